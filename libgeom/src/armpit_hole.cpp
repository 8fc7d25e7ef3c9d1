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
  std::vector<std::pair<double, double>> trunkX, trunkZ;  // (y, the trunk's side x / centre z) there
  for (size_t k = levelIndex + 1; k-- > 0 && samples.size() < 4;) {
    const auto tk = sweep.trunk(levels[k]), ak = sweep.arm(levels[k], side);
    if (!tk || !ak || levels[k].loops[*tk].bridged || levels[k].loops[*ak].bridged) continue;
    const LoopInfo &trunk = levels[k].loops[*tk], &arm = levels[k].loops[*ak];
    const double gap = side > 0 ? arm.min.x() - trunk.max.x() : trunk.min.x() - arm.max.x();
    if (gap <= 0.0) continue;
    samples.emplace_back(levels[k].y, gap);
    trunkX.emplace_back(levels[k].y, side > 0 ? trunk.max.x() : trunk.min.x());
    trunkZ.emplace_back(levels[k].y, trunk.centroid.y());
  }
  if (samples.size() < 3) return std::nullopt;
  const StraightLine gap = fitStraightLine(samples);
  if (!(gap.slope < 0.0)) return std::nullopt;
  const double root = -gap.intercept / gap.slope;
  // Between the highest whole level with a gap and a little above it; on the side of the
  // trunk extrapolated likewise (at the height found, the bridged trunk takes in the arm).
  const double y = std::clamp(root, samples.front().first, samples.front().first + 0.03 * sweep.stature());
  return Eigen::Vector3d(fitStraightLine(trunkX).at(y), y, fitStraightLine(trunkZ).at(y));
}

}  // namespace sartor::geom
