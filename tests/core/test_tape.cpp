// The tape tool against closed forms on a sphere: straight 2R·sin(θ/2), over the surface R·θ,
// round it at height h 2π·√(R² − h²); and the distance between two scans.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../geom/analytic_shapes.hpp"

#include "sartor/core/tape.hpp"

using namespace sartor;

namespace {

TEST(Tape, BetweenTwoPointsOnASphereStraightAndOverTheSurface) {
  constexpr double R = 150.0;
  const geom::TriangleMesh ball = sartor::testing::uvSphere(R, 90, 180);
  const double theta = 1.2;  // rad between the points, on a meridian
  const Eigen::Vector3d a(R * std::sin(0.3), R * std::cos(0.3), 0), b(R * std::sin(0.3 + theta), R * std::cos(0.3 + theta), 0);
  const core::PointTape t = core::tapeBetween(ball, a, b);
  const double straight = 2 * R * std::sin(theta / 2), surface = R * theta;
  std::printf("sphere R %.0f mm, %.1f° apart: straight %.3f mm (truth %.3f), surface %.3f mm (truth %.3f, %+.2f %%)\n", R, theta * 180 / std::numbers::pi,
              t.straightMm, straight, t.surface.length, surface, 100 * (t.surface.length - surface) / surface);
  EXPECT_NEAR(t.straightMm, straight, 1e-9);
  EXPECT_NEAR(t.surface.length, surface, 0.005 * surface);  // the facets' chords are shorter than the arc
}

TEST(Tape, RoundASphereAtAHeight) {
  constexpr double R = 150.0, h = 60.0;
  const geom::TriangleMesh ball = sartor::testing::uvSphere(R, 90, 180);
  const auto g = core::girthAround(ball, {0, h, R});
  ASSERT_TRUE(g.has_value());
  const double truth = 2 * std::numbers::pi * std::sqrt(R * R - h * h);
  std::printf("round the sphere at %.0f mm: girth %.3f mm, raw %.3f mm (truth %.3f, %+.3f %%)\n", h, g->girthMm, g->rawMm, truth,
              100 * (g->girthMm - truth) / truth);
  EXPECT_NEAR(g->girthMm, truth, 0.002 * truth);
  EXPECT_NEAR(g->rawMm, truth, 0.002 * truth);
  EXPECT_FALSE(core::girthAround(ball, {0, R + 10, 0}).has_value());  // above it: no loop
}

TEST(Tape, ASectionPlaneCutsEveryLoop) {
  // Two balls side by side: a plane through both centres cuts two great circles.
  geom::TriangleMesh a = sartor::testing::uvSphere(100.0, 60, 120), b = a;
  b.vertices.col(0).array() += 300.0;
  geom::TriangleMesh both = a;
  both.vertices.conservativeResize(a.nVertices() + b.nVertices(), 3);
  both.vertices.bottomRows(b.nVertices()) = b.vertices;
  both.faces.conservativeResize(a.nFaces() + b.nFaces(), 3);
  both.faces.bottomRows(b.nFaces()) = b.faces.array() + static_cast<int>(a.nVertices());
  const core::SectionLoops s = core::sectionThrough(both, {0, 0, 0});
  ASSERT_EQ(s.loops.size(), 2u);
  for (const double l : s.lengthsMm) EXPECT_NEAR(l, 2 * std::numbers::pi * 100.0, 0.002 * 2 * std::numbers::pi * 100.0);
  std::printf("two balls cut through their centres: loops of %.2f and %.2f mm (truth %.2f)\n", s.lengthsMm[0], s.lengthsMm[1], 2 * std::numbers::pi * 100.0);
}

TEST(Tape, DistanceBetweenTwoScansIsTheirGap) {
  const geom::TriangleMesh inner = sartor::testing::uvSphere(150.0, 40, 80), outer = sartor::testing::uvSphere(153.0, 90, 180);
  const std::vector<double> d = core::distancesBetween(inner, outer);
  double lo = 1e9, hi = 0;
  for (const double x : d) lo = std::min(lo, x), hi = std::max(hi, x);
  std::printf("a 150 mm ball against a 153 mm one: %.3f to %.3f mm\n", lo, hi);
  EXPECT_GT(lo, 2.9);
  EXPECT_LT(hi, 3.01);
}

}  // namespace
