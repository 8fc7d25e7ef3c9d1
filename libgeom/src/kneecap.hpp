#pragma once
// Private to libgeom's body measurement: the kneecap on a leg's front profile.

#include "body_sweep.hpp"

namespace sartor::geom {

/// The kneecap's bump on a leg's front profile.
struct Kneecap {
  bool found = false;        ///< false where the profile has no forward bump in the range
  double level = 0.0;        ///< mm: the bump's centre, y
  Eigen::Vector2d front = Eigen::Vector2d::Zero();  ///< (x, z) of the leg's front there
  double prominence = 0.0;   ///< mm: how far the bump stands forward of the profile's trend
  double confidence = 0.0;   ///< 0.5 (a faint bump) to 0.9 (a clear one)
};

/// The kneecap's centre on the front profile of one leg (side +1 the body's left, −1 its
/// right) between heights lo and hi, from the `sweep` of a body standing on y = 0, facing +z.
/// At each level the leg's front is the parabola z ≈ a + d u + e u² fitted to its loop's
/// front (u across from the loop's centroid, within 40 mm of it), taken at u = 0: the loop's
/// most forward point alone is one mesh edge deep, and 1 mm of vertex noise moves it by as
/// much as a kneecap stands out. Along that profile, at each height c a bump exp(−t²/2σ²)
/// (t = y − c, σ = 40 mm) on a straight line, a + b t + A bump(t), is fitted by weighted least
/// squares (biweight over ±110 mm); its amplitude A, the prominence, is how far the front
/// stands out at c beyond the line of the leg's taper and lean there. The kneecap is where the
/// prominence is greatest (refined by a parabola through the 1 mm grid's neighbours): a
/// matched filter. Not found where no prominence reaches 0.5 mm, or where the levels with a
/// leg loop on that side do not reach 77 mm either side of some height in the range.
/// O(levels in the range · (hi − lo) / 1 mm).
[[nodiscard]] Kneecap findKneecap(const BodySweep& sweep, int side, double lo, double hi);

}  // namespace sartor::geom
