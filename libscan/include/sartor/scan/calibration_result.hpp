#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "sartor/scan/board.hpp"
#include "sartor/scan/camera_intrinsics.hpp"

namespace sartor::scan {

/// One image that took part in a calibration.
struct CalibratedView {
  std::string imageName;
  double rms = 0.0;                  ///< its reprojection error: RMS over its corners of the pixel distance (px)
  int nCorners = 0;
  Eigen::Isometry3d boardToCamera = Eigen::Isometry3d::Identity();  ///< the board's pose in the camera (mm)
};

/// An image left out of a calibration, and why.
struct RejectedImage {
  std::string imageName;
  std::string reason;  ///< e.g. "no chessboard:9x6 found", "is 320x240, the others 640x480"
};

/// A camera's intrinsic calibration, with what it was computed from.
struct CameraCalibration {
  CameraIntrinsics intrinsics;
  double rms = 0.0;  ///< over all corners of all views (px): OpenCV's avg_reprojection_error
  std::vector<CalibratedView> views;
  std::vector<RejectedImage> rejected;
  CalibrationBoard board;
  int flags = 0;                ///< the cv::calibrateCamera flags used
  std::string sensorUri;        ///< the sensor's identity, e.g. its OpenNI2 URI
  std::string sensorName;
  std::string calibrationTime;  ///< as OpenCV's sample writes it (strftime "%c"), local time
};

}  // namespace sartor::scan
