#pragma once
// A board fixed on the synthetic scene's turntable, rendered as its depth camera sees it at
// known angles: the truth the turntable calibration tests recover.
#include <Eigen/Geometry>
#include <numbers>
#include <string>
#include <vector>

#include "board_views.hpp"
#include "sartor/scan/board_render.hpp"
#include "sartor/scan/synthetic_scene.hpp"
#include "sartor/scan/synthetic_sensor.hpp"

namespace sartor::testing {

struct TurntableBoardViews {
  scan::SyntheticScene scene;  ///< the turntable's axis: the world's Y axis; the sensor 1.5 m from it, 1 m up
  scan::CalibrationBoard board{scan::BoardKind::Chessboard, 9, 6, 60.0};  ///< 600 × 420 mm
  scan::CameraIntrinsics camera = scan::primeSenseIntrinsics();
  std::vector<double> anglesDeg;
  std::vector<scan::BoardImage> images;
  Eigen::Vector3d direction;  ///< the true axis in the camera's frame (up: the camera's −Y)
  Eigen::Vector3d point;      ///< a point of it, in the camera's frame (the world's origin)
};

/// The board 250 mm in front of the axis, 1 m up, facing the sensor at angle 0, rendered at
/// each of `anglesDeg` (counter-clockwise seen from above, as the synthetic turntable turns) by
/// the depth camera, or by another camera (`camera`, at X_camera = depthToCamera · X_depth);
/// the true axis is in the depth camera's frame either way.
inline TurntableBoardViews renderTurntableBoard(const std::vector<double>& anglesDeg, const scan::CameraIntrinsics& camera = scan::primeSenseIntrinsics(),
                                                const Eigen::Isometry3d& depthToCamera = Eigen::Isometry3d::Identity()) {
  TurntableBoardViews v;
  v.camera = camera;
  v.scene.distance = 1500.0, v.scene.height = 1000.0;
  v.anglesDeg = anglesDeg;
  const Eigen::Isometry3d sensor = v.scene.sensorPose();
  const Eigen::Isometry3d worldToCamera = sensor.inverse(Eigen::Isometry);
  v.direction = worldToCamera.linear() * Eigen::Vector3d::UnitY();
  v.point = worldToCamera * Eigen::Vector3d::Zero();
  const Eigen::Isometry3d boardInWorld = sensor * boardPose(v.board, 0, 0, 0, {0.0, 0.0, 1250.0});
  const scan::BoardRenderer renderer(v.camera, {.samplesPerPixel = 34});
  for (double angle : anglesDeg) {
    const Eigen::Isometry3d turn(Eigen::AngleAxisd(angle * std::numbers::pi / 180.0, Eigen::Vector3d::UnitY()));
    v.images.push_back(renderer.render(v.board, depthToCamera * worldToCamera * turn * boardInWorld, "angle" + std::to_string(static_cast<int>(angle)) + ".png"));
  }
  return v;
}

/// The angle between two directions (°).
inline double angleBetweenDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / std::numbers::pi;
}

/// The distance of `p` from the line through `q` along the unit `d`.
inline double distanceFromLine(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& d) {
  const Eigen::Vector3d o = p - q;
  return (o - o.dot(d) * d).norm();
}

}  // namespace sartor::testing
