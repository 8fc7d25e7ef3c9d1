#pragma once

#include "sartor/scan/depth_frame.hpp"

namespace sartor::scan {

/// The frame's depth smoothed by a bilateral filter (Tomasi and Manduchi 1998), as
/// KinectFusion smooths each raw frame before it registers it (Newcombe et al. 2011): each
/// return the weighted mean of the returns within `radiusPx` pixels, weighted by a Gaussian of
/// their distance in the image (σ radiusPx / 2) and of their difference in depth (σ `rangeMm`),
/// so that a surface's noise is averaged out while its edges, where the depth jumps by many
/// σ, stay. A pixel without a return keeps none, and lends nothing to its neighbours. Colour
/// and infrared are kept as they are. For registration, not fusion: fusion averages the raw
/// noise itself. Throws sartor::InvalidInput for a malformed frame, a radius outside 1–15 or
/// a range that is not positive. O(#pixels · radiusPx²).
[[nodiscard]] DepthFrame smoothDepth(const DepthFrame& frame, double rangeMm, int radiusPx = 3);

}  // namespace sartor::scan
