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
  /// Live frames (IntrinsicCalibrator): a view whose corners are on average closer than this to
  /// those of a view already kept adds nothing and is rejected (px; 0 keeps every view).
  double minCornerMotionPx = 0.0;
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

/// Calibration from frames as they arrive, e.g. a live camera's: each frame is searched when it
/// is added and kept when the board is in it, so that a user interface can say at once whether
/// a view counted; calibrate() then uses the views kept so far.
///
///     IntrinsicCalibrator calibrator(board, 640, 480, {.minCornerMotionPx = 20});
///     while (calibrator.nViews() < 20) calibrator.addFrame(nextInfraredFrame());
///     const CameraCalibration c = calibrator.calibrate();
class IntrinsicCalibrator {
 public:
  /// Throws sartor::InvalidInput for a board validateBoard refuses or a size that is not positive.
  IntrinsicCalibrator(const CalibrationBoard& board, int width, int height, const CalibrationOptions& options = {});

  /// Searches the frame; true when its view was kept. A frame of another size, without the
  /// board, or too like a kept view is rejected with the reason (see rejected()).
  bool addFrame(const BoardImage& frame);
  /// Keeps corners found elsewhere, under the same rules as addFrame.
  bool addObservation(BoardObservation observation);

  [[nodiscard]] int nViews() const { return static_cast<int>(views_.size()); }
  [[nodiscard]] const std::vector<BoardObservation>& views() const { return views_; }
  [[nodiscard]] const std::vector<RejectedImage>& rejected() const { return rejected_; }

  /// calibrateFromObservations over the views kept, with the rejected frames listed. Throws
  /// sartor::InvalidInput when fewer than options.minViews were kept (the message lists the rejected).
  [[nodiscard]] CameraCalibration calibrate() const;

 private:
  CalibrationBoard board_;
  int width_, height_;
  CalibrationOptions options_;
  std::vector<BoardObservation> views_;
  std::vector<RejectedImage> rejected_;
};

}  // namespace sartor::scan
