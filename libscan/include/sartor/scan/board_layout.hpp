#pragma once

#include <vector>

#include "sartor/scan/board.hpp"

namespace sartor::scan {

/// An axis-aligned rectangle in the board frame (mm).
struct BoardRectangle {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
};

/// What a board looks like printed: white paper with black rectangles on it, in the board
/// frame (mm). The one description that the renderer and the PDF writer both draw.
struct BoardLayout {
  BoardRectangle paper;               ///< the white area: the pattern and a white margin around it
  BoardRectangle pattern;             ///< the squares' outer edge
  std::vector<BoardRectangle> black;  ///< black squares, and for ChArUco each black cell of each marker
};

/// The layout of a board: for a chessboard its squares, with a white margin of one square; for
/// ChArUco the squares without a marker and the markers' black bits (their border included),
/// taken from cv::aruco's board and dictionary, with a margin of half a square.
/// Throws sartor::InvalidInput for a board that validateBoard refuses.
[[nodiscard]] BoardLayout boardLayout(const CalibrationBoard& board);

}  // namespace sartor::scan
