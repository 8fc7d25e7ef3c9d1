// Which way a body faces, from its feet: the standard mannequins turned about the vertical.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "sartor/geom/body_heading.hpp"
#include "sartor/geom/mannequin.hpp"

using namespace sartor::geom;

TEST(BodyHeading, TheMannequinsFeetSayWhichWayItFaces) {
  for (const Sex sex : {Sex::Female, Sex::Male}) {
    const TriangleMesh body = buildMannequin(defaultMannequin(sex));
    for (const double degrees : {0.0, 37.0, 90.0, 180.0, -120.0}) {
      const double a = degrees * std::numbers::pi / 180.0;
      TriangleMesh turned = body;
      // Turned by a about +Y: +Z goes to (sin a, 0, cos a).
      for (Eigen::Index v = 0; v < turned.nVertices(); ++v) {
        const double x = body.vertices(v, 0), z = body.vertices(v, 2);
        turned.vertices(v, 0) = x * std::cos(a) + z * std::sin(a), turned.vertices(v, 2) = -x * std::sin(a) + z * std::cos(a);
      }
      const auto h = headingFromFeet(turned);
      ASSERT_TRUE(h);
      const double error = std::remainder(h->angle - a, 2.0 * std::numbers::pi) * 180.0 / std::numbers::pi;
      std::printf("%s turned %+.0f°: heading %+.1f° (%+.2f° off), the feet %.0f mm before the ankles\n", sex == Sex::Female ? "woman" : "man", degrees,
                  h->angle * 180.0 / std::numbers::pi, error, h->reach);
      EXPECT_NEAR(error, 0.0, 3.0);
      EXPECT_GT(h->reach, 20.0);
    }
  }
  // A body without feet (cut off above the ankles) has no heading from them.
  TriangleMesh legless;
  legless.vertices.resize(3, 3);
  legless.vertices << 0, 500, 0, 10, 500, 0, 0, 510, 0;
  legless.faces.resize(1, 3);
  legless.faces << 0, 1, 2;
  EXPECT_FALSE(headingFromFeet(legless));
  EXPECT_FALSE(headingFromFeet(TriangleMesh{}));
}
