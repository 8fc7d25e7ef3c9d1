#pragma once
// Private to libgeom's body measurement: the back's midline profile round the neck, fitted to
// the mesh's vertices rather than read off one sagittal cut.

#include <vector>

#include "sartor/geom/section.hpp"

namespace sartor::geom {

/// The back midline z(y) sampled every 1 mm from `from` up to `to` (the body's floor at
/// y = 0, its back towards −z).
struct BackMidline {
  double from = 0.0;
  std::vector<double> z;  ///< 1e300 where the profile is not known
  /// Linear between the samples; 1e300 outside them or next to an unknown one.
  [[nodiscard]] double at(double y) const;
};

/// At each height y, the value at x = 0, t = 0 of the weighted least-squares surface
/// z ≈ a + b t + c t² + e x² (t = y' − y, biweight in t over ±15 mm, widened where fewer
/// than 40 vertices fall in it) through the vertices within 30 mm of the midline and within
/// 20 mm of the back of the sagittal section `sagittal` (x = 0). Read off the cut alone, the
/// profile is one vertex deep: on a scan's mesh (edges of 10-15 mm on the GarmentCode
/// bodies) 1 mm of vertex noise bends it by as much as the back bends into the neck. On a
/// clean mesh the fit stays within a few tenths of a millimetre of the cut. Where fewer than
/// 5 vertices lie on either side of y, or the fit is more than 3 mm off the cut, the cut's
/// own back. On a dense mesh only every k-th vertex by height is used, at most about 160 in
/// a window. O(#V) plus the samples.
[[nodiscard]] BackMidline backMidline(const TriangleMesh& mesh, const Section& sagittal, double from, double to);

}  // namespace sartor::geom
