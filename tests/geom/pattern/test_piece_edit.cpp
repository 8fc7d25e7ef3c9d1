// A piece's corner moved by hand: a line's end moves exactly there, a curve's end moves with
// its neighbouring control point (the direction it leaves the corner in kept), the markings
// stay; a move that would make the outline cross itself is refused. A point's arc length
// along an edge: exact on a line, on a circle's arc R·θ.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "pattern_test_support.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/nurbs/curve.hpp"
#include "sartor/geom/pattern/piece_edit.hpp"

namespace sartor::geom::pattern {
namespace {

Piece square() {
  const std::vector<Eigen::Vector2d> corners{{0, 0}, {100, 0}, {100, 100}, {0, 100}};
  return Piece("square", straightOutline(corners, 10.0));
}

Edge edgeOf(Segment s) {
  Edge e;
  e.segments.push_back(std::move(s));
  return e;
}

TEST(PieceEdit, ACornerMovedIsWhereItWasPutAndTheMarkingsStay) {
  Piece p = square();
  p.notches.push_back({1, 50.0, NotchKind::Slit});
  p.grainline = Grainline{{50, 10}, {50, 90}};
  const Piece moved = withCornerMoved(p, 2, {120, 110});
  EXPECT_EQ(moved.edge(2).start(), Eigen::Vector2d(120, 110));
  EXPECT_EQ(moved.edge(1).end(), Eigen::Vector2d(120, 110));
  EXPECT_EQ(moved.edge(0).start(), Eigen::Vector2d(0, 0));  // the others stay
  EXPECT_NEAR(moved.edgeLength(1), std::hypot(20.0, 110.0), 1e-12);
  EXPECT_NEAR(moved.area(), 0.5 * (100.0 * 110.0 + 120.0 * 100.0), 1e-9);  // the shoelace formula of (0,0) (100,0) (120,110) (0,100)
  ASSERT_EQ(moved.notches.size(), 1u);
  EXPECT_EQ(moved.notches[0].positionMm, 50.0);
  EXPECT_EQ(moved.grainline->start, p.grainline->start);
  EXPECT_EQ(moved.edge(0).allowanceMm, 10.0);
}

TEST(PieceEdit, AMoveThatWouldCrossTheOutlineIsRefused) {
  EXPECT_THROW((void)withCornerMoved(square(), 0, {150, 50}), InvalidInput);  // past the far side
  EXPECT_THROW((void)withCornerMoved(square(), 4, {0, 0}), InvalidInput);
  EXPECT_THROW((void)withCornerMoved(square(), 1, {NAN, 0}), InvalidInput);
}

TEST(PieceEdit, ACurvesEndMovesWithItsNeighbourSoItLeavesTheCornerAsBefore) {
  // A quarter circle of radius 100 from (100, 0) to (0, 100), closed by two lines.
  Eigen::MatrixXd points(3, 2);
  points << 100, 0, 100, 100, 0, 100;
  Eigen::VectorXd weights(3);
  weights << 1.0, std::sqrt(0.5), 1.0;  // the rational quadratic that is exactly a quarter circle
  const nurbs::Curve arc(2, {0, 0, 0, 1, 1, 1}, points, weights);
  const Piece p("quarter", {edgeOf(Segment::line({0, 0}, {100, 0})), edgeOf(Segment::curve(arc)), edgeOf(Segment::line({0, 100}, {0, 0}))});
  const Eigen::Vector2d before = p.edge(1).segments.front().tangent(0.0);
  const Piece moved = withCornerMoved(p, 1, {110, 0});
  EXPECT_EQ(moved.edge(1).start(), Eigen::Vector2d(110, 0));
  EXPECT_LT((moved.edge(1).segments.front().tangent(0.0) - before).norm(), 1e-9);
  // Along the arc: a point at 30° from its start is R·θ along it.
  const Eigen::Vector2d at30(100.0 * std::cos(std::numbers::pi / 6), 100.0 * std::sin(std::numbers::pi / 6));
  const double s = arcLengthNearest(p.edge(1), at30 * 1.05);  // a little outside: the nearest point
  std::printf("arc length to 30° on a quarter circle of 100 mm: %.4f mm (R·θ %.4f)\n", s, 100.0 * std::numbers::pi / 6);
  EXPECT_NEAR(s, 100.0 * std::numbers::pi / 6, 0.01);
  EXPECT_LT((p.edge(1).pointAtLength(s) - at30).norm(), 0.01);
  EXPECT_NEAR(arcLengthNearest(p.edge(0), {37.5, -3.0}), 37.5, 1e-5);
}

TEST(PieceEdit, ACurvesInnerControlPointReshapesItBetweenItsEnds) {
  Eigen::MatrixXd points(3, 2);
  points << 100, 0, 100, 100, 0, 100;
  Eigen::VectorXd weights(3);
  weights << 1.0, std::sqrt(0.5), 1.0;
  const Piece p("quarter", {edgeOf(Segment::line({0, 0}, {100, 0})), edgeOf(Segment::curve(nurbs::Curve(2, {0, 0, 0, 1, 1, 1}, points, weights))),
                            edgeOf(Segment::line({0, 100}, {0, 0}))});
  // The middle control point out along the diagonal: the curve's middle moves out with it,
  // its ends stay. (A rational quadratic's middle is (P0 + 2wP1 + P2) / (2 + 2w).)
  const Piece moved = withControlPointMoved(p, 1, 0, 1, {120, 120});
  const double w = std::sqrt(0.5);
  const Eigen::Vector2d middle = (Eigen::Vector2d(100, 0) + 2 * w * Eigen::Vector2d(120, 120) + Eigen::Vector2d(0, 100)) / (2 + 2 * w);
  const Eigen::Vector2d at = moved.edge(1).segments.front().point(0.5);
  std::printf("the arc's middle with its control point at (120, 120): (%.4f, %.4f), the closed form (%.4f, %.4f)\n", at.x(), at.y(), middle.x(), middle.y());
  EXPECT_LT((at - middle).norm(), 1e-9);
  EXPECT_EQ(moved.edge(1).start(), Eigen::Vector2d(100, 0));
  EXPECT_EQ(moved.edge(1).end(), Eigen::Vector2d(0, 100));
  EXPECT_GT(moved.area(), p.area());
  EXPECT_THROW((void)withControlPointMoved(p, 0, 0, 1, {50, 5}), InvalidInput);     // a straight edge has none
  EXPECT_THROW((void)withControlPointMoved(p, 1, 0, 0, {100, 5}), InvalidInput);    // an end is a corner
  EXPECT_THROW((void)withControlPointMoved(p, 1, 0, 1, {-300, -300}), InvalidInput);  // the curve would cross the piece
}

}  // namespace
}  // namespace sartor::geom::pattern
