#pragma once

#include <vector>

#include "sartor/geom/mesh.hpp"

namespace sartor::geom {

/// The distance (mm) from each of `points` to the nearest point of `surface`'s triangles, by
/// CGAL's AABB tree: the error of a reconstruction's vertices against the true surface.
/// Throws sartor::InvalidInput for a surface without faces. O((#F + #points) log #F).
[[nodiscard]] std::vector<double> distancesToSurface(const Vertices& points, const TriangleMesh& surface);

}  // namespace sartor::geom
