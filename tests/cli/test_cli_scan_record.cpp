// sartor-cli scan record: a session folder from the synthetic sensor, read back by libscan.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "sartor/scan/capture_session.hpp"

using sartor::testing::cli;
using sartor::testing::testFolder;

TEST(CliScanRecord, TheMannequinOnATurntableIsCapturedIntoASession) {
  const auto folder = testFolder() / "session";
  std::filesystem::remove_all(folder);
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
  EXPECT_NE(none.err.find("--device URI or --synthetic MESH"), std::string::npos) << none.err;
  const auto absent = cli("scan record --device nosuch://0 -o " + (testFolder() / "absent").string());
  EXPECT_EQ(absent.exitCode, 1);
  EXPECT_NE(absent.err.find("could not be opened"), std::string::npos) << absent.err;
  const auto missing = cli("scan record --synthetic /nonexistent/body.obj -o " + (testFolder() / "missing").string());
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_NE(missing.err.find("body.obj"), std::string::npos) << missing.err;
}

TEST(CliScanRecord, AnOpenNIDeviceIsRecordedFrameByFrameWithAnOniBeside) {
  // The synthetic sensor's OpenNI2 driver stands in for a camera.
  const auto folder = testFolder() / "device";
  std::filesystem::remove_all(folder);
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
