#pragma once

#include <span>

#include "sartor/scan/board_detection.hpp"
#include "sartor/scan/board_image.hpp"
#include "sartor/scan/calibration_result.hpp"

namespace sartor::scan {

/// What calibrateCamera estimates and fixes.
struct CalibrationOptions {
  bool fixAspectRatio = false;     ///< fx = fy (CALIB_FIX_ASPECT_RATIO, as OpenCV's sample results were made)
  bool zeroTangentDistortion = false;  ///< p1 = p2 = 0 (CALIB_ZERO_TANGENT_DIST)
  bool fixK3 = false;              ///< k3 = 0 (CALIB_FIX_K3)
  int minViews = 3;                ///< fewer accepted views than this is an error
  ChessboardCorners chessboardCorners = ChessboardCorners::SectorBased;  ///< how calibrateCamera finds a chessboard's corners
};

/// Intrinsic calibration from images of a board: each image is searched (detectBoard), those
/// of another size than most images and those without the board are rejected, by name and
/// with the reason; the rest calibrate (cv::calibrateCamera, or cv::aruco::calibrateCameraCharuco
/// for ChArUco). The result keeps the RMS of each view and overall.
/// Throws sartor::InvalidInput when fewer than options.minViews images remain (the message lists
/// the rejected ones).
[[nodiscard]] CameraCalibration calibrateCamera(const CalibrationBoard& board, std::span<const BoardImage> images,
                                                const CalibrationOptions& options = {});

/// The same from corners already found (live frames, or corners a test perturbed): every
/// observation must be of a `width` × `height` image; the rejected list stays empty.
[[nodiscard]] CameraCalibration calibrateFromObservations(const CalibrationBoard& board, std::span<const BoardObservation> observations,
                                                          int width, int height, const CalibrationOptions& options = {});

}  // namespace sartor::scan
