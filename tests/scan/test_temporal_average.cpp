// Temporal averaging of a still pose: the synthetic sensor's noise falls as 1/√K, and the
// share, rejection and rounding rules on hand-made pixels.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sartor/geom/error.hpp"
#include "sartor/scan/synthetic_sensor.hpp"
#include "sartor/scan/temporal_average.hpp"
#include "synthetic_scenes.hpp"

using namespace sartor;
using namespace sartor::scan;
using namespace sartor::scan::test;

namespace {

struct Residuals {
  double mean = 0, sd = 0;
  std::size_t n = 0;
};

// Residuals of depths (mm, 0 for none) against a frontal plane at depth z.
template <typename T>
Residuals residuals(const std::vector<T>& depth, double z) {
  Residuals r;
  double s = 0, s2 = 0;
  for (T d : depth) {
    if (d == 0) continue;
    const double e = static_cast<double>(d) - z;
    s += e, s2 += e * e, ++r.n;
  }
  r.mean = s / static_cast<double>(r.n);
  r.sd = std::sqrt(s2 / static_cast<double>(r.n) - r.mean * r.mean);
  return r;
}

DepthImage pixels(std::initializer_list<std::uint16_t> values) {
  DepthImage d = DepthImage::filled(static_cast<int>(values.size()), 1);
  std::copy(values.begin(), values.end(), d.data.begin());
  return d;
}

DepthFrame frameOf(const DepthImage& depth) {
  DepthFrame frame;
  frame.depth = depth;
  frame.intrinsics = {.width = depth.width, .height = depth.height, .fx = 500, .fy = 500};
  return frame;
}

}  // namespace

// Ten noisy frames of a frontal plane at 1.5 m (σ = 3.4 mm with the sensor's steps): the
// average's residuals are √10 times smaller, within 15 %.
TEST(TemporalAverage, TenNoisyFramesReduceSigmaBySqrtTen) {
  const double z = 1500.0;
  const Eigen::Isometry3d pose = lookAt({0, 1000, 3000}, {0, 1000, 0});
  const geom::TriangleMesh plane = transformed(rectangle({0, 0, z}, Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY(), 4 * z, 3 * z), pose);
  SyntheticSensorOptions options;
  options.colour = options.infrared = false;
  SyntheticSensor sensor(options);
  const RenderMesh mesh = prepareForRendering(plane);
  std::vector<DepthFrame> frames;
  std::vector<DepthImage> depths;
  for (int k = 0; k < 10; ++k) {
    frames.push_back(sensor.render(mesh, pose, k));
    depths.push_back(frames.back().depth);
  }
  const Residuals single = residuals(depths[0].data, z);
  const FloatDepthImage average = averageDepth(depths);
  const Residuals averaged = residuals(average.data, z);
  const Residuals rounded = residuals(averageFrames(frames).depth.data, z);
  const double ratio = single.sd / averaged.sd;
  std::printf("plane at 1.5 m: one frame σ %.3f mm (mean %+.3f, %zu px); average of 10 σ %.3f mm (mean %+.3f, %zu px), rounded to mm σ %.3f; "
              "σ reduced %.3f times (√10 = %.3f)\n",
              single.sd, single.mean, single.n, averaged.sd, averaged.mean, averaged.n, rounded.sd, ratio, std::sqrt(10.0));
  EXPECT_NEAR(single.sd, 3.44, 0.2);  // the model's σ(1.5 m) = 3.375 mm and its 2.25 mm steps
  EXPECT_NEAR(ratio / std::sqrt(10.0), 1.0, 0.15);
  EXPECT_LT(std::abs(averaged.mean), 0.2);
  EXPECT_EQ(averaged.n, single.n);

  // The averaged depth makes a cloud too.
  OrganisedCloudBuilder builder;
  OrganisedCloud cloud;
  builder.build(average, frames[0].intrinsics, cloud);
  EXPECT_FLOAT_EQ(cloud.point(320, 240).z(), average.at(320, 240));
}

TEST(TemporalAverage, ShareRejectionAndRoundingRules) {
  // Pixel 0 returns in 4 of 10 frames; pixel 1 is 1000 nine times and an outlier of 1100 once;
  // pixel 2 alternates 1000 and 1001.
  std::vector<DepthImage> frames;
  for (int k = 0; k < 10; ++k) {
    frames.push_back(pixels({static_cast<std::uint16_t>(k < 4 ? 900 : 0), static_cast<std::uint16_t>(k == 7 ? 1100 : 1000),
                             static_cast<std::uint16_t>(1000 + k % 2)}));
  }
  const FloatDepthImage plain = averageDepth(frames);
  EXPECT_EQ(plain.data[0], 0.0f);  // 40 % < 50 %
  EXPECT_FLOAT_EQ(plain.data[1], 1010.0f);
  EXPECT_FLOAT_EQ(plain.data[2], 1000.5f);
  TemporalAverageOptions options;
  options.minReturnShare = 0.4;
  options.rejectSigmas = 2.0;  // the outlier is 3 σ off: left out
  const FloatDepthImage robust = averageDepth(frames, options);
  EXPECT_FLOAT_EQ(robust.data[0], 900.0f);
  EXPECT_FLOAT_EQ(robust.data[1], 1000.0f);
  std::vector<DepthFrame> depthFrames;
  for (const auto& f : frames) depthFrames.push_back(frameOf(f));
  EXPECT_EQ(averageFrames(depthFrames).depth.data[2], 1001);  // 1000.5 rounds up
}

TEST(TemporalAverage, BadInputsGetClearErrors) {
  EXPECT_THROW((void)averageDepth(std::vector<DepthImage>{}), InvalidInput);
  EXPECT_THROW((void)averageFrames(std::vector<DepthFrame>{}), InvalidInput);
  const std::vector<DepthImage> mixed{DepthImage::filled(4, 3, 1000), DepthImage::filled(4, 3, 1000), DepthImage::filled(3, 4, 1000)};
  try {
    (void)averageDepth(mixed);
    ADD_FAILURE() << "frames of different sizes were averaged";
  } catch (const InvalidInput& e) {
    std::printf("mismatched sizes: %s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("frame 2"), std::string::npos);
  }
  TemporalAverageOptions none;
  none.minReturnShare = 0.0;
  EXPECT_THROW((void)averageDepth(std::vector<DepthImage>{DepthImage::filled(2, 2, 1)}, none), InvalidInput);
  DepthFrame a = frameOf(DepthImage::filled(2, 2, 1000));
  DepthFrame b = a;
  b.intrinsics.fx = 510;
  EXPECT_THROW((void)averageFrames(std::vector<DepthFrame>{a, b}), InvalidInput);
}
