#pragma once
// Conversions between libscan's calibration types and OpenCV's; private to libscan.
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <vector>

#include "sartor/scan/board_detection.hpp"
#include "sartor/scan/camera_intrinsics.hpp"

namespace sartor::scan::detail {

/// The board points of an observation's corners, in its order.
[[nodiscard]] std::vector<cv::Point3f> objectPoints(const std::vector<Eigen::Vector3d>& corners, const BoardObservation& observation);
[[nodiscard]] std::vector<cv::Point2f> imagePoints(const BoardObservation& observation);

[[nodiscard]] cv::Mat cameraMatrix(const CameraIntrinsics& camera);
[[nodiscard]] cv::Mat distortionCoefficients(const CameraIntrinsics& camera);

/// A rigid transform from OpenCV's rotation vector (or matrix) and translation.
[[nodiscard]] Eigen::Isometry3d pose(const cv::Mat& rotation, const cv::Mat& translation);

}  // namespace sartor::scan::detail
