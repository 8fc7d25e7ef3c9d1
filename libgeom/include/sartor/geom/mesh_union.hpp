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
/// itself, or when the union fails. Cost: O(#F log #F) per pair, in practice seconds for
/// a few hundred thousand faces.
[[nodiscard]] TriangleMesh meshUnion(const std::vector<TriangleMesh>& meshes,
                                     SelfIntersectionCheck check = SelfIntersectionCheck::WholeInputs);

}  // namespace sartor::geom
