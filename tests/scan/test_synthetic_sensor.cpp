// The synthetic structured-light sensor against analytic truth: planes and spheres whose depth
// along every pixel's ray is known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>

#include "sartor/geom/error.hpp"
#include "sartor/scan/synthetic_sensor.hpp"
#include "synthetic_scenes.hpp"

using namespace sartor;
using namespace sartor::scan;
using namespace sartor::scan::test;

namespace {

// Scenes are built in the camera frame and moved into the world by this pose, so that every
// render goes through a general camera-to-world transform.
const Eigen::Isometry3d kPose = lookAt({300.0, 1100.0, 2600.0}, {-100.0, 900.0, 0.0});

DepthFrame renderInCamera(const geom::TriangleMesh& meshInCamera, const SyntheticSensorOptions& options, std::int64_t frameIndex = 0) {
  SyntheticSensor sensor(options);
  return sensor.render(prepareForRendering(transformed(meshInCamera, kPose)), kPose, frameIndex);
}

SyntheticSensorOptions withModel(const StructuredLightModel& model) {
  SyntheticSensorOptions options;
  options.model = model;
  options.colour = options.infrared = false;
  return options;
}

// A frontal plane at depth z, larger than the view.
geom::TriangleMesh frontalPlane(double z) { return rectangle({0, 0, z}, Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY(), 4 * z, 3 * z); }

struct Stats {
  double mean = 0, sd = 0;
  size_t n = 0;
};
Stats stats(const std::vector<double>& x) {
  Stats s;
  s.n = x.size();
  for (double v : x) s.mean += v;
  s.mean /= static_cast<double>(x.size());
  for (double v : x) s.sd += (v - s.mean) * (v - s.mean);
  s.sd = std::sqrt(s.sd / static_cast<double>(x.size() - 1));
  return s;
}

}  // namespace

TEST(StructuredLightModel, DefaultsAreTheIssues) {
  const StructuredLightModel m;
  EXPECT_DOUBLE_EQ(m.sigma(1000), 1.5);
  EXPECT_DOUBLE_EQ(m.sigma(2000), 6.0);
  EXPECT_DOUBLE_EQ(m.sigma(3000), 13.5);
  EXPECT_DOUBLE_EQ(m.quantisationStep(800), 1.0);
  EXPECT_DOUBLE_EQ(m.quantisationStep(2000), 4.0);
  EXPECT_DOUBLE_EQ(m.maxIncidenceDeg, 75.0);
  EXPECT_EQ(m.silhouetteBandPx, 2);
  EXPECT_DOUBLE_EQ(m.minRange, 500.0);
  EXPECT_DOUBLE_EQ(m.maxRange, 3500.0);
  // Levels below 1 m are whole millimetres; beyond, neighbouring levels lie a step apart.
  EXPECT_DOUBLE_EQ(m.quantise(812.4), 812.0);
  EXPECT_DOUBLE_EQ(m.quantise(1000.2), 1000.0);
  const double level = m.quantise(2001.0), next = m.quantise(level + 3.0);
  EXPECT_NEAR(next - level, 4.0, 0.02);
  EXPECT_NEAR(level, 2001.0, 2.0);
  EXPECT_EQ(StructuredLightModel::noiseFree().sigma(2000), 0.0);
}

// A camera in front of the body looking at it: a rotation (not a mirror), the body's left (+X)
// on the image's right, up (+Y) towards the image's top.
TEST(SyntheticSensor, LookAtGivesAProperCameraPose) {
  const Eigen::Isometry3d pose = lookAt({0, 1000, 2000}, {0, 1000, 0});
  EXPECT_NEAR(pose.linear().determinant(), 1.0, 1e-12);
  EXPECT_TRUE(pose.linear().col(0).isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_TRUE(pose.linear().col(1).isApprox(-Eigen::Vector3d::UnitY()));
  EXPECT_TRUE(pose.linear().col(2).isApprox(-Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(pose.translation().isApprox(Eigen::Vector3d(0, 1000, 2000)));
  const Eigen::Vector2d left = projectToPixels(primeSenseIntrinsics(), std::vector{Eigen::Vector3d(pose.inverse() * Eigen::Vector3d(100, 1100, 0))}).front();
  EXPECT_GT(left.x(), 319.5);
  EXPECT_LT(left.y(), 239.5);
  EXPECT_THROW((void)lookAt({0, 0, 0}, {0, 0, 0}), InvalidInput);
  EXPECT_THROW((void)lookAt({0, 0, 0}, {0, 100, 0}), InvalidInput);
}

TEST(StructuredLightModel, OutOfRangeParametersAreRefused) {
  StructuredLightModel m;
  m.noiseAt1m = -1;
  EXPECT_THROW(checkModel(m), InvalidInput);
  m = {};
  m.maxIncidenceDeg = 95;
  EXPECT_THROW(checkModel(m), InvalidInput);
  m = {};
  m.maxRange = 400;
  EXPECT_THROW(checkModel(m), InvalidInput);
  SyntheticSensorOptions options;
  options.model.silhouetteBandPx = -1;
  EXPECT_THROW(SyntheticSensor{options}, InvalidInput);
  options = {};
  options.intrinsics.distortion[0] = 0.1;
  try {
    SyntheticSensor sensor(options);
    FAIL() << "lens distortion accepted";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("distortion"), std::string::npos) << e.what();
  }
}

// The issue's check, planes: residuals along the rays have the model's σ(z) within 10 % and a
// mean within 0.2 σ of zero; a frontal plane filling the view has no dropout.
TEST(SyntheticSensor, PlaneResidualsHaveTheModelsNoiseAt1To3m) {
  const StructuredLightModel model;
  for (double z : {1000.0, 2000.0, 3000.0}) {
    const DepthFrame frame = renderInCamera(frontalPlane(z), withModel(model), static_cast<std::int64_t>(z));
    std::vector<double> residuals;
    for (std::uint16_t d : frame.depth.data) {
      if (d) residuals.push_back(d - z);
    }
    const Stats s = stats(residuals);
    const double sigma = model.sigma(z);
    std::printf("plane at %.0f mm: %zu returns of %zu, residual mean %+.3f mm (%+.3f σ), sd %.3f mm, model σ %.3f mm, ratio %.3f\n", z, s.n,
                frame.depth.nPixels(), s.mean, s.mean / sigma, s.sd, sigma, s.sd / sigma);
    EXPECT_EQ(s.n, frame.depth.nPixels()) << "dropouts on a frontal plane at " << z;
    EXPECT_NEAR(s.sd / sigma, 1.0, 0.10) << z;
    EXPECT_LT(std::abs(s.mean), 0.2 * sigma) << z;
  }
}

// The issue's check, spheres: residuals normalised by σ of their exact depth, and the dropouts
// where the model puts them — beyond 75° incidence, within 2 px of the silhouette.
TEST(SyntheticSensor, SphereResidualsAndDropoutsFollowTheModelAt1To3m) {
  const StructuredLightModel model;
  const double radius = 250.0;
  const CameraIntrinsics c = primeSenseIntrinsics();
  for (double d : {1000.0, 2000.0, 3000.0}) {
    const Eigen::Vector3d centre(0, 0, d);
    const DepthFrame frame = renderInCamera(icosphere(centre, radius, 5), withModel(model), 7);
    const double silhouette = c.fx * radius / std::sqrt(d * d - radius * radius);  // px
    std::vector<double> normalised;
    int unexpectedReturns = 0, unexpectedDropouts = 0, predictedDropouts = 0;
    for (int v = 0; v < c.height; ++v) {
      for (int u = 0; u < c.width; ++u) {
        const Eigen::Vector3d ray = pixelRay(c, u, v);
        const std::uint16_t measured = frame.depth.at(u, v);
        const auto z = sphereDepth(ray, centre, radius);
        if (!z) {
          unexpectedReturns += measured != 0;
          continue;
        }
        const double incidence = incidenceDeg(ray, *z * ray - centre);
        const double toSilhouette = silhouette - std::hypot(u - c.cx, v - c.cy);  // px inside
        const bool surelyDropped = incidence > model.maxIncidenceDeg + 2.5 || toSilhouette < 1.9;
        const bool surelyReturned = incidence < model.maxIncidenceDeg - 2.5 && toSilhouette > 2.5;
        predictedDropouts += surelyDropped;
        if (measured && surelyDropped) ++unexpectedReturns;
        if (!measured && surelyReturned) ++unexpectedDropouts;
        if (measured) normalised.push_back((measured - *z) / model.sigma(*z));
      }
    }
    const Stats s = stats(normalised);
    std::printf("sphere r %.0f mm at %.0f mm: %zu returns, %d predicted dropouts; residual mean %+.3f σ, sd %.3f σ(z); "
                "unexpected returns %d, unexpected dropouts %d\n",
                radius, d, s.n, predictedDropouts, s.mean, s.sd, unexpectedReturns, unexpectedDropouts);
    EXPECT_GT(s.n, 4000u);
    EXPECT_NEAR(s.sd, 1.0, 0.10) << d;
    EXPECT_LT(std::abs(s.mean), 0.2) << d;
    EXPECT_EQ(unexpectedReturns, 0) << d;
    EXPECT_EQ(unexpectedDropouts, 0) << d;
    EXPECT_GT(predictedDropouts, 100) << d;
  }
}

// Perspective-correct depth: a plane tilted both ways, from corner to corner of the view.
TEST(SyntheticSensor, NoiseFreePlaneDepthIsTheAnalyticDepth) {
  const Eigen::Vector3d point(0, 0, 1500);
  const Eigen::Matrix3d tilt = (Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(0.35, Eigen::Vector3d::UnitY())).toRotationMatrix();
  const Eigen::Vector3d a = tilt * Eigen::Vector3d::UnitX(), b = tilt * -Eigen::Vector3d::UnitY();
  const Eigen::Vector3d normal = a.cross(b);
  const geom::TriangleMesh plane = rectangle(point, a, b, 6000, 6000);
  const CameraIntrinsics c = primeSenseIntrinsics();

  SyntheticSensor exactSensor(withModel(StructuredLightModel::exact()));
  const DepthFrame exact = exactSensor.render(prepareForRendering(transformed(plane, kPose)), kPose);
  const DepthFrame quantised = renderInCamera(plane, withModel(StructuredLightModel::noiseFree()));
  double worstView = 0, worstExact = 0, worstQuantisedInSteps = 0;
  size_t returns = 0;
  for (int v = 0; v < c.height; ++v) {
    for (int u = 0; u < c.width; ++u) {
      const auto z = planeDepth(pixelRay(c, u, v), point, normal);
      ASSERT_TRUE(z);
      const size_t i = static_cast<size_t>(v) * c.width + u;
      worstView = std::max(worstView, std::abs(exactSensor.exactView().depth(i) - *z));
      if (*z <= 65535) worstExact = std::max(worstExact, std::abs(exact.depth.data[i] - *z));
      if (const std::uint16_t q = quantised.depth.data[i]) {
        ++returns;
        worstQuantisedInSteps = std::max(worstQuantisedInSteps, std::abs(q - *z) / StructuredLightModel{}.quantisationStep(*z));
      }
    }
  }
  std::printf("tilted plane: exact view max error %.2e mm, exact model %.3f mm, noise-free model %.3f steps (%zu returns)\n", worstView,
              worstExact, worstQuantisedInSteps, returns);
  EXPECT_LT(worstView, 0.01);
  EXPECT_LE(worstExact, 0.5 + 1e-3);
  EXPECT_LT(worstQuantisedInSteps, 1.0);
  EXPECT_GT(returns, 100000u);
}

TEST(SyntheticSensor, SphereSilhouetteRadiusIsThePinholeProjection) {
  const CameraIntrinsics c = primeSenseIntrinsics();
  const double radius = 250.0;
  for (double d : {1000.0, 2000.0, 3000.0}) {
    SyntheticSensor sensor(withModel(StructuredLightModel::exact()));
    (void)sensor.render(prepareForRendering(transformed(icosphere({0, 0, d}, radius, 5), kPose)), kPose);
    const RasterView& view = sensor.exactView();
    const double expected = c.fx * radius / std::sqrt(d * d - radius * radius);
    size_t covered = 0, holes = 0;
    int right = 0;
    for (int v = 0; v < c.height; ++v) {
      for (int u = 0; u < c.width; ++u) {
        if (view.face[static_cast<size_t>(v) * c.width + u] < 0) {
          holes += std::hypot(u - c.cx, v - c.cy) < expected - 1.0;  // a pixel well inside not covered
          continue;
        }
        ++covered;
        if (v == 239 || v == 240) right = std::max(right, u);
      }
    }
    const double fromArea = std::sqrt(static_cast<double>(covered) / std::numbers::pi);
    const double fromExtent = right + 0.5 - c.cx;
    std::printf("sphere at %.0f mm: silhouette radius %.2f px from its area, %.1f px across, pinhole %.2f px\n", d, fromArea, fromExtent, expected);
    EXPECT_EQ(holes, 0u) << d;
    EXPECT_NEAR(fromArea, expected, 1.0) << d;
    EXPECT_NEAR(fromExtent, expected, 1.0) << d;
  }
}

// A floor 1 m below the camera, from 5 m behind it to 10 m ahead: its triangles cross the camera's
// plane and are clipped; what is seen is still the floor, and nothing above the horizon.
TEST(SyntheticSensor, SurfacesReachingBehindTheCameraAreClipped) {
  const CameraIntrinsics c = primeSenseIntrinsics();
  const geom::TriangleMesh floor = rectangle({0, 1000, 2500}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(), 8000, 7500);
  SyntheticSensor sensor(withModel(StructuredLightModel::exact()));
  (void)sensor.render(prepareForRendering(transformed(floor, kPose)), kPose);
  const RasterView& view = sensor.exactView();
  double worst = 0;
  size_t checked = 0, missing = 0, aboveHorizon = 0;
  for (int v = 0; v < c.height; ++v) {
    for (int u = 0; u < c.width; ++u) {
      const size_t i = static_cast<size_t>(v) * c.width + u;
      const Eigen::Vector3d ray = pixelRay(c, u, v);
      if (ray.y() <= 0) {
        aboveHorizon += view.face[i] >= 0;
        continue;
      }
      const double z = 1000 / ray.y();
      if (z > 9000 || std::abs(z * ray.x()) > 7000) continue;
      ++checked;
      if (view.face[i] < 0) {
        ++missing;
        continue;
      }
      worst = std::max(worst, std::abs(view.depth(i) - z) / z);
    }
  }
  std::printf("floor through the camera plane: %zu pixels checked, %zu missing, %zu above the horizon, worst relative depth error %.2e\n",
              checked, missing, aboveHorizon, worst);
  EXPECT_GT(checked, 100000u);
  EXPECT_EQ(missing, 0u);
  EXPECT_EQ(aboveHorizon, 0u);
  EXPECT_LT(worst, 1e-5);
}

// A small patch on the optical axis at 2 m, tilted about the camera's X axis: its incidence
// stays within 2° of the tilt.
TEST(SyntheticSensor, NoReturnBeyond75DegreesFromTheNormal) {
  for (double tiltDeg : {70.0, 80.0}) {
    const double t = tiltDeg * std::numbers::pi / 180;
    const Eigen::Vector3d a = Eigen::Vector3d::UnitX(), b(0, -std::cos(t), std::sin(t));
    SyntheticSensor sensor(withModel(StructuredLightModel::noiseFree()));
    const DepthFrame frame = sensor.render(prepareForRendering(transformed(rectangle({0, 0, 2000}, a, b, 150, 300), kPose)), kPose);
    size_t seen = 0;
    for (int32_t f : sensor.exactView().face) seen += f >= 0;
    const size_t returns = nReturns(frame.depth);
    std::printf("patch at %.0f° incidence: %zu pixels see it, %zu return\n", tiltDeg, seen, returns);
    EXPECT_GT(seen, 1000u);
    if (tiltDeg < 75) {
      EXPECT_GT(returns, seen / 2);
    } else {
      EXPECT_EQ(returns, 0u);
    }
  }
}

TEST(SyntheticSensor, NoReturnOutOfRange) {
  for (double z : {400.0, 520.0, 3480.0, 3600.0}) {
    const DepthFrame frame = renderInCamera(frontalPlane(z), withModel(StructuredLightModel::noiseFree()));
    const bool inRange = z > 500 && z < 3500;
    std::printf("plane at %.0f mm: %zu returns\n", z, nReturns(frame.depth));
    EXPECT_EQ(nReturns(frame.depth), inRange ? frame.depth.nPixels() : 0u) << z;
  }
}

// A plate at 1.5 m before a wall at 2.5 m; its edges fall half-way between pixel centres.
TEST(SyntheticSensor, SilhouetteBandIsTwoPixelsEachSide) {
  const CameraIntrinsics c = primeSenseIntrinsics();
  const double zPlate = 1500, zWall = 2500;
  const auto x = [&](double u) { return (u - c.cx) * zPlate / c.fx; };
  const auto y = [&](double v) { return (v - c.cy) * zPlate / c.fy; };
  geom::TriangleMesh scene = frontalPlane(zWall);
  const geom::TriangleMesh plate = rectangle({(x(200.5) + x(400.5)) / 2, (y(140.5) + y(340.5)) / 2, zPlate}, Eigen::Vector3d::UnitX(),
                                             -Eigen::Vector3d::UnitY(), (x(400.5) - x(200.5)) / 2, (y(340.5) - y(140.5)) / 2);
  scene.vertices.conservativeResize(8, 3);
  scene.vertices.bottomRows(4) = plate.vertices;
  scene.faces.conservativeResize(4, 3);
  scene.faces.bottomRows(2) = plate.faces.array() + 4;
  const DepthFrame frame = renderInCamera(scene, withModel(StructuredLightModel::noiseFree()));

  // Across the right edge on row 240 and the top edge on column 300: 2 px gone on each side.
  const auto level = [](double z) { return static_cast<int>(std::round(StructuredLightModel{}.quantise(z))); };
  const std::vector<int> rowExpected{level(zPlate), 0, 0, 0, 0, level(zWall)};
  const std::vector<int> colExpected{level(zWall), 0, 0, 0, 0, level(zPlate)};
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(frame.depth.at(398 + k, 240), rowExpected[static_cast<size_t>(k)]) << "column " << 398 + k;
    EXPECT_EQ(frame.depth.at(300, 138 + k), colExpected[static_cast<size_t>(k)]) << "row " << 138 + k;
  }
  // The plate covers 200 × 200 px: the band is its inner ring 2 px wide, and the outer ring
  // 2 px wide but for the four pixels diagonal to its corners.
  const size_t dropouts = frame.depth.nPixels() - nReturns(frame.depth);
  std::printf("silhouette band: %zu dropouts, expected %d\n", dropouts, (200 * 200 - 196 * 196) + (204 * 204 - 200 * 200 - 4));
  EXPECT_EQ(dropouts, static_cast<size_t>((200 * 200 - 196 * 196) + (204 * 204 - 200 * 200 - 4)));
}

// Planes swept in 0.05 mm steps: the distinct depths the sensor gives lie a step apart.
TEST(SyntheticSensor, QuantisationStepsAt08And2m) {
  SyntheticSensorOptions options = withModel(StructuredLightModel::noiseFree());
  options.intrinsics.width = 16, options.intrinsics.height = 12, options.intrinsics.cx = 7.5, options.intrinsics.cy = 5.5;
  SyntheticSensor sensor(options);
  for (const auto& [from, step] : {std::pair{790.0, 1.0}, std::pair{1980.0, 4.0}}) {
    std::set<int> levels;
    double worst = 0;
    for (double z = from; z < from + 10 * step; z += 0.05) {
      const DepthFrame frame = sensor.render(prepareForRendering(frontalPlane(z)), Eigen::Isometry3d::Identity());
      const int d = frame.depth.at(8, 6);
      levels.insert(d);
      worst = std::max(worst, std::abs(d - z));
    }
    std::vector<int> gaps;
    for (auto it = std::next(levels.begin()); it != levels.end(); ++it) gaps.push_back(*it - *std::prev(it));
    const double meanGap = static_cast<double>(*levels.rbegin() - *levels.begin()) / static_cast<double>(gaps.size());
    std::printf("quantisation near %.0f mm: %zu levels, mean step %.3f mm (model %.1f), worst error %.2f mm\n", from, levels.size(), meanGap,
                step, worst);
    EXPECT_NEAR(meanGap, step, 0.1);
    for (int g : gaps) EXPECT_LE(std::abs(g - step), 1.0);
    EXPECT_LE(worst, step / 2 + 0.5 + 0.02);
  }
}

TEST(SyntheticSensor, NoiseIsDeterministicPerSeedAndFrame) {
  const geom::TriangleMesh plane = frontalPlane(1500);
  const SyntheticSensorOptions options = withModel({});
  const DepthFrame a = renderInCamera(plane, options, 3), b = renderInCamera(plane, options, 3), c = renderInCamera(plane, options, 4);
  SyntheticSensorOptions reseeded = options;
  reseeded.model.seed = 99;
  const DepthFrame d = renderInCamera(plane, reseeded, 3);
  EXPECT_EQ(a.depth.data, b.depth.data);
  EXPECT_NE(a.depth.data, c.depth.data);
  EXPECT_NE(a.depth.data, d.depth.data);
}

TEST(SyntheticSensor, BackFacesAreNotSeen) {
  SyntheticSensor sensor(withModel(StructuredLightModel::exact()));
  const geom::TriangleMesh away = rectangle({0, 0, 1500}, -Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY(), 500, 500);
  const DepthFrame frame = sensor.render(prepareForRendering(transformed(away, kPose)), kPose);
  EXPECT_EQ(nReturns(frame.depth), 0u);
}

TEST(SyntheticSensor, ColourAndInfraredAreRegisteredAndShaded) {
  SyntheticSensorOptions options;
  options.model = StructuredLightModel::noiseFree();
  geom::TriangleMesh plate = rectangle({0, 0, 1000}, Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY(), 200, 200);
  const DepthFrame grey = renderInCamera(plate, options);
  ASSERT_TRUE(grey.hasColour() && grey.hasInfrared());
  EXPECT_NO_THROW(checkFrame(grey, "grey plate"));
  const int u = 320, v = 240;
  EXPECT_EQ(grey.colour.at(0, 0, 0), 0);  // background
  EXPECT_GT(grey.colour.at(u, v, 0), 150);
  EXPECT_GT(grey.colour.at(u, v, 0), grey.colour.at(u, v, 2));  // skin-like: more red than blue
  plate.colours = geom::Colours(4, 3);
  plate.colours.rowwise() = Eigen::Matrix<std::uint8_t, 1, 3>(220, 30, 30);
  const DepthFrame red = renderInCamera(plate, options);
  EXPECT_GT(red.colour.at(u, v, 0), 180);
  EXPECT_LT(red.colour.at(u, v, 1), 40);
  // Infrared falls as 1/z².
  const DepthFrame far = renderInCamera(rectangle({0, 0, 2000}, Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY(), 400, 400), options);
  std::printf("infrared at 1 m %d, at 2 m %d\n", grey.infrared.at(u, v), far.infrared.at(u, v));
  EXPECT_NEAR(static_cast<double>(grey.infrared.at(u, v)) / far.infrared.at(u, v), 4.0, 0.1);
}
