#pragma once
// Private to libgeom's body measurement: the armpit's level where a hole hides it.

#include <optional>

#include "body_sweep.hpp"

namespace sartor::geom {

/// A depth camera does not see into the armpit, and bridging the hole there joins the arm to
/// the trunk below the real armpit. Where the loops at the sweep level `levelIndex` (the
/// first at which the arm on `side` is separate, going down; +1 the body's left) are bridged,
/// the armpit is extrapolated instead: in an A-pose the arm leaves the trunk in a V, the gap
/// between them closing linearly up to the armpit (about 1 mm per mm on the GarmentCode
/// bodies, to within 2 mm of the apex); the arm's inner side and the trunk's side are each
/// fitted linearly over their four highest whole levels at or below `levelIndex` and met,
/// the trunk's centre extrapolated likewise. Returns that point (trunk side x, height, trunk centre z), or none
/// where nothing was bridged or too few whole levels are left. Uses only the sweep's levels.
[[nodiscard]] std::optional<Eigen::Vector3d> armpitAboveHole(const BodySweep& sweep, size_t levelIndex, int side);

}  // namespace sartor::geom
