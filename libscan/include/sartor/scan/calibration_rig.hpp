#pragma once

#include <Eigen/Geometry>
#include <span>
#include <vector>

#include "sartor/scan/board_detection.hpp"
#include "sartor/scan/camera_intrinsics.hpp"

namespace sartor::scan {

/// The board's pose in a calibrated camera from one observation (cv::solvePnP, iterative):
/// board frame → camera frame (mm). Throws sartor::InvalidInput with fewer than 4 corners.
[[nodiscard]] Eigen::Isometry3d estimateBoardPose(const CalibrationBoard& board, const BoardObservation& observation,
                                                  const CameraIntrinsics& camera);

/// Where each sensor of a rig is relative to the first.
struct RigCalibration {
  std::vector<Eigen::Isometry3d> sensorToFirst;  ///< X_first = sensorToFirst[i] · X_i (mm); the first is the identity
  std::vector<double> rotationSpreadDeg;         ///< per sensor, the largest disagreement of one placement with the mean (°)
  std::vector<double> translationSpreadMm;       ///< … and in translation (mm)
};

/// Rig extrinsics from a board seen by every sensor at once, at one or more placements:
/// `observations[sensor][placement]`, each sensor with its intrinsics. Each placement gives each
/// sensor's pose relative to the first (through the board's pose in both); the placements are
/// averaged (rotations as quaternions). Throws sartor::InvalidInput when the lists do not match.
[[nodiscard]] RigCalibration calibrateRig(const CalibrationBoard& board, const std::vector<std::vector<BoardObservation>>& observations,
                                          std::span<const CameraIntrinsics> cameras);

}  // namespace sartor::scan
