// Subject segmentation: the mannequin cut from its floor, the choice between components, and
// the people of PCL's real capture.
#include <gtest/gtest.h>

#include <cstdio>

#include "floor_scenes.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/scan/subject_segmentation.hpp"

using namespace sartor;
using namespace sartor::scan;
using namespace sartor::scan::test;

// The mannequin on its floor: with the floor removed, the subject is the body, every point of
// it more than 30 mm above the floor, and nothing else.
TEST(SubjectSegmentation, MannequinIsCutFromItsFloor) {
  const Eigen::Isometry3d pose = floorScenePose();
  SyntheticSensorOptions sensorOptions;
  sensorOptions.colour = sensorOptions.infrared = false;
  SyntheticSensor sensor(sensorOptions);
  const DepthFrame frame = sensor.render(prepareForRendering(mannequinOnFloor()), pose);
  CloudOptions cloudOptions;
  cloudOptions.normals = false;
  const OrganisedCloud cloud = organisedCloud(frame, cloudOptions);
  const std::optional<PlaneFit> floor = findFloor(cloud);
  ASSERT_TRUE(floor.has_value());
  const SubjectSegmentation subject = segmentSubject(cloud, aboveFloor(cloud, floor->plane));
  const Plane truth = worldFloorInCamera(pose);
  std::size_t body = 0, found = 0, wrong = 0;
  for (std::size_t i = 0; i < cloud.nPixels(); ++i) {
    if (!cloud.valid(i)) continue;
    const double height = truth.signedDistance(cloud.points[i].cast<double>());
    if (height > 30.0) body += 1, found += subject.mask[i];
    if (height < 15.0) wrong += subject.mask[i];
  }
  std::printf("mannequin: subject of %zu points (%zu components); %zu of %zu body points, %zu floor points\n", subject.nPoints,
              subject.nComponents, found, body, wrong);
  EXPECT_GT(static_cast<double>(found), 0.995 * static_cast<double>(body));
  EXPECT_EQ(wrong, 0u);
  // Without the floor removed, body and floor are one component.
  const SubjectSegmentation joined = segmentSubject(cloud);
  EXPECT_GT(joined.nPoints, subject.nPoints + 50000);
}

namespace {

// A 100 × 80 cloud without a return anywhere.
OrganisedCloud emptyCloud() {
  OrganisedCloud cloud;
  cloud.width = 100;
  cloud.height = 80;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  cloud.points.assign(static_cast<std::size_t>(cloud.width * cloud.height), Eigen::Vector3f(nan, nan, nan));
  return cloud;
}

}  // namespace

// Two frontal squares, a small one at the image centre and a large one off it.
TEST(SubjectSegmentation, ChoosesTheComponentNearestTheCentreOrTheLargest) {
  OrganisedCloud cloud = emptyCloud();
  const auto square = [&](int u0, int v0, int size, float z) {
    for (int v = v0; v < v0 + size; ++v) {
      for (int u = u0; u < u0 + size; ++u) cloud.points[cloud.index(u, v)] = Eigen::Vector3f(u, v, z);
    }
  };
  square(45, 35, 10, 1500.0f);  // 100 points at the centre
  square(0, 0, 30, 1500.0f);    // 900 points in a corner
  square(70, 50, 5, 1500.0f);   // 25 points: too small
  SubjectOptions options;
  options.minPoints = 50;
  const SubjectSegmentation centre = segmentSubject(cloud, {}, options);
  EXPECT_EQ(centre.nPoints, 100u);
  EXPECT_EQ(centre.nComponents, 2u);
  EXPECT_EQ(centre.mask[cloud.index(50, 40)], 1);
  options.choice = SubjectOptions::Choice::Largest;
  EXPECT_EQ(segmentSubject(cloud, {}, options).nPoints, 900u);
  // A depth jump splits a component.
  for (int v = 0; v < 30; ++v) {
    for (int u = 15; u < 30; ++u) cloud.points[cloud.index(u, v)].z() = 2000.0f;
  }
  EXPECT_EQ(segmentSubject(cloud, {}, options).nPoints, 450u);
  EXPECT_THROW((void)segmentSubject(cloud, std::vector<std::uint8_t>(3, 1)), InvalidInput);
}

// An arm held before the trunk is apart from it in the image by a jump in depth: joinWithin
// keeps it with the trunk, where something standing a metre behind stays out.
TEST(SubjectSegmentation, JoinsTheComponentsBesideTheChosenOne) {
  OrganisedCloud cloud = emptyCloud();
  // Points 5 mm apart, as a body's are 1.5 m away.
  const auto block = [&](int u0, int v0, int w, int h, float z) {
    for (int v = v0; v < v0 + h; ++v) {
      for (int u = u0; u < u0 + w; ++u) cloud.points[cloud.index(u, v)] = Eigen::Vector3f(5.0f * u, 5.0f * v, z);
    }
  };
  block(30, 10, 40, 60, 1500.0f);  // the trunk, at the centre: 2400 points
  block(40, 30, 8, 30, 1400.0f);   // the arm before it, 100 mm nearer: 240 points
  block(0, 0, 20, 80, 2600.0f);    // a wall's edge a metre behind: 1600 points
  SubjectOptions options;
  options.minPoints = 100;
  const SubjectSegmentation alone = segmentSubject(cloud, {}, options);
  EXPECT_EQ(alone.nComponents, 3u);
  EXPECT_EQ(alone.nPoints, 2400u - 240u);  // the trunk without what the arm hides
  options.joinWithin = 150.0;
  const SubjectSegmentation joined = segmentSubject(cloud, {}, options);
  EXPECT_EQ(joined.nPoints, 2400u);
  EXPECT_EQ(joined.mask[cloud.index(44, 40)], 1);  // the arm
  EXPECT_EQ(joined.mask[cloud.index(5, 40)], 0);   // the wall
  options.joinWithin = -1.0;
  EXPECT_THROW((void)segmentSubject(cloud, {}, options), InvalidInput);
}

// PCL's five people: above the floor, people are separate components of the capture.
TEST(SubjectSegmentation, RealCaptureSplitsIntoComponentsAboveTheFloor) {
  if (!std::filesystem::exists(kFivePeople)) GTEST_SKIP() << "no PCL capture at " << kFivePeople;
  const OrganisedCloud cloud = cloudFromPcd(kFivePeople);
  const std::optional<PlaneFit> floor = findFloor(cloud);
  ASSERT_TRUE(floor.has_value());
  const std::vector<std::uint8_t> kept = aboveFloor(cloud, floor->plane, 50.0);
  const SubjectSegmentation subject = segmentSubject(cloud, kept);
  double top = 0.0;
  for (std::size_t i = 0; i < cloud.nPixels(); ++i) {
    if (subject.mask[i]) top = std::max(top, floor->plane.signedDistance(cloud.points[i].cast<double>()));
  }
  std::printf("five people: %zu components of ≥ 500 points above the floor; the subject nearest the centre has %zu points and reaches %.0f mm "
              "above the floor\n",
              subject.nComponents, subject.nPoints, top);
  EXPECT_GE(subject.nComponents, 2u);
  EXPECT_GT(subject.nPoints, 500u);
}
