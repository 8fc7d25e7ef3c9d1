#include "calibration_board_option.hpp"

#include <iomanip>
#include <sstream>

#include "sartor/geom/error.hpp"

namespace sartor::cli {

void addBoardOptions(CLI::App& command, BoardOptions& options, const std::string& squareHelp) {
  command.add_option("--board", options.board, "chessboard:COLSxROWS (inner corners, e.g. chessboard:9x6) or charuco:COLSxROWS (squares)");
  command.add_option("--square", options.square, squareHelp);
  command.add_option("--marker", options.marker, "ChArUco: side of a marker, e.g. 20mm (default: half the square)");
  command.add_option("--dict", options.dictionary, "ChArUco: OpenCV's dictionary of the markers")->capture_default_str();
}

scan::CalibrationBoard boardFrom(const std::string& spec, const std::string& option, const BoardOptions& options) {
  try {
    const bool charuco = spec.rfind("charuco:", 0) == 0;
    const double square = options.square.empty() ? (charuco ? 40.0 : 25.0) : scan::parseLengthMm(options.square);
    const double marker = options.marker.empty() ? (charuco ? 0.5 * square : 0.0) : scan::parseLengthMm(options.marker);
    return scan::parseBoard(spec, square, marker, options.dictionary);
  } catch (const sartor::InvalidInput& e) {
    throw CLI::ValidationError(option, e.what());
  }
}

std::string fixed(double v, int digits) { return (std::ostringstream() << std::fixed << std::setprecision(digits) << v).str(); }

}  // namespace sartor::cli
