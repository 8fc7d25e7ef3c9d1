#include "sartor/scan/calibration_turntable.hpp"

#include <Eigen/SVD>
#include <cmath>
#include <numbers>

#include "sartor/geom/error.hpp"

namespace sartor::scan {

TurntableAxis fitTurntableAxis(std::span<const Eigen::Isometry3d> boardToCamera, std::span<const Eigen::Vector3d> corners) {
  const size_t n = boardToCamera.size();
  if (n < 2) throw InvalidInput("turntable axis: needs the board at 2 angles at least, has " + std::to_string(n));
  std::vector<Eigen::Isometry3d> motions;
  for (size_t k = 1; k < n; ++k) motions.push_back(boardToCamera[k] * boardToCamera[0].inverse());

  // Direction: the vector every R_k leaves in place.
  Eigen::MatrixXd stacked(3 * motions.size(), 3);
  for (size_t k = 0; k < motions.size(); ++k) stacked.block<3, 3>(3 * static_cast<Eigen::Index>(k), 0) = motions[k].linear() - Eigen::Matrix3d::Identity();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(stacked, Eigen::ComputeFullV);
  if (svd.singularValues()(1) < 1e-6) throw InvalidInput("turntable axis: the board does not turn between the views");
  Eigen::Vector3d direction = svd.matrixV().col(2).normalized();
  // Oriented so that the turn from the first view to the last is positive.
  const Eigen::AngleAxisd last(motions.back().linear());
  if (last.axis().dot(direction) * last.angle() < 0.0) direction = -direction;

  // Point: (I - R_k) p = t_k for every k, and d·p = d·(the board's mean position).
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Eigen::Isometry3d& t : boardToCamera) centre += t.translation();
  centre /= static_cast<double>(n);
  Eigen::MatrixXd a(3 * motions.size() + 1, 3);
  Eigen::VectorXd b(3 * motions.size() + 1);
  for (size_t k = 0; k < motions.size(); ++k) {
    a.block<3, 3>(3 * static_cast<Eigen::Index>(k), 0) = Eigen::Matrix3d::Identity() - motions[k].linear();
    b.segment<3>(3 * static_cast<Eigen::Index>(k)) = motions[k].translation();
  }
  a.row(a.rows() - 1) = direction.transpose();
  b(b.rows() - 1) = direction.dot(centre);
  TurntableAxis axis;
  axis.direction = direction;
  axis.point = a.colPivHouseholderQr().solve(b);

  // Angles about the fitted axis, and how well a pure rotation about it explains each view.
  const std::vector<Eigen::Vector3d> origin{Eigen::Vector3d::Zero()};
  const std::span<const Eigen::Vector3d> probe = corners.empty() ? std::span<const Eigen::Vector3d>(origin) : corners;
  axis.anglesDeg.push_back(0.0);
  double sum = 0.0;
  size_t count = 0;
  for (size_t k = 0; k < motions.size(); ++k) {
    const Eigen::Matrix3d& r = motions[k].linear();
    // The angle of R about `direction`: atan2 of the rotated perpendicular's components.
    const Eigen::Vector3d u = direction.unitOrthogonal();
    const Eigen::Vector3d ru = r * u;
    const double angle = std::atan2(direction.dot(u.cross(ru)), u.dot(ru));
    axis.anglesDeg.push_back(angle * 180.0 / std::numbers::pi);
    const Eigen::AngleAxisd turn(angle, direction);
    for (const Eigen::Vector3d& c : probe) {
      const Eigen::Vector3d at0 = boardToCamera[0] * c;
      const Eigen::Vector3d predicted = turn * (at0 - axis.point) + axis.point;
      sum += (predicted - boardToCamera[k + 1] * c).squaredNorm();
      ++count;
    }
  }
  axis.rmsMm = std::sqrt(sum / static_cast<double>(count));
  return axis;
}

}  // namespace sartor::scan
