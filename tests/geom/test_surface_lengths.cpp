// Straight lengths, arcs of sections, curves across sections by the published method, exact
// geodesics, and the oblique-girth transform — on cylinders and prisms with closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analytic_shapes.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/girth.hpp"
#include "sartor/geom/loft.hpp"
#include "sartor/geom/straight_length.hpp"
#include "sartor/geom/surface_curve_length.hpp"

using namespace sartor::geom;
using sartor::testing::cylinder;
using sartor::testing::ellipsePerimeter;

namespace {

}  // namespace

TEST(StraightLength, EachKindIsItsClosedForm) {
  const Eigen::Vector3d a(90, 1250, 120), b(-95, 1240, 118);
  EXPECT_DOUBLE_EQ(straightLength(a, b, StraightLength::Breadth), 185.0);
  EXPECT_DOUBLE_EQ(straightLength(a, b, StraightLength::Vertical), 10.0);
  EXPECT_DOUBLE_EQ(straightLength(a, b, StraightLength::Horizontal), std::hypot(185.0, 2.0));
  EXPECT_DOUBLE_EQ(straightLength(a, b, StraightLength::Oblique), std::sqrt(185.0 * 185.0 + 100.0 + 4.0));
}

TEST(SurfaceLengths, HalfASectionFromSideToSide) {
  const double r = 100;
  const int n = 720;
  const TriangleMesh tube = cylinder(r, n, 10);
  const Section s = sectionMesh(tube, Plane::horizontal(155));
  // Counter-clockwise in (x, z) from the body's left side (+x) round the front to its right.
  const SurfaceCurve front = sectionArcLength(s.contours[0], s.plane, {r, 155, 0}, {-r, 155, 0});
  EXPECT_NEAR(front.length, n / 2 * 2 * r * std::sin(std::numbers::pi / n), 1e-9);
  EXPECT_GT(front.points[front.points.size() / 2].z(), 0.0);  // it went round the front
  const SurfaceCurve spanned = sectionArcLength(s.contours[0], s.plane, {r, 155, 0}, {-r, 155, 0}, true);
  EXPECT_NEAR(spanned.length, front.length, 1e-9);  // nothing to span on a convex section
}

TEST(SurfaceLengths, AVerticalAndAnObliqueCurveAcrossSections) {
  const double r = 100;
  const TriangleMesh tube = cylinder(r, 720, 5);
  const SurfaceCurve vertical = sectionFollowingCurve(tube, {0, 50, r}, {0, 250, r});
  std::printf("vertical curve on the cylinder: %.4f mm (exact 200)\n", vertical.length);
  EXPECT_NEAR(vertical.length, 200.0, 0.01);
  // From x = −40 to x = 40 across the front: the curve is the cylinder cut by the vertical
  // plane through the line, x = −40 + 0.4 (y − 50), z = √(r² − x²).
  const Eigen::Vector3d a(-40, 50, std::sqrt(r * r - 1600)), b(40, 250, std::sqrt(r * r - 1600));
  const SurfaceCurve oblique = sectionFollowingCurve(tube, a, b);
  double truth = 0.0;
  const int steps = 200000;
  for (int k = 0; k < steps; ++k) {
    const auto at = [&](double t) {
      const double x = -40 + 80 * t;
      return Eigen::Vector3d(x, 50 + 200 * t, std::sqrt(r * r - x * x));
    };
    truth += (at((k + 1.0) / steps) - at(static_cast<double>(k) / steps)).norm();
  }
  std::printf("oblique curve on the cylinder: %.4f mm (exact %.4f)\n", oblique.length, truth);
  EXPECT_NEAR(oblique.length, truth, 0.05);
}

TEST(SurfaceLengths, TheGeodesicOnAPrismIsItsUnrolledStraightLine) {
  const double r = 100;
  const int n = 120;
  const TriangleMesh tube = cylinder(r, n, 20);
  // A quarter turn round the prism while rising 200 mm: unrolled, a straight line over 90 sides.
  const Eigen::Vector3d a(0, 60, r), b(r, 260, 0);
  const SurfaceCurve path = geodesic(tube, a, b);
  const double arc = n / 4 * 2 * r * std::sin(std::numbers::pi / n);
  const double exact = std::hypot(arc, 200.0);
  std::printf("geodesic on the %d-sided prism: %.4f mm (exact %.4f), %zu points\n", n, path.length, exact, path.points.size());
  EXPECT_NEAR(path.length, exact, 1e-6);
  EXPECT_LT((path.points.front() - a).norm(), 1e-6);
  EXPECT_LT((path.points.back() - b).norm(), 1e-6);
}

TEST(SurfaceLengths, TheObliqueTransformFlattensATiltedGirth) {
  // A circular tube cut by a plane tilted 30° about the X axis at height 150: an ellipse of
  // semi-axes r and r / cos 30°, which the published transform unrolls without distortion.
  const double r = 100;
  const TriangleMesh tube = cylinder(r, 720, 5);
  const double tilt = 30 * std::numbers::pi / 180;
  const Section s = sectionMesh(tube, Plane({0, 150, 0}, {0, std::cos(tilt), std::sin(tilt)}));
  ASSERT_EQ(s.contours.size(), 1u);
  const Girth g = measureGirth2d(obliqueContourTo2d(s.contours[0].points, 150.0));
  const double exact = ellipsePerimeter(r, r / std::cos(tilt));
  std::printf("oblique girth: %.4f mm (exact ellipse %.4f)\n", g.convexLength, exact);
  EXPECT_NEAR(g.convexLength, exact, 0.5);
}

TEST(SurfaceLengths, BadInputIsRefused) {
  const TriangleMesh tube = cylinder(100, 64, 10);
  EXPECT_THROW((void)sectionFollowingCurve(tube, {0, 100, 100}, {0, 110, 100}), sartor::InvalidInput);
  EXPECT_THROW((void)geodesic(TriangleMesh{}, {0, 0, 0}, {1, 1, 1}), sartor::InvalidInput);
}
