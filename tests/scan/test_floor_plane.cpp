// Floor planes by RANSAC: the synthetic floor under the mannequin recovered against its known
// plane, a dominant floor in PCL's real capture of five people, and the rules of the search.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "floor_scenes.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/scan/floor_plane.hpp"

using namespace sartor;
using namespace sartor::scan;
using namespace sartor::scan::test;

namespace {

CloudOptions pointsOnly() {
  CloudOptions options;
  options.normals = false;
  return options;
}

}  // namespace

// The mannequin on a floor, seen with the sensor's noise: the floor is found with the world's up
// given and without it, its normal within 0.5° and its offset within 2 mm of the true floor's,
// and removing it keeps the body.
TEST(FloorPlane, SyntheticFloorUnderTheMannequinIsRecovered) {
  const Eigen::Isometry3d pose = floorScenePose();
  SyntheticSensorOptions sensorOptions;
  sensorOptions.colour = sensorOptions.infrared = false;
  SyntheticSensor sensor(sensorOptions);
  const DepthFrame frame = sensor.render(prepareForRendering(mannequinOnFloor()), pose);
  const OrganisedCloud cloud = organisedCloud(frame, pointsOnly());
  const Plane truth = worldFloorInCamera(pose);
  for (const bool upGiven : {true, false}) {
    FloorOptions options;
    if (upGiven) options.up = Eigen::Vector3d(pose.linear().transpose() * Eigen::Vector3d::UnitY());
    const std::optional<PlaneFit> floor = findFloor(cloud, options);
    ASSERT_TRUE(floor.has_value()) << (upGiven ? "up given" : "up unknown");
    const double angle = angleBetweenDeg(floor->plane.normal, truth.normal);
    const double offsetError = floor->plane.offset - truth.offset;
    std::printf("synthetic floor (%s): %zu inliers of %zu points, rms %.2f mm; normal %.3f° off, offset %+.2f mm off\n",
                upGiven ? "up given" : "up unknown", floor->inliers.size(), cloud.nValid(), floor->rms, angle, offsetError);
    EXPECT_LT(angle, 0.5);
    EXPECT_LT(std::abs(offsetError), 2.0);
    EXPECT_GT(floor->inliers.size(), 50000u);
  }
  // Removing the floor keeps the body: the points more than 30 mm above the true floor.
  const std::optional<PlaneFit> floor = findFloor(cloud);
  const std::vector<std::uint8_t> kept = aboveFloor(cloud, floor->plane, 20.0);
  std::size_t body = 0, bodyKept = 0, floorKept = 0;
  for (std::size_t i = 0; i < cloud.nPixels(); ++i) {
    if (!cloud.valid(i)) continue;
    const double height = truth.signedDistance(cloud.points[i].cast<double>());
    if (height > 30.0) body += 1, bodyKept += kept[i];
    if (std::abs(height) < 5.0) floorKept += kept[i];
  }
  std::printf("floor removed at 20 mm: %zu of %zu body points kept, %zu floor points kept\n", bodyKept, body, floorKept);
  EXPECT_GT(body, 20000u);
  EXPECT_EQ(bodyKept, body);
  EXPECT_EQ(floorKept, 0u);
}

// PCL's capture of five people walking down a corridor: a dominant floor under them, roughly
// horizontal in the camera frame (the sensor was held level, looking along the corridor), with
// the people above it.
TEST(FloorPlane, RealCaptureHasADominantFloor) {
  if (!std::filesystem::exists(kFivePeople)) GTEST_SKIP() << "no PCL capture at " << kFivePeople;
  const OrganisedCloud cloud = cloudFromPcd(kFivePeople);
  ASSERT_EQ(cloud.nValid(), 239075u);
  const std::optional<PlaneFit> floor = findFloor(cloud);
  ASSERT_TRUE(floor.has_value());
  const Eigen::Vector3d n = floor->plane.normal;
  const double tilt = angleBetweenDeg(n, -Eigen::Vector3d::UnitY());
  std::printf("five people: floor normal (%.4f, %.4f, %.4f), %.2f° off the camera's up, the camera %.0f mm above it; %zu inliers of %zu, "
              "rms %.1f mm\n",
              n.x(), n.y(), n.z(), tilt, floor->plane.offset, floor->inliers.size(), cloud.nValid(), floor->rms);
  EXPECT_LT(tilt, 20.0);
  EXPECT_GT(floor->inliers.size(), 20000u);
  EXPECT_GT(floor->plane.offset, 500.0);   // the camera is above the floor ...
  EXPECT_LT(floor->plane.offset, 2500.0);  // ... at a person's height or lower
}

// RANSAC is deterministic for a seed, finds a plane among outliers, and refuses bad input.
TEST(FloorPlane, RansacFindsAPlaneAmongOutliersDeterministically) {
  OrganisedCloud cloud;
  cloud.width = 200;
  cloud.height = 100;
  std::mt19937 rng(3);
  std::normal_distribution<float> noise(0.0f, 2.0f);
  std::uniform_real_distribution<float> anywhere(-1000.0f, 1000.0f);
  const Eigen::Vector3d n = Eigen::Vector3d(0.2, -0.9, 0.3).normalized();
  const double offset = 800.0;
  for (int i = 0; i < cloud.width * cloud.height; ++i) {
    Eigen::Vector3f p(anywhere(rng), anywhere(rng), 2000.0f + anywhere(rng));
    if (i % 3 != 0) p -= (static_cast<float>(n.cast<float>().dot(p) + offset) + noise(rng)) * n.cast<float>();  // two thirds on the plane
    cloud.points.push_back(p);
  }
  const std::optional<PlaneFit> a = fitPlaneRansac(cloud), b = fitPlaneRansac(cloud);
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->inliers, b->inliers);
  const double sign = a->plane.normal.dot(n) < 0 ? -1.0 : 1.0;
  std::printf("RANSAC among a third of outliers: %zu inliers, normal %.4f° off, offset %+.3f mm off, rms %.2f mm\n", a->inliers.size(),
              angleBetweenDeg(sign * a->plane.normal, n), sign * a->plane.offset - offset, a->rms);
  EXPECT_LT(angleBetweenDeg(sign * a->plane.normal, n), 0.2);
  EXPECT_NEAR(sign * a->plane.offset, offset, 1.0);
  EXPECT_GT(a->inliers.size(), 13000u);
  EXPECT_THROW((void)fitPlaneRansac(cloud, {}, std::vector<std::uint8_t>(5, 1)), InvalidInput);
  RansacOptions bad;
  bad.inlierDistance = 0.0;
  EXPECT_THROW((void)fitPlaneRansac(cloud, bad), InvalidInput);
  EXPECT_FALSE(fitPlaneRansac(OrganisedCloud{}).has_value());
}
