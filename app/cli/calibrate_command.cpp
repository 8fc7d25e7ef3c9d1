// sartor-cli calibrate: a camera's intrinsics from images of a board, written as OpenCV
// FileStorage YAML; or, with --print-board, the board as a PDF to print at 1:1.
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "calibration_board_option.hpp"
#include "calibration_images.hpp"
#include "commands.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/scan/board_pdf.hpp"
#include "sartor/scan/calibration_file.hpp"
#include "sartor/scan/calibration_intrinsics.hpp"

namespace sartor::cli {
namespace {

struct CalibrateArgs {
  std::vector<std::string> images;
  BoardOptions board;
  std::string printBoard;
  std::string corners = "sector";
  bool fixAspectRatio = false;
  std::string sensorUri, sensorName;
  std::string output;
};

int printBoard(const Output& output, const CalibrateArgs& args, const scan::CalibrationBoard& board) {
  const scan::BoardPage page = scan::boardPage(board);
  scan::writeBoardPdf(args.output, board);
  std::cerr << "wrote " << args.output << '\n';
  std::string text = boardSpec(board) + ", square " + fixed(board.squareMm, 1) + " mm";
  if (board.kind == scan::BoardKind::Charuco) text += ", marker " + fixed(board.markerMm, 1) + " mm, dictionary " + board.dictionary;
  text += ", on " + page.name + ": print at actual size and check the 100 mm line";
  nlohmann::json json{{"board", boardSpec(board)}, {"square_mm", board.squareMm}, {"page", page.name}, {"output", args.output}};
  if (board.kind == scan::BoardKind::Charuco) json["marker_mm"] = board.markerMm, json["dictionary"] = board.dictionary;
  output.result(text, json);
  return 0;
}

int calibrate(const Output& output, const CalibrateArgs& args, const scan::CalibrationBoard& board) {
  std::vector<scan::RejectedImage> unreadable;
  const std::vector<scan::BoardImage> images = readBoardImages(args.images, unreadable);
  if (images.empty()) throw sartor::InvalidInput("none of the " + std::to_string(args.images.size()) + " files is an image");
  scan::CalibrationOptions options;
  options.fixAspectRatio = args.fixAspectRatio;
  options.chessboardCorners = args.corners == "subpixel" ? scan::ChessboardCorners::SubPixel : scan::ChessboardCorners::SectorBased;
  scan::CameraCalibration c = scan::calibrateCamera(board, images, options);
  c.rejected.insert(c.rejected.begin(), unreadable.begin(), unreadable.end());
  c.sensorUri = args.sensorUri;
  c.sensorName = args.sensorName;
  c.calibrationTime = scan::calibrationTimeNow();
  scan::saveCalibration(args.output, c);
  std::cerr << "wrote " << args.output << '\n';

  const scan::CameraIntrinsics& k = c.intrinsics;
  std::ostringstream text;
  text << "calibrated from " << c.views.size() << " of " << args.images.size() << " images (" << boardSpec(board) << ", square "
       << fixed(board.squareMm, 1) << " mm), " << k.width << "x" << k.height << '\n';
  size_t width = 5;
  for (const scan::CalibratedView& v : c.views) width = std::max(width, v.imageName.size());
  text << "  " << std::left << std::setw(static_cast<int>(width)) << "image" << std::right << std::setw(10) << "rms (px)" << std::setw(9) << "corners"
       << '\n';
  nlohmann::json views = nlohmann::json::array();
  for (const scan::CalibratedView& v : c.views) {
    text << "  " << std::left << std::setw(static_cast<int>(width)) << v.imageName << std::right << std::setw(10) << fixed(v.rms, 3)
         << std::setw(9) << v.nCorners << '\n';
    views.push_back({{"image", v.imageName}, {"rms_px", v.rms}, {"corners", v.nCorners}});
  }
  text << "overall rms " << fixed(c.rms, 3) << " px\n"
       << "fx " << fixed(k.fx, 2) << "  fy " << fixed(k.fy, 2) << "  cx " << fixed(k.cx, 2) << "  cy " << fixed(k.cy, 2) << " (px)\n"
       << "distortion k1 " << fixed(k.distortion[0], 5) << "  k2 " << fixed(k.distortion[1], 5) << "  p1 " << fixed(k.distortion[2], 5)
       << "  p2 " << fixed(k.distortion[3], 5) << "  k3 " << fixed(k.distortion[4], 5) << '\n';
  const nlohmann::json rejected = listRejected(c.rejected, "image", text);
  output.result(text.str(), {{"board", boardSpec(board)},
                             {"square_mm", board.squareMm},
                             {"image_width", k.width},
                             {"image_height", k.height},
                             {"rms_px", c.rms},
                             {"fx", k.fx},
                             {"fy", k.fy},
                             {"cx", k.cx},
                             {"cy", k.cy},
                             {"distortion", k.distortion},
                             {"views", views},
                             {"rejected", rejected},
                             {"output", args.output}});
  if (!c.rejected.empty()) Output::warning(std::to_string(c.rejected.size()) + " of " + std::to_string(args.images.size()) + " images rejected");
  return 0;
}

}  // namespace

void addCalibrateCommand(CLI::App& app, const Output& output, Action& action) {
  auto* command = app.add_subcommand("calibrate",
                                     "Calibrate a camera from images of a board, or print a board; `calibrate turntable` and `calibrate stereo` "
                                     "for extrinsics");
  auto args = std::make_shared<CalibrateArgs>();
  command->add_option("images", args->images, "Images of the board (PNG, JPEG, ...), one camera, one size")->check(CLI::ExistingFile);
  addBoardOptions(*command, args->board, "Side of a square, e.g. 25mm (required to calibrate; to print: 25mm for a chessboard, 40mm for ChArUco)");
  command->add_option("--print-board", args->printBoard, "Write this board (same syntax as --board) as a PDF to print at 1:1, instead of calibrating");
  command->add_option("--corners", args->corners, "Chessboard corners: sector (findChessboardCornersSB) or subpixel (as OpenCV's sample)")
      ->check(CLI::IsMember({"sector", "subpixel"}))
      ->capture_default_str();
  command->add_flag("--fix-aspect-ratio", args->fixAspectRatio, "Estimate fx = fy (CALIB_FIX_ASPECT_RATIO)");
  command->add_option("--sensor-uri", args->sensorUri, "The sensor's identity written with the calibration, e.g. its OpenNI2 URI");
  command->add_option("--sensor-name", args->sensorName, "The sensor's name written with the calibration");
  // Not required() here: `calibrate turntable ... -o` gives the subcommand's own.
  command->add_option("-o,--output", args->output, "The calibration (.yml) or, with --print-board, the PDF");
  addCalibrateTurntableCommand(*command, output, action);
  addCalibrateStereoCommand(*command, output, action);
  command->callback([&output, &action, args, command] {
    if (!command->get_subcommands().empty()) return;  // a subcommand ran
    if (args->output.empty()) throw CLI::RequiredError("--output");
    if (!args->printBoard.empty()) {
      if (!args->images.empty() || !args->board.board.empty()) throw CLI::ValidationError("--print-board", "prints a board: give no images and no --board");
      const scan::CalibrationBoard board = boardFrom(args->printBoard, "--print-board", args->board);
      action = [&output, args, board] { return printBoard(output, *args, board); };
      return;
    }
    if (args->board.board.empty()) throw CLI::RequiredError("--board");
    if (args->board.square.empty()) throw CLI::RequiredError("--square");
    if (args->images.empty()) throw CLI::RequiredError("images");
    const scan::CalibrationBoard board = boardFrom(args->board.board, "--board", args->board);
    action = [&output, args, board] { return calibrate(output, *args, board); };
  });
}

}  // namespace sartor::cli
