// The bilateral smoothing of a depth frame: a wall's noise averaged out, a step between two
// walls kept sharp, pixels without a return left without.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "sartor/geom/error.hpp"
#include "sartor/scan/depth_smoothing.hpp"

using namespace sartor;
using namespace sartor::scan;

namespace {

// A frame of two walls, 1500 mm away on the left half and 1800 mm on the right, each pixel with
// Gaussian noise σ 3 mm (the sensor's at 1.4 m), and a hole of no returns in the middle.
DepthFrame twoWalls() {
  DepthFrame f;
  f.intrinsics.width = 160, f.intrinsics.height = 120;
  f.intrinsics.fx = f.intrinsics.fy = 140.0, f.intrinsics.cx = 79.5, f.intrinsics.cy = 59.5;
  f.depth.width = 160, f.depth.height = 120;
  f.depth.data.assign(160 * 120, 0);
  std::mt19937 random(5);
  std::normal_distribution<double> noise(0.0, 3.0);
  for (int v = 0; v < 120; ++v) {
    for (int u = 0; u < 160; ++u) {
      if (std::abs(u - 40) < 5 && std::abs(v - 60) < 5) continue;  // the hole
      f.depth.at(u, v) = static_cast<std::uint16_t>(std::lround((u < 80 ? 1500.0 : 1800.0) + noise(random)));
    }
  }
  return f;
}

// The RMS of the depth's difference from the wall it belongs to, over the pixels at least
// `margin` pixels from the step and the image's edges, with a return.
double rmsOffTheWalls(const DepthFrame& f, int margin) {
  double sum = 0.0;
  int n = 0;
  for (int v = margin; v < 120 - margin; ++v) {
    for (int u = margin; u < 160 - margin; ++u) {
      if (std::abs(u - 80) < margin || f.depth.at(u, v) == 0) continue;
      const double d = f.depth.at(u, v) - (u < 80 ? 1500.0 : 1800.0);
      sum += d * d, ++n;
    }
  }
  return std::sqrt(sum / n);
}

}  // namespace

TEST(DepthSmoothing, AveragesAWallsNoiseAndKeepsItsSteps) {
  const DepthFrame raw = twoWalls();
  const DepthFrame smooth = smoothDepth(raw, 9.0, 3);
  const double before = rmsOffTheWalls(raw, 4), after = rmsOffTheWalls(smooth, 4);
  // Every pixel at the step stays on its own wall: within 4σ of it, not between the two.
  double worstAtStep = 0.0;
  for (int v = 0; v < 120; ++v) {
    for (int u = 76; u < 84; ++u) worstAtStep = std::max(worstAtStep, std::abs(smooth.depth.at(u, v) - (u < 80 ? 1500.0 : 1800.0)));
  }
  std::printf("noise off the walls: %.2f mm raw, %.2f mm smoothed; at the step at most %.1f mm off its wall\n", before, after, worstAtStep);
  EXPECT_NEAR(before, 3.0, 0.2);
  EXPECT_LT(after, 0.4 * before);  // about 7 px of weight: σ / √(effective count)
  EXPECT_LT(worstAtStep, 12.0);
  // No return stays none, and a return stays one.
  for (std::size_t i = 0; i < raw.depth.data.size(); ++i) EXPECT_EQ(raw.depth.data[i] == 0, smooth.depth.data[i] == 0) << i;
  EXPECT_THROW((void)smoothDepth(raw, 0.0), InvalidInput);
  EXPECT_THROW((void)smoothDepth(raw, 9.0, 0), InvalidInput);
  DepthFrame broken = raw;
  broken.depth.data.pop_back();
  EXPECT_THROW((void)smoothDepth(broken, 9.0), InvalidInput);
}
