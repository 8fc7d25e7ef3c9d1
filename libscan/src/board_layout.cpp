#include "sartor/scan/board_layout.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "charuco_opencv.hpp"

namespace sartor::scan {
namespace {

BoardLayout chessboardLayout(const CalibrationBoard& board) {
  const double s = board.squareMm;
  BoardLayout layout;
  layout.pattern = {-s, -s, board.columns * s, board.rows * s};
  layout.paper = {-2.0 * s, -2.0 * s, (board.columns + 1) * s, (board.rows + 1) * s};
  // Square (i, j) spans [(i-1)s, i s] × [(j-1)s, j s]; square (0, 0) is black.
  for (int j = 0; j <= board.rows; ++j) {
    for (int i = 0; i <= board.columns; ++i) {
      if ((i + j) % 2 == 0) layout.black.push_back({(i - 1) * s, (j - 1) * s, i * s, j * s});
    }
  }
  return layout;
}

BoardLayout charucoLayout(const CalibrationBoard& board) {
  const auto charuco = detail::charucoBoard(board);
  const double s = board.squareMm;
  BoardLayout layout;
  layout.pattern = {0.0, 0.0, board.columns * s, board.rows * s};
  layout.paper = {-0.5 * s, -0.5 * s, (board.columns + 0.5) * s, (board.rows + 0.5) * s};
  // Every white square holds a marker: the squares whose centre no marker covers are black.
  for (int j = 0; j < board.rows; ++j) {
    for (int i = 0; i < board.columns; ++i) {
      const double cx = (i + 0.5) * s, cy = (j + 0.5) * s;
      const bool marked = std::any_of(charuco->objPoints.begin(), charuco->objPoints.end(), [&](const std::vector<cv::Point3f>& m) {
        const double mx = 0.25 * (m[0].x + m[1].x + m[2].x + m[3].x), my = 0.25 * (m[0].y + m[1].y + m[2].y + m[3].y);
        return std::abs(mx - cx) < 0.25 * s && std::abs(my - cy) < 0.25 * s;
      });
      if (!marked) layout.black.push_back({i * s, j * s, (i + 1) * s, (j + 1) * s});
    }
  }
  // Each marker's cells: the canonical marker image at one pixel per cell, its pixel (r, c)
  // placed between corner 0 (top left of the image), corner 1 (top right) and corner 3 (bottom left).
  const int cells = charuco->dictionary->markerSize + 2;
  for (size_t m = 0; m < charuco->objPoints.size(); ++m) {
    cv::Mat bits;
    charuco->dictionary->drawMarker(charuco->ids[m], cells, bits, 1);
    const cv::Point3f o = charuco->objPoints[m][0];
    const cv::Point3f u = (charuco->objPoints[m][1] - o) * (1.0f / static_cast<float>(cells));
    const cv::Point3f v = (charuco->objPoints[m][3] - o) * (1.0f / static_cast<float>(cells));
    for (int r = 0; r < cells; ++r) {
      for (int c = 0; c < cells; ++c) {
        if (bits.at<uint8_t>(r, c) != 0) continue;
        const cv::Point3f a = o + u * static_cast<float>(c) + v * static_cast<float>(r);
        const cv::Point3f b = a + u + v;
        layout.black.push_back({std::min<double>(a.x, b.x), std::min<double>(a.y, b.y), std::max<double>(a.x, b.x),
                                std::max<double>(a.y, b.y)});
      }
    }
  }
  return layout;
}

}  // namespace

BoardLayout boardLayout(const CalibrationBoard& board) {
  validateBoard(board);
  return board.kind == BoardKind::Chessboard ? chessboardLayout(board) : charucoLayout(board);
}

}  // namespace sartor::scan
