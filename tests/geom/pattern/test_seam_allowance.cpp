// Cutting lines from per-edge seam allowances, against exact offsets: corner coordinates in
// closed form, a circle's offset radius, a hem folded onto its side seam.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "pattern_test_support.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/nurbs/conics.hpp"
#include "sartor/geom/pattern/polygon.hpp"
#include "sartor/geom/pattern/seam_allowance.hpp"

namespace sartor::geom::pattern {
namespace {

using test::expectVertices;
using V = Eigen::Vector2d;
constexpr double kCorner = 1e-3;  // mm: the grid is 1e-4 mm
const double kDeg = std::numbers::pi / 180.0;

void expectSimple(const std::vector<V>& line, const std::string& what) {
  const auto crossing = findSelfCrossing(line);
  EXPECT_FALSE(crossing) << what << ": the cutting line crosses itself at (" << crossing->point.x() << ", "
                         << crossing->point.y() << ")";
  EXPECT_GT(polygonArea(line), 0.0) << what << ": the cutting line runs clockwise";
}

TEST(SeamAllowance, RectangleWithFourWidthsHasTheExactMitredCorners) {
  const Piece piece = test::rectangle(200, 100, 10, 20, 5, 15);
  const std::vector<V> line = cuttingLine(piece);
  // Each corner is where the two offset lines meet: x = 200 + 20, y = −10, ...
  expectVertices(line, {{-15, -10}, {220, -10}, {220, 105}, {-15, 105}}, kCorner, "rectangle 10/20/5/15 mm");
  expectSimple(line, "rectangle");
  EXPECT_NEAR(polygonArea(line), 235.0 * 115.0, 0.05);
}

TEST(SeamAllowance, ZeroWidthEdgeIsCutOnTheSeamLine) {
  const Piece piece = test::rectangle(200, 100, 0, 10, 10, 10);
  const std::vector<V> line = cuttingLine(piece);
  // The mitres of the side allowances end on the seam line y = 0 itself.
  expectVertices(line, {{-10, 0}, {210, 0}, {210, 110}, {-10, 110}}, kCorner, "rectangle, bottom edge width 0");
  expectSimple(line, "zero width");
}

TEST(SeamAllowance, AllZeroWidthsGiveTheSeamLine) {
  const Piece piece = test::rectangle(200, 100, 0, 0, 0, 0);
  expectVertices(cuttingLine(piece), {{0, 0}, {200, 0}, {200, 100}, {0, 100}}, kCorner, "rectangle, all widths 0");
}

TEST(SeamAllowance, SquaredCornersExtendEachOffsetByItsOwnWidth) {
  Piece piece = test::rectangle(200, 100, 10, 20, 10, 10);
  for (int i = 0; i < 4; ++i) piece.setCornerStyle(i, CornerStyle::Squared);
  const std::vector<V> line = cuttingLine(piece);
  // Bottom-right: the bottom's offset y = −10 runs 10 mm past the corner to (210, −10), the
  // right's offset x = 220 runs 20 mm below it to (220, −20), joined straight. Top-right:
  // (220, 100 + 20) and (200 + 10, 110). Equal widths meet in a square: (−10, ±...).
  expectVertices(line, {{-10, -10}, {210, -10}, {220, -20}, {220, 120}, {210, 110}, {-10, 110}}, kCorner,
                 "rectangle, squared corners");
  expectSimple(line, "squared");
}

// An isosceles triangle with a 20° apex and 80° base corners, allowance 10 mm all round.
Piece sharpTriangle() {
  const double apexY = 50.0 / std::tan(10.0 * kDeg);
  const std::vector<V> corners{{-50, 0}, {50, 0}, {0, apexY}};
  return Piece("triangle", straightOutline(corners, 10.0));
}

TEST(SeamAllowance, SharpCornerIsCutSquareAtTheMitreLimit) {
  const Piece piece = sharpTriangle();
  const double apexY = piece.edge(2).start().y();
  const double w = 10.0;
  // Base corners (interior angle 80°): the mitre point lies w / sin 40° out along the
  // outward bisector, within the limit 2w.
  const double baseMitre = w / std::sin(40.0 * kDeg);
  const V bottomLeft = V(-50, 0) + baseMitre * V(std::cos(220.0 * kDeg), std::sin(220.0 * kDeg));
  const V bottomRight = V(50, 0) + baseMitre * V(std::cos(-40.0 * kDeg), std::sin(-40.0 * kDeg));
  // Apex (20°): the mitre would reach w / sin 10° = 57.6 mm > 2w, so it is cut by the line
  // y = apexY + 2w across the bisector; there each offset line is at |x| = (w − 2w sin 10°) / cos 10°.
  const double cutX = (w - 2.0 * w * std::sin(10.0 * kDeg)) / std::cos(10.0 * kDeg);
  const std::vector<V> line = cuttingLine(piece);
  expectVertices(line, {bottomLeft, bottomRight, {cutX, apexY + 2 * w}, {-cutX, apexY + 2 * w}}, kCorner,
                 "20° triangle, mitre limit 2");
  expectSimple(line, "20° triangle");
}

TEST(SeamAllowance, SharpCornerWithinAHigherMitreLimitKeepsItsPoint) {
  const Piece piece = sharpTriangle();
  const double apexY = piece.edge(2).start().y();
  SeamAllowanceOptions options;
  options.mitreLimit = 6.0;  // 57.6 mm < 60 mm
  const std::vector<V> line = cuttingLine(piece, options);
  const double baseMitre = 10.0 / std::sin(40.0 * kDeg);
  expectVertices(line,
                 {V(-50, 0) + baseMitre * V(std::cos(220.0 * kDeg), std::sin(220.0 * kDeg)),
                  V(50, 0) + baseMitre * V(std::cos(-40.0 * kDeg), std::sin(-40.0 * kDeg)),
                  {0.0, apexY + 10.0 / std::sin(10.0 * kDeg)}},
                 kCorner, "20° triangle, mitre limit 6");
}

TEST(SeamAllowance, ReflexCornerOfAnLIsTheTrueOffsetCorner) {
  const std::vector<V> corners{{0, 0}, {200, 0}, {200, 100}, {100, 100}, {100, 200}, {0, 200}};
  std::vector<Edge> edges = straightOutline(corners);
  const double w[6] = {5, 8, 10, 20, 12, 15};
  for (int i = 0; i < 6; ++i) edges[static_cast<size_t>(i)].allowanceMm = w[i];
  const Piece piece("L", std::move(edges));
  const std::vector<V> line = cuttingLine(piece);
  // The reflex corner (100, 100): the offsets y = 100 + 10 and x = 100 + 20 cross at
  // (120, 110), with no loop beyond it.
  const std::vector<V> expected{{-15, -5}, {208, -5}, {208, 110}, {120, 110}, {120, 212}, {-15, 212}};
  expectVertices(line, expected, kCorner, "L with a reflex corner");
  expectSimple(line, "L");
  EXPECT_NEAR(polygonArea(line), polygonArea(expected), 0.05);
}

TEST(SeamAllowance, CircleEdgeOffsetsToRadiusRPlusW) {
  const V centre(30, -20);
  const double r = 100.0;
  const double w = 10.0;
  Edge edge;
  edge.segments.push_back(Segment::curve(nurbs::circle(centre, r)));
  edge.allowanceMm = w;
  const Piece piece("disc", {edge});
  SeamAllowanceOptions options;
  options.toleranceMm = 0.01;
  const std::vector<V> line = cuttingLine(piece, options);
  double worstVertex = 0.0;
  double worstChord = 0.0;
  for (size_t i = 0; i < line.size(); ++i) {
    worstVertex = std::max(worstVertex, std::abs((line[i] - centre).norm() - (r + w)));
    const V mid = 0.5 * (line[i] + line[(i + 1) % line.size()]);
    worstChord = std::max(worstChord, (r + w) - (mid - centre).norm());
  }
  std::printf("disc r = 100, w = 10: %zu vertices, radius error %.2e mm at vertices, chord sag %.2e mm\n", line.size(),
              worstVertex, worstChord);
  EXPECT_GT(line.size(), 50u);
  EXPECT_LT(worstVertex, 0.01);
  EXPECT_LT(worstChord, 0.01 + 1e-4);
  EXPECT_NEAR(polygonArea(line), std::numbers::pi * (r + w) * (r + w), 2 * std::numbers::pi * (r + w) * 0.01);
  expectSimple(line, "disc");
}

// The upper half of the disc of radius r about the origin as an exact rational quadratic.
nurbs::Curve upperSemicircle(double r) {
  Eigen::MatrixXd p(5, 2);
  p << r, 0, r, r, 0, r, -r, r, -r, 0;
  Eigen::VectorXd weights(5);
  weights << 1, std::sqrt(0.5), 1, std::sqrt(0.5), 1;
  return {2, {0, 0, 0, 0.5, 0.5, 1, 1, 1}, p, weights};
}

TEST(SeamAllowance, HalfDiscHasExactCornersAndAnArcAtRadiusRPlusW) {
  const double r = 80.0;
  Edge diameter;
  diameter.segments.push_back(Segment::line({-r, 0}, {r, 0}));
  diameter.allowanceMm = 5.0;
  Edge arc;
  arc.segments.push_back(Segment::curve(upperSemicircle(r)));
  arc.allowanceMm = 10.0;
  const Piece piece("half disc", {diameter, arc});
  EXPECT_NEAR(piece.area(), std::numbers::pi * r * r / 2, 1e-9 * r * r);
  const std::vector<V> line = cuttingLine(piece);
  // The corners: the diameter's offset y = −5 meets the arc's offset tangent x = ±(r + 10).
  int corners = 0;
  double worstArc = 0.0;
  for (const V& p : line) {
    if (p.y() < -1e-6) {
      ++corners;
      const V expected(p.x() > 0 ? r + 10 : -(r + 10), -5.0);
      EXPECT_LT((p - expected).norm(), kCorner) << "corner (" << p.x() << ", " << p.y() << ")";
    } else {
      worstArc = std::max(worstArc, std::abs(p.norm() - (r + 10)));
    }
  }
  std::printf("half disc: %zu vertices, arc radius error %.2e mm\n", line.size(), worstArc);
  EXPECT_EQ(corners, 2);
  EXPECT_LT(worstArc, 0.01);
  expectSimple(line, "half disc");
}

// A skirt-like panel: hem from (0, 0) to (400, 0), side seams to a waist (allowance 10) at
// y = 600 that is dx wider on each side (dx < 0: flared towards the hem). The hem folds up at
// both its corners.
struct HemCase {
  double dx;
  double hem;  // allowances (mm)
  double side;
  const char* name;
};

class MirroredHem : public ::testing::TestWithParam<HemCase> {};

TEST_P(MirroredHem, HemCornerFoldsOntoTheSideSeamAllowance) {
  const double dx = GetParam().dx;
  const double hem = GetParam().hem;
  const double side = GetParam().side;
  const std::vector<V> corners{{0, 0}, {400, 0}, {400 + dx, 600}, {-dx, 600}};
  std::vector<Edge> edges = straightOutline(corners);
  edges[0].allowanceMm = hem;
  edges[1].allowanceMm = side;
  edges[2].allowanceMm = 10;
  edges[3].allowanceMm = side;
  edges[0].endCorner = CornerStyle::MirroredFirst;   // bottom right: the hem (first) folds
  edges[3].endCorner = CornerStyle::MirroredSecond;  // bottom left: the hem (second) folds
  const Piece piece("skirt", std::move(edges));
  const std::vector<V> line = cuttingLine(piece);

  // The side seams' outward normals; their cutting lines are at distance `side` outside them.
  const double n = std::hypot(dx, 600.0);
  const V right(600 / n, -dx / n);
  const V left(-600 / n, -dx / n);
  // On the hem line y = 0 the cutting line meets the side's: (x − 400)·right.x = side. At
  // the hem's depth y = −hem the folded allowance lies on the side's: its mirror (x, +hem) is
  // at distance `side` outside the side seam. The waist corners are mitres with y = 610.
  const V xRight(400 + side / right.x(), 0);
  const V mRight(400 + (side - hem * right.y()) / right.x(), -hem);
  const V xLeft(side / left.x(), 0);
  const V mLeft((side - hem * left.y()) / left.x(), -hem);
  const V waistRight(400 + (side - 610 * right.y()) / right.x(), 610);
  const V waistLeft((side - 610 * left.y()) / left.x(), 610);
  // A side at right angles to the hem: X lies on the straight line from M to the waist.
  const std::vector<V> expected = dx == 0.0 ? std::vector<V>{mLeft, mRight, waistRight, waistLeft}
                                            : std::vector<V>{mLeft, mRight, xRight, waistRight, waistLeft, xLeft};
  expectVertices(line, expected, kCorner, std::string("mirrored hem, ") + GetParam().name);
  expectSimple(line, GetParam().name);
  // Folded up along the hem line, the hem's end lies on the side's cutting line.
  const V folded(mRight.x(), hem);
  EXPECT_NEAR((folded - corners[1]).dot(right), side, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(SeamAllowance, MirroredHem,
                         // "deep": the folded hem's end cuts into the hem's own allowance, left of
                         // the side seam's foot (x < 400 at y = −60).
                         ::testing::Values(HemCase{-50, 40, 15, "flared"}, HemCase{50, 40, 15, "tapered"},
                                           HemCase{0, 40, 15, "straight"}, HemCase{-150, 60, 5, "deep"}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(SeamAllowance, ConcaveArcOffsetsToRadiusRMinusW) {
  // A rectangle whose top is a concave quarter circle about (100, 200), radius 100√2, from
  // (200, 100) down through (100, 58.6) to (0, 100): its offset is the arc of radius R − w.
  const V centre(100, 200);
  const double radius = 100.0 * std::sqrt(2.0);
  Eigen::MatrixXd p(3, 2);
  p << 200, 100, 100, 0, 0, 100;
  Eigen::VectorXd weights(3);
  weights << 1, std::sqrt(0.5), 1;
  std::vector<Edge> edges = straightOutline(std::vector<V>{{0, 0}, {200, 0}, {200, 100}, {0, 100}});
  edges[2].segments = {Segment::curve(nurbs::Curve(2, {0, 0, 0, 1, 1, 1}, p, weights))};
  const Piece piece("bite", std::move(edges));
  EXPECT_NEAR(piece.area(), 200.0 * 100.0 - (std::numbers::pi / 4 * radius * radius - 100.0 * 100.0), 1e-8);
  const std::vector<V> line = cuttingLine(piece);
  int onArc = 0;
  double worst = 0.0;
  for (const V& q : line) {
    if (q.x() > 30 && q.x() < 170 && q.y() > 40) {
      ++onArc;
      worst = std::max(worst, std::abs((q - centre).norm() - (radius - 10.0)));
    }
  }
  std::printf("concave arc R = %.2f, w = 10: %d vertices on the offset arc, radius error %.2e mm\n", radius, onArc,
              worst);
  EXPECT_GT(onArc, 20);
  EXPECT_LT(worst, 0.01);
  expectSimple(line, "concave arc");
}

TEST(SeamAllowance, RefusesAMitreLimitBelowOne) {
  SeamAllowanceOptions options;
  options.mitreLimit = 0.5;
  EXPECT_THROW((void)cuttingLine(test::rectangle(10, 10, 1, 1, 1, 1), options), InvalidInput);
}

}  // namespace
}  // namespace sartor::geom::pattern
