#pragma once

#include <Eigen/Core>

#include <vector>

#include "sartor/geom/mesh.hpp"

namespace sartor::geom {

/// The component (faces joined through shared vertices) of each face, numbered from 0 in
/// decreasing number of faces. O(#F α(#V)).
[[nodiscard]] std::vector<int> faceComponents(const TriangleMesh& mesh);

/// The mesh without its components of fewer than `share` of the largest's faces (the
/// fragments a scan's noise leaves beside the surface), the vertices they alone used dropped
/// and the rest renumbered in order; normals and colours follow their vertices.
[[nodiscard]] TriangleMesh withoutSmallComponents(const TriangleMesh& mesh, double share = 0.01);

}  // namespace sartor::geom
