#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "sartor/geom/mesh.hpp"

namespace sartor::geom {

/// The patches of a mesh between its cut edges: faces are in one patch where a path across
/// edges that are not cuts joins them. Returns each face's patch, numbered from 0, and the
/// number of patches. `cuts` are edges as vertex pairs, in either order.
struct MeshPatches {
  std::vector<int> ofFace;
  int count = 0;
};
[[nodiscard]] MeshPatches patchesBetweenCuts(const TriangleMesh& mesh, const std::vector<std::pair<int, int>>& cuts);

/// Whether `p` is inside the closed mesh `closed`, by the parity of the faces a ray from it
/// along +x crosses; none where the ray passes too near an edge or a vertex to tell.
[[nodiscard]] std::optional<bool> containsPoint(const TriangleMesh& closed, const Eigen::Vector3d& p);

}  // namespace sartor::geom
