// The armpit's level over a hole, from the closing of the gap between arm and trunk.
#include "armpit_hole.hpp"

#include <algorithm>
#include <utility>
#include <vector>

namespace sartor::geom {
namespace {

constexpr double kShortBridge = 0.005;  // of the stature

}  // namespace

std::optional<Eigen::Vector3d> armpitAboveHole(const BodySweep& sweep, size_t levelIndex, int side) {
  // The sweep's level just below the armpit found (no further cut of the mesh).
  const auto& levels = sweep.levels();
  const Level& at = levels[levelIndex];
  const auto t = sweep.trunk(at), a = sweep.arm(at, side);
  if (!(t && at.loops[*t].bridged) && !(a && at.loops[*a].bridged)) return std::nullopt;
  // The arm's inner side and the trunk's side, each fitted over its own four highest whole
  // levels: the hole round the armpit reaches further down the trunk's side than the arm's,
  // which leans away from it, and the arm's side steepens towards the armpit (about 25 mm
  // below it on the grid's mannequins), so every level of the arm counts. (The gap fitted
  // only where both loops were whole came out 1.4-7.5 mm too high there.) A loop bridged
  // over a few millimetres only, a face or two of the hole's rim, counts as whole: the
  // bridge's chord lies within a tenth of a millimetre of a limb's surface.
  const auto whole = [&](const Level& l, size_t i) {
    return !l.loops[i].bridged || l.section.contours[l.loops[i].contour].bridgedLength <= kShortBridge * sweep.stature();
  };
  std::vector<std::pair<double, double>> armX, trunkX, trunkZ;  // (y, x / z), highest first
  for (size_t k = levelIndex + 1; k-- > 0 && (armX.size() < 4 || trunkX.size() < 4);) {
    const auto tk = sweep.trunk(levels[k]), ak = sweep.arm(levels[k], side);
    if (ak && whole(levels[k], *ak) && armX.size() < 4) {
      const LoopInfo& arm = levels[k].loops[*ak];
      armX.emplace_back(levels[k].y, side > 0 ? arm.min.x() : arm.max.x());
    }
    if (tk && whole(levels[k], *tk) && trunkX.size() < 4) {
      const LoopInfo& trunk = levels[k].loops[*tk];
      trunkX.emplace_back(levels[k].y, side > 0 ? trunk.max.x() : trunk.min.x());
      trunkZ.emplace_back(levels[k].y, trunk.centroid.y());
    }
  }
  if (armX.size() < 3 || trunkX.size() < 3) return std::nullopt;
  const StraightLine arm = fitStraightLine(armX), trunk = fitStraightLine(trunkX);
  // The gap side·(arm − trunk) = 0.
  const double slope = side * (arm.slope - trunk.slope);
  if (!(slope < 0.0)) return std::nullopt;
  const double root = -side * (arm.intercept - trunk.intercept) / slope;
  // Between the highest whole level of the arm and a little above it; on the side of the
  // trunk extrapolated likewise (at the height found, the bridged trunk takes in the arm).
  const double y = std::clamp(root, armX.front().first, armX.front().first + 0.03 * sweep.stature());
  return Eigen::Vector3d(trunk.at(y), y, fitStraightLine(trunkZ).at(y));
}

}  // namespace sartor::geom
