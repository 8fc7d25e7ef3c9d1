// The whole OpenNI2 path without hardware: the synthetic sensor's driver (synth://0) found in
// the build tree's private driver folder, its modes, streams and frames (the very frames
// SyntheticSensor renders), .oni recording and playback through OpenNI2's own recorder and file
// device, a real Kinect recording, and the faults: a URI that is not there, a truncated or
// corrupt .oni, a device that disappears mid-stream.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include "sartor/geom/mesh_io.hpp"
#include "sartor/scan/device_error.hpp"
#include "sartor/scan/openni_runtime.hpp"
#include "sartor/scan/openni_source.hpp"
#include "sartor/scan/synthetic_scene.hpp"
#include "sartor/scan/synthetic_source.hpp"
#include "synthetic_scenes.hpp"

namespace fs = std::filesystem;
using namespace sartor::scan;
using namespace std::chrono_literals;

namespace {

const fs::path kSharedData(SARTOR_SHARED_DATA_DIR);

fs::path outputFolder() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(SARTOR_TEST_OUTPUT_DIR) / (std::string(info->test_suite_name()) + "." + info->name());
  fs::create_directories(dir);
  return dir;
}

/// The frames the driver delivers, rendered here by a SyntheticSensor of the same scene: frame
/// k from the turntable pose of view k, with noise of the scene's seed and frame k.
class Expected {
 public:
  Expected() : scene_(syntheticSceneFromEnvironment()), options_(scene_.sourceOptions()), sensor_(options_.sensor) {}
  DepthFrame frame(std::int64_t k) {
    const int view = static_cast<int>((k / options_.framesPerView) % options_.turntable.steps);
    const auto timestamp = static_cast<std::int64_t>(std::llround(1e6 * static_cast<double>(k) / 30.0));
    return sensor_.render(subject(), options_.turntable.cameraPoseInSubject(view, options_.sensorPose), k, timestamp);
  }

 private:
  /// The scene's subject, built or read once per process (the standard woman takes a second).
  const RenderMesh& subject() const {
    static std::map<std::string, RenderMesh> subjects;
    auto it = subjects.find(scene_.mesh.string());
    if (it == subjects.end()) it = subjects.emplace(scene_.mesh.string(), prepareForRendering(scene_.loadSubject())).first;
    return it->second;
  }
  SyntheticScene scene_;
  SyntheticSourceOptions options_;
  SyntheticSensor sensor_;
};

std::vector<DepthFrame> readFrames(OpenNISource& source, int n) {
  std::vector<DepthFrame> frames;
  while (static_cast<int>(frames.size()) < n) {
    FrameRead r = source.readFrame(2000ms);
    if (r.status == FrameRead::Status::End) break;
    if (!r.hasFrame()) {
      ADD_FAILURE() << "no frame within 2 s after " << frames.size();
      break;
    }
    frames.push_back(std::move(*r.frame));
  }
  return frames;
}

/// A file of a scene for the driver, named by $SARTOR_SYNTH_SCENE while alive.
class SceneFile {
 public:
  explicit SceneFile(const std::string& text) : path_(outputFolder() / "scene.txt") {
    std::ofstream(path_) << text;
    ::setenv(kSyntheticSceneVariable, path_.c_str(), 1);
  }
  ~SceneFile() { ::unsetenv(kSyntheticSceneVariable); }
  SceneFile(const SceneFile&) = delete;
  SceneFile& operator=(const SceneFile&) = delete;

 private:
  fs::path path_;
};

}  // namespace

TEST(OpenNISynthetic, TheDriverIsLoadedFromTheBuildTreeAndListedOnlyOnRequest) {
  const OpenNIRuntime runtime;
  EXPECT_TRUE(fs::exists(OpenNIRuntime::driverFolder() / "libSartorSynth.so.0")) << OpenNIRuntime::driverFolder();
  const std::vector<DeviceInfo> all = runtime.enumerateDevices(true);
  const auto synth = std::find_if(all.begin(), all.end(), [](const DeviceInfo& d) { return d.uri == "synth://0"; });
  ASSERT_NE(synth, all.end()) << "the synthetic driver is not loaded from " << OpenNIRuntime::driverFolder();
  EXPECT_EQ(synth->vendor, "Sartor");
  EXPECT_EQ(synth->name, "Synthetic structured-light sensor");
  const std::vector<DeviceInfo> real = runtime.enumerateDevices();
  EXPECT_EQ(real.size() + 1, all.size());
  for (const DeviceInfo& d : real) EXPECT_FALSE(isSyntheticUri(d.uri)) << d.uri;
  std::printf("%zu real device(s) connected\n", real.size());
}

TEST(OpenNISynthetic, OffersItsModesRegistrationSyncAndFieldOfView) {
  OpenNISource source("synth://0");
  EXPECT_EQ(source.info().uri, "synth://0");
  EXPECT_EQ(source.name(), "Sartor Synthetic structured-light sensor");
  using F = VideoMode::Format;
  EXPECT_EQ(source.depthModes(), (std::vector<VideoMode>{{F::Depth1mm, 640, 480, 30}, {F::Depth1mm, 320, 240, 30}}));
  EXPECT_EQ(source.colourModes(), (std::vector<VideoMode>{{F::Rgb888, 640, 480, 30}}));
  EXPECT_EQ(source.depthMode(), (VideoMode{F::Depth1mm, 640, 480, 30}));
  ASSERT_TRUE(source.colourMode());
  EXPECT_EQ(*source.colourMode(), (VideoMode{F::Rgb888, 640, 480, 30}));
  EXPECT_TRUE(source.isRegistered());
  EXPECT_TRUE(source.isFrameSynced());
  EXPECT_FALSE(source.isPlayback());
  // The intrinsics come back through OpenNI2's float fields of view.
  const CameraIntrinsics k = source.intrinsics(), p = primeSenseIntrinsics();
  EXPECT_EQ(k.width, 640);
  EXPECT_EQ(k.height, 480);
  EXPECT_NEAR(k.fx, p.fx, 1e-3);
  EXPECT_NEAR(k.fy, p.fy, 1e-3);
  EXPECT_DOUBLE_EQ(k.cx, p.cx);
  EXPECT_DOUBLE_EQ(k.cy, p.cy);
  EXPECT_THROW((void)source.nFrames(), DeviceError);  // a live device is not a recording
  EXPECT_THROW((void)source.readFrame(10ms), DeviceError);  // not started

  OpenNISourceOptions depthOnly;
  depthOnly.colour = false;
  OpenNISource alone("synth://0", depthOnly);
  EXPECT_FALSE(alone.colourMode());
  alone.start();
  const std::vector<DepthFrame> frames = readFrames(alone, 2);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_FALSE(frames[0].hasColour());
  EXPECT_EQ(frames[0].depth.width, 640);
}

TEST(OpenNISynthetic, ItsFramesAreTheSyntheticSensorsByteForByte) {
  OpenNISource source("synth://0");
  Expected expected;
  source.start();
  const std::vector<DepthFrame> frames = readFrames(source, 6);
  source.stop();
  ASSERT_EQ(frames.size(), 6u);
  for (const DepthFrame& f : frames) {
    const DepthFrame e = expected.frame(f.index);
    EXPECT_EQ(f.depth.width, 640);
    EXPECT_EQ(f.depth.height, 480);
    EXPECT_TRUE(f.depth.data == e.depth.data) << "depth of frame " << f.index;
    ASSERT_TRUE(f.hasColour()) << "frame " << f.index;
    EXPECT_TRUE(f.colour.data == e.colour.data) << "colour of frame " << f.index;
    EXPECT_TRUE(f.registered);
    EXPECT_EQ(f.timestampUs, e.timestampUs);
    EXPECT_GT(nReturns(f.depth), 20000u);  // the body, about 1.5 m away
  }
  EXPECT_EQ(frames.front().index, 0);
}

TEST(OpenNISynthetic, DeliversTheSmallDepthMode) {
  OpenNISourceOptions options;
  options.depthMode = VideoMode{VideoMode::Format::Depth1mm, 320, 240, 30};
  OpenNISource source("synth://0", options);
  EXPECT_EQ(source.intrinsics().width, 320);
  EXPECT_NEAR(source.intrinsics().fx, primeSenseIntrinsics().fx / 2, 1e-3);
  source.start();
  const std::vector<DepthFrame> frames = readFrames(source, 2);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].depth.width, 320);
  EXPECT_EQ(frames[0].depth.height, 240);
  EXPECT_GT(nReturns(frames[0].depth), 5000u);
  if (frames[0].hasColour()) {
    EXPECT_FALSE(frames[0].registered);  // 640×480 colour beside 320×240 depth
  }

  OpenNISourceOptions bad;
  bad.depthMode = VideoMode{VideoMode::Format::Depth1mm, 1280, 1024, 30};
  try {
    OpenNISource refused("synth://0", bad);
    FAIL() << "a mode the device lacks was accepted";
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("1280×1024"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("320×240"), std::string::npos) << e.what();  // lists the ones it has
  }
}

TEST(OpenNISynthetic, AUriThatIsNotThereGivesOpenNIsReason) {
  try {
    OpenNISource source("synth://7");
    FAIL() << "synth://7 was opened";
  } catch (const DeviceError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'synth://7' could not be opened"), std::string::npos) << what;
    EXPECT_NE(what.find("Couldn't open device"), std::string::npos) << what;  // OpenNI2's own words
  }
  EXPECT_THROW(OpenNISource("/nonexistent/take.oni"), DeviceError);
}

TEST(OpenNISynthetic, TheDeviceDisappearingMidStreamIsADeviceErrorAfterTheFramesRead) {
  const SceneFile scene("disconnect_after_frames = 5\n");
  OpenNISource source("synth://0");
  source.start();
  std::vector<DepthFrame> kept;
  try {
    for (int i = 0; i < 100; ++i) {
      FrameRead r = source.readFrame(500ms);
      if (r.hasFrame()) kept.push_back(std::move(*r.frame));
    }
    FAIL() << "the disconnection was not noticed";
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("'synth://0' was disconnected after"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(source.isRunning());
  EXPECT_GE(kept.size(), 3u);
  EXPECT_LE(kept.size(), 5u);
  for (const DepthFrame& f : kept) EXPECT_GT(nReturns(f.depth), 20000u);
  EXPECT_THROW(source.start(), DeviceError);
}

TEST(OpenNISynthetic, ADeviceThatStopsGivingFramesIsTakenForLostAfterFiveSeconds) {
  const SceneFile scene("freeze_after_frames = 3\n");
  OpenNISource source("synth://0");
  source.start();
  int frames = 0, timeouts = 0;
  const auto began = std::chrono::steady_clock::now();
  try {
    for (int i = 0; i < 100; ++i) {
      const FrameRead r = source.readFrame(500ms);
      (r.hasFrame() ? frames : timeouts) += 1;
    }
    FAIL() << "the silent device was not taken for lost";
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("gave no frame for 5 s after 3 frames"), std::string::npos) << e.what();
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  EXPECT_EQ(frames, 3);
  EXPECT_GE(timeouts, 8);  // timeouts first, as for any slow frame
  EXPECT_GT(seconds, 5.0);
  EXPECT_LT(seconds, 7.0);
  EXPECT_FALSE(source.isRunning());
}

TEST(OpenNISynthetic, RendersTheSceneItsFileNamesATurningSphere) {
  // A sphere 300 mm across beside the turntable axis, 4 steps per turn, one frame per view:
  // frame k shows view k mod 4, the sphere on the sensor's right, then at its back, left, front.
  const fs::path mesh = outputFolder() / "sphere.ply";
  sartor::geom::writeMesh(mesh, sartor::scan::test::icosphere({250.0, 1000.0, 0.0}, 150.0, 3));
  const SceneFile scene("mesh = " + mesh.string() + "\nturntable_steps = 4\nseed = 7\n");
  OpenNISource source("synth://0");
  Expected expected;
  source.start();
  const std::vector<DepthFrame> frames = readFrames(source, 6);
  ASSERT_EQ(frames.size(), 6u);
  for (const DepthFrame& f : frames) {
    const DepthFrame e = expected.frame(f.index);
    EXPECT_TRUE(f.depth.data == e.depth.data) << "depth of frame " << f.index;
    EXPECT_TRUE(f.colour.data == e.colour.data) << "colour of frame " << f.index;
  }
  // The views differ: the sphere moves around the axis.
  EXPECT_FALSE(expected.frame(0).depth.data == expected.frame(1).depth.data);
  EXPECT_GT(nReturns(expected.frame(0).depth), 1000u);
}

TEST(OpenNISynthetic, ABadSceneFileIsTheReasonItDoesNotOpen) {
  const SceneFile scene("turntable_steps = none\n");
  try {
    OpenNISource source("synth://0");
    FAIL() << "synth://0 opened with a bad scene";
  } catch (const DeviceError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("cannot show its scene"), std::string::npos) << what;
    EXPECT_NE(what.find("scene.txt:1 turntable_steps: 'none'"), std::string::npos) << what;
  }
}

TEST(OniRecording, RecordedFromTheSyntheticDriverPlaysBackFrameIdentical) {
  const fs::path oni = outputFolder() / "synthetic.oni";
  fs::remove(oni);
  {
    OpenNISource live("synth://0");
    live.startRecording(oni);
    EXPECT_TRUE(live.isRecording());
    live.start();
    (void)readFrames(live, 12);
    live.stopRecording();
    live.stop();
  }
  ASSERT_TRUE(fs::exists(oni));
  std::printf("%s: %ju bytes\n", oni.c_str(), static_cast<std::uintmax_t>(fs::file_size(oni)));

  OpenNISource played(oni.string());
  EXPECT_TRUE(played.isPlayback());
  const std::int64_t n = played.nFrames();
  EXPECT_GE(n, 10);
  EXPECT_EQ(played.depthMode().width, 640);
  EXPECT_EQ(played.depthMode().height, 480);
  EXPECT_NEAR(played.intrinsics().fx, primeSenseIntrinsics().fx, 1e-3);
  played.start();
  const std::vector<DepthFrame> frames = readFrames(played, 1000);
  ASSERT_EQ(static_cast<std::int64_t>(frames.size()), n);
  EXPECT_EQ(played.readFrame(100ms).status, FrameRead::Status::End);
  // The recorder starts with the first frame the driver delivered after it: frame 0 or 1.
  Expected expected;
  std::int64_t k0 = -1;
  for (std::int64_t k = 0; k < 4 && k0 < 0; ++k) {
    if (expected.frame(k).depth.data == frames[0].depth.data) k0 = k;
  }
  ASSERT_GE(k0, 0) << "the first played frame is none of the driver's first four";
  for (std::size_t j = 0; j < frames.size(); ++j) {
    const DepthFrame e = expected.frame(k0 + static_cast<std::int64_t>(j));
    EXPECT_EQ(frames[j].index, static_cast<std::int64_t>(j));
    EXPECT_TRUE(frames[j].depth.data == e.depth.data) << "depth of played frame " << j;
    ASSERT_TRUE(frames[j].hasColour()) << "played frame " << j;
    EXPECT_TRUE(frames[j].colour.data == e.colour.data) << "colour of played frame " << j;
  }
  std::printf("%jd frames recorded from driver frame %jd, all identical on playback\n", static_cast<std::intmax_t>(n),
              static_cast<std::intmax_t>(k0));

  // Seek, then loop.
  played.seek(3);
  FrameRead third = played.readFrame(1000ms);
  ASSERT_TRUE(third.hasFrame());
  EXPECT_EQ(third.frame->index, 3);
  EXPECT_TRUE(third.frame->depth.data == frames[3].depth.data);
  EXPECT_THROW(played.seek(n), DeviceError);
  played.setLoop(true);
  played.seek(n - 1);
  const std::vector<DepthFrame> wrapped = readFrames(played, 2);
  ASSERT_EQ(wrapped.size(), 2u);
  EXPECT_EQ(wrapped[0].index, n - 1);
  EXPECT_EQ(wrapped[1].index, 0);
  EXPECT_TRUE(wrapped[1].depth.data == frames[0].depth.data);

  // In real time: the 12 frames take their recorded 11 frame periods (367 ms); OpenNI2's
  // player may drop the last one as it starts its next pass.
  played.setLoop(false);
  played.setSpeed(1.0);
  played.seek(0);
  const auto began = std::chrono::steady_clock::now();
  const std::vector<DepthFrame> realTime = readFrames(played, 1000);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  EXPECT_GE(static_cast<std::int64_t>(realTime.size()), n - 1);
  EXPECT_GT(seconds, 0.8 * static_cast<double>(n - 2) / 30.0);
  EXPECT_LT(seconds, 3.0 * static_cast<double>(n) / 30.0 + 0.5);
  std::printf("real-time playback of %zu frames: %.3f s\n", realTime.size(), seconds);
  played.stop();

  // Truncated copies, and a file that is no recording at all: clear errors, no crash. Cut to
  // a fifth, OpenNI2's player refuses the file; cut in half, it still plays the depth frames
  // it has (the colour of the last ones is lost), each the recorded one.
  const fs::path cut = outputFolder() / "truncated.oni";
  fs::copy_file(oni, cut, fs::copy_options::overwrite_existing);
  fs::resize_file(cut, fs::file_size(oni) / 5);
  try {
    OpenNISource broken(cut.string());
    FAIL() << "a recording cut to a fifth opened";
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find(cut.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("truncated or corrupt"), std::string::npos) << e.what();
    std::printf("cut to a fifth: %s\n", e.what());
  }
  fs::copy_file(oni, cut, fs::copy_options::overwrite_existing);
  fs::resize_file(cut, fs::file_size(oni) / 2);
  try {
    OpenNISource half(cut.string());
    half.start();
    const std::vector<DepthFrame> some = readFrames(half, 1000);
    std::size_t withColour = 0;
    for (const DepthFrame& f : some) {
      ASSERT_LT(static_cast<std::size_t>(f.index), frames.size());
      EXPECT_TRUE(f.depth.data == frames[static_cast<std::size_t>(f.index)].depth.data) << "frame " << f.index;
      withColour += f.hasColour() ? 1 : 0;
    }
    std::printf("cut in half: %zu depth frames, %zu with colour\n", some.size(), withColour);
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find(cut.string()), std::string::npos) << e.what();
    std::printf("cut in half: %s\n", e.what());
  }
  const fs::path garbage = outputFolder() / "garbage.oni";
  std::ofstream(garbage) << std::string(4096, 'x');
  try {
    OpenNISource broken(garbage.string());
    FAIL() << "a file of garbage opened as a recording";
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find(garbage.string()), std::string::npos) << e.what();
  }
}

TEST(OniRecording, ARealKinectRecordingPlaysBackWithItsFrameCountAndResolution) {
  const fs::path oni = kSharedData / "openni-oni-3dj" / "test.oni";
  if (!fs::exists(oni)) GTEST_SKIP() << oni << " is absent: the shared public data is not here";
  OpenNISource played(oni.string());
  const std::int64_t n = played.nFrames();
  std::printf("%s: %jd depth frames, depth %s, colour %s\n", oni.c_str(), static_cast<std::intmax_t>(n), toString(played.depthMode()).c_str(),
              played.colourMode() ? toString(*played.colourMode()).c_str() : "none");
  EXPECT_EQ(played.depthMode().width, 640);
  EXPECT_EQ(played.depthMode().height, 480);
  // The Kinect's fields of view, recorded as the OpenNI 1 xnFOV property: fx 575.8 px, the
  // focal length OpenNI has always reported for a Kinect's depth camera.
  const CameraIntrinsics k = played.intrinsics();
  std::printf("intrinsics from the recorded fields of view: fx %.2f fy %.2f cx %.1f cy %.1f\n", k.fx, k.fy, k.cx, k.cy);
  EXPECT_NEAR(k.fx, 575.8, 0.1);
  EXPECT_NEAR(k.fy, 575.8, 0.1);
  played.start();
  const std::vector<DepthFrame> frames = readFrames(played, 1000);
  EXPECT_EQ(static_cast<std::int64_t>(frames.size()), n);
  std::size_t withColour = 0;
  for (const DepthFrame& f : frames) {
    EXPECT_EQ(f.depth.width, 640);
    EXPECT_EQ(f.depth.height, 480);
    EXPECT_GT(nReturns(f.depth), 1000u) << "frame " << f.index;
    withColour += f.hasColour() ? 1 : 0;
  }
  std::printf("%zu frames read, %zu with their colour\n", frames.size(), withColour);
  EXPECT_EQ(played.readFrame(100ms).status, FrameRead::Status::End);
}
