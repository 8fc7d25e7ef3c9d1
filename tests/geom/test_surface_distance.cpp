// Point-to-surface distances against a box's closed form, outside and inside it.
#include <gtest/gtest.h>

#include <cmath>

#include "analytic_shapes.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/surface_distance.hpp"

using namespace sartor::geom;

TEST(SurfaceDistance, PointsRoundABoxAreAtTheirClosedFormDistances) {
  const TriangleMesh box = sartor::testing::box(Eigen::Vector3d::Zero(), Eigen::Vector3d(100, 100, 100));
  Vertices points(5, 3);
  points << 50, 50, 150,  // above the top face
      150, 150, 50,        // beside an edge
      150, 150, 150,       // beyond a corner
      50, 50, 50,          // the centre: every face 50 away
      10, 50, 40;          // inside, nearest the x = 0 face
  const std::vector<double> d = distancesToSurface(points, box);
  ASSERT_EQ(d.size(), 5u);
  EXPECT_NEAR(d[0], 50.0, 1e-9);
  EXPECT_NEAR(d[1], std::sqrt(2.0) * 50.0, 1e-9);
  EXPECT_NEAR(d[2], std::sqrt(3.0) * 50.0, 1e-9);
  EXPECT_NEAR(d[3], 50.0, 1e-9);
  EXPECT_NEAR(d[4], 10.0, 1e-9);
  EXPECT_THROW((void)distancesToSurface(points, TriangleMesh{}), sartor::InvalidInput);
}
