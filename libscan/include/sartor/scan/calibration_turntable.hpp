#pragma once

#include <Eigen/Geometry>
#include <span>
#include <vector>

namespace sartor::scan {

/// A turntable's rotation axis in a camera's frame.
struct TurntableAxis {
  Eigen::Vector3d direction = Eigen::Vector3d::UnitY();  ///< unit; the views turn positively about it
  Eigen::Vector3d point = Eigen::Vector3d::Zero();       ///< on the axis, level with the board's mean position (mm)
  std::vector<double> anglesDeg;  ///< each view's angle from the first (°)
  double rmsMm = 0.0;             ///< how far the board's corners are from a pure rotation about the axis (RMS, mm)
};

/// Fits the axis of a turntable from the poses of a board fixed on it, seen by a still camera at
/// several angles (board frame → camera frame, e.g. estimateBoardPose). Each view's motion from
/// the first, M_k = T_k T_0⁻¹, is a rotation R_k about the axis: the direction is the null
/// vector of the stacked (R_k − I) (least squares), the point solves the stacked
/// (I − R_k) p = t_k, held in the plane through the board's mean position. `corners` (board
/// frame, mm) measure the residual; without them the board's origin does.
/// Throws sartor::InvalidInput with fewer than 2 poses or when they do not turn.
[[nodiscard]] TurntableAxis fitTurntableAxis(std::span<const Eigen::Isometry3d> boardToCamera, std::span<const Eigen::Vector3d> corners = {});

}  // namespace sartor::scan
