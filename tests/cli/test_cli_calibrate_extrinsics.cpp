// sartor-cli calibrate turntable and calibrate stereo on board images rendered with the library
// at known poses; a turntable session recorded with the calibrated axis, merged by scan cloud.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <numbers>
#include <sstream>
#include <nlohmann/json.hpp>

#include "../scan/synthetic_scenes.hpp"
#include "../scan/turntable_board_views.hpp"
#include "cli_runner.hpp"
#include "ply_points.hpp"
#include "sartor/geom/mesh_io.hpp"
#include "sartor/scan/calibration_file.hpp"
#include "sartor/scan/capture_session.hpp"
#include "sartor/scan/session_recording.hpp"
#include "sartor/scan/synthetic_source.hpp"

namespace fs = std::filesystem;
using sartor::testing::cli;
using sartor::testing::CliRun;
using sartor::testing::emptyTestFolder;
using sartor::testing::testFolder;
using namespace sartor::scan;

namespace {

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Eigen::Vector3d vector3(const nlohmann::json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }

/// A camera file holding `camera` as if calibrated, of the sensor `uri`.
fs::path writeCamera(const fs::path& path, const CameraIntrinsics& camera, const std::string& uri = {}) {
  CameraCalibration c;
  c.intrinsics = camera;
  c.rms = 0.05;
  c.sensorUri = uri;
  c.sensorName = "synthetic sensor";
  saveCalibration(path, c);
  return path;
}

/// Two balls of 150 mm, 250 mm either side of the turntable's axis, 1 m up.
sartor::geom::TriangleMesh twoBalls(const Eigen::Vector3d& left, const Eigen::Vector3d& right) {
  using sartor::scan::test::icosphere;
  const sartor::geom::TriangleMesh a = icosphere(left, 150.0, 4), b = icosphere(right, 150.0, 4);
  sartor::geom::TriangleMesh both;
  both.vertices.resize(a.nVertices() + b.nVertices(), 3);
  both.vertices << a.vertices, b.vertices;
  both.faces.resize(a.nFaces() + b.nFaces(), 3);
  both.faces << a.faces, (b.faces.array() + static_cast<int>(a.nVertices())).matrix();
  return both;
}

}  // namespace

TEST(CliCalibrateTurntable, RecoversTheAxisAndASessionRecordedWithItMergesOntoTheSubject) {
  // The board on the synthetic scene's turntable, seen by its depth camera from -40° to 40°.
  const sartor::testing::TurntableBoardViews truth = sartor::testing::renderTurntableBoard({-40, -30, -20, -10, 0, 10, 20, 30, 40});
  const fs::path folder = testFolder();
  std::string images;
  for (const BoardImage& image : truth.images) {
    writeBoardImage(folder / image.name, image);
    images += " " + (folder / image.name).string();
  }
  writeBoardImage(folder / "floor.png", {"floor", 640, 480, std::vector<uint8_t>(640 * 480, 90)});
  images += " " + (folder / "floor.png").string();
  const fs::path camera = writeCamera(folder / "depth_camera.yml", truth.camera, "synth://0");
  const fs::path turntable = folder / "turntable.yml";
  const CliRun r = cli("calibrate turntable" + images + " --camera " + camera.string() + " --board chessboard:9x6 --square 60mm -o " + turntable.string() +
                       " --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const Eigen::Vector3d direction = vector3(j["axis_direction"]), point = vector3(j["axis_point_mm"]);
  const double directionError = sartor::testing::angleBetweenDeg(direction, truth.direction);
  const double pointError = sartor::testing::distanceFromLine(point, truth.point, truth.direction);
  std::printf("[cli turntable] direction off by %.4f deg, point %.3f mm from the true axis, rms %.3f mm\n", directionError, pointError,
              j["rms_mm"].get<double>());
  EXPECT_LT(directionError, 0.5);
  EXPECT_LT(pointError, 3.0);
  ASSERT_EQ(j["views"].size(), 9u);
  EXPECT_EQ(j["views"][0]["image"], "angle-40.png");
  EXPECT_NEAR(j["views"][8]["angle_deg"].get<double>(), 80.0, 0.3);
  ASSERT_EQ(j["rejected"].size(), 1u);
  EXPECT_EQ(j["rejected"][0]["image"], "floor.png");
  EXPECT_NE(r.err.find("1 of 10 images rejected"), std::string::npos) << r.err;
  // The file holds what was printed, with the camera file's sensor.
  const TurntableCalibration saved = loadTurntableCalibration(turntable);
  EXPECT_TRUE(saved.axis.direction.isApprox(direction, 1e-9));
  EXPECT_EQ(saved.sensorUri, "synth://0");
  EXPECT_EQ(saved.viewNames.size(), 9u);
  // Kept in a project as a turntable's calibration (a camera's file stays a camera's).
  const fs::path project = folder / "T.sartor";
  fs::remove(project), fs::remove(project.string() + ".bak");
  ASSERT_EQ(cli("project new " + project.string()).exitCode, 0);
  const CliRun kept = cli("project add " + project.string() + " --calibration " + turntable.string());
  ASSERT_EQ(kept.exitCode, 0) << kept.err;
  ASSERT_EQ(cli("project add " + project.string() + " --calibration " + camera.string()).exitCode, 0);
  const auto info = nlohmann::json::parse(cli("project info " + project.string() + " --json").out);
  ASSERT_EQ(info["objects"].size(), 2u);
  EXPECT_EQ(info["objects"][0]["operation"], "calibrate_turntable") << info.dump();
  EXPECT_EQ(info["objects"][1]["operation"], "calibrate") << info.dump();
  const CliRun text = cli("calibrate turntable" + images + " --camera " + camera.string() + " --board chessboard:9x6 --square 60mm -o " +
                          (folder / "again.yml").string());
  ASSERT_EQ(text.exitCode, 0) << text.err;
  for (const char* expected : {"angle40.png", "axis direction (", "rms ", "rejected 1 image:", "floor.png: no chessboard:9x6 found"}) {
    EXPECT_NE(text.out.find(expected), std::string::npos) << expected << "\n" << text.out;
  }

  // A session of two balls on that turntable, each view's pose from the calibrated axis (the
  // synthetic source gives view k at the turntable's k-th step, exactly).
  const Eigen::Vector3d left(-250.0, 1000.0, 0.0), right(250.0, 1000.0, 0.0);
  SyntheticScene scene = truth.scene;
  scene.turntableSteps = 6, scene.framesPerView = 3;
  SyntheticDepthSource source(twoBalls(left, right), scene.sourceOptions("turntable"));
  const fs::path session = folder / "balls";
  fs::remove_all(session);
  RecordingOptions options;
  options.framesPerView = 3;
  const Recording recording = recordSession(source, turntableViews(saved.axis, 6), session, options);
  ASSERT_FALSE(recording.stoppedEarly) << *recording.stoppedEarly;
  const fs::path cloudFile = folder / "balls_cloud.ply";
  const CliRun cloud = cli("scan cloud " + session.string() + " -o " + cloudFile.string() + " --json");
  ASSERT_EQ(cloud.exitCode, 0) << cloud.err;

  // The turntable's frame is the world's up to the calibration's error, its origin raised to
  // the board's height on the axis: the balls' centres there.
  const Eigen::Isometry3d worldToTurntable = cameraToTurntable(saved.axis) * scene.sensorPose().inverse(Eigen::Isometry);
  const double tilt = Eigen::AngleAxisd(worldToTurntable.linear()).angle() * 180.0 / std::numbers::pi;
  EXPECT_LT(tilt, 0.5);
  const Eigen::Vector3d l = worldToTurntable * left, rt = worldToTurntable * right;
  const auto points = sartor::testing::readPlyPoints(cloudFile);
  ASSERT_GT(points.size(), 50000u);
  std::vector<double> errors;
  for (const auto& p : points) {
    const Eigen::Vector3d q = p.cast<double>();
    errors.push_back(std::abs((q - ((q - l).norm() < (q - rt).norm() ? l : rt)).norm() - 150.0));
  }
  std::sort(errors.begin(), errors.end());
  const double median = errors[errors.size() / 2], p95 = errors[errors.size() * 95 / 100];
  std::printf("[cli turntable] the turntable's frame %.3f deg from the world's; %zu points of 6 views: distance to the balls median %.2f mm, "
              "95th percentile %.2f mm\n",
              tilt, points.size(), median, p95);
  EXPECT_LT(median, 1.5);
  EXPECT_LT(p95, 5.0);
  // Every side of both balls is seen: points in all four quadrants round each centre.
  for (const Eigen::Vector3d& c : {l, rt}) {
    int quadrants[4] = {0, 0, 0, 0};
    for (const auto& p : points) {
      const Eigen::Vector3d d = p.cast<double>() - c;
      if (d.norm() < 160.0) ++quadrants[(d.x() > 0.0 ? 1 : 0) + (d.z() > 0.0 ? 2 : 0)];
    }
    for (int q : quadrants) EXPECT_GT(q, 1000);
  }
}

TEST(CliCalibrateTurntable, ADeviceSessionTakesItsPosesFromTheCalibration) {
  // The synthetic OpenNI2 device's frames come in real time, so the merge is tested above on
  // the synthetic source; here the device session's poses are the calibration's.
  TurntableCalibration t;
  t.axis.direction = Eigen::Vector3d(0.0, -1.0, 0.03).normalized();
  t.axis.point = Eigen::Vector3d(10.0, 0.0, 1500.0);
  t.camera = primeSenseIntrinsics();
  t.sensorUri = "synth://0";
  const fs::path file = testFolder() / "turntable.yml";
  saveTurntableCalibration(file, t);
  const fs::path folder = emptyTestFolder("session");
  const CliRun r = cli("scan record --device synth://0 --turntable 3 --turntable-calibration " + file.string() + " -o " + folder.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  const CaptureSession s = readSession(folder);
  const std::vector<SessionView> expected = turntableViews(t.axis, 3);
  ASSERT_EQ(s.views.size(), 3u);
  for (size_t v = 0; v < 3; ++v) {
    EXPECT_TRUE(s.views[v].cameraToSubject.isApprox(expected[v].cameraToSubject, 1e-9)) << v;
    EXPECT_NEAR(*s.views[v].turntableAngleDeg, 120.0 * static_cast<double>(v), 1e-9);
  }
  // Without a calibration the poses stay the identity; with the synthetic sensor it is refused.
  fs::remove_all(folder);
  ASSERT_EQ(cli("scan record --device synth://0 --turntable 2 -o " + folder.string()).exitCode, 0);
  EXPECT_TRUE(readSession(folder).views[1].cameraToSubject.isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_EQ(cli("scan record --synthetic mannequin --turntable-calibration " + file.string() + " -o " + (testFolder() / "x").string()).exitCode, 2);
  // A calibration of another sensor and size is used, with warnings.
  t.sensorUri = "freenect://0";
  t.camera.width = 1280, t.camera.height = 1024;
  saveTurntableCalibration(file, t);
  fs::remove_all(folder);
  const CliRun other = cli("scan record --device synth://0 --turntable 2 --turntable-calibration " + file.string() + " -o " + folder.string());
  ASSERT_EQ(other.exitCode, 0) << other.err;
  EXPECT_NE(other.err.find("1280x1024"), std::string::npos) << other.err;
  EXPECT_NE(other.err.find("freenect://0"), std::string::npos) << other.err;
}

TEST(CliCalibrateTurntable, RefusesBadUsageAndTooFewBoards) {
  const fs::path folder = testFolder();
  const fs::path camera = writeCamera(folder / "camera.yml", primeSenseIntrinsics());
  writeBoardImage(folder / "floor.png", {"floor", 640, 480, std::vector<uint8_t>(640 * 480, 90)});
  const std::string image = (folder / "floor.png").string(), out = (folder / "t.yml").string();
  EXPECT_EQ(cli("calibrate turntable " + image + " --board chessboard:9x6 --square 60mm -o " + out).exitCode, 2);  // no --camera
  EXPECT_EQ(cli("calibrate turntable " + image + " --camera " + camera.string() + " --square 60mm -o " + out).exitCode, 2);  // no --board
  EXPECT_EQ(cli("calibrate turntable --camera " + camera.string() + " --board chessboard:9x6 --square 60mm -o " + out).exitCode, 2);  // no images
  const CliRun few = cli("calibrate turntable " + image + " " + image + " --camera " + camera.string() + " --board chessboard:9x6 --square 60mm -o " + out);
  EXPECT_EQ(few.exitCode, 1);
  EXPECT_NE(few.err.find("found in 0 of 2 images"), std::string::npos) << few.err;
  EXPECT_FALSE(fs::exists(out));
  const CliRun notCamera = cli("calibrate turntable " + image + " --camera " + image + " --board chessboard:9x6 --square 60mm -o " + out);
  EXPECT_EQ(notCamera.exitCode, 1);
  EXPECT_NE(notCamera.err.find("floor.png"), std::string::npos) << notCamera.err;
}

namespace {

CameraIntrinsics infraredCamera() { return {640, 480, 575.0, 575.0, 319.5, 239.5, {-0.06, 0.01, 0.0, 0.0, 0.0}}; }
CameraIntrinsics colourCamera() { return {640, 480, 525.0, 526.0, 322.0, 244.0, {0.08, -0.15, 0.001, 0.0005, 0.0}}; }

/// Depth (infrared) frame → colour frame: 25 mm along X, turned by under a degree.
Eigen::Isometry3d trueDepthToColour() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = (Eigen::AngleAxisd(sartor::testing::radians(0.6), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(sartor::testing::radians(-0.3), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  t.translation() = Eigen::Vector3d(-25.0, 0.4, 1.1);
  return t;
}

}  // namespace

TEST(CliCalibrateStereo, DepthToColourFromRenderedPairsWritesROfOpenCVsStereoSample) {
  const CalibrationBoard board{BoardKind::Chessboard, 9, 6, 25.0};
  const BoardRenderer infrared(infraredCamera(), {.samplesPerPixel = 34}), colour(colourCamera(), {.samplesPerPixel = 34});
  const auto poses = sartor::testing::calibrationPoses(board, 1.35);
  const fs::path folder = testFolder();
  std::string pairs, fewPairs;
  for (size_t i = 0; i < poses.size(); i += 3) {
    const fs::path ir = folder / ("ir" + std::to_string(i) + ".png"), rgb = folder / ("colour" + std::to_string(i) + ".png");
    writeBoardImage(ir, infrared.render(board, poses[i]));
    writeBoardImage(rgb, colour.render(board, trueDepthToColour() * poses[i]));
    pairs += " " + ir.string() + " " + rgb.string();
    if (i < 9) fewPairs += " " + ir.string() + " " + rgb.string();
  }
  writeBoardImage(folder / "blocked.png", {"blocked", 640, 480, std::vector<uint8_t>(640 * 480, 40)});
  const std::string blocked = " " + (folder / "ir0.png").string() + " " + (folder / "blocked.png").string();
  pairs += blocked, fewPairs += blocked;
  const fs::path depthFile = writeCamera(folder / "depth.yml", infraredCamera(), "synth://0");
  const fs::path colourFile = writeCamera(folder / "colour.yml", colourCamera(), "synth://0");
  const fs::path out = folder / "stereo.yml";
  const std::string cameras = " --depth-camera " + depthFile.string() + " --colour-camera " + colourFile.string();
  const CliRun r = cli("calibrate stereo --pairs" + pairs + cameras + " --board chessboard:9x6 --square 25mm -o " + out.string() + " --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  Eigen::Matrix3d rotation;
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) rotation(a, b) = j["R"][a][b].get<double>();
  }
  const double rotationError = Eigen::AngleAxisd(rotation.transpose() * trueDepthToColour().linear()).angle() * 180.0 / std::numbers::pi;
  const double translationError = (vector3(j["T"]) - trueDepthToColour().translation()).norm();
  std::printf("[cli stereo] %d pairs, rms %.4f px; rotation off by %.4f deg, translation by %.3f mm\n", j["pairs"].get<int>(), j["rms_px"].get<double>(),
              rotationError, translationError);
  EXPECT_EQ(j["pairs"].get<int>(), 9);
  EXPECT_LT(rotationError, 0.1);
  EXPECT_LT(translationError, 1.0);
  EXPECT_LT(j["rms_px"].get<double>(), 0.1);
  ASSERT_EQ(j["rejected"].size(), 1u);
  EXPECT_NE(j["rejected"][0]["reason"].get<std::string>().find("blocked.png"), std::string::npos) << j["rejected"];
  // OpenCV's stereo_calib keys, T in mm; the sensor from the depth camera's file.
  const StereoCalibration saved = loadStereoCalibration(out);
  EXPECT_TRUE(saved.firstToSecond.linear().isApprox(rotation, 1e-9));
  EXPECT_DOUBLE_EQ(saved.first.fx, infraredCamera().fx);
  EXPECT_DOUBLE_EQ(saved.second.fx, colourCamera().fx);
  EXPECT_NE(slurp(out).find("sensor_uri: \"synth://0\""), std::string::npos);

  const CliRun text = cli("calibrate stereo --pairs" + fewPairs + cameras + " --board chessboard:9x6 --square 25mm -o " + (folder / "again.yml").string());
  ASSERT_EQ(text.exitCode, 0) << text.err;
  for (const char* expected : {"X_colour = R X_depth + T", "T  (", "rms ", "rejected 1 pair:"}) {
    EXPECT_NE(text.out.find(expected), std::string::npos) << expected << "\n" << text.out;
  }
  // An odd count of images, or no intrinsics: bad usage.
  EXPECT_EQ(cli("calibrate stereo --pairs " + depthFile.string() + cameras + " --board chessboard:9x6 --square 25mm -o " + out.string()).exitCode, 2);
  EXPECT_EQ(cli("calibrate stereo --pairs" + pairs + " --board chessboard:9x6 --square 25mm -o " + out.string()).exitCode, 2);
}

TEST(CliCalibrateTurntable, AnAxisFoundWithTheColourCameraIsWrittenInTheDepthCamerasFrame) {
  // The board on the turntable seen by the sensor's colour camera, 25 mm beside its depth camera.
  const sartor::testing::TurntableBoardViews truth =
      sartor::testing::renderTurntableBoard({-40, -20, 0, 20, 40}, colourCamera(), trueDepthToColour());
  const fs::path folder = testFolder();
  std::string images;
  for (const BoardImage& image : truth.images) {
    writeBoardImage(folder / image.name, image);
    images += " " + (folder / image.name).string();
  }
  const fs::path camera = writeCamera(folder / "colour.yml", colourCamera(), "synth://0");
  StereoCalibration stereo;
  stereo.first = primeSenseIntrinsics();
  stereo.second = colourCamera();
  stereo.firstToSecond = trueDepthToColour();
  const fs::path extrinsics = folder / "depth_to_colour.yml";
  saveStereoCalibration(extrinsics, stereo);
  const fs::path out = folder / "turntable.yml";
  const std::string common = "calibrate turntable" + images + " --camera " + camera.string() + " --board chessboard:9x6 --square 60mm";
  const CliRun r = cli(common + " --depth-to-colour " + extrinsics.string() + " -o " + out.string() + " --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const Eigen::Vector3d direction = vector3(j["axis_direction"]), point = vector3(j["axis_point_mm"]);
  const double directionError = sartor::testing::angleBetweenDeg(direction, truth.direction);
  const double pointError = sartor::testing::distanceFromLine(point, truth.point, truth.direction);
  std::printf("[cli turntable, colour camera] in the depth camera's frame: direction off by %.4f deg, point %.3f mm from the true axis\n",
              directionError, pointError);
  EXPECT_LT(directionError, 0.5);
  EXPECT_LT(pointError, 3.0);
  const TurntableCalibration saved = loadTurntableCalibration(out);
  EXPECT_EQ(saved.camera.width, primeSenseIntrinsics().width);
  EXPECT_DOUBLE_EQ(saved.camera.fx, primeSenseIntrinsics().fx);  // the depth camera's, as scan record checks
  // Without the extrinsics the axis is in the colour camera's frame, about a centimetre off the depth camera's.
  const CliRun colourFrame = cli(common + " -o " + (folder / "colour_frame.yml").string() + " --json");
  ASSERT_EQ(colourFrame.exitCode, 0) << colourFrame.err;
  const Eigen::Vector3d colourPoint = vector3(nlohmann::json::parse(colourFrame.out)["axis_point_mm"]);
  EXPECT_GT(sartor::testing::distanceFromLine(colourPoint, truth.point, truth.direction), 5.0);
}
