#pragma once

#include <Eigen/Geometry>
#include <span>
#include <string>
#include <vector>

#include "sartor/scan/board_image.hpp"
#include "sartor/scan/calibration_result.hpp"

namespace sartor::scan {

/// A turntable's rotation axis in a camera's frame.
struct TurntableAxis {
  Eigen::Vector3d direction = Eigen::Vector3d::UnitY();  ///< unit; the views turn positively about it
  Eigen::Vector3d point = Eigen::Vector3d::Zero();       ///< on the axis, level with the board's mean position (mm)
  std::vector<double> anglesDeg;  ///< each view's angle from the first (°), unwrapped: a full turn goes past 180°
  double rmsMm = 0.0;             ///< how far the board's corners are from a pure rotation about the axis (RMS, mm)
  std::vector<double> viewRmsMm;  ///< the same per view (the first, the reference, 0)
};

/// Fits the axis of a turntable from the poses of a board fixed on it, seen by a still camera at
/// several angles (board frame → camera frame, e.g. estimateBoardPose). Each view's motion from
/// the first, M_k = T_k T_0⁻¹, is a rotation R_k about the axis: the direction is the null
/// vector of the stacked (R_k − I) (least squares), the point solves the stacked
/// (I − R_k) p = t_k, held in the plane through the board's mean position. The direction is
/// the one the board turns positively about from view to view (the sum of the steps' signed
/// angles decides, so views round a full turn are oriented too). `corners` (board frame, mm)
/// measure the residual; without them the board's origin does.
/// Throws sartor::InvalidInput with fewer than 2 poses or when they do not turn.
[[nodiscard]] TurntableAxis fitTurntableAxis(std::span<const Eigen::Isometry3d> boardToCamera, std::span<const Eigen::Vector3d> corners = {});

/// A turntable calibrated from images of a board fixed on it: the axis in the still camera's
/// frame and what it was computed from.
struct TurntableCalibration {
  TurntableAxis axis;
  CameraIntrinsics camera;             ///< the camera the axis is in (its images' size)
  CalibrationBoard board;
  std::vector<std::string> viewNames;  ///< the images used, in the order of axis.anglesDeg
  std::vector<RejectedImage> rejected;
  std::string sensorUri;               ///< the sensor's identity, e.g. its OpenNI2 URI
  std::string sensorName;
  std::string calibrationTime;         ///< as OpenCV's calibration sample writes it (strftime "%c")
};

/// The turntable's axis from images of a board fixed on it, in the order the turntable turned,
/// seen by one still camera of known intrinsics: the board found in each (images of another
/// size than the camera's, or without the whole board, rejected by name), its pose by
/// estimateBoardPose, the axis by fitTurntableAxis. Throws sartor::InvalidInput when fewer than
/// 2 images remain or the board does not turn.
[[nodiscard]] TurntableCalibration calibrateTurntable(const CalibrationBoard& board, std::span<const BoardImage> images, const CameraIntrinsics& camera);

/// The same axis in another camera's frame, X_other = cameraToOther · X_camera: for an axis
/// found with a depth sensor's colour camera, cameraToOther is the depth-to-colour extrinsics'
/// inverse. The angles and residuals are the axis's own.
[[nodiscard]] TurntableAxis transformedAxis(const TurntableAxis& axis, const Eigen::Isometry3d& cameraToOther);

/// The turntable's own frame, as the project's: origin at axis.point, Y up along the axis (of
/// ±direction, the one up in the camera's image, whose Y is down), Z towards the camera (a
/// subject facing the camera at the first view faces +Z), X = Y × Z. Returns camera → turntable
/// (mm). Throws sartor::InvalidInput for a camera on the axis.
[[nodiscard]] Eigen::Isometry3d cameraToTurntable(const TurntableAxis& axis);

/// The camera's pose in the turntable's frame once the turntable has turned by `angleDeg` from
/// the first view about the calibrated axis (camera → turntable frame, mm): the subject's point x
/// of the first view is at R(angle)(x − p) + p in that view, so this is
/// cameraToTurntable(axis) · (that motion)⁻¹. Angle 0 gives cameraToTurntable(axis).
[[nodiscard]] Eigen::Isometry3d cameraPoseOnTurntable(const TurntableAxis& axis, double angleDeg);

}  // namespace sartor::scan
