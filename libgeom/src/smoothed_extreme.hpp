#pragma once
// Private to libgeom's body measurement: the soles' and the crown's heights of a mesh, read
// through a scan's noise.

#include <Eigen/Core>

#include "sartor/geom/mesh.hpp"

namespace sartor::geom {

// The lowest (direction < 0) or highest (> 0) height of the surface, and the mean (x, z) of
// the vertices within 1 mm of it (the middle of a flat crown). A scan's noise pushes the
// extreme vertex of a dense mesh 2-3 of its standard deviations out (stature +5-6 mm under
// 1 mm of noise on the mannequin grid), so where the vertices within 25 mm of the extreme
// are noisy their heights are replaced twice by the mean of each vertex's and its
// neighbours' (in the band), about 4 times less noisy. Noise is told from curvature by the
// median second difference of the heights, |r - the neighbours' mean r| with r a vertex's
// height less its neighbours' mean, away from the band's edge: 0.03-0.12 mm on the clean
// mannequins and GarmentCode bodies, 0.38 on MakeHuman's feet, 0.72-0.95 under 1 mm of
// noise. Below 0.45 mm (and on fewer than 50 vertices) the extreme vertex itself, so a clean
// body keeps it exactly (two rings' mean would lift a GarmentCode heel by 1.4 mm); from 0.65
// mm the smoothed heights; blended between. O(#F).
struct SmoothedExtreme {
  double height;           // mm
  Eigen::Vector2d middle;  // (x, z)
  double noisy;            // 0 on a clean mesh, 1 under 0.65 mm or more of second difference
};
[[nodiscard]] SmoothedExtreme smoothedExtreme(const TriangleMesh& mesh, int direction);

}  // namespace sartor::geom
