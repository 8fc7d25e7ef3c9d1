#include "sartor/scan/turntable.hpp"

#include <numbers>
#include <string>

#include "sartor/geom/error.hpp"

namespace sartor::scan {

double Turntable::angle(int view) const {
  if (steps < 1) throw InvalidInput("turntable: " + std::to_string(steps) + " steps, expected at least 1");
  return 2.0 * std::numbers::pi * static_cast<double>(view) / static_cast<double>(steps);
}

Eigen::Isometry3d Turntable::subjectMotion(int view) const {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  motion.linear() = Eigen::AngleAxisd(angle(view), Eigen::Vector3d::UnitY()).toRotationMatrix();
  motion.translation() = axisPoint - motion.linear() * axisPoint;
  return motion;
}

Eigen::Isometry3d Turntable::cameraPoseInSubject(int view, const Eigen::Isometry3d& sensorPose) const {
  return subjectMotion(view).inverse(Eigen::Isometry) * sensorPose;
}

}  // namespace sartor::scan
