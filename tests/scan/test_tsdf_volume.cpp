// Depth frames fused into a truncated signed distance volume and its zero level set: against
// the closed form of a plane seen head-on, and a ball captured on a turntable.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <vector>

#include "sartor/geom/error.hpp"
#include "sartor/geom/mesh.hpp"
#include "sartor/geom/mesh_components.hpp"
#include "sartor/scan/camera_intrinsics.hpp"
#include "sartor/scan/synthetic_capture.hpp"
#include "sartor/scan/tsdf_volume.hpp"
#include "synthetic_scenes.hpp"

using namespace sartor;
using namespace sartor::scan;
using namespace sartor::scan::test;

namespace {

// A frame of a wall at depth z (mm) across the whole image.
DepthFrame wallAt(std::uint16_t z) {
  DepthFrame frame;
  frame.intrinsics = primeSenseIntrinsics();
  frame.depth = DepthImage::filled(frame.intrinsics.width, frame.intrinsics.height, z);
  frame.registered = false;
  return frame;
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(p * static_cast<double>(v.size() - 1))];
}

}  // namespace

// A wall 1000 mm in front of the camera: each voxel holds its distance to the wall along its
// pixel's ray over the truncation, clamped to 1 in front; behind the truncation it is unseen.
TEST(TsdfVolume, AWallSeenHeadOnHoldsTheDistanceAlongEachRay) {
  TsdfOptions options;
  options.voxelSize = 2.0, options.truncation = 8.0;
  // Voxel centres at x = -100, -98, …; y likewise; z = 980 … 1020.
  TsdfVolume volume(Eigen::AlignedBox3d(Eigen::Vector3d(-100, -100, 980), Eigen::Vector3d(100, 100, 1020)), options);
  volume.integrate(wallAt(1000), Eigen::Isometry3d::Identity());
  const Eigen::Vector3i n = volume.dimensions();
  ASSERT_EQ(n, Eigen::Vector3i(101, 101, 21));
  double worst = 0.0;
  int seen = 0, unseen = 0;
  for (int k = 0; k < n.z(); ++k) {
    for (int j = 0; j < n.y(); j += 10) {
      for (int i = 0; i < n.x(); i += 10) {
        const Eigen::Vector3d p = volume.voxelCentre(i, j, k);
        const double ray = std::sqrt(1.0 + (p.x() * p.x() + p.y() * p.y()) / (p.z() * p.z()));
        const double sdf = (1000.0 - p.z()) * ray;
        if (sdf < -options.truncation) {
          EXPECT_EQ(volume.weight(i, j, k), 0.0f) << p.transpose();
          ++unseen;
          continue;
        }
        ++seen;
        EXPECT_EQ(volume.weight(i, j, k), 1.0f);
        worst = std::max(worst, std::abs(volume.distance(i, j, k) - std::min(1.0, sdf / options.truncation)));
      }
    }
  }
  std::printf("%d voxels checked in front of the wall or within the truncation behind it, %d behind it unseen; worst difference %.2g\n", seen, unseen,
              worst);
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(unseen, 0);
  // A second frame of the wall 4 mm nearer moves the mean half way.
  volume.integrate(wallAt(996), Eigen::Isometry3d::Identity());
  const Eigen::Vector3d centre = volume.voxelCentre(50, 50, 10);  // on the axis, z = 1000
  EXPECT_EQ(centre, Eigen::Vector3d(0, 0, 1000));
  EXPECT_NEAR(volume.distance(50, 50, 10), 0.5 * (0.0 + (996.0 - 1000.0) / 8.0), 1e-6);
  EXPECT_EQ(volume.weight(50, 50, 10), 2.0f);
}

// A lens with strong distortion: each voxel is fused through the pixel OpenCV's projectPoints
// puts it at. The frame returns on the pixels of one colour of a checkerboard only, so a
// voxel is seen exactly where its pixel is one of those.
TEST(TsdfVolume, VoxelsAreProjectedThroughTheLensDistortion) {
  DepthFrame frame = wallAt(1000);
  frame.intrinsics.distortion = {-0.25, 0.1, 0.002, -0.001, -0.02};
  for (int v = 0; v < frame.depth.height; ++v) {
    for (int u = 0; u < frame.depth.width; ++u) frame.depth.at(u, v) = (u + v) % 2 == 0 ? 1000 : 0;
  }
  TsdfVolume volume(Eigen::AlignedBox3d(Eigen::Vector3d(-500, -380, 990), Eigen::Vector3d(500, 380, 994)));
  volume.integrate(frame, Eigen::Isometry3d::Identity());
  int checked = 0, wrong = 0;
  for (int j = 0; j < volume.dimensions().y(); j += 3) {
    for (int i = 0; i < volume.dimensions().x(); i += 3) {
      const Eigen::Vector3d p = volume.voxelCentre(i, j, 0);
      const Eigen::Vector2d px = projectToPixels(frame.intrinsics, std::vector{p}).front();
      // Away from the rounding's ties, where float and double may round apart.
      if (std::abs(px.x() - std::floor(px.x()) - 0.5) < 0.01 || std::abs(px.y() - std::floor(px.y()) - 0.5) < 0.01) continue;
      const long u = std::lround(px.x()), v = std::lround(px.y());
      if (u < 0 || v < 0 || u >= frame.depth.width || v >= frame.depth.height) continue;
      ++checked;
      wrong += (volume.weight(i, j, 0) > 0.0f) != ((u + v) % 2 == 0);
    }
  }
  std::printf("%d voxels checked against cv::projectPoints, %d seen through another pixel\n", checked, wrong);
  EXPECT_GT(checked, 5000);
  EXPECT_EQ(wrong, 0);
}

// A ball of 150 mm on a turntable, 24 views from 1.5 m with the sensor's default error model
// (noise, quantisation, dropouts at grazing incidence and at silhouettes): the surface lies on
// the ball and faces out, and is open only where no view saw the ball (its poles).
TEST(TsdfVolume, ABallFromTwentyFourTurntableViewsLiesOnTheBall) {
  const Eigen::Vector3d centre(0.0, 1000.0, 0.0);
  constexpr double radius = 150.0;
  const Turntable table{Eigen::Vector3d::Zero(), 24};
  SyntheticSensorOptions sensorOptions;
  sensorOptions.colour = sensorOptions.infrared = false;
  SyntheticSensor sensor(sensorOptions);
  const auto views = captureTurntable(sensor, prepareForRendering(icosphere(centre, radius, 5)), table, lookAt({0, 1000, 1500}, centre), 30.0);
  TsdfOptions options;
  const double margin = radius + 2.0 * options.truncation;
  TsdfVolume volume(Eigen::AlignedBox3d(centre.array() - margin, centre.array() + margin), options);
  const auto start = std::chrono::steady_clock::now();
  for (const TurntableView& view : views) volume.integrate(view.frame, view.cameraPoseInSubject);
  const auto fused = std::chrono::steady_clock::now();
  const geom::TriangleMesh raw = volume.extractSurface();
  const auto extracted = std::chrono::steady_clock::now();
  // The noise leaves small closed bubbles in the band behind the surface: dropped.
  const geom::TriangleMesh surface = geom::withoutSmallComponents(raw);
  const std::vector<int> components = geom::faceComponents(raw);
  std::printf("%d components, %lld faces in all but the largest\n", components.empty() ? 0 : *std::max_element(components.begin(), components.end()) + 1,
              static_cast<long long>(raw.nFaces() - surface.nFaces()));
  std::vector<double> off;
  for (Eigen::Index v = 0; v < surface.nVertices(); ++v) off.push_back(std::abs((surface.vertices.row(v).transpose() - centre).norm() - radius));
  double mean = 0.0;
  for (double d : off) mean += d / static_cast<double>(off.size());
  const geom::EdgeCounts edges = geom::countEdges(surface);
  // The faces face out: the area whose normal runs along the ball's radius out, of all (the
  // noise wrinkles the surface at the voxels' scale: 0.2 % of it, scattered, turns the other
  // way).
  double outward = 0.0, area = 0.0;
  for (Eigen::Index f = 0; f < surface.nFaces(); ++f) {
    const Eigen::Vector3d a = surface.vertices.row(surface.faces(f, 0)), b = surface.vertices.row(surface.faces(f, 1)),
                          c = surface.vertices.row(surface.faces(f, 2));
    const Eigen::Vector3d n = 0.5 * (b - a).cross(c - a);
    area += n.norm(), outward += n.dot((a + b + c) / 3.0 - centre) > 0.0 ? n.norm() : 0.0;
  }
  // Open only round the poles, which the sensor level with the ball sees at grazing incidence
  // from every view (no return beyond 75°): the holes' rims lie within 50° of the vertical,
  // none round the equator, which every view sees best.
  double rimFromPole = 0.0;
  {
    std::vector<int> uses(static_cast<size_t>(surface.nVertices()), 0);
    std::map<std::pair<int, int>, int> edgeUses;
    for (Eigen::Index f = 0; f < surface.nFaces(); ++f) {
      for (int e = 0; e < 3; ++e) {
        const int a = surface.faces(f, e), b = surface.faces(f, (e + 1) % 3);
        ++edgeUses[{std::min(a, b), std::max(a, b)}];
      }
    }
    for (const auto& [edge, n] : edgeUses) {
      if (n != 1) continue;
      const Eigen::Vector3d d = (surface.vertices.row(edge.first).transpose() - centre).normalized();
      rimFromPole = std::max(rimFromPole, std::acos(std::abs(d.y())) * 180.0 / std::numbers::pi);
    }
  }
  std::printf("%d^3 voxels of %.0f mm: fused 24 views in %.0f ms, surface in %.0f ms: %lld vertices, %lld faces (%.4f %% of the area facing out), %lld boundary edges, "
              "all within %.1f° of a pole\n",
              volume.dimensions().x(), options.voxelSize, std::chrono::duration<double, std::milli>(fused - start).count(),
              std::chrono::duration<double, std::milli>(extracted - fused).count(), static_cast<long long>(surface.nVertices()),
              static_cast<long long>(surface.nFaces()), 100.0 * outward / area,
              static_cast<long long>(edges.boundary), rimFromPole);
  std::printf("distance to the ball: mean %.3f mm (limit 1.0), 95th percentile %.3f mm (limit 3), largest %.3f mm\n", mean, percentile(off, 0.95),
              percentile(off, 1.0));
  EXPECT_LT(mean, 1.0);
  EXPECT_LT(percentile(off, 0.95), 3.0);
  // Manifold but for the rare cell whose one sheet crosses a face twice (a tube through it, as
  // in marching cubes' tunnel cases) where its neighbour's does too: their shared edge joins
  // four faces (reconstruction's repair splits them). 14 of 333,000 edges here.
  std::printf("%lld non-manifold edges of %lld\n", static_cast<long long>(edges.nonManifold), static_cast<long long>(edges.total));
  EXPECT_LT(static_cast<double>(edges.nonManifold), 1e-4 * static_cast<double>(edges.total));
  EXPECT_GT(outward, 0.995 * area);
  EXPECT_LT(rimFromPole, 50.0);
}

// Frames never seen leave nothing to extract; bad boxes and options are refused by name.
TEST(TsdfVolume, BadInputIsRefusedAndAnUnseenVolumeIsEmpty) {
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-50, -50, 950), Eigen::Vector3d(50, 50, 1050));
  EXPECT_EQ(TsdfVolume(box).extractSurface().nFaces(), 0);
  TsdfOptions thin;
  thin.truncation = 3.0;  // under two voxels of 2 mm
  EXPECT_THROW(TsdfVolume(box, thin), InvalidInput);
  TsdfOptions huge;
  huge.voxelSize = 0.5;
  EXPECT_THROW(TsdfVolume(Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d(1000, 2000, 1000)), huge), InvalidInput);
  EXPECT_THROW(TsdfVolume(Eigen::AlignedBox3d()), InvalidInput);
  TsdfVolume volume(box);
  DepthFrame wrong = wallAt(1000);
  wrong.depth.data.pop_back();
  EXPECT_THROW(volume.integrate(wrong, Eigen::Isometry3d::Identity()), InvalidInput);
}
