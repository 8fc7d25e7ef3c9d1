// sartor-cli scan record and scan cloud: a session folder from the synthetic sensor, read back by
// libscan, and its views merged into one cloud.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <Eigen/Core>
#include <algorithm>
#include <cstring>
#include <fstream>

#include "../scan/synthetic_scenes.hpp"
#include "cli_runner.hpp"
#include "ply_points.hpp"
#include "sartor/geom/mesh_io.hpp"
#include "sartor/scan/capture_session.hpp"

using sartor::testing::cli;
using sartor::testing::readPlyPoints;
using sartor::testing::emptyTestFolder;
using sartor::testing::testFolder;

TEST(CliScanRecord, TheMannequinOnATurntableIsCapturedIntoASession) {
  const auto folder = emptyTestFolder("session");
  const auto run = cli("scan record --synthetic mannequin --turntable 3 --frames 2 -o " + folder.string() + " --format json");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["frames"], 6);
  EXPECT_EQ(j["views"], 3);
  EXPECT_TRUE(j["complete"].get<bool>());
  const sartor::scan::CaptureSession s = sartor::scan::readSession(folder);
  ASSERT_EQ(s.views.size(), 3u);
  EXPECT_NEAR(*s.views[2].turntableAngleDeg, 240.0, 1e-9);
  // The whole body is in view: returns in the top and bottom quarters of the image.
  const auto frame = sartor::scan::loadFrame(s, 0, 1);
  size_t top = 0, bottom = 0;
  for (int v = 0; v < frame.depth.height; ++v) {
    for (int u = 0; u < frame.depth.width; ++u) {
      if (frame.depth.at(u, v) == 0) continue;
      if (v < frame.depth.height / 4) ++top;
      if (v >= 3 * frame.depth.height / 4) ++bottom;
    }
  }
  EXPECT_GT(top, 500u);
  EXPECT_GT(bottom, 500u);

  // A second capture into the same folder is refused and the first kept.
  const auto again = cli("scan record --synthetic mannequin --turntable 1 -o " + folder.string());
  EXPECT_EQ(again.exitCode, 1);
  EXPECT_NE(again.err.find("holds a capture session already"), std::string::npos) << again.err;
  EXPECT_EQ(sartor::scan::readSession(folder).nFrames(), 6u);
}

TEST(CliScanRecord, WithoutASourceOrACameraItSaysWhy) {
  const auto none = cli("scan record -o " + (testFolder() / "none").string());
  EXPECT_EQ(none.exitCode, 2);
  EXPECT_NE(none.err.find("--device [URI] or --synthetic MESH"), std::string::npos) << none.err;
  // The first camera connected: none is (the synthetic sensor is not a camera).
  const auto first = cli("scan record --device -o " + (testFolder() / "first").string());
  EXPECT_EQ(first.exitCode, 1);
  EXPECT_NE(first.err.find("no depth camera is connected"), std::string::npos) << first.err;
  const auto absent = cli("scan record --device nosuch://0 -o " + (testFolder() / "absent").string());
  EXPECT_EQ(absent.exitCode, 1);
  EXPECT_NE(absent.err.find("could not be opened"), std::string::npos) << absent.err;
  const auto missing = cli("scan record --synthetic /nonexistent/body.obj -o " + (testFolder() / "missing").string());
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_NE(missing.err.find("body.obj"), std::string::npos) << missing.err;
}

TEST(CliScanRecord, AnOpenNIDeviceIsRecordedFrameByFrameWithAnOniBeside) {
  // The synthetic sensor's OpenNI2 driver stands in for a camera.
  const auto folder = emptyTestFolder("device");
  const auto run = cli("scan record --device synth://0 --turntable 2 --frames 2 --oni -o " + folder.string() + " --format json");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["frames"], 4);
  EXPECT_EQ(j["oni"], "capture.oni");
  const sartor::scan::CaptureSession s = sartor::scan::readSession(folder);
  EXPECT_EQ(s.sensor.uri, "synth://0");
  ASSERT_EQ(s.views.size(), 2u);
  EXPECT_NEAR(*s.views[1].turntableAngleDeg, 180.0, 1e-9);
  ASSERT_TRUE(s.oni);
  EXPECT_GT(std::filesystem::file_size(folder / *s.oni), 1000000u);
  const auto frame = sartor::scan::loadFrame(s, 1, 1);
  EXPECT_GT(sartor::scan::nReturns(frame.depth), 20000u);
  EXPECT_TRUE(frame.hasColour());
}

TEST(CliScanCloud, TheViewsOfATurntableSessionMergeOntoTheSubject) {
  // Two balls of 150 mm off the turntable's axis: a view moved by a wrong pose would put its
  // points off both.
  using sartor::scan::test::icosphere;
  const Eigen::Vector3d left(-250.0, 1000.0, 0.0), right(250.0, 1000.0, 0.0);
  sartor::geom::TriangleMesh a = icosphere(left, 150.0, 4), b = icosphere(right, 150.0, 4);
  sartor::geom::TriangleMesh both;
  both.vertices.resize(a.nVertices() + b.nVertices(), 3);
  both.vertices << a.vertices, b.vertices;
  both.faces.resize(a.nFaces() + b.nFaces(), 3);
  both.faces << a.faces, (b.faces.array() + static_cast<int>(a.nVertices())).matrix();
  const auto mesh = testFolder() / "balls.ply";
  sartor::geom::writeMesh(mesh, both);
  const auto folder = emptyTestFolder("balls");
  ASSERT_EQ(cli("scan record --synthetic " + mesh.string() + " --turntable 6 --frames 3 --distance 1500 -o " + folder.string()).exitCode, 0);

  const auto cloudFile = testFolder() / "balls_cloud.ply";
  const auto run = cli("scan cloud " + folder.string() + " -o " + cloudFile.string() + " --format json");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["views"], 6);
  EXPECT_TRUE(j["normals"].get<bool>());
  const auto points = readPlyPoints(cloudFile);
  ASSERT_EQ(points.size(), j["points"].get<size_t>());
  std::vector<double> errors;
  for (const auto& p : points) {
    const Eigen::Vector3d q = p.cast<double>();
    errors.push_back(std::abs((q - (q.x() < 0.0 ? left : right)).norm() - 150.0));
  }
  std::sort(errors.begin(), errors.end());
  const double median = errors[errors.size() / 2], p95 = errors[errors.size() * 95 / 100];
  // σ(1.35 m) = 2.7 mm before averaging 3 frames: about 1.6 mm after.
  std::printf("%zu points of 6 views: distance to the balls median %.2f mm, 95th percentile %.2f mm\n", points.size(), median, p95);
  EXPECT_LT(median, 1.5);
  EXPECT_LT(p95, 5.0);
  // Every side of both balls is seen: points in all four quadrants round each centre.
  for (const Eigen::Vector3d& c : {left, right}) {
    int quadrants[4] = {0, 0, 0, 0};
    for (const auto& p : points) {
      const Eigen::Vector3d d = p.cast<double>() - c;
      if (d.norm() < 160.0) ++quadrants[(d.x() > 0.0 ? 1 : 0) + (d.z() > 0.0 ? 2 : 0)];
    }
    for (int q : quadrants) EXPECT_GT(q, 1000);
  }
}

TEST(CliScanCloud, AFrameOfARealOniRecordingInTheCameraFrame) {
  const std::filesystem::path oni = std::filesystem::path(SARTOR_SHARED_DATA_DIR) / "openni-oni-3dj" / "test.oni";
  if (!std::filesystem::exists(oni)) GTEST_SKIP() << "public test data not available at " << oni;
  const auto cloudFile = testFolder() / "oni_cloud.ply";
  const auto run = cli("scan cloud " + oni.string() + " --frame 5 -o " + cloudFile.string() + " --format json");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["frame"], "camera");
  const auto points = readPlyPoints(cloudFile);
  EXPECT_GT(points.size(), 100000u);
  // In the camera's frame every return is in front of it, within the range kept.
  EXPECT_TRUE(std::all_of(points.begin(), points.end(), [](const Eigen::Vector3f& p) { return p.z() >= 500.0f && p.z() <= 3500.0f; }));
  EXPECT_EQ(cli("scan cloud " + oni.string() + " --frame 999 -o " + cloudFile.string()).exitCode, 1);
}

TEST(CliScanRecord, ACameraOnATurntableTurnedByHandIsAskedForEachTurn) {
  // Each view after the first is asked for on the terminal and answered with Enter; with no
  // answer the capture stops, keeping the views taken (exit 1).
  const auto folder = emptyTestFolder("by_hand");
  const auto answers = testFolder() / "enter.txt";
  std::ofstream(answers) << "\n\n";
  const auto run = cli("scan record --device synth://0 --turntable 3 --turn prompt -o " + folder.string() + " --format json < " + answers.string());
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NE(run.err.find("Turn the turntable to view 2 of 3 (120°) and press Enter"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("view 3 of 3 (240°)"), std::string::npos) << run.err;
  EXPECT_EQ(nlohmann::json::parse(run.out)["views"], 3);

  const auto unanswered = emptyTestFolder("unanswered");
  const auto stopped = cli("scan record --device synth://0 --turntable 3 --turn prompt -o " + unanswered.string() + " --format json < /dev/null");
  EXPECT_EQ(stopped.exitCode, 1) << stopped.err;
  const auto j = nlohmann::json::parse(stopped.out);
  EXPECT_EQ(j["views"], 1);
  EXPECT_NE(j["stopped_early"].get<std::string>().find("stopped before view 2"), std::string::npos);
  EXPECT_EQ(sartor::scan::readSession(unanswered).nFrames(), 1u);

  // A motorised turntable: a wait between views; a wait that is not a time is bad usage.
  const auto motor = emptyTestFolder("motor");
  EXPECT_EQ(cli("scan record --device synth://0 --turntable 2 --turn 100ms -o " + motor.string() + " < /dev/null").exitCode, 0);
  EXPECT_EQ(cli("scan record --device synth://0 --turn 3x -o " + (testFolder() / "bad").string()).exitCode, 2);
  EXPECT_EQ(cli("scan record --synthetic mannequin --turn prompt -o " + (testFolder() / "bad").string()).exitCode, 2);
}
