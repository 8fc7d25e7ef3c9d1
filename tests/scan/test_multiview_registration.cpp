// Multi-view registration of the mannequin's 24 turntable views by a column of two sensors:
// from poses 5° and 30 mm off, each view back to its true pose; a view of a subject that moved
// is found out.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "sartor/geom/error.hpp"
#include "sartor/geom/mannequin.hpp"
#include "sartor/scan/depth_smoothing.hpp"
#include "sartor/scan/multiview_registration.hpp"
#include "sartor/scan/organised_cloud.hpp"
#include "sartor/scan/synthetic_capture.hpp"

using namespace sartor;
using namespace sartor::scan;

namespace {

// The views of `body` (24 turntable stops, two sensors 1.5 m away), each view's points with
// normals, moved into the subject's frame by `poseError[v]` times its true pose.
std::vector<PointCloud> capture(const geom::TriangleMesh& body, const std::vector<Eigen::Isometry3d>& poseError,
                                const geom::TriangleMesh* movedSubject = nullptr, int movedView = -1) {
  SyntheticSensorOptions options;
  options.colour = options.infrared = false;
  const FramedTurntable framed = framedTurntable(geom::boundingBox(body), options.intrinsics, 24, 1500.0, 2);
  auto views = captureTurntable(options, prepareForRendering(body), framed);
  if (movedSubject) {
    // That view shows another subject at the same pose: the customer moved while it was taken.
    const auto other = captureTurntable(options, prepareForRendering(*movedSubject), framed);
    views[static_cast<std::size_t>(movedView)] = other[static_cast<std::size_t>(movedView)];
  }
  OrganisedCloudBuilder builder;
  OrganisedCloud cloud;
  std::vector<PointCloud> out(views.size());
  for (std::size_t v = 0; v < views.size(); ++v) {
    // Smoothed as reconstruction smooths them (three σ of the noise at 1.5 m); from the raw
    // frames (σ 3 mm) the views stayed up to 4.8 mm off, opposite the first view.
    builder.build(smoothDepth(views[v].frame, 10.0), cloud);
    appendValidPoints(cloud, poseError[v] * views[v].cameraPoseInSubject, out[v]);
  }
  return out;
}

// Pose errors of 5° about a random axis through the body's middle and 30 mm in a random
// direction, for every view but the first (which holds the frame).
std::vector<Eigen::Isometry3d> poseErrors(std::size_t n, const Eigen::Vector3d& middle, unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<double> gauss;
  std::vector<Eigen::Isometry3d> out(n, Eigen::Isometry3d::Identity());
  for (std::size_t v = 1; v < n; ++v) {
    const Eigen::Vector3d axis = Eigen::Vector3d(gauss(random), gauss(random), gauss(random)).normalized();
    const Eigen::Vector3d shift = 30.0 * Eigen::Vector3d(gauss(random), gauss(random), gauss(random)).normalized();
    out[v] = Eigen::Translation3d(middle + shift) * Eigen::AngleAxisd(5.0 * std::numbers::pi / 180.0, axis) * Eigen::Translation3d(-middle);
  }
  return out;
}

}  // namespace

TEST(MultiviewRegistration, ViewsFiveDegreesAndThirtyMillimetresOffAreBroughtBack) {
  const geom::TriangleMesh body = geom::buildMannequin(geom::defaultMannequin(geom::Sex::Female));
  const Eigen::Vector3d middle = geom::boundingBox(body).center();
  const std::vector<Eigen::Isometry3d> errors = poseErrors(48, middle, 7);
  const std::vector<PointCloud> views = capture(body, errors);
  const auto start = std::chrono::steady_clock::now();
  const Registration r = registerViews(views);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  // What is left of each view's error: its correction times the error, at the view's points.
  double worstAngle = 0.0, worstShift = 0.0, worstPoint = 0.0;
  for (std::size_t v = 0; v < views.size(); ++v) {
    const Eigen::Isometry3d left = r.views[v].correction * errors[v];
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    // The true points of the view: the error undone.
    std::vector<Eigen::Vector3d> truth;
    for (const auto& p : views[v].points) truth.push_back(errors[v].inverse() * p.cast<double>());
    for (const auto& p : truth) centre += p / static_cast<double>(truth.size());
    worstAngle = std::max(worstAngle, Eigen::AngleAxisd(left.linear()).angle() * 180.0 / std::numbers::pi);
    worstShift = std::max(worstShift, (left * centre - centre).norm());
    for (const auto& p : truth) worstPoint = std::max(worstPoint, (left * p - p).norm());
    EXPECT_TRUE(r.views[v].registered) << "view " << v << ": " << r.views[v].problem;
  }
  std::printf("48 views from 5° and 30 mm off: %d rounds (%s) in %.0f ms, median residual %.2f mm; left at worst %.3f° and %.2f mm at a view's "
              "middle, %.2f mm at any point\n",
              r.rounds, r.converged ? "converged" : "NOT converged", ms, r.medianRms, worstAngle, worstShift, worstPoint);
  EXPECT_TRUE(r.converged);
  // The limits.
  EXPECT_LT(worstAngle, 0.5);
  EXPECT_LT(worstShift, 2.0);
}

TEST(MultiviewRegistration, AViewOfASubjectThatMovedIsReportedNotRegistered) {
  const geom::TriangleMesh body = geom::buildMannequin(geom::defaultMannequin(geom::Sex::Female));
  // While view 13 was taken the customer lowered her arms by 60 mm: no rigid motion of that
  // view brings it onto the others.
  geom::MannequinParameters moved = geom::defaultMannequin(geom::Sex::Female);
  moved.arm.origin.y() -= 60.0;
  const geom::TriangleMesh other = geom::buildMannequin(moved);
  const std::vector<Eigen::Isometry3d> exact(48, Eigen::Isometry3d::Identity());
  const std::vector<PointCloud> views = capture(body, exact, &other, 13);
  const Registration r = registerViews(views);
  for (std::size_t v = 0; v < views.size(); ++v) {
    if (!r.views[v].registered || v == 13) std::printf("view %zu: residual %.2f mm, overlap %.2f: %s\n", v, r.views[v].rms, r.views[v].overlap, r.views[v].problem.c_str());
  }
  EXPECT_FALSE(r.views[13].registered);
  EXPECT_FALSE(r.views[13].problem.empty());
  int others = 0;
  for (std::size_t v = 0; v < views.size(); ++v) others += v != 13 && !r.views[v].registered;
  EXPECT_EQ(others, 0);
}

TEST(MultiviewRegistration, BadInputIsRefused) {
  PointCloud a;
  a.points.emplace_back(0, 0, 0);
  EXPECT_THROW((void)registerViews({a}), InvalidInput);
  EXPECT_THROW((void)registerViews({a, a}), InvalidInput);  // no normals
  a.normals.emplace_back(0, 0, 1);
  RegistrationOptions bad;
  bad.maxRounds = 0;
  EXPECT_THROW((void)registerViews({a, a}, bad), InvalidInput);
}
