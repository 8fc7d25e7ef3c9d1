// sartor-cli calibrate turntable: a turntable's axis in a still camera's frame from images of a
// board fixed on the turntable at several angles, written as OpenCV FileStorage YAML.
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "calibration_board_option.hpp"
#include "calibration_images.hpp"
#include "commands.hpp"
#include "sartor/core/turntable_calibration.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/scan/calibration_file.hpp"
#include "sartor/scan/calibration_turntable.hpp"

namespace sartor::cli {
namespace {

struct TurntableArgs {
  std::vector<std::string> images;
  std::string camera;
  std::string depthToColour;
  BoardOptions board;
  std::string sensorUri, sensorName;
  std::string output;
};

std::string vector3(const Eigen::Vector3d& v, int digits) {
  return "(" + fixed(v.x(), digits) + ", " + fixed(v.y(), digits) + ", " + fixed(v.z(), digits) + ")";
}

int calibrateTurntable(const Output& output, const TurntableArgs& args, const scan::CalibrationBoard& board) {
  core::TurntableCalibrationInput input{{args.images.begin(), args.images.end()}, args.camera, board, std::nullopt, args.sensorUri, args.sensorName};
  if (!args.depthToColour.empty()) input.depthToColour = args.depthToColour;
  const scan::TurntableCalibration c = core::calibrateTurntable(input);
  scan::saveTurntableCalibration(args.output, c);
  std::cerr << "wrote " << args.output << '\n';

  const scan::TurntableAxis& axis = c.axis;
  std::ostringstream text;
  text << "turntable axis from " << c.viewNames.size() << " of " << args.images.size() << " images (" << boardSpec(board) << ", square "
       << fixed(board.squareMm, 1) << " mm), camera " << c.camera.width << "x" << c.camera.height << '\n';
  size_t width = 5;
  for (const std::string& name : c.viewNames) width = std::max(width, name.size());
  text << "  " << std::left << std::setw(static_cast<int>(width)) << "image" << std::right << std::setw(11) << "angle (°)" << std::setw(10) << "rms (mm)"
       << '\n';
  nlohmann::json views = nlohmann::json::array();
  for (size_t v = 0; v < c.viewNames.size(); ++v) {
    text << "  " << std::left << std::setw(static_cast<int>(width)) << c.viewNames[v] << std::right << std::setw(10) << fixed(axis.anglesDeg[v], 2)
         << std::setw(10) << (v == 0 ? std::string("ref") : fixed(axis.viewRmsMm[v], 3)) << '\n';
    views.push_back({{"image", c.viewNames[v]}, {"angle_deg", axis.anglesDeg[v]}, {"rms_mm", axis.viewRmsMm[v]}});
  }
  text << "axis direction " << vector3(axis.direction, 5) << " through " << vector3(axis.point, 1) << " mm, in the "
       << (args.depthToColour.empty() ? "camera's frame" : "depth camera's frame") << "\n"
       << "rms " << fixed(axis.rmsMm, 3) << " mm (the board's corners from a pure turn about the axis)\n";
  const nlohmann::json rejected = listRejected(c.rejected, "image", text);
  output.result(text.str(), {{"board", boardSpec(board)},
                             {"square_mm", board.squareMm},
                             {"axis_direction", {axis.direction.x(), axis.direction.y(), axis.direction.z()}},
                             {"axis_point_mm", {axis.point.x(), axis.point.y(), axis.point.z()}},
                             {"rms_mm", axis.rmsMm},
                             {"views", views},
                             {"rejected", rejected},
                             {"output", args.output}});
  if (!c.rejected.empty()) Output::warning(std::to_string(c.rejected.size()) + " of " + std::to_string(args.images.size()) + " images rejected");
  return 0;
}

}  // namespace

void addCalibrateTurntableCommand(CLI::App& calibrate, const Output& output, Action& action) {
  auto* command = calibrate.add_subcommand(
      "turntable", "A turntable's axis from images of a board fixed on it, seen by one still camera as the turntable turns one way");
  auto args = std::make_shared<TurntableArgs>();
  command->add_option("images", args->images, "Images of the board at several angles, in the order the turntable turned")
      ->check(CLI::ExistingFile)
      ->required();
  command->add_option("--camera", args->camera, "The still camera's calibration (sartor-cli calibrate; for scan record: the depth camera's)")
      ->check(CLI::ExistingFile)
      ->required();
  command->add_option("--depth-to-colour", args->depthToColour,
                      "The images are a depth sensor's colour camera's (--camera): write the axis in its depth camera's frame, through "
                      "these extrinsics (sartor-cli calibrate stereo)")
      ->check(CLI::ExistingFile);
  addBoardOptions(*command, args->board);
  command->add_option("--sensor-uri", args->sensorUri, "The sensor's identity written with the calibration (default: the camera file's)");
  command->add_option("--sensor-name", args->sensorName, "The sensor's name written with the calibration (default: the camera file's)");
  command->add_option("-o,--output", args->output, "The turntable calibration to write (.yml)")->required();
  command->callback([&output, &action, args] {
    if (args->board.board.empty()) throw CLI::RequiredError("--board");
    if (args->board.square.empty()) throw CLI::RequiredError("--square");
    const scan::CalibrationBoard board = boardFrom(args->board.board, "--board", args->board);
    action = [&output, args, board] { return calibrateTurntable(output, *args, board); };
  });
}

}  // namespace sartor::cli
