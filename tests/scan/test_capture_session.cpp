// Capture sessions: a folder written as frames arrive, read back frame for frame.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "sartor/geom/error.hpp"
#include "sartor/scan/capture_session.hpp"
#include "sartor/scan/session_recording.hpp"
#include "sartor/scan/synthetic_source.hpp"
#include "synthetic_scenes.hpp"

using namespace sartor::scan;
namespace fs = std::filesystem;

namespace {

// A fresh folder under the build's test output (each test its own: CTest runs them in parallel).
fs::path freshFolder(const std::string& name) {
  const fs::path folder = fs::path(SARTOR_TEST_OUTPUT_DIR) / ("session_" + name);
  fs::remove_all(folder);
  fs::create_directories(folder.parent_path());
  return folder;
}

// A ball on a 4-step turntable, 2 frames a view, colour and infrared.
SyntheticSourceOptions turntableOptions() {
  SyntheticSourceOptions o;
  o.name = "ball";
  o.turntable = Turntable{{0.0, 1000.0, 0.0}, 4};
  o.framesPerView = 2;
  return o;
}

sartor::geom::TriangleMesh ball() { return sartor::scan::test::icosphere({0.0, 1000.0, 0.0}, 250.0, 4); }

// A still subject, looping: frames keep coming, as from a live camera.
SyntheticSourceOptions liveCamera() {
  SyntheticSourceOptions o;
  o.name = "still";
  o.loop = true;
  return o;
}

RecordingOptions twoPerView() {
  RecordingOptions options;
  options.framesPerView = 2;
  return options;
}

}  // namespace

TEST(CaptureSession, ATurntableRecordingReadsBackFrameForFrame) {
  const fs::path folder = freshFolder("turntable");
  SyntheticDepthSource source(ball(), turntableOptions());
  const auto views = turntableViews(source.options().turntable, source.options().sensorPose);
  const Recording r = recordSession(source, views, folder, twoPerView());
  ASSERT_FALSE(r.stoppedEarly) << *r.stoppedEarly;
  EXPECT_EQ(r.session.nFrames(), 8u);

  const CaptureSession s = readSession(folder);
  EXPECT_EQ(s.sensor.uri, "synth://ball");
  EXPECT_EQ(s.sensor.intrinsics.width, source.intrinsics().width);
  EXPECT_DOUBLE_EQ(s.sensor.intrinsics.fx, source.intrinsics().fx);
  ASSERT_EQ(s.views.size(), 4u);
  // The same frames again from a second source: byte for byte what the files hold.
  SyntheticDepthSource again(ball(), turntableOptions());
  again.start();
  double worstPose = 0.0;
  for (int v = 0; v < 4; ++v) {
    ASSERT_EQ(s.views[static_cast<size_t>(v)].frames.size(), 2u);
    EXPECT_NEAR(*s.views[static_cast<size_t>(v)].turntableAngleDeg, 90.0 * v, 1e-9);
    worstPose = std::max(worstPose, (s.views[static_cast<size_t>(v)].cameraToSubject.matrix() - again.cameraPoseInSubject(2 * v).matrix()).norm());
    for (int k = 0; k < 2; ++k) {
      const DepthFrame truth = *again.readFrame(std::chrono::milliseconds(100)).frame;
      const DepthFrame read = loadFrame(s, v, k);
      EXPECT_EQ(read.depth.data, truth.depth.data) << "view " << v << " frame " << k;
      EXPECT_EQ(read.colour.data, truth.colour.data);
      EXPECT_EQ(read.infrared.data, truth.infrared.data);
      EXPECT_EQ(read.index, truth.index);
      EXPECT_GT(nReturns(read.depth), 10000u);
    }
  }
  std::printf("8 frames of 4 views read back byte for byte; poses within %.1e\n", worstPose);
  EXPECT_LT(worstPose, 1e-9);
  fs::remove_all(folder);
}

TEST(CaptureSession, ASensorLostMidCaptureKeepsEveryFrameTaken) {
  const fs::path folder = freshFolder("lost");
  SyntheticSourceOptions o = turntableOptions();
  o.disconnectAfterFrames = 3;
  SyntheticDepthSource source(ball(), o);
  const Recording r = recordSession(source, turntableViews(o.turntable, o.sensorPose), folder, twoPerView());
  ASSERT_TRUE(r.stoppedEarly);
  std::printf("%s\n", r.stoppedEarly->c_str());
  EXPECT_NE(r.stoppedEarly->find("disconnected"), std::string::npos) << *r.stoppedEarly;
  EXPECT_NE(r.stoppedEarly->find("3 frames taken are kept"), std::string::npos) << *r.stoppedEarly;
  const CaptureSession s = readSession(folder);
  EXPECT_EQ(s.nFrames(), 3u);
  EXPECT_EQ(loadFrame(s, 1, 0).index, 2);
  fs::remove_all(folder);
}

TEST(CaptureSession, ASourceThatEndsEarlyStopsTheCaptureWithTheReason) {
  const fs::path folder = freshFolder("ends");
  SyntheticSourceOptions o = turntableOptions();
  o.framesPerView = 1;  // 4 frames, 8 asked for
  SyntheticDepthSource source(ball(), o);
  const Recording r = recordSession(source, turntableViews(o.turntable, o.sensorPose), folder, twoPerView());
  ASSERT_TRUE(r.stoppedEarly);
  EXPECT_NE(r.stoppedEarly->find("ended after 4 frames"), std::string::npos) << *r.stoppedEarly;
  EXPECT_EQ(readSession(folder).nFrames(), 4u);
  fs::remove_all(folder);
}

TEST(CaptureSession, BadSessionsAreRefusedNamingWhy) {
  const fs::path folder = freshFolder("bad");
  SyntheticSourceOptions o = turntableOptions();
  o.turntable.steps = 1, o.framesPerView = 1;
  SyntheticDepthSource source(ball(), o);
  (void)recordSession(source, turntableViews(o.turntable, o.sensorPose), folder);
  const auto message = [&] {
    try {
      (void)readSession(folder);
    } catch (const sartor::Error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message(), "accepted");
  // Nothing is overwritten: a second capture into the same folder is refused.
  EXPECT_THROW(SessionWriter(folder, {"synth://x", "x", source.intrinsics()}), sartor::FileError);

  const fs::path json = folder / "session.json";
  nlohmann::json good;
  std::ifstream(json) >> good;
  const auto write = [&](const nlohmann::json& j) { std::ofstream(json) << j.dump(); };

  nlohmann::json noIntrinsics = good;
  noIntrinsics.erase("intrinsics");
  write(noIntrinsics);
  EXPECT_NE(message().find("has no \"intrinsics\""), std::string::npos) << message();

  nlohmann::json badPose = good;
  badPose["views"][0]["camera_to_subject"][0] = 2.0;
  write(badPose);
  EXPECT_NE(message().find("not a rotation"), std::string::npos) << message();

  write(good);
  fs::remove(folder / good["views"][0]["frames"][0]["depth"].get<std::string>());
  EXPECT_NE(message().find("which is missing"), std::string::npos) << message();

  std::ofstream(json) << "{ not json";
  EXPECT_NE(message().find("not valid JSON"), std::string::npos) << message();
  fs::remove(json);
  EXPECT_THROW((void)readSession(folder), sartor::FileError);
  fs::remove_all(folder);
}

TEST(CaptureSession, AFrameOfAnotherSizeIsRefused) {
  const fs::path folder = freshFolder("size");
  SessionWriter writer(folder, {"synth://x", "x", primeSenseIntrinsics()});
  const int view = writer.addView({});
  DepthFrame small;
  small.intrinsics = primeSenseIntrinsics();
  small.intrinsics.width = 320, small.intrinsics.height = 240;
  small.depth = DepthImage::filled(320, 240, 1000);
  EXPECT_THROW(writer.addFrame(view, small), sartor::InvalidInput);
  EXPECT_THROW(writer.addFrame(7, small), sartor::InvalidInput);
  EXPECT_EQ(readSession(folder).nFrames(), 0u);
  fs::remove_all(folder);
}

// A camera on a turntable turned by hand: before each view after the first the capture asks
// for the turn, then drops the frames the camera queued while it turned.
TEST(CaptureSession, EachViewAfterTheFirstWaitsForTheTurnAndDropsTheFramesTakenMeanwhile) {
  const fs::path folder = freshFolder("turned");
  SyntheticDepthSource source(ball(), liveCamera());
  std::vector<SessionView> views(3);
  for (int k = 0; k < 3; ++k) views[static_cast<size_t>(k)].turntableAngleDeg = 120.0 * k;
  RecordingOptions options = twoPerView();
  options.settleFrames = 3;
  std::vector<std::pair<int, int>> asked;
  options.beforeView = [&](int view, int count) { asked.emplace_back(view, count); };
  const Recording r = recordSession(source, views, folder, options);
  ASSERT_FALSE(r.stoppedEarly) << *r.stoppedEarly;
  EXPECT_EQ(asked, (std::vector<std::pair<int, int>>{{1, 3}, {2, 3}}));
  // View v's frames follow v turns, each after 3 dropped frames: indices 0 1, 5 6, 10 11.
  const CaptureSession s = readSession(folder);
  ASSERT_EQ(s.views.size(), 3u);
  for (int v = 0; v < 3; ++v) {
    for (int k = 0; k < 2; ++k) EXPECT_EQ(loadFrame(s, v, k).index, 5 * v + k) << "view " << v << " frame " << k;
  }
  fs::remove_all(folder);
}

// No turn (the operator gave up, or the turntable failed): the capture ends with what was taken.
TEST(CaptureSession, ACancelledTurnEndsTheCaptureKeepingTheViewsTaken) {
  const fs::path folder = freshFolder("cancelled");
  SyntheticDepthSource source(ball(), liveCamera());
  RecordingOptions options = twoPerView();
  options.beforeView = [](int view, int) {
    if (view == 2) throw sartor::Cancelled();
  };
  EXPECT_THROW((void)recordSession(source, std::vector<SessionView>(4), folder, options), sartor::Cancelled);
  const CaptureSession s = readSession(folder);
  EXPECT_EQ(s.views.size(), 2u);
  EXPECT_EQ(s.nFrames(), 4u);
  options.settleFrames = -1;
  EXPECT_THROW((void)recordSession(source, std::vector<SessionView>(2), freshFolder("negative"), options), sartor::InvalidInput);
  fs::remove_all(folder);
}
