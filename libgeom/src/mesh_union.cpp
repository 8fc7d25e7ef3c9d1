// The only CGAL corefinement in the library: kept in this one file for build time.
#include "sartor/geom/mesh_union.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <future>
#include <string>
#include <vector>

#include "sartor/geom/error.hpp"

namespace sartor::geom {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

SurfaceMesh toSurfaceMesh(const TriangleMesh& mesh, size_t index, SelfIntersectionCheck check) {
  checkIndices(mesh, "mesh union input " + std::to_string(index));
  SurfaceMesh out;
  std::vector<SurfaceMesh::Vertex_index> v;
  v.reserve(static_cast<size_t>(mesh.nVertices()));
  for (Eigen::Index i = 0; i < mesh.nVertices(); ++i) {
    v.push_back(out.add_vertex({mesh.vertices(i, 0), mesh.vertices(i, 1), mesh.vertices(i, 2)}));
  }
  for (Eigen::Index f = 0; f < mesh.nFaces(); ++f) {
    if (out.add_face(v[mesh.faces(f, 0)], v[mesh.faces(f, 1)], v[mesh.faces(f, 2)]) == SurfaceMesh::null_face()) {
      throw InvalidInput("mesh union: input " + std::to_string(index) + " is not manifold at face " + std::to_string(f));
    }
  }
  if (!CGAL::is_closed(out)) throw InvalidInput("mesh union: input " + std::to_string(index) + " is not closed");
  if (check == SelfIntersectionCheck::WholeInputs && PMP::does_self_intersect(out)) throw InvalidInput("mesh union: input " + std::to_string(index) + " intersects itself");
  if (!PMP::is_outward_oriented(out)) throw InvalidInput("mesh union: input " + std::to_string(index) + " faces inwards");
  return out;
}

TriangleMesh toTriangleMesh(const SurfaceMesh& mesh) {
  TriangleMesh out;
  out.vertices.resize(static_cast<Eigen::Index>(mesh.number_of_vertices()), 3);
  std::vector<int> index(mesh.num_vertices(), -1);  // over all slots, removed ones included
  int n = 0;
  for (const auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    out.vertices.row(n) << p.x(), p.y(), p.z();
    index[v.idx()] = n++;
  }
  out.faces.resize(static_cast<Eigen::Index>(mesh.number_of_faces()), 3);
  Eigen::Index f = 0;
  for (const auto face : mesh.faces()) {
    int k = 0;
    for (const auto v : CGAL::vertices_around_face(mesh.halfedge(face), mesh)) out.faces(f, k++) = index[v.idx()];
    ++f;
  }
  return out;
}

}  // namespace

TriangleMesh meshUnion(const std::vector<TriangleMesh>& meshes, SelfIntersectionCheck check) {
  if (meshes.empty()) return {};
  // Each input converted and checked (closed, no self-intersection, outward) on a thread of
  // its own; the corefinements then run one after the other.
  std::vector<std::future<SurfaceMesh>> checked;
  for (size_t i = 0; i < meshes.size(); ++i) {
    checked.push_back(std::async(std::launch::async, [&meshes, i, check] { return toSurfaceMesh(meshes[i], i, check); }));
  }
  SurfaceMesh result = checked.front().get();
  for (size_t i = 1; i < meshes.size(); ++i) {
    SurfaceMesh part = checked[i].get();
    SurfaceMesh out;
    bool closed = false;
    try {
      // The faces near the intersection checked here whatever `check` says: the
      // corefinement needs them sound.
      closed = PMP::corefine_and_compute_union(result, part, out, PMP::parameters::throw_on_self_intersection(true));
    } catch (const PMP::Corefinement::Self_intersection_exception&) {
      throw InvalidInput("mesh union: input " + std::to_string(i) + " or the union before it intersects itself where they meet");
    }
    if (!closed) throw InvalidInput("mesh union: the union with input " + std::to_string(i) + " is not a closed manifold surface");
    result = std::move(out);
  }
  result.collect_garbage();
  return toTriangleMesh(result);
}

}  // namespace sartor::geom
