#include "sartor/geom/mesh_components.hpp"

#include <algorithm>
#include <numeric>

namespace sartor::geom {
namespace {

// Union–find over the vertices, by size, with path halving.
struct DisjointSets {
  std::vector<int> parent, size;
  explicit DisjointSets(Eigen::Index n) : parent(static_cast<size_t>(n)), size(static_cast<size_t>(n), 1) {
    std::iota(parent.begin(), parent.end(), 0);
  }
  int find(int x) {
    while (parent[static_cast<size_t>(x)] != x) x = parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
    return x;
  }
  void join(int a, int b) {
    a = find(a), b = find(b);
    if (a == b) return;
    if (size[static_cast<size_t>(a)] < size[static_cast<size_t>(b)]) std::swap(a, b);
    parent[static_cast<size_t>(b)] = a, size[static_cast<size_t>(a)] += size[static_cast<size_t>(b)];
  }
};

}  // namespace

std::vector<int> faceComponents(const TriangleMesh& mesh) {
  DisjointSets sets(mesh.nVertices());
  for (Eigen::Index f = 0; f < mesh.nFaces(); ++f) sets.join(mesh.faces(f, 0), mesh.faces(f, 1)), sets.join(mesh.faces(f, 0), mesh.faces(f, 2));
  // Faces per root, then the roots in decreasing order of their faces.
  std::vector<int> faces(static_cast<size_t>(mesh.nVertices()), 0);
  for (Eigen::Index f = 0; f < mesh.nFaces(); ++f) ++faces[static_cast<size_t>(sets.find(mesh.faces(f, 0)))];
  std::vector<int> roots;
  for (size_t v = 0; v < faces.size(); ++v) {
    if (faces[v] > 0) roots.push_back(static_cast<int>(v));
  }
  std::stable_sort(roots.begin(), roots.end(), [&](int a, int b) { return faces[static_cast<size_t>(a)] > faces[static_cast<size_t>(b)]; });
  std::vector<int> number(faces.size(), -1);
  for (size_t r = 0; r < roots.size(); ++r) number[static_cast<size_t>(roots[r])] = static_cast<int>(r);
  std::vector<int> component(static_cast<size_t>(mesh.nFaces()));
  for (Eigen::Index f = 0; f < mesh.nFaces(); ++f) component[static_cast<size_t>(f)] = number[static_cast<size_t>(sets.find(mesh.faces(f, 0)))];
  return component;
}

TriangleMesh withoutSmallComponents(const TriangleMesh& mesh, double share) {
  const std::vector<int> component = faceComponents(mesh);
  std::vector<Eigen::Index> faces(component.empty() ? 0 : static_cast<size_t>(*std::max_element(component.begin(), component.end())) + 1, 0);
  for (int c : component) ++faces[static_cast<size_t>(c)];
  const double least = faces.empty() ? 0.0 : share * static_cast<double>(faces.front());
  std::vector<int> newIndex(static_cast<size_t>(mesh.nVertices()), -1);
  std::vector<Eigen::Index> keptFaces;
  for (Eigen::Index f = 0; f < mesh.nFaces(); ++f) {
    if (static_cast<double>(faces[static_cast<size_t>(component[static_cast<size_t>(f)])]) < least) continue;
    keptFaces.push_back(f);
    for (int e = 0; e < 3; ++e) newIndex[static_cast<size_t>(mesh.faces(f, e))] = 0;
  }
  std::vector<Eigen::Index> keptVertices;
  for (size_t v = 0; v < newIndex.size(); ++v) {
    if (newIndex[v] == 0) newIndex[v] = static_cast<int>(keptVertices.size()), keptVertices.push_back(static_cast<Eigen::Index>(v));
  }
  TriangleMesh out;
  const auto nV = static_cast<Eigen::Index>(keptVertices.size());
  out.vertices.resize(nV, 3);
  if (mesh.normals.rows() == mesh.nVertices()) out.normals.resize(nV, 3);
  if (mesh.colours.rows() == mesh.nVertices()) out.colours.resize(nV, 3);
  for (Eigen::Index v = 0; v < nV; ++v) {
    out.vertices.row(v) = mesh.vertices.row(keptVertices[static_cast<size_t>(v)]);
    if (out.normals.rows()) out.normals.row(v) = mesh.normals.row(keptVertices[static_cast<size_t>(v)]);
    if (out.colours.rows()) out.colours.row(v) = mesh.colours.row(keptVertices[static_cast<size_t>(v)]);
  }
  out.faces.resize(static_cast<Eigen::Index>(keptFaces.size()), 3);
  for (size_t f = 0; f < keptFaces.size(); ++f) {
    for (int e = 0; e < 3; ++e) out.faces(static_cast<Eigen::Index>(f), e) = newIndex[static_cast<size_t>(mesh.faces(keptFaces[f], e))];
  }
  return out;
}

}  // namespace sartor::geom
