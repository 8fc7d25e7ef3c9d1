// Point-to-surface distances on CGAL's AABB tree of triangles (the CGAL templates stay here).
#include "sartor/geom/surface_distance.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>

#include "sartor/geom/error.hpp"

namespace sartor::geom {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangle = Kernel::Triangle_3;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, std::vector<Triangle>::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

}  // namespace

std::vector<double> distancesToSurface(const Vertices& points, const TriangleMesh& surface) {
  if (surface.nFaces() == 0) throw InvalidInput("surface distance: the surface has no faces");
  const auto point = [&](int v) { return Kernel::Point_3(surface.vertices(v, 0), surface.vertices(v, 1), surface.vertices(v, 2)); };
  std::vector<Triangle> triangles;
  triangles.reserve(static_cast<size_t>(surface.nFaces()));
  for (Eigen::Index f = 0; f < surface.nFaces(); ++f) triangles.emplace_back(point(surface.faces(f, 0)), point(surface.faces(f, 1)), point(surface.faces(f, 2)));
  Tree tree(triangles.begin(), triangles.end());
  tree.accelerate_distance_queries();
  std::vector<double> out;
  out.reserve(static_cast<size_t>(points.rows()));
  for (Eigen::Index i = 0; i < points.rows(); ++i) out.push_back(std::sqrt(tree.squared_distance(Kernel::Point_3(points(i, 0), points(i, 1), points(i, 2)))));
  return out;
}

}  // namespace sartor::geom
