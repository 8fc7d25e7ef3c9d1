// Exact geodesics on meshes through CGAL's Surface_mesh_shortest_path; the only translation
// unit that instantiates it.
#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>

#include <algorithm>
#include <iterator>

#include "sartor/geom/error.hpp"
#include "sartor/geom/surface_curve_length.hpp"

namespace sartor::geom {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Traits = CGAL::Surface_mesh_shortest_path_traits<Kernel, Mesh>;
using ShortestPath = CGAL::Surface_mesh_shortest_path<Traits>;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
using AabbTraits = CGAL::AABB_traits<Kernel, Primitive>;
using Tree = CGAL::AABB_tree<AabbTraits>;

Mesh toSurfaceMesh(const TriangleMesh& mesh) {
  Mesh out;
  std::vector<Mesh::Vertex_index> v;
  v.reserve(static_cast<size_t>(mesh.nVertices()));
  for (Eigen::Index i = 0; i < mesh.nVertices(); ++i) v.push_back(out.add_vertex({mesh.vertices(i, 0), mesh.vertices(i, 1), mesh.vertices(i, 2)}));
  for (Eigen::Index f = 0; f < mesh.nFaces(); ++f) {
    const auto face = out.add_face(v[static_cast<size_t>(mesh.faces(f, 0))], v[static_cast<size_t>(mesh.faces(f, 1))],
                                   v[static_cast<size_t>(mesh.faces(f, 2))]);
    if (face == Mesh::null_face()) throw InvalidInput("geodesic: face " + std::to_string(f) + " makes the mesh non-manifold");
  }
  return out;
}

// The faces near the straight segment from a to b (a capsule round it): a geodesic between
// body landmarks stays within half their distance of it, and the exact algorithm's cost grows
// faster than the number of faces, so it runs on this patch only.
TriangleMesh patchAround(const TriangleMesh& mesh, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double margin = 0.5 * (b - a).norm() + 20.0;
  const Eigen::Vector3d lo = a.cwiseMin(b).array() - margin, hi = a.cwiseMax(b).array() + margin;
  const Eigen::Vector3d ab = b - a;
  const double abLength2 = std::max(ab.squaredNorm(), 1e-12);
  const auto distanceToSegment = [&](const Eigen::Vector3d& p) {
    const double t = std::clamp((p - a).dot(ab) / abLength2, 0.0, 1.0);
    return (p - (a + t * ab)).norm();
  };
  std::vector<int> newIndex(static_cast<size_t>(mesh.nVertices()), -1);
  std::vector<Eigen::Vector3i> faces;
  TriangleMesh patch;
  std::vector<Eigen::Vector3d> vertices;
  for (Eigen::Index f = 0; f < mesh.nFaces(); ++f) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) c += mesh.vertices.row(mesh.faces(f, k)).transpose() / 3.0;
    if ((c.array() < lo.array()).any() || (c.array() > hi.array()).any() || distanceToSegment(c) > margin) continue;
    Eigen::Vector3i face;
    for (int k = 0; k < 3; ++k) {
      int& v = newIndex[static_cast<size_t>(mesh.faces(f, k))];
      if (v < 0) v = static_cast<int>(vertices.size()), vertices.emplace_back(mesh.vertices.row(mesh.faces(f, k)).transpose());
      face[k] = v;
    }
    faces.push_back(face);
  }
  patch.vertices.resize(static_cast<Eigen::Index>(vertices.size()), 3);
  for (size_t i = 0; i < vertices.size(); ++i) patch.vertices.row(static_cast<Eigen::Index>(i)) = vertices[i].transpose();
  patch.faces.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (size_t i = 0; i < faces.size(); ++i) patch.faces.row(static_cast<Eigen::Index>(i)) = faces[i].transpose();
  return patch;
}

}  // namespace

SurfaceCurve geodesic(const TriangleMesh& mesh, const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  if (mesh.nFaces() == 0) throw InvalidInput("geodesic: the mesh is empty");
  checkIndices(mesh, "geodesic");
  const TriangleMesh patch = patchAround(mesh, from, to);
  if (patch.nFaces() == 0) throw InvalidInput("geodesic: the mesh has no faces near the two points");
  const Mesh surface = toSurfaceMesh(patch);
  ShortestPath shortest(surface);
  Tree tree;
  shortest.build_aabb_tree(tree);
  const auto source = shortest.locate<AabbTraits>(Kernel::Point_3(from.x(), from.y(), from.z()), tree);
  const auto target = shortest.locate<AabbTraits>(Kernel::Point_3(to.x(), to.y(), to.z()), tree);
  shortest.add_source_point(source);
  std::vector<Kernel::Point_3> path;
  shortest.shortest_path_points_to_source_points(target.first, target.second, std::back_inserter(path));
  SurfaceCurve curve;
  curve.length = shortest.shortest_distance_to_source_points(target.first, target.second).first;
  if (curve.length < 0.0) throw InvalidInput("geodesic: the two points lie on parts of the mesh that do not connect");
  for (auto it = path.rbegin(); it != path.rend(); ++it) curve.points.emplace_back(it->x(), it->y(), it->z());
  return curve;
}

}  // namespace sartor::geom
