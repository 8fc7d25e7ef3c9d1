// sartor-cli calibrate stereo: a depth sensor's depth-to-colour extrinsics (R, T) from pairs of
// infrared and colour images of a board taken at the same moments, written as OpenCV
// FileStorage YAML with the keys of OpenCV's stereo_calib sample.
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <sstream>

#include "calibration_board_option.hpp"
#include "calibration_images.hpp"
#include "commands.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/scan/calibration_file.hpp"
#include "sartor/scan/calibration_stereo.hpp"

namespace sartor::cli {
namespace {

struct StereoArgs {
  std::vector<std::string> pairs;  // infrared, colour, infrared, colour, ...
  std::string depthCamera, colourCamera;
  BoardOptions board;
  bool refineIntrinsics = false;
  std::string sensorUri, sensorName;
  std::string output;
};

int calibrateStereo(const Output& output, const StereoArgs& args, const scan::CalibrationBoard& board) {
  const scan::CameraCalibration depth = scan::loadCalibration(args.depthCamera);
  const scan::CameraCalibration colour = scan::loadCalibration(args.colourCamera);
  std::vector<scan::BoardImage> infrared, colourImages;
  std::vector<scan::RejectedImage> unreadable;
  for (size_t i = 0; i + 1 < args.pairs.size(); i += 2) {
    try {
      scan::BoardImage a = scan::readBoardImage(args.pairs[i]);
      scan::BoardImage b = scan::readBoardImage(args.pairs[i + 1]);
      infrared.push_back(std::move(a)), colourImages.push_back(std::move(b));
    } catch (const sartor::FileError& e) {
      unreadable.push_back({std::filesystem::path(args.pairs[i]).filename().string(), std::string("unreadable pair: ") + e.what()});
    }
  }
  scan::StereoOptions options;
  options.refineIntrinsics = args.refineIntrinsics;
  scan::StereoCalibration s = scan::calibrateDepthToColour(board, infrared, colourImages, depth.intrinsics, colour.intrinsics, options);
  s.rejected.insert(s.rejected.begin(), unreadable.begin(), unreadable.end());
  const std::string uri = args.sensorUri.empty() ? depth.sensorUri : args.sensorUri;
  const std::string name = args.sensorName.empty() ? depth.sensorName : args.sensorName;
  scan::saveStereoCalibration(args.output, s, uri, name);
  std::cerr << "wrote " << args.output << '\n';

  const Eigen::Matrix3d r = s.firstToSecond.linear();
  const Eigen::Vector3d t = s.firstToSecond.translation();
  const double angle = Eigen::AngleAxisd(r).angle() * 180.0 / std::numbers::pi;
  std::ostringstream text;
  text << "depth-to-colour extrinsics from " << s.nPairs << " of " << args.pairs.size() / 2 << " pairs (" << boardSpec(board) << ", square "
       << fixed(board.squareMm, 1) << " mm)" << (args.refineIntrinsics ? ", both cameras' intrinsics refined" : "") << '\n'
       << "X_colour = R X_depth + T\n";
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) {
    text << (i == 0 ? "R  " : "   ") << std::setw(10) << fixed(r(i, 0), 6) << std::setw(10) << fixed(r(i, 1), 6) << std::setw(10) << fixed(r(i, 2), 6)
         << (i == 0 ? "   (a turn of " + fixed(angle, 3) + "°)" : std::string()) << '\n';
    rows.push_back({r(i, 0), r(i, 1), r(i, 2)});
  }
  text << "T  (" << fixed(t.x(), 2) << ", " << fixed(t.y(), 2) << ", " << fixed(t.z(), 2) << ") mm\n"
       << "rms " << fixed(s.rms, 3) << " px\n";
  const nlohmann::json rejected = listRejected(s.rejected, "pair", text);
  output.result(text.str(), {{"board", boardSpec(board)},
                             {"pairs", s.nPairs},
                             {"R", rows},
                             {"T", {t.x(), t.y(), t.z()}},
                             {"rotation_deg", angle},
                             {"rms_px", s.rms},
                             {"rejected", rejected},
                             {"output", args.output}});
  if (!s.rejected.empty()) Output::warning(std::to_string(s.rejected.size()) + " of " + std::to_string(args.pairs.size() / 2) + " pairs rejected");
  return 0;
}

}  // namespace

void addCalibrateStereoCommand(CLI::App& calibrate, const Output& output, Action& action) {
  auto* command = calibrate.add_subcommand(
      "stereo", "A depth sensor's depth-to-colour extrinsics from pairs of infrared and colour images of a board taken at the same moments");
  auto args = std::make_shared<StereoArgs>();
  command->add_option("--pairs", args->pairs, "IR COLOUR [IR COLOUR ...]: each infrared image followed by the colour image taken with it")
      ->check(CLI::ExistingFile)
      ->required();
  command->add_option("--depth-camera", args->depthCamera, "The infrared (depth) camera's calibration (sartor-cli calibrate)")
      ->check(CLI::ExistingFile)
      ->required();
  command->add_option("--colour-camera", args->colourCamera, "The colour camera's calibration (sartor-cli calibrate)")
      ->check(CLI::ExistingFile)
      ->required();
  addBoardOptions(*command, args->board);
  command->add_flag("--refine-intrinsics", args->refineIntrinsics, "Refine both cameras' intrinsics with the extrinsics (they start from the files')");
  command->add_option("--sensor-uri", args->sensorUri, "The sensor's identity written with the calibration (default: the depth camera file's)");
  command->add_option("--sensor-name", args->sensorName, "The sensor's name written with the calibration (default: the depth camera file's)");
  command->add_option("-o,--output", args->output, "The stereo calibration to write (.yml: M1 D1 M2 D2 R T)")->required();
  command->callback([&output, &action, args] {
    if (args->pairs.size() % 2 != 0) {
      throw CLI::ValidationError("--pairs", "takes pairs of images, infrared then colour; " + std::to_string(args->pairs.size()) + " given");
    }
    if (args->board.board.empty()) throw CLI::RequiredError("--board");
    if (args->board.square.empty()) throw CLI::RequiredError("--square");
    const scan::CalibrationBoard board = boardFrom(args->board.board, "--board", args->board);
    action = [&output, args, board] { return calibrateStereo(output, *args, board); };
  });
}

}  // namespace sartor::cli
