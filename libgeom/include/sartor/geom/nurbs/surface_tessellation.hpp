#pragma once

#include "sartor/geom/mesh.hpp"
#include "sartor/geom/nurbs/surface.hpp"

namespace sartor::geom::nurbs {

struct TessellationOptions {
  double chordalTolerance = 0.1;  ///< largest distance (mm) between the surface and a triangle edge
  int maxSegmentsPerDirection = 4096;
  double maxEdgeLength = 0.0;     ///< mm: grid edges longer than this are split too (0: no limit)
  bool normals = true;            ///< the exact unit normal at every vertex (off: `normals` empty)
};

/// A triangle mesh of a surface with its exact unit normals, one per vertex (unless asked not).
struct SurfaceTessellation {
  TriangleMesh mesh;
  Vertices normals;
  int segmentsU = 0;
  int segmentsV = 0;
};

/// Tessellates on a rectilinear parameter grid that contains every knot, splitting a grid
/// interval while the surface strays from its chord at the interval's middle by more than
/// the tolerance or is longer than maxEdgeLength (checked along every grid line of the other
/// direction), and both intervals
/// of a cell whose diagonal strays by more (checked at its middle). Each grid cell gives
/// two triangles, counter-clockwise seen from the side Su × Sv points to. O(grid size).
[[nodiscard]] SurfaceTessellation tessellate(const Surface& surface, const TessellationOptions& options = {});

}  // namespace sartor::geom::nurbs
