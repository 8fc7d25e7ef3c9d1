#pragma once

#include <array>
#include <vector>

#include "sartor/geom/mesh.hpp"

namespace sartor::geom {

/// The faces of two meshes that may touch each other: those whose bounding boxes share a cell
/// of a uniform grid with a face of the other mesh. Any two faces that intersect have
/// overlapping boxes, and overlapping boxes share a cell, so every intersecting pair is among
/// them; the rest of each mesh is at least a cell's worth from the other one's surface.
/// O(#F · cells per face) with hashing. `cell` in mm, > 0.
struct FacesNearEachOther {
  std::vector<char> inA;  ///< per face of a: 1 where it is near b
  std::vector<char> inB;  ///< per face of b: 1 where it is near a
};
[[nodiscard]] FacesNearEachOther facesNearEachOther(const TriangleMesh& a, const TriangleMesh& b, double cell);

}  // namespace sartor::geom
