// The standard mannequin standing on a turntable, captured by a column of two synthetic
// sensors 1.5 m away (24 views, the default error model), reconstructed, and measured by the
// same engine as the mannequin itself: the surface, the stature and the trunk's girths within
// the limits.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

#include "sartor/geom/body_heading.hpp"
#include "sartor/geom/body_measurement.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/mannequin.hpp"
#include "sartor/geom/surface_distance.hpp"
#include "sartor/scan/reconstruction.hpp"
#include "sartor/scan/synthetic_capture.hpp"
#include "synthetic_scenes.hpp"

using namespace sartor;
using namespace sartor::scan;

namespace {

const geom::TriangleMesh& standardWoman() {
  static const geom::TriangleMesh body = geom::buildMannequin(geom::defaultMannequin(geom::Sex::Female));
  return body;
}

// The capture: 24 views from 1.5 m, where one sensor sees 1.2 m of the body's height
// and two one above the other see all of it; the body stands on a floor, which each view sees
// too. Each view at its true pose, moved by `poseError` where one is given.
std::vector<ReconstructionView> capturedViews(const std::vector<Eigen::Isometry3d>& poseError = {}) {
  SyntheticSensorOptions sensorOptions;
  sensorOptions.colour = sensorOptions.infrared = false;
  const FramedTurntable framed = framedTurntable(geom::boundingBox(standardWoman()), sensorOptions.intrinsics, 24, 1500.0, 2);
  const auto captured = captureTurntable(sensorOptions, prepareForRendering(standingOnFloor(standardWoman())), framed);
  std::vector<ReconstructionView> views;
  for (size_t v = 0; v < captured.size(); ++v) {
    views.push_back({captured[v].frame, (poseError.empty() ? Eigen::Isometry3d::Identity() : poseError[v]) * captured[v].cameraPoseInSubject,
                     static_cast<int>(v)});
  }
  return views;
}

// Reconstructs `views` and checks the surface against the true body: closed, on the floor,
// within the limits of distance, stature and girths.
// The limits for the surface's distance to the truth (mean, 95th percentile, mm).
struct SurfaceLimits {
  double mean = 1.0, p95 = 3.0;
};

void expectTheBody(std::vector<ReconstructionView> views, const char* what, const ReconstructionOptions& options = {}, SurfaceLimits limits = {}) {
  const geom::TriangleMesh& body = standardWoman();
  const auto start = std::chrono::steady_clock::now();
  const Reconstruction r = reconstruct(std::move(views), options);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  const geom::EdgeCounts edges = geom::countEdges(r.mesh);
  std::printf("%s: %lld faces in %.0f ms (clean-up %.0f, registration %.0f, fusion %.0f, surface %.0f, holes %.0f), truncation %.1f mm, %d of %d "
              "holes filled, %lld boundary edges\n",
              what, static_cast<long long>(r.mesh.nFaces()), ms, r.times.cleanUp, r.times.registration, r.times.fusion, r.times.surface, r.times.holes,
              r.truncation, r.holesFilled, r.holes, static_cast<long long>(edges.boundary));
  for (const std::string& w : r.warnings) std::printf("  warning: %s\n", w.c_str());
  ASSERT_TRUE(r.registration);
  std::printf("  registration: %d rounds, median residual %.2f mm\n", r.registration->rounds, r.registration->medianRms);
  EXPECT_TRUE(r.registration->converged);
  EXPECT_EQ(r.viewsFused, 48);
  EXPECT_EQ(r.floorsRemoved, 48);
  // The floor the views saw, levelled at Y = 0: the calibration's floor was the true one. (It
  // is seen about 1 mm high: of the exact depths, 0.06 mm; quantised, 0.2–0.85 mm from the
  // lower sensor, and the upper sees it only 2.9–3.5 m away, where the range cuts the noise's
  // far side.)
  ASSERT_TRUE(r.floor);
  std::printf("floor seen: normal (%.5f, %.5f, %.5f), at Y = %.2f mm\n", r.floor->normal.x(), r.floor->normal.y(), r.floor->normal.z(), -r.floor->offset);
  EXPECT_GT(r.floor->normal.y(), std::cos(0.2 * M_PI / 180.0));
  EXPECT_NEAR(r.floor->offset, 0.0, 1.5);
  // On the floor: the fusion's soles bulge below it, and are set on it; Poisson's end a little
  // above it, where the floor's band was cut away, and are closed there.
  EXPECT_GE(geom::boundingBox(r.mesh).min().y(), 0.0);
  EXPECT_LT(geom::boundingBox(r.mesh).min().y(), options.method == SurfaceMethod::Poisson ? 3.0 : 1e-9);
  // Facing +Z, as calibrated: the feet agree.
  ASSERT_TRUE(r.headingDeg);
  std::printf("  the feet point %+.2f° from +Z\n", *r.headingDeg);
  EXPECT_NEAR(*r.headingDeg, 0.0, 3.0);
  EXPECT_FALSE(r.turnedToFace);
  EXPECT_EQ(edges.boundary, 0);
  EXPECT_EQ(r.holesFilled, r.holes);

  // The surface against the true one: each reconstructed vertex's distance to the body.
  std::vector<double> off = geom::distancesToSurface(r.mesh.vertices, body);
  std::sort(off.begin(), off.end());
  double mean = 0.0;
  for (double d : off) mean += d / static_cast<double>(off.size());
  const double p95 = off[off.size() * 95 / 100];
  std::printf("distance to the true surface: mean %.3f mm (limit %.1f), 95th percentile %.3f mm (limit %.1f), largest %.1f mm\n", mean, limits.mean,
              p95, limits.p95, off.back());
  EXPECT_LT(mean, limits.mean);
  EXPECT_LT(p95, limits.p95);

  const geom::BodyMeasurement truth = geom::measureBody(body), got = geom::measureBody(r.mesh);
  std::printf("%-14s %9s %9s %8s %6s\n", "key", "truth", "scan", "diff", "limit");
  const auto compare = [&](const char* key, double limit) {
    const double t = truth.measurements.valueMm(key).value(), g = got.measurements.valueMm(key).value_or(NAN);
    std::printf("%-14s %9.1f %9.1f %+8.2f %6.0f\n", key, t, g, g - t, limit);
    EXPECT_NEAR(g, t, limit) << key;
  };
  // The limits for the trunk's girths.
  for (const char* key : {"bust_girth", "waist_girth", "hip_girth"}) compare(key, 4.0);
  compare("stature", 2.0);
}

}  // namespace

TEST(Reconstruction, TheMannequinFromTwentyFourTurntableViewsMeasuresAsItself) {
  expectTheBody(capturedViews(), "24 views by 2 sensors from 1.5 m");
}

// The calibration 5° and 30 mm off for every view but the first: registration brings the
// views together again, and the body is as well made as from the true poses.
TEST(Reconstruction, ViewsFromPosesFiveDegreesAndThirtyMillimetresOffMakeTheSameBody) {
  std::mt19937 random(3);
  std::normal_distribution<double> gauss;
  const Eigen::Vector3d middle = geom::boundingBox(standardWoman()).center();
  std::vector<Eigen::Isometry3d> errors(48, Eigen::Isometry3d::Identity());
  for (size_t v = 1; v < errors.size(); ++v) {
    const Eigen::Vector3d axis = Eigen::Vector3d(gauss(random), gauss(random), gauss(random)).normalized();
    const Eigen::Vector3d shift = 30.0 * Eigen::Vector3d(gauss(random), gauss(random), gauss(random)).normalized();
    errors[v] = Eigen::Translation3d(middle + shift) * Eigen::AngleAxisd(5.0 * M_PI / 180.0, axis) * Eigen::Translation3d(-middle);
  }
  expectTheBody(capturedViews(errors), "the same from poses 5° and 30 mm off");
}

// While one view was taken the customer lowered her arms: that view does not register with the
// others, is left out with a warning naming it, and the body is made of the other 47.
TEST(Reconstruction, AViewInWhichTheSubjectMovedIsLeftOut) {
  std::vector<ReconstructionView> views = capturedViews();
  geom::MannequinParameters moved = geom::defaultMannequin(geom::Sex::Female);
  moved.arm.origin.y() -= 60.0;
  SyntheticSensorOptions sensorOptions;
  sensorOptions.colour = sensorOptions.infrared = false;
  const FramedTurntable framed = framedTurntable(geom::boundingBox(standardWoman()), sensorOptions.intrinsics, 24, 1500.0, 2);
  views[13].frame = captureTurntable(sensorOptions, prepareForRendering(standingOnFloor(geom::buildMannequin(moved))), framed)[13].frame;
  const Reconstruction r = reconstruct(std::move(views));
  for (const std::string& w : r.warnings) std::printf("warning: %s\n", w.c_str());
  ASSERT_TRUE(r.registration);
  double least = 1.0;
  for (size_t k = 0; k < r.registration->views.size(); ++k) {
    if (k != 13) least = std::min(least, r.registration->views[k].overlap);
  }
  std::printf("the other views' overlaps: %.0f %% at least, %.0f %% the median; view 13's %.0f %%\n", 100.0 * least,
              100.0 * r.registration->medianOverlap, 100.0 * r.registration->views[13].overlap);
  std::printf("%d of %d holes filled\n", r.holesFilled, r.holes);
  EXPECT_EQ(r.viewsFused, 47);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("view 13 "), std::string::npos);
  // Closed: here two borders along one line were left where the repair split a non-manifold
  // edge of the fusion's surface, until fillHoles sewed them together.
  EXPECT_EQ(geom::countEdges(r.mesh).boundary, 0);
}

// A customer who stood turned a quarter to her left at the turntable's 0°: the body is turned
// back to face +Z, and measures as before.
TEST(Reconstruction, ABodyThatStoodTurnedIsTurnedToFacePlusZ) {
  geom::TriangleMesh turned = standardWoman();
  const Eigen::Vector3d middle = geom::boundingBox(turned).center();
  for (Eigen::Index v = 0; v < turned.nVertices(); ++v) {
    const Eigen::Vector3d p = turned.vertices.row(v).transpose() - Eigen::Vector3d(middle.x(), 0.0, middle.z());
    turned.vertices.row(v) = (Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitY()) * p + Eigen::Vector3d(middle.x(), 0.0, middle.z())).transpose();
  }
  SyntheticSensorOptions sensorOptions;
  sensorOptions.colour = sensorOptions.infrared = false;
  const FramedTurntable framed = framedTurntable(geom::boundingBox(standardWoman()), sensorOptions.intrinsics, 12, 1500.0, 2);
  std::vector<ReconstructionView> views;
  for (const auto& v : captureTurntable(sensorOptions, prepareForRendering(standingOnFloor(turned)), framed)) views.push_back({v.frame, v.cameraPoseInSubject});
  const Reconstruction r = reconstruct(std::move(views));
  ASSERT_TRUE(r.headingDeg);
  const auto after = geom::headingFromFeet(r.mesh);
  ASSERT_TRUE(after);
  std::printf("stood turned: the feet pointed %+.1f° from +Z, after turning %+.2f°\n", *r.headingDeg, after->angle * 180.0 / M_PI);
  EXPECT_TRUE(r.turnedToFace);
  EXPECT_NEAR(*r.headingDeg, 90.0, 3.0);
  EXPECT_NEAR(after->angle * 180.0 / M_PI, 0.0, 0.5);
  const geom::BodyMeasurement truth = geom::measureBody(standardWoman()), got = geom::measureBody(r.mesh);
  for (const char* key : {"bust_girth", "waist_girth", "hip_girth", "stature"}) {
    const double t = truth.measurements.valueMm(key).value(), g = got.measurements.valueMm(key).value_or(NAN);
    std::printf("  %-12s %9.1f %9.1f %+6.2f\n", key, t, g, g - t);
    EXPECT_NEAR(g, t, 4.0) << key;
  }
}

// The same views by Poisson reconstruction, on 120,000 points (the default budget, 300,000,
// takes 60 s: tests/bench/bench_reconstruct measures it). Its girths and stature within the
// issue's limits; its surface further off the truth than the fusion's, most of all round the
// soles (half the vertices over 4 mm off: Poisson rounds the feet where the floor's band was
// cut away), then between the thighs, at the hands and under the arms: held at the 1.3 and
// 5.1 mm it gives now (80,000 points gave 1.3–1.6 and 5–7 mm, its hip up to 4.7 mm short).
TEST(Reconstruction, TheMannequinByPoissonMeasuresAsItself) {
  ReconstructionOptions options;
  options.method = SurfaceMethod::Poisson;
  options.pointBudget = 120000;
  expectTheBody(capturedViews(), "Poisson on 120,000 points", options, {1.5, 6.0});
}

// A calibration whose subject frame is tilted 1° and 15 mm low: the surface is levelled on the
// floor the views saw, so that the ball resting on it stands on Y = 0 with its top 300 mm up.
TEST(Reconstruction, TheSurfaceIsLevelledOnTheFloorTheViewsSee) {
  constexpr double kRadius = 150.0;
  const Eigen::Vector3d centre(0.0, kRadius, 0.0);
  const geom::TriangleMesh scene = standingOnFloor(test::icosphere(centre, kRadius, 5), 2000.0);
  SyntheticSensorOptions sensorOptions;
  sensorOptions.colour = sensorOptions.infrared = false;
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-kRadius, 0.0, -kRadius), Eigen::Vector3d(kRadius, 2.0 * kRadius, kRadius));
  FramedTurntable framed = framedTurntable(box, sensorOptions.intrinsics, 8, 1200.0);
  // The sensor a little higher, looking down at the ball, so that it sees the floor round it.
  framed.sensorPoses.front() = lookAt({0.0, 600.0, 1200.0}, centre);
  const auto captured = captureTurntable(sensorOptions, prepareForRendering(scene), framed);
  // What the calibration says: the true poses, seen from a frame turned 1° about X and 15 mm low.
  const Eigen::Isometry3d off = Eigen::Translation3d(0.0, -15.0, 0.0) * Eigen::AngleAxisd(M_PI / 180.0, Eigen::Vector3d::UnitX());
  std::vector<ReconstructionView> views;
  for (const auto& v : captured) views.push_back({v.frame, off * v.cameraPoseInSubject});
  ReconstructionOptions options;
  options.levelOnFloor = false;
  const Reconstruction tilted = reconstruct(views, options);
  options.levelOnFloor = true;
  const Reconstruction level = reconstruct(views, options);
  ASSERT_TRUE(level.floor);
  const double tilt = std::acos(std::clamp(level.floor->normal.y(), -1.0, 1.0)) * 180.0 / M_PI;
  const Eigen::AlignedBox3d before = geom::boundingBox(tilted.mesh), after = geom::boundingBox(level.mesh);
  std::printf("floor seen tilted %.3f° (made 1°), at Y = %.2f mm (made −15); the ball's top at %.2f mm before levelling, %.2f after (true 300)\n",
              tilt, -level.floor->offset, before.max().y(), after.max().y());
  EXPECT_NEAR(tilt, 1.0, 0.05);
  EXPECT_TRUE(level.toProjectFrame.linear().isApprox(off.linear().transpose(), 1e-3));
  // The ball touches the floor at a point: its cap within the floor's band is not seen, and
  // the hole there is closed a little above the floor.
  EXPECT_GE(after.min().y(), 0.0);
  EXPECT_LT(after.min().y(), 20.0);
  EXPECT_NEAR(after.max().y(), 2.0 * kRadius, 1.5);
  EXPECT_GT(std::abs(before.max().y() - 2.0 * kRadius), 10.0);
  EXPECT_TRUE(tilted.toProjectFrame.isApprox(Eigen::Isometry3d::Identity()));
}

// A ball red on its +X half and blue on the other, seen in colour from 12 views: the surface's
// vertices take the colour of the half they lie on.
TEST(Reconstruction, VerticesTakeTheColourTheViewsSaw) {
  const Eigen::Vector3d centre(0.0, 1000.0, 0.0);
  geom::TriangleMesh ball = test::icosphere(centre, 150.0, 5);
  ball.colours.resize(ball.nVertices(), 3);
  for (Eigen::Index v = 0; v < ball.nVertices(); ++v) {
    if (ball.vertices(v, 0) > centre.x()) ball.colours.row(v) << 200, 40, 30;
    else ball.colours.row(v) << 30, 50, 210;
  }
  SyntheticSensorOptions sensorOptions;
  sensorOptions.infrared = false;
  const FramedTurntable framed{Turntable{{0.0, 0.0, 0.0}, 12}, {lookAt({0.0, 1000.0, 1200.0}, centre)}, 1200.0};
  const auto captured = captureTurntable(sensorOptions, prepareForRendering(ball), framed);
  ASSERT_TRUE(captured.front().frame.hasColour());
  std::vector<ReconstructionView> views;
  for (const auto& v : captured) views.push_back({v.frame, v.cameraPoseInSubject});
  ReconstructionOptions options;
  options.levelOnFloor = false;  // no floor
  // A ball's views may turn about its centre and still lie on it: registration would turn its
  // colours with them (a body has no such symmetry).
  options.refinePoses = false;
  for (const SurfaceMethod method : {SurfaceMethod::Tsdf, SurfaceMethod::Poisson}) {
    options.method = method, options.pointBudget = 30000;
    const Reconstruction r = reconstruct(views, options);
    ASSERT_EQ(r.mesh.colours.rows(), r.mesh.nVertices());
    int red = 0, blue = 0, wrong = 0;
    for (Eigen::Index v = 0; v < r.mesh.nVertices(); ++v) {
      const double x = r.mesh.vertices(v, 0) - centre.x();
      if (std::abs(x) < 20.0) continue;  // the seam, blurred by the voxels and the fusion
      // Round the poles no view sees the ball: the holes' patches there take the nearest seen
      // colour, a guess (0.5 % of the vertices, all within 30° of a pole, came out the other
      // half's).
      if (std::abs(r.mesh.vertices(v, 1) - centre.y()) > 0.8 * 150.0) continue;
      const bool looksRed = r.mesh.colours(v, 0) > r.mesh.colours(v, 2);
      (x > 0.0 ? red : blue) += 1;
      wrong += looksRed != (x > 0.0);
    }
    std::printf("%s: %d vertices on the red half, %d on the blue, %d of them the other half's colour\n",
                method == SurfaceMethod::Tsdf ? "fusion" : "Poisson", red, blue, wrong);
    // (Poisson's mesh is the coarser: some 500 vertices a half.)
    EXPECT_GT(red, 300);
    EXPECT_GT(blue, 300);
    EXPECT_LT(wrong, (red + blue) / 200);
  }
  options.method = SurfaceMethod::Tsdf;
  // Without colour frames, no colours.
  for (auto& v : views) v.frame.colour = {};
  EXPECT_EQ(reconstruct(views, options).mesh.colours.rows(), 0);
}

// Every stage reports its progress in order and can be cancelled from it: the fraction never
// goes back, and stopping at any stage ends the work with sartor::Cancelled.
TEST(Reconstruction, EachStageReportsProgressAndCanBeCancelled) {
  const Eigen::Vector3d centre(0.0, 1000.0, 0.0);
  const geom::TriangleMesh ball = test::icosphere(centre, 150.0, 4);
  SyntheticSensorOptions sensorOptions;
  sensorOptions.colour = sensorOptions.infrared = false;
  const FramedTurntable framed{Turntable{{0.0, 0.0, 0.0}, 8}, {lookAt({0.0, 1000.0, 1200.0}, centre)}, 1200.0};
  std::vector<ReconstructionView> views;
  for (const auto& v : captureTurntable(sensorOptions, prepareForRendering(ball), framed)) views.push_back({v.frame, v.cameraPoseInSubject});
  ReconstructionOptions options;
  options.levelOnFloor = false;
  options.edge = 8.0;
  for (const SurfaceMethod method : {SurfaceMethod::Tsdf, SurfaceMethod::Poisson}) {
    options.method = method, options.pointBudget = 5000;
    std::vector<std::string> stages;
    double last = 0.0;
    bool backwards = false;
    (void)reconstruct(views, options, geom::Progress([&](double f, std::string_view stage) {
                        if (stages.empty() || stages.back() != stage) stages.emplace_back(stage);
                        backwards = backwards || f < last - 1e-9;
                        last = f;
                        return true;
                      }));
    std::printf("%s: ", method == SurfaceMethod::Tsdf ? "tsdf" : "poisson");
    for (const auto& s : stages) std::printf("%s; ", s.c_str());
    std::printf("\n");
    EXPECT_FALSE(backwards);
    EXPECT_NEAR(last, 1.0, 1e-12);
    EXPECT_GE(stages.size(), 5u);
    // Cancelled at each stage in turn.
    for (const std::string& stop : stages) {
      if (stop == "done") continue;
      EXPECT_THROW((void)reconstruct(views, options, geom::Progress([&](double, std::string_view stage) { return stage != stop; })), Cancelled) << stop;
    }
  }
}
