#pragma once

#include <vector>

#include "sartor/geom/mesh.hpp"

namespace sartor::geom {

/// How much of each input meshUnion checks for self-intersections.
enum class SelfIntersectionCheck {
  WholeInputs,          ///< every face of every input (a box-intersection pass per input)
  NearTheIntersection,  ///< only the faces the corefinement meets: for inputs known to be
                        ///< sound away from their overlap, at a fraction of the cost
};

/// The boolean union of closed, self-intersection-free, outward-oriented triangle meshes
/// (exact predicates, corefinement): one watertight, manifold mesh of their outer surface.
/// Throws sartor::InvalidInput naming the mesh (by index) that is not closed or intersects
/// itself, or when the union fails. Only the faces of each mesh near the next one are
/// corefined (the parts of a body meet over a small share of their surfaces); where faces lie
/// on each other, the whole meshes are. Cost: O(#F) per pair, and O(#F log #F) over the
/// faces near the overlap.
[[nodiscard]] TriangleMesh meshUnion(const std::vector<TriangleMesh>& meshes,
                                     SelfIntersectionCheck check = SelfIntersectionCheck::WholeInputs);

}  // namespace sartor::geom
