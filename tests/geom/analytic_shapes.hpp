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

}  // namespace sartor::testing
