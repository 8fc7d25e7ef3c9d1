// Shapes with known offsets, and polygon comparisons that print their error.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "sartor/geom/pattern/piece.hpp"

namespace sartor::geom::pattern::test {

inline double distanceToSide(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

/// The distance from p to the boundary of a closed polygon.
inline double distanceToBoundary(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& polygon) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < polygon.size(); ++i) {
    best = std::min(best, distanceToSide(p, polygon[i], polygon[(i + 1) % polygon.size()]));
  }
  return best;
}

/// Expects `actual` to have exactly the vertices `expected` (in any rotation of the same
/// cyclic order), each within `tolerance` mm; prints the worst error.
inline void expectVertices(const std::vector<Eigen::Vector2d>& actual, const std::vector<Eigen::Vector2d>& expected,
                           double tolerance, const std::string& what) {
  ASSERT_EQ(actual.size(), expected.size()) << what << ": vertex count";
  // Align the cycles at the actual vertex nearest expected[0].
  size_t start = 0;
  for (size_t i = 1; i < actual.size(); ++i) {
    if ((actual[i] - expected[0]).norm() < (actual[start] - expected[0]).norm()) start = i;
  }
  double worst = 0.0;
  for (size_t i = 0; i < expected.size(); ++i) {
    const Eigen::Vector2d& a = actual[(start + i) % actual.size()];
    const double error = (a - expected[i]).norm();
    worst = std::max(worst, error);
    EXPECT_LT(error, tolerance) << what << ": vertex " << i << " is (" << a.x() << ", " << a.y() << "), expected ("
                                << expected[i].x() << ", " << expected[i].y() << ")";
  }
  std::printf("%s: %zu vertices, worst corner error %.2e mm\n", what.c_str(), actual.size(), worst);
}

/// The piece [0, w] × [0, h] with edges bottom, right, top, left and these allowances.
inline Piece rectangle(double w, double h, double bottom, double right, double top, double left) {
  const std::vector<Eigen::Vector2d> corners{{0, 0}, {w, 0}, {w, h}, {0, h}};
  std::vector<Edge> edges = straightOutline(corners);
  edges[0].allowanceMm = bottom;
  edges[1].allowanceMm = right;
  edges[2].allowanceMm = top;
  edges[3].allowanceMm = left;
  return Piece("rectangle", std::move(edges));
}

}  // namespace sartor::geom::pattern::test
