// The technician's capture as the wizard runs it: the synthetic turntable, and a depth camera
// through OpenNI2 (the project's own synthetic driver, synth://0, stands in for one), each
// written as a session that reads back, and its live preview.
#include <gtest/gtest.h>

#include "sample_project.hpp"
#include "sartor/core/capture.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/scan/depth_frame.hpp"

using namespace sartor;

TEST(Capture, TheSyntheticTurntableWritesASessionOfEveryViewAndSensor) {
  const auto folder = test::freshFolder("capture_synthetic") / "session";
  core::CaptureOptions o;
  o.turntableSteps = 4;
  o.sensors = 2;
  std::vector<double> progress;
  const scan::CaptureSession s = core::captureSession(o, folder, geom::Progress([&](double f, std::string_view) {
                                                        progress.push_back(f);
                                                        return true;
                                                      }));
  EXPECT_EQ(s.views.size(), 8u);  // 4 turns × 2 sensors
  EXPECT_EQ(s.nFrames(), 8u);
  EXPECT_EQ(scan::readSession(folder).nFrames(), 8u);
  EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end()));
  const scan::DepthFrame preview = core::previewFrame(o);
  std::printf("synthetic preview: %dx%d, %zu returns\n", preview.depth.width, preview.depth.height, scan::nReturns(preview.depth));
  EXPECT_GT(scan::nReturns(preview.depth), 10000u);
  o.turntableSteps = 0;
  EXPECT_THROW((void)core::captureSession(o, folder.parent_path() / "none"), InvalidInput);
}

TEST(Capture, ADepthCameraThroughOpenNI2IsRecordedAndStreams) {
  const auto folder = test::freshFolder("capture_device") / "session";
  core::CaptureOptions o;
  o.device = "synth://0";
  o.turntableSteps = 3;
  int turns = 0;
  o.beforeView = [&](int, int) { ++turns; };  // the technician turns the turntable
  const scan::CaptureSession s = core::captureSession(o, folder);
  EXPECT_EQ(s.views.size(), 3u);
  EXPECT_EQ(s.nFrames(), 3u);
  EXPECT_EQ(turns, 2);
  EXPECT_EQ(s.sensor.uri, "synth://0");
  core::PreviewStream stream(o);
  std::optional<scan::DepthFrame> frame;
  for (int i = 0; i < 40 && !frame; ++i) frame = stream.next(100);
  ASSERT_TRUE(frame.has_value());
  std::printf("synth://0 through OpenNI2: %zu frames recorded, preview %dx%d with %zu returns\n", s.nFrames(), frame->depth.width, frame->depth.height,
              scan::nReturns(frame->depth));
  EXPECT_GT(scan::nReturns(frame->depth), 1000u);
  o.device = "synth://no-such-camera";
  EXPECT_ANY_THROW((void)core::captureSession(o, folder.parent_path() / "other"));
}
