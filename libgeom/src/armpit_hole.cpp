// The armpit's level over a hole, from the closing of the gap between arm and trunk.
#include "armpit_hole.hpp"

#include <algorithm>
#include <utility>
#include <vector>

namespace sartor::geom {

std::optional<Eigen::Vector3d> armpitAboveHole(const BodySweep& sweep, size_t levelIndex, int side) {
  // The sweep's level just below the armpit found (no further cut of the mesh).
  const auto& levels = sweep.levels();
  const Level& at = levels[levelIndex];
  const auto t = sweep.trunk(at), a = sweep.arm(at, side);
  if (!(t && at.loops[*t].bridged) && !(a && at.loops[*a].bridged)) return std::nullopt;
  std::vector<std::pair<double, double>> samples;  // (y, gap), highest first
  std::vector<Eigen::Vector2d> trunks;           // the trunk's side x and centre z there
  for (size_t k = levelIndex + 1; k-- > 0 && samples.size() < 4;) {
    const auto tk = sweep.trunk(levels[k]), ak = sweep.arm(levels[k], side);
    if (!tk || !ak || levels[k].loops[*tk].bridged || levels[k].loops[*ak].bridged) continue;
    const LoopInfo &trunk = levels[k].loops[*tk], &arm = levels[k].loops[*ak];
    const double gap = side > 0 ? arm.min.x() - trunk.max.x() : trunk.min.x() - arm.max.x();
    if (gap <= 0.0) continue;
    samples.emplace_back(levels[k].y, gap);
    trunks.emplace_back(side > 0 ? trunk.max.x() : trunk.min.x(), trunk.centroid.y());
  }
  if (samples.size() < 3) return std::nullopt;
  double sy = 0, sg = 0, syy = 0, syg = 0;
  for (const auto& [y, g] : samples) sy += y, sg += g, syy += y * y, syg += y * g;
  const double n = static_cast<double>(samples.size());
  const double slope = (n * syg - sy * sg) / (n * syy - sy * sy);
  if (!(slope < 0.0)) return std::nullopt;
  const double root = -(sg - slope * sy) / n / slope;
  // Between the highest whole level with a gap and a little above it; on the side of the
  // trunk extrapolated likewise (at the height found, the bridged trunk takes in the arm).
  const double y = std::clamp(root, samples.front().first, samples.front().first + 0.03 * sweep.stature());
  Eigen::Vector2d st = Eigen::Vector2d::Zero(), syt = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < samples.size(); ++i) st += trunks[i], syt += samples[i].first * trunks[i];
  const Eigen::Vector2d trunkSlope = (n * syt - sy * st) / (n * syy - sy * sy);
  const Eigen::Vector2d trunk = st / n + trunkSlope * (y - sy / n);
  return Eigen::Vector3d(trunk.x(), y, trunk.y());
}

}  // namespace sartor::geom
