// sartor-cli scan reconstruct: a turntable session of a ball, recorded by scan record, fused
// into one closed surface on the ball, and remeshed; and sessions that cannot be fused,
// refused by name.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <Eigen/Core>
#include <algorithm>
#include <cstdio>

#include "../scan/synthetic_scenes.hpp"
#include "cli_runner.hpp"
#include "sartor/geom/mesh_io.hpp"
#include "sartor/scan/capture_session.hpp"
#include "sartor/scan/synthetic_sensor.hpp"

using sartor::testing::cli;
using sartor::testing::emptyTestFolder;
using sartor::testing::testFolder;

TEST(CliScanReconstruct, ATurntableSessionOfABallFusesOntoTheBall) {
  const Eigen::Vector3d centre(0.0, 1000.0, 0.0);
  const auto mesh = testFolder() / "reconstruct_ball.ply";
  sartor::geom::writeMesh(mesh, sartor::scan::test::icosphere(centre, 150.0, 5));
  const auto folder = emptyTestFolder("reconstruct_ball");
  ASSERT_EQ(cli("scan record --synthetic " + mesh.string() + " --turntable 12 --distance 1500 -o " + folder.string()).exitCode, 0);

  const auto surfaceFile = testFolder() / "reconstruct_ball_surface.ply";
  const auto run = cli("scan reconstruct " + folder.string() + " --voxel 3 -o " + surfaceFile.string() + " --format json");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["views_fused"], 12);
  EXPECT_EQ(j["method"], "tsdf");
  EXPECT_EQ(j["truncation_mm"], 12.0);
  for (const char* stage : {"clean_up", "registration", "fusion", "surface", "holes"}) EXPECT_GT(j["times_ms"][stage].get<double>(), 0.0) << stage;
  // The poses refined together: the views agree to within the noise, none left out. (A ball
  // turned about its centre is the same ball: its views may turn freely, and do, by a few
  // degrees; the surface below shows that they stay on it.)
  ASSERT_TRUE(j["registration"].is_object());
  EXPECT_EQ(j["registration"]["views"].size(), 12u);
  for (const auto& v : j["registration"]["views"]) {
    EXPECT_TRUE(v["registered"].get<bool>()) << v;
    EXPECT_LT(v["rms_mm"].get<double>(), 2.0) << v;
  }
  EXPECT_TRUE(j["floor"].is_null());  // no floor in that scene
  // The poles, which the sensor level with the ball never sees, are filled: the surface is closed.
  EXPECT_GE(j["holes"].get<int>(), 2);
  EXPECT_EQ(j["holes_filled"], j["holes"]);
  EXPECT_EQ(j["boundary_edges"], 0);
  const sartor::geom::TriangleMesh surface = sartor::geom::readMesh(surfaceFile).mesh;
  ASSERT_EQ(surface.nFaces(), j["faces"].get<long long>());
  std::vector<double> off;
  for (Eigen::Index v = 0; v < surface.nVertices(); ++v) off.push_back(std::abs((surface.vertices.row(v).transpose() - centre).norm() - 150.0));
  std::sort(off.begin(), off.end());
  double mean = 0.0;
  for (double d : off) mean += d / static_cast<double>(off.size());
  std::printf("%zu vertices from 12 views at 1.5 m, 3 mm voxels: distance to the ball mean %.2f mm, 95th percentile %.2f mm; %lld boundary edges\n",
              off.size(), mean, off[off.size() * 95 / 100], j["boundary_edges"].get<long long>());
  EXPECT_LT(mean, 1.0);
  EXPECT_LT(off[off.size() * 95 / 100], 3.0);
  // The ball's whole girth is there: vertices all round it at its equator.
  int quadrants[4] = {0, 0, 0, 0};
  for (Eigen::Index v = 0; v < surface.nVertices(); ++v) {
    const Eigen::Vector3d d = surface.vertices.row(v).transpose() - centre;
    if (std::abs(d.y()) < 10.0) ++quadrants[(d.x() > 0.0 ? 1 : 0) + (d.z() > 0.0 ? 2 : 0)];
  }
  for (int q : quadrants) EXPECT_GT(q, 100);

  // Remeshed to 8 mm edges: fewer faces, still closed and on the ball.
  const auto remeshedFile = testFolder() / "reconstruct_ball_remeshed.ply";
  const auto remeshed = cli("scan reconstruct " + folder.string() + " --voxel 3 --edge 8 -o " + remeshedFile.string() + " --format json");
  ASSERT_EQ(remeshed.exitCode, 0) << remeshed.err;
  const auto r = nlohmann::json::parse(remeshed.out);
  EXPECT_EQ(r["boundary_edges"], 0);
  EXPECT_LT(r["faces"].get<double>(), 0.2 * j["faces"].get<double>());
  const sartor::geom::TriangleMesh coarse = sartor::geom::readMesh(remeshedFile).mesh;
  double worst = 0.0;
  for (Eigen::Index v = 0; v < coarse.nVertices(); ++v) worst = std::max(worst, std::abs((coarse.vertices.row(v).transpose() - centre).norm() - 150.0));
  std::printf("remeshed to 8 mm: %lld faces, worst distance to the ball %.2f mm\n", static_cast<long long>(coarse.nFaces()), worst);
  EXPECT_LT(worst, 6.0);

  // By Poisson reconstruction of 20,000 of the views' points: closed and on the ball too.
  const auto poissonFile = testFolder() / "reconstruct_ball_poisson.ply";
  const auto poisson = cli("scan reconstruct " + folder.string() + " --method poisson --points 20000 -o " + poissonFile.string() + " --format json");
  ASSERT_EQ(poisson.exitCode, 0) << poisson.err;
  const auto p = nlohmann::json::parse(poisson.out);
  EXPECT_EQ(p["method"], "poisson");
  EXPECT_LE(p["points"].get<int>(), 20000);
  EXPECT_GT(p["points"].get<int>(), 15000);
  EXPECT_EQ(p["boundary_edges"], 0);
  const sartor::geom::TriangleMesh smooth = sartor::geom::readMesh(poissonFile).mesh;
  // Where the views saw it, within 45° of the equator (no view sees the poles, which Poisson
  // closes over and the hole filling after it rounds off).
  std::vector<double> offPoisson;
  for (Eigen::Index v = 0; v < smooth.nVertices(); ++v) {
    const Eigen::Vector3d d = smooth.vertices.row(v).transpose() - centre;
    if (std::abs(d.y()) < 0.7 * d.norm()) offPoisson.push_back(std::abs(d.norm() - 150.0));
  }
  std::sort(offPoisson.begin(), offPoisson.end());
  double meanPoisson = 0.0;
  for (double d : offPoisson) meanPoisson += d / static_cast<double>(offPoisson.size());
  std::printf("Poisson of %d points: %lld faces; within 45° of the equator, distance to the ball mean %.2f mm, 95th percentile %.2f mm\n", p["points"].get<int>(),
              static_cast<long long>(smooth.nFaces()), meanPoisson, offPoisson[offPoisson.size() * 95 / 100]);
  EXPECT_LT(meanPoisson, 1.0);
  EXPECT_LT(offPoisson[offPoisson.size() * 95 / 100], 3.0);
  EXPECT_NE(cli("scan reconstruct " + folder.string() + " --method marching -o " + poissonFile.string()).exitCode, 0);
}

TEST(CliScanReconstruct, ASessionWithoutFramesOrReturnsIsRefusedByName) {
  const auto missing = cli("scan reconstruct " + (testFolder() / "no_such_session").string() + " -o " + (testFolder() / "x.ply").string());
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_NE(missing.err.find("no_such_session"), std::string::npos) << missing.err;

  const auto empty = emptyTestFolder("reconstruct_empty");
  {
    sartor::scan::SessionWriter writer(empty, sartor::scan::SessionSensor{"synth://turntable", "nothing", sartor::scan::primeSenseIntrinsics()});
    (void)writer.addView(sartor::scan::SessionView{});
  }
  const auto none = cli("scan reconstruct " + empty.string() + " -o " + (testFolder() / "x.ply").string());
  EXPECT_EQ(none.exitCode, 1);
  EXPECT_NE(none.err.find("has no frames to fuse"), std::string::npos) << none.err;

  // A room too far away: every return beyond the depth range.
  const auto folder = emptyTestFolder("reconstruct_far");
  const auto mesh = testFolder() / "reconstruct_far_ball.ply";
  sartor::geom::writeMesh(mesh, sartor::scan::test::icosphere({0.0, 1000.0, 0.0}, 150.0, 3));
  ASSERT_EQ(cli("scan record --synthetic " + mesh.string() + " --turntable 2 --distance 1500 -o " + folder.string()).exitCode, 0);
  const auto far = cli("scan reconstruct " + folder.string() + " --max-depth 1000 -o " + (testFolder() / "x.ply").string());
  EXPECT_EQ(far.exitCode, 1);
  EXPECT_NE(far.err.find("none of the 2 views has returns within 500–1000 mm"), std::string::npos) << far.err;
  EXPECT_NE(far.err.find("an empty room"), std::string::npos) << far.err;
}

// A view without frames and a view that sees nothing are left out, each named by its number in
// the session, and the rest is fused.
TEST(CliScanReconstruct, ViewsWithNothingToFuseAreLeftOutByName) {
  const Eigen::Vector3d centre(0.0, 1000.0, 0.0);
  const auto folder = emptyTestFolder("reconstruct_gaps");
  {
    sartor::scan::SessionWriter writer(folder, sartor::scan::SessionSensor{"synth://turntable", "ball", sartor::scan::primeSenseIntrinsics()});
    (void)writer.addView(sartor::scan::SessionView{});  // view 0: no frames
    sartor::scan::SessionView seen;
    seen.cameraToSubject = sartor::scan::lookAt({0, 1000, 1500}, centre);
    sartor::scan::SyntheticSensorOptions options;
    options.colour = options.infrared = false;
    writer.addFrame(writer.addView(seen), sartor::scan::renderDepthFrame(sartor::scan::test::icosphere(centre, 150.0, 4), seen.cameraToSubject, options));
    sartor::scan::DepthFrame nothing;
    nothing.intrinsics = sartor::scan::primeSenseIntrinsics();
    nothing.depth = sartor::scan::DepthImage::filled(nothing.intrinsics.width, nothing.intrinsics.height, 0);
    nothing.registered = false;
    writer.addFrame(writer.addView(seen), nothing);  // view 2: no returns
  }
  const auto run = cli("scan reconstruct " + folder.string() + " --voxel 4 -o " + (testFolder() / "gaps.ply").string() + " --format json");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["views_fused"], 1);
  ASSERT_EQ(j["warnings"].size(), 3u) << j["warnings"];  // the two views left out, and one view only
  EXPECT_NE(j["warnings"][0].get<std::string>().find("view 0 has no frames"), std::string::npos) << j["warnings"];
  EXPECT_NE(j["warnings"][1].get<std::string>().find("view 2: no returns"), std::string::npos) << j["warnings"];
  EXPECT_NE(run.err.find("view 2: no returns"), std::string::npos) << run.err;
}
