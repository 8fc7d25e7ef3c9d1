#pragma once
// Private to libgeom: every undirected edge of a triangle mesh with the faces that use it.

#include <algorithm>
#include <vector>

#include "sartor/geom/mesh.hpp"

namespace sartor::geom {

/// Calls visit(lo, hi, faces, count) once for each edge (lo < hi its vertices) with the
/// `count` faces that use it. The edges are bucketed by their lower vertex (a counting sort,
/// O(#F)) and each vertex's few edges sorted: a fifth of the time of sorting all edge pairs.
/// A face with a vertex index out of range is left out.
template <class Visit>
void forEachEdge(const TriangleMesh& mesh, const Visit& visit) {
  const auto nV = static_cast<size_t>(mesh.nVertices());
  const auto valid = [&](Eigen::Index f) {
    return mesh.faces.row(f).minCoeff() >= 0 && static_cast<size_t>(mesh.faces.row(f).maxCoeff()) < nV;
  };
  std::vector<int> start(nV + 1, 0);
  for (Eigen::Index f = 0; f < mesh.nFaces(); ++f) {
    if (!valid(f)) continue;
    for (int k = 0; k < 3; ++k) ++start[static_cast<size_t>(std::min(mesh.faces(f, k), mesh.faces(f, (k + 1) % 3))) + 1];
  }
  for (size_t v = 0; v < nV; ++v) start[v + 1] += start[v];
  struct Use {
    int hi, face;
  };
  std::vector<Use> uses(static_cast<size_t>(start[nV]));
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (Eigen::Index f = 0; f < mesh.nFaces(); ++f) {
    if (!valid(f)) continue;
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.faces(f, k), b = mesh.faces(f, (k + 1) % 3);
      uses[static_cast<size_t>(fill[static_cast<size_t>(std::min(a, b))]++)] = {std::max(a, b), static_cast<int>(f)};
    }
  }
  std::vector<int> faces;
  for (size_t lo = 0; lo < nV; ++lo) {
    const auto first = uses.begin() + start[lo], last = uses.begin() + start[lo + 1];
    std::sort(first, last, [](const Use& x, const Use& y) { return x.hi < y.hi; });
    for (auto it = first; it != last;) {
      faces.clear();
      auto run = it;
      for (; run != last && run->hi == it->hi; ++run) faces.push_back(run->face);
      visit(static_cast<int>(lo), it->hi, faces.data(), static_cast<int>(faces.size()));
      it = run;
    }
  }
}

}  // namespace sartor::geom
