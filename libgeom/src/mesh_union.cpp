// The only CGAL corefinement in the library: kept in this one file for build time.
//
// Two bodies' parts meet over a small share of their surfaces (a limb's root inside the
// trunk). Only the faces near the other mesh are corefined; the rest of each mesh keeps its
// faces, and every patch between the intersection curves is kept or dropped whole by whether
// it lies inside the other mesh. Where that cannot be told (faces lying on each other), the
// whole meshes go through CGAL's boolean union instead.
#include "sartor/geom/mesh_union.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <functional>
#include <future>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "mesh_patches.hpp"
#include "mesh_union_near.hpp"
#include "overlap_cells.hpp"
#include "sartor/geom/error.hpp"

namespace sartor::geom {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

// The faces of `mesh` where `take` says, as a CGAL mesh, with the original index of each of
// its vertices (vertex i of the result is original[i]); none where a face cannot be added (a
// vertex whose faces there form two fans, which a halfedge mesh cannot hold).
std::optional<SurfaceMesh> surfaceMeshOf(const TriangleMesh& mesh, const std::vector<char>& take, std::vector<int>& original) {
  SurfaceMesh out;
  std::vector<SurfaceMesh::Vertex_index> v(static_cast<size_t>(mesh.nVertices()));
  std::vector<char> added(static_cast<size_t>(mesh.nVertices()), 0);
  original.clear();
  for (Eigen::Index f = 0; f < mesh.nFaces(); ++f) {
    if (!take[static_cast<size_t>(f)]) continue;
    std::array<SurfaceMesh::Vertex_index, 3> corner;
    for (int k = 0; k < 3; ++k) {
      const int i = mesh.faces(f, k);
      if (!added[static_cast<size_t>(i)]) {
        v[static_cast<size_t>(i)] = out.add_vertex({mesh.vertices(i, 0), mesh.vertices(i, 1), mesh.vertices(i, 2)});
        added[static_cast<size_t>(i)] = 1;
        original.push_back(i);
      }
      corner[static_cast<size_t>(k)] = v[static_cast<size_t>(i)];
    }
    if (out.add_face(corner[0], corner[1], corner[2]) == SurfaceMesh::null_face()) return std::nullopt;
  }
  return out;
}

SurfaceMesh wholeSurfaceMesh(const TriangleMesh& mesh, const std::string& name) {
  std::vector<int> original;
  std::optional<SurfaceMesh> out = surfaceMeshOf(mesh, std::vector<char>(static_cast<size_t>(mesh.nFaces()), 1), original);
  if (!out) throw InvalidInput("mesh union: " + name + " is not manifold at a vertex");
  return std::move(*out);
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

// One input's checks: indices, closed and manifold, outward, and where asked no
// self-intersection anywhere.
void checkInput(const TriangleMesh& mesh, size_t index, SelfIntersectionCheck check) {
  const std::string name = "mesh union: input " + std::to_string(index);
  checkIndices(mesh, name);
  const EdgeCounts edges = countEdges(mesh);
  if (edges.boundary > 0) throw InvalidInput(name + " is not closed");
  if (edges.nonManifold > 0) throw InvalidInput(name + " is not manifold");
  if (!(enclosedVolume(mesh) > 0.0)) throw InvalidInput(name + " faces inwards");
  if (check == SelfIntersectionCheck::WholeInputs && PMP::does_self_intersect(wholeSurfaceMesh(mesh, "input " + std::to_string(index)))) {
    throw InvalidInput(name + " intersects itself");
  }
}

// A mesh after its faces near the other were corefined: its far faces as they were, the
// corefined ones in their place, and the intersection curves' edges (vertex pairs).
struct CutMesh {
  TriangleMesh mesh;
  std::vector<std::pair<int, int>> cuts;
};

CutMesh cutMesh(const TriangleMesh& mesh, const std::vector<char>& near, const SurfaceMesh& corefined, const std::vector<int>& original,
                SurfaceMesh::Property_map<SurfaceMesh::Edge_index, bool> isCut) {
  CutMesh out;
  std::vector<int> index(corefined.num_vertices(), -1);
  Eigen::Index nV = mesh.nVertices();
  for (const auto v : corefined.vertices()) {
    index[v.idx()] = v.idx() < original.size() ? original[v.idx()] : static_cast<int>(nV++);
  }
  out.mesh.vertices.resize(nV, 3);
  out.mesh.vertices.topRows(mesh.nVertices()) = mesh.vertices;
  for (const auto v : corefined.vertices()) {
    if (v.idx() < original.size()) continue;
    const auto& p = corefined.point(v);
    out.mesh.vertices.row(index[v.idx()]) << p.x(), p.y(), p.z();
  }
  const auto far = static_cast<Eigen::Index>(std::count(near.begin(), near.end(), 0));
  out.mesh.faces.resize(far + static_cast<Eigen::Index>(corefined.number_of_faces()), 3);
  Eigen::Index f = 0;
  for (Eigen::Index g = 0; g < mesh.nFaces(); ++g) {
    if (!near[static_cast<size_t>(g)]) out.mesh.faces.row(f++) = mesh.faces.row(g);
  }
  for (const auto face : corefined.faces()) {
    int k = 0;
    for (const auto v : CGAL::vertices_around_face(corefined.halfedge(face), corefined)) out.mesh.faces(f, k++) = index[v.idx()];
    ++f;
  }
  for (const auto e : corefined.edges()) {
    if (isCut[e]) out.cuts.emplace_back(index[corefined.vertex(e, 0).idx()], index[corefined.vertex(e, 1).idx()]);
  }
  return out;
}

// Per face of `cut`: 1 where its patch lies outside `other`; none where a patch's side
// cannot be told.
std::optional<std::vector<char>> outsideFaces(const CutMesh& cut, const TriangleMesh& other) {
  const MeshPatches patches = patchesBetweenCuts(cut.mesh, cut.cuts);
  // Each patch is tested at the centroids of its largest faces, farthest from degeneracy.
  std::vector<std::vector<std::pair<double, Eigen::Index>>> faces(static_cast<size_t>(patches.count));
  for (Eigen::Index f = 0; f < cut.mesh.nFaces(); ++f) {
    const Eigen::Vector3d a = cut.mesh.vertices.row(cut.mesh.faces(f, 0)), b = cut.mesh.vertices.row(cut.mesh.faces(f, 1)),
                          c = cut.mesh.vertices.row(cut.mesh.faces(f, 2));
    faces[static_cast<size_t>(patches.ofFace[static_cast<size_t>(f)])].emplace_back((b - a).cross(c - a).squaredNorm(), f);
  }
  std::vector<char> patchOutside(static_cast<size_t>(patches.count), 0);
  for (size_t p = 0; p < faces.size(); ++p) {
    auto& candidates = faces[p];
    const size_t tries = std::min<size_t>(candidates.size(), 5);
    std::partial_sort(candidates.begin(), candidates.begin() + static_cast<std::ptrdiff_t>(tries), candidates.end(), std::greater<>());
    std::optional<bool> inside;
    for (size_t t = 0; t < tries && !inside; ++t) {
      const Eigen::Index f = candidates[t].second;
      const Eigen::Vector3d centroid = (cut.mesh.vertices.row(cut.mesh.faces(f, 0)) + cut.mesh.vertices.row(cut.mesh.faces(f, 1)) +
                                        cut.mesh.vertices.row(cut.mesh.faces(f, 2))) / 3.0;
      inside = containsPoint(other, centroid);
    }
    if (!inside) return std::nullopt;
    patchOutside[p] = !*inside;
  }
  std::vector<char> out(static_cast<size_t>(cut.mesh.nFaces()));
  for (size_t f = 0; f < out.size(); ++f) out[f] = patchOutside[static_cast<size_t>(patches.ofFace[f])];
  return out;
}

// The kept faces of both cut meshes as one mesh, the intersection curves' vertices (made in
// both meshes at the same points) joined, unused vertices dropped.
TriangleMesh joined(const CutMesh& a, const std::vector<char>& keepA, const CutMesh& b, const std::vector<char>& keepB) {
  std::map<std::array<double, 3>, int> onCurve;  // a's curve vertices by position
  const auto position = [](const TriangleMesh& m, int i) { return std::array<double, 3>{m.vertices(i, 0), m.vertices(i, 1), m.vertices(i, 2)}; };
  TriangleMesh out;
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> faces;
  std::vector<int> index(static_cast<size_t>(a.mesh.nVertices()), -1);
  const auto vertexOf = [&](const TriangleMesh& m, std::vector<int>& idx, int i) {
    if (idx[static_cast<size_t>(i)] < 0) {
      idx[static_cast<size_t>(i)] = static_cast<int>(vertices.size());
      vertices.emplace_back(m.vertices.row(i));
    }
    return idx[static_cast<size_t>(i)];
  };
  for (Eigen::Index f = 0; f < a.mesh.nFaces(); ++f) {
    if (keepA[static_cast<size_t>(f)]) faces.push_back({vertexOf(a.mesh, index, a.mesh.faces(f, 0)), vertexOf(a.mesh, index, a.mesh.faces(f, 1)),
                                                        vertexOf(a.mesh, index, a.mesh.faces(f, 2))});
  }
  for (const auto& [u, v] : a.cuts) {
    for (int i : {u, v}) onCurve.emplace(position(a.mesh, i), vertexOf(a.mesh, index, i));
  }
  std::vector<int> indexB(static_cast<size_t>(b.mesh.nVertices()), -1);
  for (const auto& [u, v] : b.cuts) {
    for (int i : {u, v}) {
      const auto it = onCurve.find(position(b.mesh, i));
      if (it != onCurve.end()) indexB[static_cast<size_t>(i)] = it->second;
    }
  }
  for (Eigen::Index f = 0; f < b.mesh.nFaces(); ++f) {
    if (keepB[static_cast<size_t>(f)]) faces.push_back({vertexOf(b.mesh, indexB, b.mesh.faces(f, 0)), vertexOf(b.mesh, indexB, b.mesh.faces(f, 1)),
                                                        vertexOf(b.mesh, indexB, b.mesh.faces(f, 2))});
  }
  out.vertices.resize(static_cast<Eigen::Index>(vertices.size()), 3);
  for (size_t i = 0; i < vertices.size(); ++i) out.vertices.row(static_cast<Eigen::Index>(i)) = vertices[i];
  out.faces.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (size_t f = 0; f < faces.size(); ++f) out.faces.row(static_cast<Eigen::Index>(f)) << faces[f][0], faces[f][1], faces[f][2];
  return out;
}

double meanEdgeLength(const TriangleMesh& m) {
  double sum = 0.0;
  for (Eigen::Index f = 0; f < m.nFaces(); ++f) sum += (m.vertices.row(m.faces(f, 0)) - m.vertices.row(m.faces(f, 1))).norm();
  return m.nFaces() ? sum / static_cast<double>(m.nFaces()) : 0.0;
}

[[noreturn]] void selfIntersecting(size_t index) {
  throw InvalidInput("mesh union: input " + std::to_string(index) + " or the union before it intersects itself where they meet");
}

// CGAL's boolean union of the whole meshes.
TriangleMesh wholeUnion(const TriangleMesh& a, const TriangleMesh& b, size_t index) {
  SurfaceMesh ma = wholeSurfaceMesh(a, "the union before input " + std::to_string(index)), mb = wholeSurfaceMesh(b, "input " + std::to_string(index)), out;
  bool closed = false;
  try {
    closed = PMP::corefine_and_compute_union(ma, mb, out, PMP::parameters::throw_on_self_intersection(true));
  } catch (const PMP::Corefinement::Self_intersection_exception&) {
    selfIntersecting(index);
  }
  if (!closed) throw InvalidInput("mesh union: the union with input " + std::to_string(index) + " is not a closed manifold surface");
  out.collect_garbage();
  return toTriangleMesh(out);
}

}  // namespace

std::optional<TriangleMesh> unionNearTheOverlap(const TriangleMesh& a, const TriangleMesh& b, size_t index) {
  // Cells of the longer mean edge: a face covers a few of them.
  const double cell = std::max(meanEdgeLength(a), meanEdgeLength(b));
  if (!(cell > 0.0)) return std::nullopt;
  const FacesNearEachOther near = facesNearEachOther(a, b, cell);
  std::vector<int> originalA, originalB;
  std::optional<SurfaceMesh> subsetA = surfaceMeshOf(a, near.inA, originalA), subsetB = surfaceMeshOf(b, near.inB, originalB);
  if (!subsetA || !subsetB) return std::nullopt;
  SurfaceMesh& nearA = *subsetA;
  SurfaceMesh& nearB = *subsetB;
  auto cutA = nearA.add_property_map<SurfaceMesh::Edge_index, bool>("e:cut", false).first;
  auto cutB = nearB.add_property_map<SurfaceMesh::Edge_index, bool>("e:cut", false).first;
  try {
    PMP::corefine(nearA, nearB, PMP::parameters::edge_is_constrained_map(cutA).throw_on_self_intersection(true),
                  PMP::parameters::edge_is_constrained_map(cutB));
  } catch (const PMP::Corefinement::Self_intersection_exception&) {
    selfIntersecting(index);
  }
  const CutMesh partsA = cutMesh(a, near.inA, nearA, originalA, cutA), partsB = cutMesh(b, near.inB, nearB, originalB, cutB);
  const auto keepA = outsideFaces(partsA, b), keepB = outsideFaces(partsB, a);
  if (!keepA || !keepB) return std::nullopt;
  TriangleMesh out = joined(partsA, *keepA, partsB, *keepB);
  const EdgeCounts edges = countEdges(out);
  if (edges.boundary > 0 || edges.nonManifold > 0 || out.nFaces() == 0) return std::nullopt;
  return out;
}

TriangleMesh meshUnion(const std::vector<TriangleMesh>& meshes, SelfIntersectionCheck check) {
  if (meshes.empty()) return {};
  // Each input checked on a thread of its own; the unions then run one after the other.
  std::vector<std::future<void>> checked;
  for (size_t i = 0; i < meshes.size(); ++i) {
    checked.push_back(std::async(std::launch::async, [&meshes, i, check] { checkInput(meshes[i], i, check); }));
  }
  for (auto& c : checked) c.get();
  TriangleMesh result = meshes.front();
  for (size_t i = 1; i < meshes.size(); ++i) {
    std::optional<TriangleMesh> near = unionNearTheOverlap(result, meshes[i], i);
    result = near ? std::move(*near) : wholeUnion(result, meshes[i], i);
  }
  return result;
}

}  // namespace sartor::geom
