#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

namespace sartor::scan {

/// The printed pattern a camera is calibrated against.
enum class BoardKind {
  Chessboard,  ///< black and white squares; OpenCV finds its inner corners
  Charuco,     ///< a chessboard with an ArUco marker in each white square; corners found by id
};

/// A calibration board. The board frame: X along the columns, Y along the rows, Z = 0 on the
/// board's surface; lengths in mm.
/// - Chessboard: `columns` × `rows` **inner corners** (OpenCV's pattern size; "9x6" has 10 × 7
///   squares). Inner corner (i, j) lies at (i·square, j·square, 0); the square diagonally before
///   corner (0, 0) is black. Use columns ≠ rows, or the detected order can be transposed.
/// - ChArUco: `columns` × `rows` **squares** (cv::aruco::CharucoBoard's squaresX, squaresY),
///   markers of `markerMm` from `dictionary`; corners and frame are OpenCV's.
struct CalibrationBoard {
  BoardKind kind = BoardKind::Chessboard;
  int columns = 9;
  int rows = 6;
  double squareMm = 25.0;
  double markerMm = 0.0;               ///< ChArUco only: the marker's side (mm)
  std::string dictionary = "6x6_250";  ///< ChArUco only: an OpenCV predefined dictionary, e.g. "6x6_250"
};

/// Parses a board as the command line gives it: "chessboard:9x6" (inner corners) or
/// "charuco:5x7" (squares), with its square size, and for ChArUco the marker size and dictionary.
/// Throws sartor::InvalidInput naming the spec and what was expected.
[[nodiscard]] CalibrationBoard parseBoard(std::string_view spec, double squareMm, double markerMm = 0.0,
                                          std::string_view dictionary = "6x6_250");

/// "chessboard:9x6" or "charuco:5x7".
[[nodiscard]] std::string boardSpec(const CalibrationBoard& board);

/// Throws sartor::InvalidInput when the board cannot exist (too few corners, a non-positive
/// size, a marker that does not fit in its square, an unknown dictionary or too few markers in it).
void validateBoard(const CalibrationBoard& board);

/// A length with its unit, "25mm", "2.5cm", "0.025m" or a bare number of millimetres, in mm.
/// Throws sartor::InvalidInput for anything else.
[[nodiscard]] double parseLengthMm(std::string_view text);

/// The board's corners in the board frame (mm, z = 0), indexed by corner id: row by row for a
/// chessboard, OpenCV's ChArUco corner ids for ChArUco.
[[nodiscard]] std::vector<Eigen::Vector3d> boardCorners(const CalibrationBoard& board);

/// The dictionaries `CalibrationBoard::dictionary` accepts ("4x4_50" … "7x7_1000", "aruco_original").
[[nodiscard]] std::vector<std::string> charucoDictionaryNames();

}  // namespace sartor::scan
