#pragma once

#include "sartor/geom/mesh.hpp"
#include "sartor/geom/progress.hpp"

namespace sartor::geom {

/// What fillHoles did.
struct HoleFilling {
  TriangleMesh mesh;
  int holes = 0;            ///< boundary loops found
  int filled = 0;           ///< of them, closed
  Eigen::Index added = 0;   ///< faces added
};

/// The mesh with every hole closed by a patch that continues the surface round it: each
/// boundary loop triangulated (Liepa 2003, restricted to its 3D Delaunay triangulation),
/// refined to the density of the faces round it and faired (its curvature continued
/// smoothly from the rim), by CGAL's triangulate_refine_and_fair_hole. The faces are first
/// made a consistently oriented manifold (vertices where two sheets touch are duplicated).
/// A loop that cannot be patched is left open and counted. Normals and colours are dropped.
/// O(Σ loop size³) at worst; a loop of more than `largestHole` edges is left open (the rim of
/// a partial scan, not a hole).
[[nodiscard]] HoleFilling fillHoles(const TriangleMesh& mesh, int largestHole = 5000, const Progress& progress = {});

/// The mesh remeshed to edges of about `edgeLength` (mm) by CGAL's isotropic remeshing
/// (Botsch and Kobbelt 2004: splits, collapses, flips and tangential smoothing, `iterations`
/// rounds), its boundary kept. Throws sartor::InvalidInput for an edge length that is not
/// positive.
[[nodiscard]] TriangleMesh remeshIsotropic(const TriangleMesh& mesh, double edgeLength, int iterations = 3, const Progress& progress = {});

}  // namespace sartor::geom
