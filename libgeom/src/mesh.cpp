#include "sartor/geom/mesh.hpp"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "edge_faces.hpp"
#include "sartor/geom/error.hpp"

namespace sartor::geom {

Eigen::AlignedBox3d boundingBox(const TriangleMesh& mesh) {
  Eigen::AlignedBox3d box;
  for (Eigen::Index i = 0; i < mesh.nVertices(); ++i) box.extend(mesh.vertices.row(i).transpose());
  return box;
}

double surfaceArea(const TriangleMesh& mesh) {
  double area = 0.0;
  for (Eigen::Index f = 0; f < mesh.nFaces(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.faces(f, 0));
    const Eigen::Vector3d b = mesh.vertices.row(mesh.faces(f, 1));
    const Eigen::Vector3d c = mesh.vertices.row(mesh.faces(f, 2));
    area += 0.5 * (b - a).cross(c - a).norm();
  }
  return area;
}

double enclosedVolume(const TriangleMesh& mesh) {
  double sixVolume = 0.0;
  for (Eigen::Index f = 0; f < mesh.nFaces(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.faces(f, 0));
    const Eigen::Vector3d b = mesh.vertices.row(mesh.faces(f, 1));
    const Eigen::Vector3d c = mesh.vertices.row(mesh.faces(f, 2));
    sixVolume += a.dot(b.cross(c));
  }
  return sixVolume / 6.0;
}

EdgeCounts countEdges(const TriangleMesh& mesh) {
  EdgeCounts counts;
  forEachEdge(mesh, [&](int, int, const int*, int uses) {
    ++counts.total;
    if (uses == 1) ++counts.boundary;
    if (uses > 2) ++counts.nonManifold;
  });
  return counts;
}

void checkIndices(const TriangleMesh& mesh, std::string_view what) {
  // x − x is 0 for a finite x and NaN for an infinite or NaN one: one vectorised sum finds
  // any non-finite coordinate, a third of the time of allFinite's element-wise tests (this
  // holds under IEEE arithmetic, not under -ffast-math).
  if (!((mesh.vertices.array() - mesh.vertices.array()).sum() == 0.0)) {
    throw InvalidInput(std::string(what) + ": a vertex coordinate is not a finite number");
  }
  const auto n = mesh.nVertices();
  // The common case in two vectorised passes; the loop below only finds the culprit.
  if (mesh.nFaces() == 0 || (mesh.faces.minCoeff() >= 0 && mesh.faces.maxCoeff() < n)) return;
  for (Eigen::Index f = 0; f < mesh.nFaces(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.faces(f, k);
      if (v < 0 || v >= n) {
        throw InvalidInput(std::string(what) + ": face " + std::to_string(f) + " refers to vertex " +
                           std::to_string(v) + ", but the mesh has " + std::to_string(n) +
                           " vertices");
      }
    }
  }
}

}  // namespace sartor::geom
