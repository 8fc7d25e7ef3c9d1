#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace sartor::scan {

/// A turntable under the subject: it turns in `steps` equal steps about a vertical axis (the
/// project frame's +Y) through `axisPoint`, counter-clockwise seen from above; the sensor
/// stays where it is. View k is taken after k steps, at angle 2π·k / steps.
struct Turntable {
  Eigen::Vector3d axisPoint = Eigen::Vector3d::Zero();  ///< mm, any point of the axis
  int steps = 8;

  /// The angle of view k (radians). Throws sartor::InvalidInput when steps < 1.
  [[nodiscard]] double angle(int view) const;
  /// The subject's motion at view k: a subject point x is at axisPoint + R_y(angle)(x − axisPoint).
  [[nodiscard]] Eigen::Isometry3d subjectMotion(int view) const;
  /// The equivalent pose of the sensor in the subject's own frame at view k, for a sensor at
  /// `sensorPose` (camera to world): subjectMotion(view)⁻¹ · sensorPose. Rendering the unturned
  /// subject from it gives view k.
  [[nodiscard]] Eigen::Isometry3d cameraPoseInSubject(int view, const Eigen::Isometry3d& sensorPose) const;
};

}  // namespace sartor::scan
