// Plane sections of meshes: analytic tubes as truth, vertices on the plane, holes bridged,
// several loops and their selection, the sweep against one plane at a time, bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analytic_shapes.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/loft.hpp"
#include "sartor/geom/placeholder_body.hpp"
#include "sartor/geom/section.hpp"

using namespace sartor::geom;
using sartor::testing::ellipsePerimeter;

namespace {

// An elliptic tube along Y: semi-axes a across X, b along Z, rings every `step` mm from
// y0 to y1, n points around.
TriangleMesh ellipticTube(double a, double b, double y0, double y1, double step, int n, double x = 0.0) {
  std::vector<EllipseRing> rings;
  for (double y = y0; y <= y1 + 1e-9; y += step) {
    rings.push_back({{x, y, 0}, Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), b, a});
  }
  return triangulate(loftClosedTube(rings, n));
}

double polygonPerimeter(double a, double b, int n) {
  double length = 0.0;
  for (int k = 0; k < n; ++k) {
    const double t0 = 2 * std::numbers::pi * k / n, t1 = 2 * std::numbers::pi * (k + 1) / n;
    length += std::hypot(a * (std::cos(t1) - std::cos(t0)), b * (std::sin(t1) - std::sin(t0)));
  }
  return length;
}

}  // namespace

TEST(Section, AnEllipticTubeGivesItsPolygonExactlyAndTheEllipseClosely) {
  const double a = 150, b = 100;
  const int n = 400;
  const TriangleMesh tube = ellipticTube(a, b, 0, 300, 10, n);
  // Between rings and on a ring: the section of the prism is the same polygon.
  for (double y : {123.4, 150.0}) {
    const Section s = sectionMesh(tube, Plane::horizontal(y));
    ASSERT_EQ(s.contours.size(), 1u) << y;
    const SectionContour& c = s.contours[0];
    EXPECT_EQ(c.kind, ContourKind::Closed);
    EXPECT_NEAR(contourLength(c), polygonPerimeter(a, b, n), 1e-9) << y;
    const double ramanujan = ellipsePerimeter(a, b);
    std::printf("section at y=%.1f: %zu points, length %.4f mm, ellipse %.4f mm\n", y, c.points.size(), contourLength(c), ramanujan);
    EXPECT_NEAR(contourLength(c), ramanujan, 0.01);
    EXPECT_NEAR(contourArea(c, s.plane), 0.5 * n * a * b * std::sin(2 * std::numbers::pi / n), 1e-6);
    EXPECT_LT(contourCentroid(c, s.plane).norm() - y, 1e-9);
  }
}

TEST(Section, ContoursRunCounterClockwiseInThePlaneFrame) {
  const Section s = sectionMesh(ellipticTube(150, 100, 0, 100, 10, 64), Plane::horizontal(55));
  const auto q = contourInPlane(s.contours[0], s.plane);
  double twice = 0;
  for (size_t i = 0; i < q.size(); ++i) twice += q[i].x() * q[(i + 1) % q.size()].y() - q[(i + 1) % q.size()].x() * q[i].y();
  EXPECT_GT(twice, 0.0);
  // The plane frame of a horizontal section is the body's (x, z).
  EXPECT_TRUE(s.plane.axisU().isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_TRUE(s.plane.axisV().isApprox(Eigen::Vector3d::UnitZ()));
}

TEST(Section, AHoleInTheMeshIsBridgedAndReported) {
  TriangleMesh tube = ellipticTube(150, 100, 0, 300, 10, 400);
  // Remove the faces around the front (+z) near y = 150 over about 20 mm of the girth.
  std::vector<int> keep;
  for (Eigen::Index f = 0; f < tube.nFaces(); ++f) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) c += tube.vertices.row(tube.faces(f, k)).transpose() / 3.0;
    if (!(std::abs(c.y() - 150) < 25 && std::abs(c.x()) < 10 && c.z() > 0)) keep.push_back(static_cast<int>(f));
  }
  Triangles faces(static_cast<Eigen::Index>(keep.size()), 3);
  for (size_t i = 0; i < keep.size(); ++i) faces.row(static_cast<Eigen::Index>(i)) = tube.faces.row(keep[i]);
  tube.faces = faces;
  const Section bridged = sectionMesh(tube, Plane::horizontal(150));
  ASSERT_EQ(bridged.contours.size(), 1u);
  EXPECT_EQ(bridged.contours[0].kind, ContourKind::Bridged);
  std::printf("hole bridged: %.2f mm of bridge, loop %.3f mm (whole %.3f mm)\n", bridged.contours[0].bridgedLength,
              contourLength(bridged.contours[0]), polygonPerimeter(150, 100, 400));
  EXPECT_GT(bridged.contours[0].bridgedLength, 15.0);
  EXPECT_LT(bridged.contours[0].bridgedLength, 25.0);
  EXPECT_NEAR(contourLength(bridged.contours[0]), polygonPerimeter(150, 100, 400), 0.05);
  const Section open = sectionMesh(tube, Plane::horizontal(150), {.maxGap = 5.0});
  ASSERT_EQ(open.contours.size(), 1u);
  EXPECT_EQ(open.contours[0].kind, ContourKind::Open);
  EXPECT_FALSE(largestLoop(open).has_value());
}

TEST(Section, TwoLegsGiveTwoLoopsAndTheNearOneIsPicked) {
  TriangleMesh legs = ellipticTube(60, 55, 0, 800, 20, 120, -90);
  append(legs, ellipticTube(70, 60, 0, 800, 20, 120, 90));
  const Section s = sectionMesh(legs, Plane::horizontal(400));
  ASSERT_EQ(s.contours.size(), 2u);
  const size_t larger = *largestLoop(s);
  EXPECT_GT(contourCentroid(s.contours[larger], s.plane).x(), 0.0);
  const size_t left = *loopNear(s, Eigen::Vector3d(-150, 400, 0));
  EXPECT_LT(contourCentroid(s.contours[left], s.plane).x(), 0.0);
}

TEST(Section, TheSweepAgreesWithOnePlaneAtATime) {
  const TriangleMesh body = makePlaceholderBody();
  std::vector<double> levels;
  for (double y = 2.5; y < 1650; y += 37.5) levels.push_back(y);
  std::reverse(levels.begin(), levels.end());  // any order
  const auto swept = sectionsAtLevels(body, Eigen::Vector3d::UnitY(), levels);
  ASSERT_EQ(swept.size(), levels.size());
  for (size_t k = 0; k < levels.size(); ++k) {
    const Section single = sectionMesh(body, Plane::horizontal(levels[k]));
    ASSERT_EQ(swept[k].contours.size(), single.contours.size()) << levels[k];
    double a = 0, b = 0;
    for (const auto& c : swept[k].contours) a += contourLength(c);
    for (const auto& c : single.contours) b += contourLength(c);
    EXPECT_NEAR(a, b, 1e-9) << levels[k];
  }
}

TEST(Section, ObliquePlanesCutTheTubeInAnEllipse) {
  // A circular tube of radius r cut at 30° from horizontal: an ellipse of semi-axes r and
  // r / cos 30°.
  const double r = 100;
  const TriangleMesh tube = ellipticTube(r, r, -300, 300, 5, 720);
  const double tilt = 30 * std::numbers::pi / 180;
  const Section s = sectionMesh(tube, Plane(Eigen::Vector3d::Zero(), Eigen::Vector3d(std::sin(tilt), std::cos(tilt), 0)));
  ASSERT_EQ(s.contours.size(), 1u);
  const double A = r / std::cos(tilt), B = r;
  const double ramanujan = ellipsePerimeter(A, B);
  EXPECT_NEAR(contourLength(s.contours[0]), ramanujan, 0.05);
  EXPECT_NEAR(contourArea(s.contours[0], s.plane), std::numbers::pi * A * B, 0.001 * std::numbers::pi * A * B);
}

TEST(Section, BadInputIsAClearError) {
  EXPECT_THROW((void)sectionMesh(TriangleMesh{}, Plane::horizontal(0)), sartor::InvalidInput);
  TriangleMesh nan = ellipticTube(10, 10, 0, 10, 5, 8);
  nan.vertices(3, 1) = std::nan("");
  EXPECT_THROW((void)sectionMesh(nan, Plane::horizontal(5)), sartor::InvalidInput);
  EXPECT_THROW(Plane(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()), sartor::InvalidInput);
  EXPECT_TRUE(sectionMesh(ellipticTube(10, 10, 0, 10, 5, 8), Plane::horizontal(500)).contours.empty());
}

TEST(Section, APlaneThroughAFaceGivesOneContourNotTwo) {
  // A 200 × 100 × 120 box cut exactly through its top face: the top's vertices count as on
  // the plane's positive side, so the sides give the one loop round the top's edges.
  const TriangleMesh box = sartor::testing::box({-100, 0, -60}, {100, 100, 60});
  const Section top = sectionMesh(box, Plane::horizontal(100));
  ASSERT_EQ(top.contours.size(), 1u);
  EXPECT_EQ(top.contours[0].kind, ContourKind::Closed);
  EXPECT_NEAR(contourLength(top.contours[0]), 2 * (200 + 120), 1e-9);
  EXPECT_NEAR(contourArea(top.contours[0], top.plane), 200 * 120, 1e-9);
  const Section middle = sectionMesh(box, Plane::horizontal(50));
  ASSERT_EQ(middle.contours.size(), 1u);
  EXPECT_NEAR(contourLength(middle.contours[0]), 2 * (200 + 120), 1e-9);
}
