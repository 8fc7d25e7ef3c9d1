#include "bust_apex.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <optional>

namespace sartor::geom {
namespace {

constexpr double kHeight = 10.0, kAcross = 35.0, kDepth = 20.0;  // mm

// The paraboloid's vertex across (its u and z) about `centre`, or none.
std::optional<Eigen::Vector2d> apexAbout(const BodySweep& sweep, const Eigen::Vector3d& centre, int side) {
  Eigen::Matrix<double, 5, 5> normal = Eigen::Matrix<double, 5, 5>::Zero();
  Eigen::Matrix<double, 5, 1> rhs = Eigen::Matrix<double, 5, 1>::Zero();
  double lo = 0.0, hi = 0.0;  // the reach of the points in u
  int n = 0;
  for (const Level& level : sweep.levels()) {
    const double t = level.y - centre.y();
    if (std::abs(t) > kHeight) continue;
    const auto trunk = sweep.trunk(level);
    if (!trunk) continue;
    for (const Eigen::Vector2d& p : level.loops[*trunk].points) {
      const double u = p.x() - centre.x();
      if (p.x() * side <= 0.0 || std::abs(u) > kAcross || p.y() < centre.z() - kDepth) continue;
      Eigen::Matrix<double, 5, 1> row;
      row << 1.0, u, u * u, t, t * t;
      normal += row * row.transpose(), rhs += p.y() * row;
      lo = std::min(lo, u), hi = std::max(hi, u), ++n;
    }
  }
  if (n < 12 || !(hi - lo > kAcross)) return std::nullopt;
  const Eigen::Matrix<double, 5, 1> c = normal.ldlt().solve(rhs);
  if (!(c(2) < 0.0)) return std::nullopt;
  const double u = -c(1) / (2.0 * c(2));
  if (!(u > lo && u < hi)) return std::nullopt;
  return Eigen::Vector2d(u, c(0) + c(1) * u + c(2) * u * u);
}

}  // namespace

Eigen::Vector3d bustApex(const BodySweep& sweep, const Eigen::Vector3d& peak, int side) {
  // Fitted again about the vertex found: the window about a peak off to one side of a flat
  // front leans the vertex towards it.
  Eigen::Vector3d apex = peak;
  for (int k = 0; k < 4; ++k) {
    const auto a = apexAbout(sweep, apex, side);
    if (!a) break;
    apex.x() += a->x(), apex.z() = a->y();
    if (std::abs(a->x()) < 0.5) break;
  }
  return apex;
}

}  // namespace sartor::geom
