// 16-bit depth images: the TUM RGB-D frame read at its scale of 5000 to the metre, a lossless
// round trip through PNG, and the errors for files that are not depth images.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>

#include "sartor/geom/error.hpp"
#include "sartor/scan/depth_image_io.hpp"

using namespace sartor;
using namespace sartor::scan;

namespace {

const std::filesystem::path kTum = std::filesystem::path(SARTOR_SHARED_DATA_DIR) / "tum-rgbd-sample" / "TUM_depth.png";
const std::filesystem::path kOutput = std::filesystem::path(SARTOR_TEST_OUTPUT_DIR) / "depth_image_io";

std::filesystem::path output(const std::string& name) {
  std::filesystem::create_directories(kOutput);
  return kOutput / name;
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// TUM's depth PNGs hold 5000 units to the metre: read in millimetres, each pixel is its raw value
// divided by 5, rounded. The published figures of the sample (PROVENANCE.md): 80.8 % valid,
// maximum 46655 (9331 mm), median 12075 (2415 mm).
TEST(DepthImageIo, TumPngIsReadAtItsScale) {
  if (!std::filesystem::exists(kTum)) GTEST_SKIP() << "no TUM RGB-D sample at " << kTum;
  const DepthImage depth = readDepthImage(kTum, 5000.0);
  const cv::Mat raw = cv::imread(kTum.string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(raw.type(), CV_16UC1);
  ASSERT_EQ(depth.width, 640);
  ASSERT_EQ(depth.height, 480);
  std::size_t wrong = 0, valid = 0;
  std::vector<std::uint16_t> values;
  for (int v = 0; v < raw.rows; ++v) {
    for (int u = 0; u < raw.cols; ++u) {
      const int r = raw.at<std::uint16_t>(v, u);
      wrong += depth.at(u, v) != (2 * r + 5) / 10;  // r / 5 rounded, halves up
      if (depth.at(u, v) != 0) {
        ++valid;
        values.push_back(depth.at(u, v));
      }
    }
  }
  std::sort(values.begin(), values.end());
  const double share = static_cast<double>(valid) / static_cast<double>(depth.nPixels());
  std::printf("TUM depth: %zu valid pixels (%.2f %%), median %u mm, max %u mm; at (320, 240) raw %u -> %u mm; %zu pixels off raw/5\n", valid,
              100.0 * share, values[values.size() / 2], values.back(), raw.at<std::uint16_t>(240, 320), depth.at(320, 240), wrong);
  EXPECT_EQ(wrong, 0u);
  EXPECT_NEAR(share, 0.808, 0.0006);
  EXPECT_EQ(values.back(), 9331);
  EXPECT_NEAR(values[values.size() / 2], 2415, 1);
  // At the default scale the raw values are taken as millimetres.
  EXPECT_EQ(readDepthImage(kTum).at(320, 240), raw.at<std::uint16_t>(240, 320));
}

TEST(DepthImageIo, PngRoundTripIsLossless) {
  DepthImage depth = DepthImage::filled(97, 61);
  std::mt19937 rng(7);
  for (auto& d : depth.data) d = static_cast<std::uint16_t>(rng() % 65536);
  depth.data[0] = 0;
  depth.data[1] = 65535;
  const auto file = output("round_trip.png");
  writeDepthPng(file, depth);
  const DepthImage back = readDepthImage(file);
  EXPECT_EQ(back.width, depth.width);
  EXPECT_EQ(back.height, depth.height);
  EXPECT_TRUE(back.data == depth.data);
  EXPECT_FALSE(std::filesystem::exists(file.string() + ".partial"));
}

TEST(DepthImageIo, BadFilesGetClearErrors) {
  const auto missing = output("missing.png");
  std::filesystem::remove(missing);
  EXPECT_THROW((void)readDepthImage(missing), FileError);

  const auto colour = output("colour.png");
  cv::imwrite(colour.string(), cv::Mat(4, 5, CV_8UC3, cv::Scalar(10, 20, 30)));
  const std::string message = messageOf([&] { (void)readDepthImage(colour); });
  std::printf("an 8-bit colour PNG: %s\n", message.c_str());
  EXPECT_NE(message.find("8-bit"), std::string::npos);
  EXPECT_NE(message.find("colour.png"), std::string::npos);

  const auto text = output("not_an_image.png");
  std::ofstream(text) << "not a png";
  EXPECT_THROW((void)readDepthImage(text), FileError);

  // 60000 units at 500 to the metre would be 120 m: beyond a uint16 of millimetres.
  DepthImage far = DepthImage::filled(3, 2, 100);
  far.at(2, 1) = 60000;
  const auto farFile = output("far.png");
  writeDepthPng(farFile, far);
  const std::string overflow = messageOf([&] { (void)readDepthImage(farFile, 500.0); });
  std::printf("overflow: %s\n", overflow.c_str());
  EXPECT_NE(overflow.find("(2, 1)"), std::string::npos);
  EXPECT_THROW((void)readDepthImage(farFile, 0.0), InvalidInput);
  EXPECT_THROW(writeDepthPng(output("empty.png"), DepthImage{}), InvalidInput);
  EXPECT_THROW(writeDepthPng(output("no_such_folder") / "x.png", far), FileError);
}
