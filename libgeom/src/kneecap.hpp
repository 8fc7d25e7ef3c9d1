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
/// right) between heights lo and hi, on `mesh` (floor at y = 0, facing +z) and its `sweep`.
/// The profile is fitted to the mesh's vertices on the front of the leg (within 30 mm across
/// of the leg loop's centroid, in front of it) rather than read off the sections' extremes,
/// which 1 mm of vertex noise moves by as much as a kneecap stands out. At each height c a
/// bump exp(−t²/2σ²) (t = y − c, σ = 40 mm: the kneecap and the soft parts round it) on the
/// plane-and-parabola of the leg's front, z ≈ a + b t + A bump(t) + d u + e u² (u across from
/// the centroid), is fitted by weighted least squares (biweights over ±110 mm up and down and
/// ±30 mm across); the
/// bump's amplitude A, its prominence, is how far the front stands out at c beyond the line
/// of the leg's taper and lean there. The kneecap is where the prominence is greatest
/// (refined by a parabola through the 1 mm grid's neighbours): a matched filter. Not found
/// where no prominence reaches 0.5 mm, or where the sweep has no leg loop on that side over
/// most of the range. O(#V) plus (hi − lo) / 1 mm fits of the vertices round them.
[[nodiscard]] Kneecap findKneecap(const TriangleMesh& mesh, const BodySweep& sweep, int side, double lo, double hi);

}  // namespace sartor::geom
