// Holes filled and surfaces remeshed (CGAL): a ball with caps cut away, closed again on the
// ball; the ball remeshed to a chosen edge length, on the ball.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "analytic_shapes.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/mesh_components.hpp"
#include "sartor/geom/mesh_repair.hpp"

using namespace sartor::geom;

namespace {

const Eigen::Vector3d kCentre(0.0, 1000.0, 0.0);
constexpr double kRadius = 150.0;

// The ball without the faces whose centre lies more than `cos` up or down its axis.
TriangleMesh withoutPoles(const TriangleMesh& ball, double cos) {
  std::vector<Eigen::Index> kept;
  for (Eigen::Index f = 0; f < ball.nFaces(); ++f) {
    const Eigen::Vector3d c = (ball.vertices.row(ball.faces(f, 0)) + ball.vertices.row(ball.faces(f, 1)) + ball.vertices.row(ball.faces(f, 2))).transpose() / 3.0;
    if (std::abs((c - kCentre).normalized().y()) < cos) kept.push_back(f);
  }
  TriangleMesh out;
  out.vertices = ball.vertices;
  out.faces.resize(static_cast<Eigen::Index>(kept.size()), 3);
  for (size_t k = 0; k < kept.size(); ++k) out.faces.row(static_cast<Eigen::Index>(k)) = ball.faces.row(kept[k]);
  return withoutSmallComponents(out, 0.0);  // the unused pole vertices dropped
}

double worstOffBall(const TriangleMesh& m) {
  double worst = 0.0;
  for (Eigen::Index v = 0; v < m.nVertices(); ++v) worst = std::max(worst, std::abs((m.vertices.row(v).transpose() - kCentre).norm() - kRadius));
  return worst;
}

}  // namespace

TEST(MeshRepair, TheHolesOfABallAreFilledOnTheBall) {
  const TriangleMesh ball = sartor::testing::icosphere(kCentre, kRadius, 4);
  const TriangleMesh open = withoutPoles(ball, std::cos(25.0 * std::numbers::pi / 180.0));  // caps of 25°
  ASSERT_GT(countEdges(open).boundary, 50);
  const HoleFilling filled = fillHoles(open);
  const double sphere = 4.0 / 3.0 * std::numbers::pi * std::pow(kRadius, 3);
  std::printf("%d holes, %d filled, %lld faces added; volume %+.3f %% of the ball's, worst distance to the ball %.2f mm (cap height %.1f mm)\n",
              filled.holes, filled.filled, static_cast<long long>(filled.added), 100.0 * (enclosedVolume(filled.mesh) / sphere - 1.0),
              worstOffBall(filled.mesh), kRadius * (1.0 - std::cos(25.0 * std::numbers::pi / 180.0)));
  EXPECT_EQ(filled.holes, 2);
  EXPECT_EQ(filled.filled, 2);
  EXPECT_EQ(countEdges(filled.mesh).boundary, 0);
  EXPECT_EQ(countEdges(filled.mesh).nonManifold, 0);
  // Faired, the patches follow the ball's curvature: a flat cap would lose 2 × 1.2 % of the
  // volume and lie 14 mm inside the pole.
  EXPECT_NEAR(enclosedVolume(filled.mesh) / sphere, 1.0, 0.005);
  EXPECT_LT(worstOffBall(filled.mesh), 4.0);
  // A hole of more edges than asked is the rim of a partial scan: left open.
  EXPECT_EQ(fillHoles(open, 10).filled, 0);
}

TEST(MeshRepair, ABallIsRemeshedToTheEdgeLengthAskedOnTheBall) {
  const TriangleMesh ball = sartor::testing::icosphere(kCentre, kRadius, 5);  // edges of about 5 mm
  const TriangleMesh coarse = remeshIsotropic(ball, 12.0);
  double sum = 0.0;
  int n = 0;
  for (Eigen::Index f = 0; f < coarse.nFaces(); ++f) {
    for (int e = 0; e < 3; ++e) sum += (coarse.vertices.row(coarse.faces(f, e)) - coarse.vertices.row(coarse.faces(f, (e + 1) % 3))).norm(), ++n;
  }
  std::printf("%lld faces to %lld: mean edge %.2f mm (asked 12), worst distance to the ball %.3f mm\n", static_cast<long long>(ball.nFaces()),
              static_cast<long long>(coarse.nFaces()), sum / n, worstOffBall(coarse));
  EXPECT_NEAR(sum / n, 12.0, 3.0);
  EXPECT_EQ(countEdges(coarse).boundary, 0);
  EXPECT_GT(enclosedVolume(coarse), 0.0);
  // Vertices stay on or near the input's faces: the remeshing projects them back onto it, but
  // the collapses before it leave some at the midpoints of chords of up to the target's
  // length, (12 mm)² / (8 × 150 mm) = 0.12 mm inside, and midpoints of those again.
  EXPECT_LT(worstOffBall(coarse), 0.5);
  EXPECT_THROW((void)remeshIsotropic(ball, 0.0), sartor::InvalidInput);
}
