// Depth to points: the organised cloud against PCL's cloud of a real Kinect frame, against
// analytic planes and spheres seen by the synthetic sensor, and against OpenCV's projection
// through a distorted lens.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>

#include "pcd_oracle.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/scan/depth_image_io.hpp"
#include "sartor/scan/organised_cloud.hpp"
#include "sartor/scan/synthetic_sensor.hpp"
#include "synthetic_scenes.hpp"

using namespace sartor;
using namespace sartor::scan;
using namespace sartor::scan::test;

namespace {

const std::filesystem::path kGrabber = std::filesystem::path(SARTOR_SHARED_DATA_DIR) / "pcl-kinect" / "grabber_sequence";
const Eigen::Isometry3d kPose = lookAt({300.0, 1100.0, 2600.0}, {-100.0, 900.0, 0.0});

DepthFrame renderInCamera(const geom::TriangleMesh& meshInCamera, const StructuredLightModel& model, std::int64_t frameIndex = 0) {
  SyntheticSensorOptions options;
  options.model = model;
  options.colour = options.infrared = false;
  SyntheticSensor sensor(options);
  return sensor.render(prepareForRendering(transformed(meshInCamera, kPose)), kPose, frameIndex);
}

CloudOptions withoutNormals(double minDepth = 0.0, double maxDepth = std::numeric_limits<double>::infinity()) {
  CloudOptions options;
  options.minDepth = minDepth;
  options.maxDepth = maxDepth;
  options.normals = false;
  return options;
}

double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / std::numbers::pi;
}

double percentile(std::vector<double> x, double p) {
  if (x.empty()) return NAN;
  const auto k = static_cast<std::size_t>(p * static_cast<double>(x.size() - 1));
  std::nth_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(k), x.end());
  return x[k];
}

// A plane through p with unit normal n facing the sensor, larger than the view.
geom::TriangleMesh planeFacing(const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
  const Eigen::Vector3d a = n.unitOrthogonal(), b = n.cross(a);
  return rectangle(p, a, b, 6000.0, 6000.0);  // faces a × b = n
}

struct NormalErrors {
  std::vector<double> deg;
  std::size_t facingAway = 0;
};

}  // namespace

// PCL's grabber wrote the first frame of its test sequence both as a 16-bit depth TIFF (mm) and
// as the point cloud it made from it with fx = fy = 525, cx = 320, cy = 240: ours must be the same.
TEST(OrganisedCloud, KinectFrameMatchesPclsCloudPointForPoint) {
  const auto tiff = kGrabber / "frame_20121214T142255.814212_depth.tiff";
  const auto pcd = kGrabber / "frame_20121214T142255.814212.pcd";
  if (!std::filesystem::exists(tiff) || !std::filesystem::exists(pcd)) GTEST_SKIP() << "no PCL grabber sequence in " << kGrabber;
  DepthFrame frame;
  frame.depth = readDepthImage(tiff, 1000.0);
  frame.intrinsics = {.width = 640, .height = 480, .fx = 525.0, .fy = 525.0, .cx = 320.0, .cy = 240.0};
  const OrganisedCloud cloud = organisedCloud(frame, withoutNormals());
  const PcdCloud pcl = readPcdXyz(pcd);
  ASSERT_EQ(pcl.width, cloud.width);
  ASSERT_EQ(pcl.height, cloud.height);
  std::size_t both = 0, onlyOurs = 0, onlyPcl = 0;
  double maxError = 0.0;
  for (std::size_t i = 0; i < cloud.nPixels(); ++i) {
    const bool ours = cloud.valid(i), theirs = !std::isnan(pcl.points[i].z());
    if (ours && theirs) {
      ++both;
      maxError = std::max(maxError, (cloud.points[i].cast<double>() - 1000.0 * pcl.points[i].cast<double>()).cwiseAbs().maxCoeff());
    } else if (ours) {
      ++onlyOurs;
    } else if (theirs) {
      ++onlyPcl;
    }
  }
  std::printf("PCL grabber frame: %zu points in both, %zu only ours, %zu only PCL's; max coordinate error %.6f mm\n", both, onlyOurs,
              onlyPcl, maxError);
  EXPECT_EQ(both, 271575u);
  EXPECT_EQ(onlyOurs, 0u);
  EXPECT_EQ(onlyPcl, 0u);
  EXPECT_LT(maxError, 0.01);
}

// A tilted plane and a sphere seen by the noise-free sensor (its depth in steps of 1.4–1.7 mm
// here): every point on the surface within the depth's quantisation, normals within 0.5° of
// the surface's (median), 2° (95 %) and 4° (all: the steps' terraces on surfaces facing the
// sensor), every one facing the sensor.
TEST(OrganisedCloud, PlaneAndSpherePointsAndNormalsMatchTheSurfaces) {
  const StructuredLightModel model = StructuredLightModel::noiseFree();
  const CameraIntrinsics c = primeSenseIntrinsics();
  struct Case {
    const char* name;
    geom::TriangleMesh mesh;
    std::function<std::optional<double>(const Eigen::Vector3d&)> depth;    // exact depth along a ray
    std::function<Eigen::Vector3d(const Eigen::Vector3d&)> normal;         // towards the sensor at a point
  };
  const Eigen::Vector3d planePoint(0, 0, 1200), planeNormal = Eigen::Vector3d(0.35, -0.45, -1.0).normalized();
  const Eigen::Vector3d centre(80, -40, 1300);
  const double radius = 300.0;
  std::vector<Case> cases;
  cases.push_back({"plane at 1.2 m, tilted 29°", planeFacing(planePoint, planeNormal),
                   [&](const Eigen::Vector3d& ray) { return planeDepth(ray, planePoint, planeNormal); },
                   [&](const Eigen::Vector3d&) { return planeNormal; }});
  cases.push_back({"sphere of 300 mm at 1.3 m", icosphere(centre, radius, 6),
                   [&](const Eigen::Vector3d& ray) { return sphereDepth(ray, centre, radius); },
                   [&](const Eigen::Vector3d& p) { return Eigen::Vector3d((p - centre).normalized()); }});
  for (const Case& kase : cases) {
    const DepthFrame frame = renderInCamera(kase.mesh, model);
    const OrganisedCloud cloud = organisedCloud(frame);  // normals of the default radius, 5 px
    ASSERT_TRUE(cloud.hasNormals());
    double maxDepthExcess = -1e9, maxRayError = 0.0;
    NormalErrors errors;
    std::size_t nNormals = 0;
    for (int v = 0; v < c.height; ++v) {
      for (int u = 0; u < c.width; ++u) {
        const std::size_t i = cloud.index(u, v);
        if (frame.depth.at(u, v) == 0) {
          EXPECT_FALSE(cloud.valid(i));
          continue;
        }
        ASSERT_TRUE(cloud.valid(i));
        const Eigen::Vector3d ray = pixelRay(c, u, v);
        const Eigen::Vector3d p = cloud.points[i].cast<double>();
        maxRayError = std::max(maxRayError, (p - p.z() * ray).norm());
        const auto exact = kase.depth(ray);
        ASSERT_TRUE(exact.has_value());
        // Quantisation moves a depth by at most half a step, the output's rounding by 0.5 mm.
        maxDepthExcess = std::max(maxDepthExcess, std::abs(p.z() - *exact) - (model.quantisationStep(*exact) / 2.0 + 0.5));
        if (std::isnan(cloud.normals[i].x())) continue;
        ++nNormals;
        const Eigen::Vector3d n = cloud.normals[i].cast<double>();
        EXPECT_NEAR(n.norm(), 1.0, 1e-5);
        errors.deg.push_back(angleDeg(n, kase.normal(p.z() * ray)));
        if (n.dot(p) >= 0.0) ++errors.facingAway;
      }
    }
    const std::size_t nPoints = cloud.nValid();
    const double p95 = percentile(errors.deg, 0.95), worst = percentile(errors.deg, 1.0), median = percentile(errors.deg, 0.5);
    std::printf("%s: %zu points, %zu normals; depth beyond quantisation %.3f mm, off the ray %.5f mm; normal error median %.3f°, "
                "95%% %.3f°, max %.3f°; %zu facing away\n",
                kase.name, nPoints, nNormals, maxDepthExcess, maxRayError, median, p95, worst, errors.facingAway);
    EXPECT_GT(nPoints, 50000u) << kase.name;
    EXPECT_GT(static_cast<double>(nNormals), 0.9 * static_cast<double>(nPoints)) << kase.name;
    EXPECT_LE(maxDepthExcess, 0.05) << kase.name;
    EXPECT_LT(maxRayError, 0.01) << kase.name;
    EXPECT_LT(median, 0.5) << kase.name;
    EXPECT_LT(p95, 2.0) << kase.name;
    EXPECT_LT(worst, 4.0) << kase.name;  // where the depth's steps are widest, on surfaces facing the sensor
    EXPECT_EQ(errors.facingAway, 0u) << kase.name;
  }
}

// Normals stop at a depth discontinuity: a small frontal square 400 mm in front of a wall
// keeps the wall's normals off its edge, and neither surface's normals bend towards the other.
TEST(OrganisedCloud, NormalsDoNotCrossDepthDiscontinuities) {
  geom::TriangleMesh scene = rectangle({0, 0, 1800}, Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY(), 4000, 3000);
  const geom::TriangleMesh box = rectangle({0, 0, 1400}, Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY(), 200, 200);
  scene.vertices.conservativeResize(8, 3);
  scene.vertices.bottomRows(4) = box.vertices;
  scene.faces.conservativeResize(4, 3);
  scene.faces.bottomRows(2) = box.faces.array() + 4;
  StructuredLightModel model = StructuredLightModel::exact();
  const DepthFrame frame = renderInCamera(scene, model);
  const OrganisedCloud cloud = organisedCloud(frame);
  double worst = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < cloud.nPixels(); ++i) {
    if (std::isnan(cloud.normals[i].x())) continue;
    ++n;
    worst = std::max(worst, angleDeg(cloud.normals[i].cast<double>(), -Eigen::Vector3d::UnitZ()));
  }
  std::printf("wall and square: %zu normals, worst %.4f° off the frontal normal\n", n, worst);
  EXPECT_GT(n, 250000u);
  EXPECT_LT(worst, 0.01);
}

// Returns outside [minDepth, maxDepth] are dropped, all others kept.
TEST(OrganisedCloud, RangeLimitsDropReturnsOutsideThem) {
  const Eigen::Vector3d n = Eigen::Vector3d(0.0, -0.6, -1.0).normalized();
  const DepthFrame frame = renderInCamera(planeFacing({0, 0, 1300}, n), StructuredLightModel::exact());
  const OrganisedCloud cloud = organisedCloud(frame, withoutNormals(1100.0, 1500.0));
  std::size_t inRange = 0, kept = 0, wrong = 0;
  for (std::size_t i = 0; i < cloud.nPixels(); ++i) {
    const std::uint16_t d = frame.depth.data[i];
    const bool expected = d >= 1100 && d <= 1500;
    inRange += expected;
    kept += cloud.valid(i);
    wrong += expected != cloud.valid(i);
  }
  std::printf("range 1.1-1.5 m: %zu of %zu returns in range, %zu kept, %zu wrong\n", inRange, nReturns(frame.depth), kept, wrong);
  EXPECT_GT(inRange, 50000u);
  EXPECT_LT(inRange, nReturns(frame.depth));
  EXPECT_EQ(wrong, 0u);
}

// Through a distorted lens each point is projected by OpenCV back onto its own pixel.
TEST(OrganisedCloud, DistortedCameraPointsProjectBackToTheirPixels) {
  CameraIntrinsics c = primeSenseIntrinsics();
  c.distortion = {-0.25, 0.08, 0.001, -0.0015, -0.01};
  DepthFrame frame;
  frame.intrinsics = c;
  frame.depth = DepthImage::filled(c.width, c.height);
  for (int v = 0; v < c.height; ++v) {
    for (int u = 0; u < c.width; ++u) frame.depth.at(u, v) = static_cast<std::uint16_t>(800 + 2 * u + v);
  }
  const OrganisedCloud cloud = organisedCloud(frame, withoutNormals());
  std::vector<Eigen::Vector3d> points;
  for (const auto& p : cloud.points) points.push_back(p.cast<double>());
  const std::vector<Eigen::Vector2d> pixels = projectToPixels(c, points);
  double worst = 0.0, worstCorner = 0.0, pinholeShift = 0.0;
  for (int v = 0; v < c.height; ++v) {
    for (int u = 0; u < c.width; ++u) {
      const std::size_t i = cloud.index(u, v);
      ASSERT_EQ(points[i].z(), frame.depth.at(u, v));
      const double e = (pixels[i] - Eigen::Vector2d(u, v)).norm();
      worst = std::max(worst, e);
      if ((u == 0 || u == c.width - 1) && (v == 0 || v == c.height - 1)) worstCorner = std::max(worstCorner, e);
      pinholeShift = std::max(pinholeShift, (points[i] - points[i].z() * pixelRay(c, u, v)).norm());
    }
  }
  std::printf("distorted lens: reprojection error max %.5f px (corners %.5f px); the distortion moves points up to %.1f mm\n", worst,
              worstCorner, pinholeShift);
  EXPECT_LT(worst, 0.01);
  EXPECT_GT(pinholeShift, 10.0);  // the distortion was really applied
}

// Exact float depths of a tilted plane, through a pinhole and through a distorted lens (each
// pixel's own ray rather than a column's and a row's): every tangent lies in the plane, so every
// normal is the plane's up to float rounding.
TEST(OrganisedCloud, NormalsOfAnExactPlaneAreThePlanesThroughAPinholeAndADistortedLens) {
  const Eigen::Vector3d n = Eigen::Vector3d(0.3, -0.4, -1.0).normalized(), q(0.0, 0.0, 1400.0);
  for (const bool distorted : {false, true}) {
    CameraIntrinsics c = primeSenseIntrinsics();
    if (distorted) c.distortion = {-0.25, 0.08, 0.001, -0.0015, -0.01};
    OrganisedCloudBuilder builder;
    OrganisedCloud cloud;
    FloatDepthImage depth = FloatDepthImage::filled(c.width, c.height);
    builder.build(depth, c, cloud);  // no returns: only to make the rays
    for (int v = 0; v < c.height; ++v) {
      for (int u = 0; u < c.width; ++u) {
        const std::size_t i = cloud.index(u, v);
        const Eigen::Vector3d ray(builder.raysX()[i], builder.raysY()[i], 1.0);
        depth.at(u, v) = static_cast<float>(n.dot(q) / n.dot(ray));
      }
    }
    builder.build(depth, c, cloud);
    double worst = 0.0;
    std::size_t nNormals = 0;
    for (const Eigen::Vector3f& normal : cloud.normals) {
      if (normal.x() != normal.x()) continue;
      ++nNormals;
      worst = std::max(worst, angleDeg(normal.cast<double>(), n));
    }
    std::printf("exact plane, %s: %zu normals, worst %.5f deg from the plane's\n", distorted ? "distorted lens" : "pinhole", nNormals, worst);
    EXPECT_EQ(nNormals, static_cast<std::size_t>((c.width - 10) * (c.height - 10)));  // all but the 5 px border
    EXPECT_LT(worst, 0.01);
  }
}

// The rays are cached per intrinsics: a builder used for two cameras gives each its own.
TEST(OrganisedCloud, BuilderFollowsAChangeOfIntrinsics) {
  DepthFrame frame;
  frame.intrinsics = primeSenseIntrinsics();
  frame.depth = DepthImage::filled(640, 480, 1000);
  OrganisedCloudBuilder builder(withoutNormals());
  OrganisedCloud a, b;
  builder.build(frame, a);
  frame.intrinsics.cx = 300.0;
  builder.build(frame, b);
  EXPECT_NEAR(a.point(0, 0).x(), (0 - 319.5) * 1000.0 / 570.3, 1e-3);
  EXPECT_NEAR(b.point(0, 0).x(), (0 - 300.0) * 1000.0 / 570.3, 1e-3);
}

TEST(OrganisedCloud, BadInputsGetClearErrors) {
  EXPECT_THROW(organisedCloud(DepthFrame{}), InvalidInput);
  DepthFrame frame;
  frame.intrinsics = primeSenseIntrinsics();
  frame.depth = DepthImage::filled(320, 240, 1000);
  try {
    (void)organisedCloud(frame);
    ADD_FAILURE() << "a depth image of another size than its intrinsics' was accepted";
  } catch (const InvalidInput& e) {
    std::printf("mismatched sizes: %s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("320×240"), std::string::npos);
  }
  frame.depth = DepthImage::filled(640, 480, 1000);
  frame.intrinsics.fx = 0.0;
  EXPECT_THROW(organisedCloud(frame), InvalidInput);
  CloudOptions noRadius;
  noRadius.normal.radius = 0;
  EXPECT_THROW(OrganisedCloudBuilder{noRadius}, InvalidInput);
  EXPECT_THROW(OrganisedCloudBuilder{withoutNormals(2000.0, 1000.0)}, InvalidInput);
  OrganisedCloudBuilder builder;
  OrganisedCloud cloud;
  EXPECT_THROW(builder.build(FloatDepthImage::filled(10, 10, 1.0f), primeSenseIntrinsics(), cloud), InvalidInput);
}
