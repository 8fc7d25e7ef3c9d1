#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "sartor/scan/board.hpp"
#include "sartor/scan/board_image.hpp"

namespace sartor::scan {

/// The board's corners found in one image.
struct BoardObservation {
  std::string imageName;
  int imageWidth = 0, imageHeight = 0;       ///< the image's size (px)
  std::vector<int> cornerIds;                ///< which corner of boardCorners(board) each pixel is
  std::vector<Eigen::Vector2d> pixels;       ///< sub-pixel corner positions (px, OpenCV's: pixel centres at integers)
};

/// How a chessboard's corners are found.
enum class ChessboardCorners {
  SectorBased,  ///< cv::findChessboardCornersSB with CALIB_CB_ACCURACY, falling back to SubPixel where it finds nothing
  SubPixel,     ///< cv::findChessboardCorners then cv::cornerSubPix (half-window 11 px, 30 iterations), as OpenCV's calibration sample does
};

/// Finds the board in an image; nullopt when it is not there (or not whole, for a chessboard).
/// - Chessboard: by `method`. On exact renders SectorBased corners are within ≈ 0.04 px RMS of
///   the truth, SubPixel's ≈ 0.06 px; SubPixel reproduces the results OpenCV published for its
///   sample images (SectorBased's fallback shrinks the half-window where squares are small). All corners, in the order of boardCorners(board): OpenCV's
///   order is turned round when the square before corner 0 is white, so that the same physical
///   corner has the same id in every view (stereo and rig calibration need that).
/// - ChArUco: cv::aruco::detectMarkers, refineDetectedMarkers, interpolateCornersCharuco; the
///   corners found (at least 6, not all on one line), by id, moved by (−0.5, −0.5) px with
///   OpenCV 4.6, whose corners are that far off (on exact renders and on its own photographs).
[[nodiscard]] std::optional<BoardObservation> detectBoard(const CalibrationBoard& board, const BoardImage& image,
                                                        ChessboardCorners method = ChessboardCorners::SectorBased);

}  // namespace sartor::scan
