#pragma once
// Closed forms and analytic meshes that the geometry tests measure against.
#include <cmath>
#include <numbers>
#include <vector>

#include "sartor/geom/loft.hpp"

namespace sartor::testing {

/// The perimeter of an ellipse of semi-axes a and b by Ramanujan's second approximation
/// (relative error below 1e-9 for the aspects the tests use).
inline double ellipsePerimeter(double a, double b) {
  const double h = std::pow((a - b) / (a + b), 2);
  return std::numbers::pi * (a + b) * (1 + 3 * h / (10 + std::sqrt(4 - 3 * h)));
}

/// A closed circular tube of radius r along Y from 0 to 300 mm: n sides, rings every `step`.
inline geom::TriangleMesh cylinder(double r, int n, double step) {
  std::vector<geom::EllipseRing> rings;
  for (double y = 0; y <= 300 + 1e-9; y += step) rings.push_back({{0, y, 0}, Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), r, r});
  return geom::triangulate(geom::loftClosedTube(rings, n));
}

/// The axis-aligned box from `lo` to `hi`: 8 vertices, 12 triangles facing outwards.
inline geom::TriangleMesh box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  geom::TriangleMesh box;
  box.vertices.resize(8, 3);
  for (int i = 0; i < 8; ++i) box.vertices.row(i) << ((i & 1) ? hi : lo).x(), ((i & 2) ? hi : lo).y(), ((i & 4) ? hi : lo).z();
  box.faces.resize(12, 3);
  box.faces << 0, 3, 1, 0, 2, 3, 4, 7, 6, 4, 5, 7, 0, 5, 4, 0, 1, 5, 2, 7, 3, 2, 6, 7, 0, 6, 2, 0, 4, 6, 1, 7, 5, 1, 3, 7;
  return box;
}

}  // namespace sartor::testing
