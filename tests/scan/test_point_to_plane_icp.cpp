// Point-to-plane ICP between two turntable views of the standard mannequin, 15° apart, with
// the sensor's default error model: from a pose 5° and 30 mm off, back to the true one.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "sartor/geom/error.hpp"
#include "sartor/geom/mannequin.hpp"
#include "sartor/scan/organised_cloud.hpp"
#include "sartor/scan/point_to_plane_icp.hpp"
#include "sartor/scan/synthetic_capture.hpp"

using namespace sartor;
using namespace sartor::scan;

namespace {

// Views 0 and 1 of a 24-view turntable capture of the mannequin, each view's points (with
// normals) in the subject's frame by its true pose.
std::pair<PointCloud, PointCloud> twoViews(double distance) {
  const geom::TriangleMesh body = geom::buildMannequin(geom::defaultMannequin(geom::Sex::Female));
  const Eigen::AlignedBox3d box = geom::boundingBox(body);
  SyntheticSensorOptions options;
  options.colour = options.infrared = false;
  SyntheticSensor sensor(options);
  // The upper body from `distance`, the sensor at the chest's height.
  const Eigen::Vector3d target(box.center().x(), 1250.0, box.center().z());
  const auto views = captureTurntable(sensor, prepareForRendering(body), Turntable{{target.x(), 0, target.z()}, 24},
                                      lookAt(target + Eigen::Vector3d(0, 0, distance), target));
  OrganisedCloudBuilder builder;
  OrganisedCloud cloud;
  PointCloud a, b;
  builder.build(views[0].frame, cloud), appendValidPoints(cloud, views[0].cameraPoseInSubject, a);
  builder.build(views[1].frame, cloud), appendValidPoints(cloud, views[1].cameraPoseInSubject, b);
  return {std::move(a), std::move(b)};
}

}  // namespace

TEST(PointToPlaneIcp, TwoViewsFromAPoseFiveDegreesAndThirtyMillimetresOffAreBroughtBack) {
  const auto [target, source] = twoViews(1500.0);
  // The source's points moved by the error of a bad initial pose.
  const Eigen::Isometry3d error = Eigen::Translation3d(18.0, -12.0, 21.0) * Eigen::AngleAxisd(5.0 * std::numbers::pi / 180.0, Eigen::Vector3d(1, 2, 0.5).normalized());
  ASSERT_NEAR(error.translation().norm(), 30.2, 0.1);
  PointCloud moved = source;
  for (auto& p : moved.points) p = (error * p.cast<double>()).cast<float>();
  for (auto& n : moved.normals) n = (error.linear() * n.cast<double>()).cast<float>();
  const IcpResult r = pointToPlaneIcp(moved, target);
  // The motion found should undo the error: motion · error = identity.
  const Eigen::Isometry3d left = r.motion * error;
  const double angle = Eigen::AngleAxisd(left.linear()).angle() * 180.0 / std::numbers::pi;
  // Measured where it matters, at the points: the worst displacement of a source point.
  double worst = 0.0;
  for (const auto& p : source.points) worst = std::max(worst, (left * p.cast<double>() - p.cast<double>()).norm());
  std::printf("%zu and %zu points; %d iterations (%s), %zu pairs, residual %.2f mm; left: %.3f° and %.2f mm, points moved by %.2f mm at most\n",
              source.points.size(), target.points.size(), r.iterations, r.converged ? "converged" : "NOT converged", r.pairs, r.rms, angle,
              left.translation().norm(), worst);
  EXPECT_TRUE(r.converged);
  EXPECT_LT(angle, 0.5);
  EXPECT_LT(worst, 2.0);
}

TEST(PointToPlaneIcp, CloudsThatCannotBeRegisteredAreRefused) {
  PointCloud empty, one;
  one.points.push_back(Eigen::Vector3f::Zero());
  EXPECT_THROW((void)pointToPlaneIcp(empty, one), InvalidInput);
  EXPECT_THROW((void)pointToPlaneIcp(one, one), InvalidInput);  // no normals
  one.normals.push_back(Eigen::Vector3f::UnitZ());
  PointCloud far;
  far.points.push_back(Eigen::Vector3f(1000, 0, 0));
  EXPECT_THROW((void)pointToPlaneIcp(far, one), InvalidInput);  // nothing within reach
}
