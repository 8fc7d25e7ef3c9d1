#pragma once

#include <Eigen/Geometry>
#include <span>
#include <vector>

#include "sartor/scan/board_detection.hpp"
#include "sartor/scan/calibration_result.hpp"

namespace sartor::scan {

/// The rigid transform between two cameras that saw the same board at the same moments: for a
/// depth sensor, its infrared camera (the depth frame) and its colour camera.
struct StereoCalibration {
  Eigen::Isometry3d firstToSecond = Eigen::Isometry3d::Identity();  ///< X_second = firstToSecond · X_first (mm)
  double rms = 0.0;  ///< reprojection RMS over both cameras' corners (px)
  int nPairs = 0;    ///< the pairs used
  CameraIntrinsics first, second;  ///< as given, or refined with StereoOptions::refineIntrinsics
  std::vector<RejectedImage> rejected;  ///< pairs left out (named by the first image), and why
};

struct StereoOptions {
  bool refineIntrinsics = false;  ///< also refine both cameras (CALIB_USE_INTRINSIC_GUESS), not only the transform
  int minPairs = 1;
};

/// cv::stereoCalibrate over pairs of observations (the i-th of `first` with the i-th of
/// `second`), corners matched by id, with both cameras' intrinsics known (CALIB_FIX_INTRINSIC)
/// or refined jointly. Pairs with fewer than 4 common corners are rejected.
/// Throws sartor::InvalidInput when the lists differ in length or too few pairs remain.
[[nodiscard]] StereoCalibration calibrateStereo(const CalibrationBoard& board, std::span<const BoardObservation> first,
                                                std::span<const BoardObservation> second, const CameraIntrinsics& firstCamera,
                                                const CameraIntrinsics& secondCamera, const StereoOptions& options = {});

/// Depth-to-colour extrinsics from pairs of images of a board taken at the same moments: infrared
/// (the depth camera's own image) and colour. Pairs where either image lacks the board are
/// rejected by name. Throws as calibrateStereo does.
[[nodiscard]] StereoCalibration calibrateDepthToColour(const CalibrationBoard& board, std::span<const BoardImage> infrared,
                                                       std::span<const BoardImage> colour, const CameraIntrinsics& depthCamera,
                                                       const CameraIntrinsics& colourCamera, const StereoOptions& options = {});

}  // namespace sartor::scan
