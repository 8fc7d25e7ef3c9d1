// Pieces and their outlines: lengths, areas, orientation and sampling against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "pattern_test_support.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/nurbs/conics.hpp"
#include "sartor/geom/pattern/polygon.hpp"

namespace sartor::geom::pattern {
namespace {

using V = Eigen::Vector2d;

Piece disc(const V& centre, double r) {
  Edge e;
  e.segments.push_back(Segment::curve(nurbs::circle(centre, r)));
  return Piece("disc", {e});
}

TEST(Piece, RectangleHasExactLengthsAndArea) {
  const Piece piece = test::rectangle(200, 100, 10, 10, 10, 10);
  EXPECT_EQ(piece.nEdges(), 4);
  EXPECT_DOUBLE_EQ(piece.edgeLength(0), 200.0);
  EXPECT_DOUBLE_EQ(piece.edgeLength(1), 100.0);
  EXPECT_DOUBLE_EQ(piece.perimeter(), 600.0);
  EXPECT_DOUBLE_EQ(piece.area(), 20000.0);
  EXPECT_EQ(piece.pointOnEdge(1, 30.0), V(200, 30));
  EXPECT_EQ(piece.pointOnEdge(2, 50.0), V(150, 100));
  EXPECT_EQ(piece.outlinePolyline().size(), 4u);
}

TEST(Piece, CircleHasLength2PiRAndAreaPiRSquared) {
  const V centre(12, -7);
  const double r = 150.0;
  const Piece piece = disc(centre, r);
  const double lengthError = std::abs(piece.edgeLength(0) - 2 * std::numbers::pi * r);
  const double areaError = std::abs(piece.area() - std::numbers::pi * r * r);
  std::printf("circle r = 150: length error %.2e mm, area error %.2e mm²\n", lengthError, areaError);
  EXPECT_LT(lengthError, 1e-9);
  EXPECT_LT(areaError, 1e-7);
  // A quarter of the way round, counter-clockwise from +x.
  EXPECT_LT((piece.pointOnEdge(0, std::numbers::pi * r / 2) - (centre + V(0, r))).norm(), 1e-8);
}

TEST(Piece, OutlinePolylineMeetsTheChordalTolerance) {
  const V centre(0, 0);
  const double r = 150.0;
  const Piece piece = disc(centre, r);
  for (const double tolerance : {0.1, 0.01, 0.001}) {
    const std::vector<V> polygon = piece.outlinePolyline(tolerance);
    double worstVertex = 0.0;
    double worstSag = 0.0;
    for (size_t i = 0; i < polygon.size(); ++i) {
      worstVertex = std::max(worstVertex, std::abs(polygon[i].norm() - r));
      worstSag = std::max(worstSag, r - (0.5 * (polygon[i] + polygon[(i + 1) % polygon.size()])).norm());
    }
    // The fewest chords that keep the sagitta within the tolerance: 2π / (2 acos(1 − t/r)).
    const double fewest = std::numbers::pi / std::acos(1.0 - tolerance / r);
    std::printf("tolerance %.3f mm: %zu points (at least %.0f), sag %.2e mm, vertex error %.2e mm\n", tolerance,
                polygon.size(), fewest, worstSag, worstVertex);
    EXPECT_LT(worstVertex, 1e-9);
    EXPECT_LE(worstSag, tolerance);
    EXPECT_GE(static_cast<double>(polygon.size()), fewest);
    EXPECT_LT(static_cast<double>(polygon.size()), 4.0 * fewest);
    EXPECT_GT(polygonArea(polygon), 0.0);
  }
}

TEST(Piece, ThreeDimensionalCurveInThePlaneIsAccepted) {
  const nurbs::Curve flat(1, {0, 0, 1, 1}, (Eigen::MatrixXd(2, 3) << 0, 0, 0, 100, 50, 0).finished());
  const Segment s = Segment::curve(flat);
  EXPECT_EQ(s.nurbs()->dimension(), 2);
  EXPECT_NEAR(s.length(), std::hypot(100.0, 50.0), 1e-9);
  const nurbs::Curve lifted(1, {0, 0, 1, 1}, (Eigen::MatrixXd(2, 3) << 0, 0, 0, 100, 50, 3).finished());
  EXPECT_THROW((void)Segment::curve(lifted), InvalidInput);
}

TEST(Piece, SegmentNormalsPointOutwardOnACounterClockwiseOutline) {
  const Segment bottom = Segment::line({0, 0}, {100, 0});
  EXPECT_EQ(bottom.outwardNormal(0.5), V(0, -1));
  EXPECT_EQ(bottom.offsetPoint(0.25, 10.0), V(25, -10));
  const Segment circle = Segment::curve(nurbs::circle({0, 0}, 50));
  EXPECT_LT((circle.outwardNormal(0.25) - V(0, 1)).norm(), 1e-12);  // at (0, 50), outward is +y
  EXPECT_LT((circle.offsetPoint(0.5, 5.0) - V(-55, 0)).norm(), 1e-12);
}

TEST(Piece, ReversedClockwiseOutlineIsAccepted) {
  // Clockwise: refused as it is; reverseOutline turns it and moves the corner styles.
  const std::vector<V> clockwise{{0, 0}, {0, 100}, {200, 100}, {200, 0}};
  std::vector<Edge> edges = straightOutline(clockwise);
  edges[0].endCorner = CornerStyle::MirroredFirst;  // at (0, 100)
  edges[2].endCorner = CornerStyle::Squared;        // at (200, 0)
  edges[2].name = "hem";
  EXPECT_LT(signedArea(edges), 0.0);
  const std::vector<Edge> turned = reverseOutline(edges);
  const Piece piece("turned", turned);
  EXPECT_DOUBLE_EQ(piece.area(), 20000.0);
  // Old edge 2 ((200, 100) → (200, 0)) is new edge 1, from (200, 0) to (200, 100).
  EXPECT_EQ(piece.edge(1).name, "hem");
  EXPECT_EQ(piece.edge(1).start(), V(200, 0));
  // The corner at (0, 100) now ends new edge 2; its first edge was the old edge 0, now the
  // second: the fold moves to the other side of the corner.
  EXPECT_EQ(piece.edge(2).end(), V(0, 100));
  EXPECT_EQ(piece.edge(2).endCorner, CornerStyle::MirroredSecond);
  EXPECT_EQ(piece.edge(0).end(), V(200, 0));
  EXPECT_EQ(piece.edge(0).endCorner, CornerStyle::Squared);
  // Twice is the original.
  const std::vector<Edge> back = reverseOutline(turned);
  for (size_t i = 0; i < edges.size(); ++i) {
    EXPECT_EQ(back[i].start(), edges[i].start());
    EXPECT_EQ(back[i].endCorner, edges[i].endCorner);
  }
}

TEST(Piece, SelfCrossingSearchFindsABowTieAndPassesASimpleStar) {
  const std::vector<V> bowTie{{0, 0}, {100, 100}, {100, 0}, {0, 100}};
  const auto crossing = findSelfCrossing(bowTie);
  ASSERT_TRUE(crossing);
  EXPECT_EQ(crossing->first, 0u);
  EXPECT_EQ(crossing->second, 2u);
  EXPECT_LT((crossing->point - V(50, 50)).norm(), 1e-12);
  std::vector<V> star;
  for (int i = 0; i < 24; ++i) {
    const double t = std::numbers::pi * i / 12.0;
    star.emplace_back((i % 2 ? 60.0 : 100.0) * std::cos(t), (i % 2 ? 60.0 : 100.0) * std::sin(t));
  }
  EXPECT_FALSE(findSelfCrossing(star));
  // A spike that doubles back over its own side.
  EXPECT_TRUE(findSelfCrossing(std::vector<V>{{0, 0}, {100, 0}, {50, 0}, {50, 50}}));
}

}  // namespace
}  // namespace sartor::geom::pattern
