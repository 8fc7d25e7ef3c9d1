#pragma once
// Private to libgeom's body measurement: where across the breast its front is most forward.

#include "body_sweep.hpp"

namespace sartor::geom {

/// The bust point `peak` (the most forward trunk point found on one side at the bust level)
/// moved across to the apex of the front there: the vertex of the paraboloid
/// z ≈ a + b u + c u² + d t + e t² (u = x − peak.x, t = y − peak.y) fitted by least squares to
/// the trunk's section points of the sweep's levels within ±10 mm of its height, ±35 mm of
/// its x on that side (`side`: +1 the body's left, −1 its right) and 20 mm of its z. A
/// breast's front is flat across, so the single most forward point of a level moved by up to
/// 10 mm under 1 mm of vertex noise; the fitted vertex stands on all of them. Fitted again
/// about each vertex found, up to four times; where the front there is flat or hollow across
/// (no vertex within the reach), 17.5 mm uphill instead. On a breast steeper on one side than
/// the other (the parametric mannequin's) the vertex lies towards the gentler side of the most
/// forward point (by 10 mm there). `peak` where too few points are within that reach.
[[nodiscard]] Eigen::Vector3d bustApex(const BodySweep& sweep, const Eigen::Vector3d& peak, int side);

}  // namespace sartor::geom
