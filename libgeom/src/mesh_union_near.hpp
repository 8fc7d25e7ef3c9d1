#pragma once

#include <cstddef>
#include <optional>

#include "sartor/geom/mesh.hpp"

namespace sartor::geom {

/// The union of two closed, outward meshes by corefining only the faces of each that lie
/// near the other; every patch between the intersection curves is then kept or dropped by
/// whether it lies inside the other mesh. None where a patch's side cannot be told (faces
/// lying on each other) or the result would not be watertight: meshUnion then takes CGAL's
/// boolean union of the whole meshes. `index` names b in messages.
[[nodiscard]] std::optional<TriangleMesh> unionNearTheOverlap(const TriangleMesh& a, const TriangleMesh& b, std::size_t index);

}  // namespace sartor::geom
