#include "mesh_patches.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "edge_faces.hpp"
#include "edge_nodes.hpp"

namespace sartor::geom {
namespace {

int root(std::vector<int>& parent, int i) {
  while (parent[static_cast<size_t>(i)] != i) {
    parent[static_cast<size_t>(i)] = parent[static_cast<size_t>(parent[static_cast<size_t>(i)])];
    i = parent[static_cast<size_t>(i)];
  }
  return i;
}

}  // namespace

MeshPatches patchesBetweenCuts(const TriangleMesh& mesh, const std::vector<std::pair<int, int>>& cuts) {
  std::vector<std::uint64_t> cut;
  cut.reserve(cuts.size());
  for (const auto& [a, b] : cuts) cut.push_back(edgeKey(a, b));
  std::sort(cut.begin(), cut.end());
  std::vector<int> parent(static_cast<size_t>(mesh.nFaces()));
  std::iota(parent.begin(), parent.end(), 0);
  forEachEdge(mesh, [&](int lo, int hi, const int* faces, int count) {
    if (std::binary_search(cut.begin(), cut.end(), edgeKey(lo, hi))) return;
    for (int k = 1; k < count; ++k) parent[static_cast<size_t>(root(parent, faces[k]))] = root(parent, faces[0]);
  });
  MeshPatches out;
  out.ofFace.assign(parent.size(), -1);
  std::vector<int> number(parent.size(), -1);
  for (size_t f = 0; f < parent.size(); ++f) {
    int& n = number[static_cast<size_t>(root(parent, static_cast<int>(f)))];
    if (n < 0) n = out.count++;
    out.ofFace[f] = n;
  }
  return out;
}

std::optional<bool> containsPoint(const TriangleMesh& closed, const Eigen::Vector3d& p) {
  bool inside = false;
  const Eigen::Vector2d q(p.y(), p.z());
  for (Eigen::Index f = 0; f < closed.nFaces(); ++f) {
    const Eigen::Vector3d a = closed.vertices.row(closed.faces(f, 0)), b = closed.vertices.row(closed.faces(f, 1)),
                          c = closed.vertices.row(closed.faces(f, 2));
    // Seen along x, the face must hold (y, z) of the point.
    if (std::max({a.y(), b.y(), c.y()}) < q.x() || std::min({a.y(), b.y(), c.y()}) > q.x()) continue;
    if (std::max({a.z(), b.z(), c.z()}) < q.y() || std::min({a.z(), b.z(), c.z()}) > q.y()) continue;
    if (std::max({a.x(), b.x(), c.x()}) < p.x()) continue;
    const auto area = [&](const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
      return (u.y() - q.x()) * (v.z() - q.y()) - (u.z() - q.y()) * (v.y() - q.x());
    };
    const double wa = area(b, c), wb = area(c, a), wc = area(a, b), sum = wa + wb + wc;
    // Too near an edge or a vertex, or a face seen edge-on: the parity cannot be trusted.
    const double scale = 1e-9 * (std::abs(wa) + std::abs(wb) + std::abs(wc));
    if (std::abs(wa) <= scale || std::abs(wb) <= scale || std::abs(wc) <= scale) return std::nullopt;
    if (std::abs(sum) <= scale) continue;  // parallel to the ray, which runs beside it
    if ((wa > 0) != (wb > 0) || (wb > 0) != (wc > 0)) continue;
    const double x = (wa * a.x() + wb * b.x() + wc * c.x()) / sum;
    if (std::abs(x - p.x()) <= 1e-9 * (1.0 + std::abs(p.x()))) return std::nullopt;  // on the surface
    if (x > p.x()) inside = !inside;
  }
  return inside;
}

}  // namespace sartor::geom
