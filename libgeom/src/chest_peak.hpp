#pragma once
// Private to libgeom's body measurement: the bust level of a flat (male) chest.

#include <optional>

#include "body_sweep.hpp"

namespace sartor::geom {

/// On a flat chest the most forward trunk point below the armpits is the belly; the bust
/// (nipple) level is the pectoral muscle's peak instead: going down from `top` to `bottom`,
/// the first local maximum of the trunk's front profile (its most forward point at 0.02–0.06
/// of the stature from the midline, on `side`: +1 the body's left, −1 its right) that stands
/// out by at least 1.5 mm from the hollow below it. The point at that level's most forward
/// point of the band, or none.
[[nodiscard]] std::optional<Eigen::Vector3d> pectoralPeak(const BodySweep& sweep, double top, double bottom, int side);

}  // namespace sartor::geom
