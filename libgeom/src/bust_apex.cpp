#include "bust_apex.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <optional>

namespace sartor::geom {
namespace {

constexpr double kHeight = 10.0, kAcross = 35.0, kDepth = 20.0;  // mm
constexpr int kSteps = 4;

// The paraboloid fitted about `centre`: its z across, z(u) = c0 + c1 u + c2 u², and the reach
// of its points in u; none where too few points are there.
struct Fit {
  double c0, c1, c2;
  double lo, hi;
  [[nodiscard]] double at(double u) const { return c0 + c1 * u + c2 * u * u; }
};
std::optional<Fit> fitAbout(const BodySweep& sweep, const Eigen::Vector3d& centre, int side) {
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
  if (!c.allFinite()) return std::nullopt;
  return Fit{c(0), c(1), c(2), lo, hi};
}

}  // namespace

Eigen::Vector3d bustApex(const BodySweep& sweep, const Eigen::Vector3d& peak, int side) {
  // Fitted again about the vertex found: the window about a peak off to one side of a flat
  // front leans the vertex towards it. Where the front about the point is flat or hollow
  // across (no vertex inside the window: a man's flat pectoral between its apex and the
  // sternum, where noise put the most forward point), half the window uphill, and again.
  // (Stopping there put the small man's bust points 10 mm nearer together under noise.)
  Eigen::Vector3d apex = peak;
  for (int k = 0; k < kSteps; ++k) {
    const auto f = fitAbout(sweep, apex, side);
    if (!f) break;
    double u = f->c2 < 0.0 ? -f->c1 / (2.0 * f->c2) : 1e300;
    if (!(u > f->lo && u < f->hi)) {
      if (f->c1 == 0.0) break;
      u = (f->c1 > 0.0 ? 0.5 : -0.5) * kAcross;
    }
    apex.x() += u, apex.z() = f->at(u);
    if (std::abs(u) < 0.5) break;
  }
  return apex;
}

}  // namespace sartor::geom
