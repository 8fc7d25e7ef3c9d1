// Turntable and rig captures with the synthetic sensor, and the synthetic depth source: its
// sequence, its errors and the fault it can inject (the device disappearing mid-capture).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <numbers>

#include "sartor/geom/error.hpp"
#include "sartor/geom/mannequin.hpp"
#include "sartor/scan/device_error.hpp"
#include "sartor/scan/synthetic_capture.hpp"
#include "sartor/scan/synthetic_source.hpp"
#include "synthetic_scenes.hpp"

using namespace sartor;
using namespace sartor::scan;
using namespace sartor::scan::test;
using namespace std::chrono_literals;

namespace {

const Eigen::Vector3d kCentre(300.0, 1000.0, 0.0);  // a ball off the turntable's axis (the Y axis)
constexpr double kRadius = 150.0;

SyntheticSensorOptions exactSensor() {
  SyntheticSensorOptions options;
  options.model = StructuredLightModel::exact();
  options.colour = options.infrared = false;
  return options;
}

// The point of pixel (u, v) at depth z, in the frame that `pose` maps the camera into.
Eigen::Vector3d backProject(const CameraIntrinsics& c, const Eigen::Isometry3d& pose, int u, int v, double z) {
  return pose * (z * pixelRay(c, u, v));
}

SyntheticSourceOptions smallSource(int steps) {
  SyntheticSourceOptions o;
  o.name = "test";
  o.sensor.intrinsics.width = 160, o.sensor.intrinsics.height = 120;
  o.sensor.intrinsics.fx = o.sensor.intrinsics.fy = 142.6;
  o.sensor.intrinsics.cx = 79.5, o.sensor.intrinsics.cy = 59.5;
  o.turntable.steps = steps;
  return o;
}

}  // namespace

TEST(Turntable, ViewKIsAtAngle360kOverN) {
  const Turntable table{{100.0, 0.0, -50.0}, 8};
  const Eigen::Isometry3d sensor = lookAt({0, 1200, 2000}, {0, 1000, 0});
  for (int k = 0; k < 8; ++k) {
    EXPECT_NEAR(table.angle(k), 2 * std::numbers::pi * k / 8, 1e-15);
    // The axis stays put; a point turns about it counter-clockwise seen from above.
    const Eigen::Isometry3d motion = table.subjectMotion(k);
    EXPECT_LT((motion * Eigen::Vector3d(100, 700, -50) - Eigen::Vector3d(100, 700, -50)).norm(), 1e-9);
    const Eigen::Vector3d turned = motion * Eigen::Vector3d(100 + 500, 0, -50);
    EXPECT_NEAR(turned.x() - 100, 500 * std::cos(table.angle(k)), 1e-9);
    EXPECT_NEAR(turned.z() + 50, -500 * std::sin(table.angle(k)), 1e-9);
    // A subject point seen by the fixed sensor after the turn is where the pose in the subject's
    // frame sees the unturned point.
    const Eigen::Vector3d p(250, 1100, 80);
    const Eigen::Vector3d seenTurned = sensor.inverse() * (motion * p), seenFromPose = table.cameraPoseInSubject(k, sensor).inverse() * p;
    EXPECT_LT((seenTurned - seenFromPose).norm(), 1e-9);
  }
  EXPECT_THROW((void)Turntable({}, 0).angle(0), InvalidInput);
}

// Each view of a ball turning off-axis: every pixel back-projects through the view's pose onto
// the ball, and the ball's centre projects onto the ball at the depth of its nearest point.
TEST(Turntable, ViewsReprojectTheSubjectConsistently) {
  const Turntable table{Eigen::Vector3d::Zero(), 6};
  const Eigen::Isometry3d sensorPose = lookAt({0, 1000, 2500}, {0, 1000, 0});
  SyntheticSensor sensor(exactSensor());
  const auto views = captureTurntable(sensor, prepareForRendering(icosphere(kCentre, kRadius, 5)), table, sensorPose, 30.0);
  ASSERT_EQ(views.size(), 6u);
  const CameraIntrinsics c = sensor.options().intrinsics;
  std::vector<double> centreColumns;
  for (const TurntableView& view : views) {
    EXPECT_EQ(view.frame.index, view.view);
    EXPECT_EQ(view.frame.timestampUs, std::llround(1e6 * view.view / 30.0));
    EXPECT_NEAR(view.angle, 2 * std::numbers::pi * view.view / 6, 1e-15);
    double worst = 0;
    size_t returns = 0;
    for (int v = 0; v < c.height; ++v) {
      for (int u = 0; u < c.width; ++u) {
        if (const std::uint16_t z = view.frame.depth.at(u, v)) {
          ++returns;
          worst = std::max(worst, std::abs((backProject(c, view.cameraPoseInSubject, u, v, z) - kCentre).norm() - kRadius));
        }
      }
    }
    const Eigen::Vector3d centreInCamera = view.cameraPoseInSubject.inverse() * kCentre;
    const Eigen::Vector2d pixel = projectToPixels(c, std::vector{centreInCamera}).front();
    const int u = static_cast<int>(std::lround(pixel.x())), v = static_cast<int>(std::lround(pixel.y()));
    const double nearest = (centreInCamera.norm() - kRadius) * centreInCamera.z() / centreInCamera.norm();
    std::printf("view %d at %5.1f°: %zu returns, worst distance off the ball %.3f mm, centre at (%.1f, %.1f) px, depth there %d, expected %.1f mm\n",
                view.view, view.angle * 180 / std::numbers::pi, returns, worst, pixel.x(), pixel.y(), view.frame.depth.at(u, v), nearest);
    EXPECT_GT(returns, 2000u);
    EXPECT_LT(worst, 0.6);
    EXPECT_NEAR(view.frame.depth.at(u, v), nearest, 1.0);
    centreColumns.push_back(pixel.x());
  }
  // At 0° the ball is at +X (the sensor's right), at 180° on its left, at 90° and 270° in line.
  EXPECT_GT(centreColumns[0], c.cx + 50);
  EXPECT_LT(centreColumns[3], c.cx - 50);
}

// A column of sensors: one above the other at the middles of equal bands of the subject's
// height, all at the distance asked, the top one above the subject looking down at its band;
// too few for the distance is refused.
TEST(FramedTurntable, AColumnOfSensorsCoversTheHeightInBands) {
  const Eigen::AlignedBox3d body(Eigen::Vector3d(-350, 0, -150), Eigen::Vector3d(350, 1700, 150));
  const CameraIntrinsics k = SyntheticSensorOptions{}.intrinsics;
  const FramedTurntable one = framedTurntable(body, k, 24);
  ASSERT_EQ(one.sensorPoses.size(), 1u);
  // The whole height in 90 % of the view's height, level with the middle.
  const double halfView = 0.5 * k.height / k.fy;
  EXPECT_NEAR(one.distance, 0.5 * 1700.0 / 0.9 / std::min(halfView, 0.5 * k.width / k.fx) + std::hypot(350.0, 150.0), 1e-6);
  EXPECT_NEAR(one.sensorPoses[0].translation().y(), 850.0, 1e-9);
  const FramedTurntable two = framedTurntable(body, k, 24, 1500.0, 2);
  ASSERT_EQ(two.sensorPoses.size(), 2u);
  EXPECT_EQ(two.turntable.steps, 24);
  // The lower sensor level with the middle of the lower half; the upper 450 mm above the top,
  // its optical axis through the middle of the upper half.
  const Eigen::Isometry3d& lower = two.sensorPoses[0];
  const Eigen::Isometry3d& upper = two.sensorPoses[1];
  EXPECT_TRUE(lower.translation().isApprox(Eigen::Vector3d(0, 425, 1500), 1e-12));
  EXPECT_NEAR((lower.linear() * Eigen::Vector3d::UnitZ() - Eigen::Vector3d(0, 0, -1)).norm(), 0.0, 1e-12);
  EXPECT_TRUE(upper.translation().isApprox(Eigen::Vector3d(0, 2150, 1500), 1e-12));
  const Eigen::Vector3d axis = upper.linear() * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR((upper.translation() + 1500.0 / -axis.z() * axis - Eigen::Vector3d(0, 1275, 0)).norm(), 0.0, 1e-9);
  // From 0.7 m the lower view reaches 656 mm up the front (150 mm nearer than the axis), the
  // upper, looking down from 1910 mm, down to 729 mm: a gap, which four sensors close; from
  // 0.8 m two overlap.
  EXPECT_THROW((void)framedTurntable(body, k, 24, 700.0, 2), InvalidInput);
  EXPECT_NO_THROW((void)framedTurntable(body, k, 24, 700.0, 4));
  EXPECT_NO_THROW((void)framedTurntable(body, k, 24, 800.0, 2));
  EXPECT_THROW((void)framedTurntable(body, k, 24, 1500.0, 0), InvalidInput);
}

// The column's capture: every view from each sensor, the views in order, each sensor with its
// own noise; the floor under the subject is seen by both.
TEST(FramedTurntable, ItsCaptureGivesEachViewFromEachSensor) {
  const geom::TriangleMesh ball = icosphere(kCentre, kRadius, 4);
  const geom::TriangleMesh scene = standingOnFloor(ball, 2000.0);
  ASSERT_EQ(scene.nFaces(), ball.nFaces() + 64);
  // The disc's faces are level and face up.
  for (Eigen::Index f = ball.nFaces(); f < scene.nFaces(); ++f) {
    const Eigen::Vector3d a = scene.vertices.row(scene.faces(f, 0)), b = scene.vertices.row(scene.faces(f, 1)), c = scene.vertices.row(scene.faces(f, 2));
    EXPECT_GT((b - a).cross(c - a).normalized().y(), 1.0 - 1e-12);
    EXPECT_EQ(a.y(), 0.0);
  }
  const Eigen::AlignedBox3d box(Eigen::Vector3d(kCentre.x() - kRadius, 0.0, kCentre.z() - kRadius), (kCentre.array() + kRadius).matrix());
  const FramedTurntable framed = framedTurntable(box, SyntheticSensorOptions{}.intrinsics, 3, 1500.0, 2);
  const auto views = captureTurntable(SyntheticSensorOptions{}, prepareForRendering(scene), framed);
  ASSERT_EQ(views.size(), 6u);
  for (size_t i = 0; i < views.size(); ++i) {
    EXPECT_EQ(views[i].view, static_cast<int>(i / 2));
    EXPECT_EQ(views[i].sensor, static_cast<int>(i % 2));
    EXPECT_TRUE(views[i].cameraPoseInSubject.isApprox(framed.turntable.cameraPoseInSubject(views[i].view, framed.sensorPoses[i % 2])));
    EXPECT_GT(nReturns(views[i].frame.depth), 20000u);  // the floor fills the lower part of each view
  }
  EXPECT_THROW((void)standingOnFloor(ball, 0.0), InvalidInput);
}

// Two sensors at right angles, one frame each: both see the ball where it is, with their own noise.
TEST(SyntheticRig, EachSensorSeesTheSubjectFromItsPose) {
  SyntheticRig rig;
  rig.sensors.push_back({"front", lookAt({300, 1000, 2000}, kCentre), exactSensor()});
  rig.sensors.push_back({"left", lookAt({2300, 1000, 0}, kCentre), exactSensor()});
  rig.sensors.push_back({"front noisy", lookAt({300, 1000, 2000}, kCentre), SyntheticSensorOptions{}});
  rig.sensors.push_back({"front noisy 2", lookAt({300, 1000, 2000}, kCentre), SyntheticSensorOptions{}});
  const auto frames = captureRig(rig, prepareForRendering(icosphere(kCentre, kRadius, 5)));
  ASSERT_EQ(frames.size(), 4u);
  for (size_t k = 0; k < 2; ++k) {
    double worst = 0;
    const CameraIntrinsics& c = frames[k].intrinsics;
    for (int v = 0; v < c.height; ++v) {
      for (int u = 0; u < c.width; ++u) {
        if (const std::uint16_t z = frames[k].depth.at(u, v)) {
          worst = std::max(worst, std::abs((backProject(c, rig.sensors[k].pose, u, v, z) - kCentre).norm() - kRadius));
        }
      }
    }
    std::printf("rig sensor %s: %zu returns, worst distance off the ball %.3f mm\n", rig.sensors[k].name.c_str(), nReturns(frames[k].depth), worst);
    EXPECT_GT(nReturns(frames[k].depth), 5000u);
    EXPECT_LT(worst, 0.6);
  }
  EXPECT_NE(frames[2].depth.data, frames[3].depth.data) << "two identical sensors share their noise";
}

TEST(SyntheticDepthSource, DeliversTheTurntableSequenceThenEnds) {
  SyntheticSourceOptions options = smallSource(4);
  options.framesPerView = 2;
  options.turntable.axisPoint = {0, 0, 0};
  SyntheticDepthSource source(icosphere(kCentre, kRadius, 4), options);
  EXPECT_EQ(source.uri(), "synth://test");
  EXPECT_EQ(source.intrinsics().width, 160);
  EXPECT_THROW((void)source.readFrame(10ms), DeviceError);  // not started
  source.start();
  EXPECT_TRUE(source.isRunning());
  for (std::int64_t k = 0; k < 8; ++k) {
    FrameRead read = source.readFrame(100ms);
    ASSERT_TRUE(read.hasFrame()) << k;
    EXPECT_NO_THROW(checkFrame(*read.frame, "synthetic frame"));
    EXPECT_EQ(read.frame->index, k);
    EXPECT_EQ(source.viewOf(k), k / 2);
    EXPECT_GT(nReturns(read.frame->depth), 100u);
    const Eigen::Isometry3d expected = options.turntable.cameraPoseInSubject(static_cast<int>(k / 2), options.sensorPose);
    EXPECT_TRUE(source.cameraPoseInSubject(k).isApprox(expected));
  }
  EXPECT_EQ(source.readFrame(100ms).status, FrameRead::Status::End);
  source.stop();
  EXPECT_FALSE(source.isRunning());
}

// The device disappears after 3 frames: the fourth read says so, and the three frames are
// intact — identical to those of the same source without the fault.
TEST(SyntheticDepthSource, DisconnectionAfterKFramesStopsWithAClearMessage) {
  SyntheticSourceOptions options = smallSource(6);
  const geom::TriangleMesh ball = icosphere(kCentre, kRadius, 4);
  SyntheticDepthSource healthy(ball, options);
  options.disconnectAfterFrames = 3;
  SyntheticDepthSource failing(ball, options);
  healthy.start();
  failing.start();
  std::vector<DepthFrame> kept;
  try {
    for (;;) {
      FrameRead read = failing.readFrame(100ms);
      ASSERT_TRUE(read.hasFrame());
      kept.push_back(std::move(*read.frame));
    }
  } catch (const DeviceError& e) {
    std::printf("after %zu frames: %s\n", kept.size(), e.what());
    EXPECT_NE(std::string(e.what()).find("disconnected"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("synth://test"), std::string::npos) << e.what();
  }
  ASSERT_EQ(kept.size(), 3u);
  for (const DepthFrame& frame : kept) {
    const FrameRead reference = healthy.readFrame(100ms);
    ASSERT_TRUE(reference.hasFrame());
    EXPECT_EQ(frame.index, reference.frame->index);
    EXPECT_EQ(frame.depth.data, reference.frame->depth.data);
    EXPECT_EQ(frame.colour.data, reference.frame->colour.data);
  }
  EXPECT_FALSE(failing.isRunning());
  EXPECT_THROW((void)failing.readFrame(10ms), DeviceError);
  EXPECT_THROW(failing.start(), DeviceError);
}

// In real time at 2 frames/s, a short wait for the second frame times out; a longer one gets it.
TEST(SyntheticDepthSource, PacedFramesTimeOutWithoutEnding) {
  SyntheticSourceOptions options = smallSource(1);
  options.paced = true;
  options.loop = true;
  options.framesPerSecond = 2.0;
  SyntheticDepthSource source(icosphere(kCentre, kRadius, 3), options);
  source.start();
  EXPECT_TRUE(source.readFrame(1000ms).hasFrame());
  EXPECT_EQ(source.readFrame(1ms).status, FrameRead::Status::Timeout);
  const FrameRead second = source.readFrame(2000ms);
  ASSERT_TRUE(second.hasFrame());
  EXPECT_EQ(second.frame->index, 1);
  EXPECT_EQ(second.frame->timestampUs, 500000);
}

TEST(SyntheticDepthSource, RefusesBadOptions) {
  const geom::TriangleMesh ball = icosphere(kCentre, kRadius, 2);
  SyntheticSourceOptions options = smallSource(0);
  EXPECT_THROW(SyntheticDepthSource(ball, options), InvalidInput);
  options = smallSource(2);
  options.disconnectAfterFrames = -1;
  EXPECT_THROW(SyntheticDepthSource(ball, options), InvalidInput);
  geom::TriangleMesh broken = ball;
  broken.faces(0, 0) = 100000;
  EXPECT_THROW(SyntheticDepthSource(broken, smallSource(2)), InvalidInput);
}

// The standard mannequin from the front at 1.5 m: the sensor sees its front, not the inside of
// its back — the depth at the middle of the waist is the front of the body there.
TEST(SyntheticSensor, SeesTheFrontOfTheMannequin) {
  const geom::TriangleMesh body = geom::buildMannequin(geom::defaultMannequin(geom::Sex::Female));
  SyntheticSensorOptions options = exactSensor();
  const Eigen::Isometry3d pose = lookAt({0, 1000, 1500}, {0, 1000, 0});
  const DepthFrame frame = renderDepthFrame(body, pose, options);
  double front = -1e9;
  for (Eigen::Index i = 0; i < body.nVertices(); ++i) {
    if (std::abs(body.vertices(i, 1) - 1000) < 15 && std::abs(body.vertices(i, 0)) < 15) front = std::max(front, body.vertices(i, 2));
  }
  const int seen = frame.depth.at(320, 240);
  std::printf("mannequin: %zu returns; depth at the image centre %d mm, body front there %.1f mm from the camera\n", nReturns(frame.depth), seen,
              1500 - front);
  EXPECT_NEAR(seen, 1500 - front, 3.0);
  EXPECT_GT(nReturns(frame.depth), 30000u);
}
