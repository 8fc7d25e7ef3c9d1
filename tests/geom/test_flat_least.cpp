// leastOfFlatProfile against profiles whose least is known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "flat_least.hpp"

using sartor::geom::leastOfFlatProfile;

namespace {

std::vector<double> levels(double from, double to, double step) {
  std::vector<double> ys;
  for (double y = from; y <= to + 1e-9; y += step) ys.push_back(y);
  return ys;
}

}  // namespace

// A parabola's vertex between samples is found exactly, from a start off it.
TEST(FlatLeast, AParabolasVertexBetweenSamples) {
  const std::vector<double> ys = levels(900.0, 1100.0, 5.0);
  const double vertex = 1012.3;
  const auto girth = [&](size_t i) { return 850.0 + 0.004 * (ys[i] - vertex) * (ys[i] - vertex); };
  const double found = leastOfFlatProfile(ys, girth, 1005.0, 35.0);
  std::printf("vertex %.3f found %.3f (error %+.4f mm)\n", vertex, found, found - vertex);
  EXPECT_NEAR(found, vertex, 1e-6);
}

// A flat least with a slowly varying ripple (a scan's rows of noisy vertices, here 0.6 mm of
// girth with a 30 mm period): the least sample wanders, the fitted least stays near the
// ripple-free vertex, much nearer than the least sample.
TEST(FlatLeast, ARippleOnAFlatLeastMovesItLittle) {
  const std::vector<double> ys = levels(900.0, 1100.0, 5.0);
  const double vertex = 1000.0;
  double worstFit = 0.0, worstSample = 0.0;
  for (double phase = 0.0; phase < 6.28; phase += 0.5) {
    const auto girth = [&](size_t i) {
      const double u = ys[i] - vertex;
      return 850.0 + 0.002 * u * u + 0.6 * std::sin(2.0 * M_PI * ys[i] / 30.0 + phase);
    };
    size_t least = 0;
    for (size_t i = 1; i < ys.size(); ++i) least = girth(i) < girth(least) ? i : least;
    worstSample = std::max(worstSample, std::abs(ys[least] - vertex));
    worstFit = std::max(worstFit, std::abs(leastOfFlatProfile(ys, girth, ys[least], 35.0) - vertex));
  }
  std::printf("least sample up to %.1f mm off, fitted least up to %.2f mm off\n", worstSample, worstFit);
  EXPECT_LT(worstFit, 2.0);
  EXPECT_LT(worstFit, 0.5 * worstSample);
}

// Where the profile does not reach far enough on both sides, or only falls, the start stays.
TEST(FlatLeast, WithoutAMinimumTheStartStays) {
  const std::vector<double> ys = levels(900.0, 1100.0, 5.0);
  const auto falling = [&](size_t i) { return 1000.0 - ys[i]; };
  EXPECT_DOUBLE_EQ(leastOfFlatProfile(ys, falling, 1000.0, 35.0), 1000.0);
  const auto bowl = [&](size_t i) { return (ys[i] - 905.0) * (ys[i] - 905.0); };
  EXPECT_DOUBLE_EQ(leastOfFlatProfile(ys, bowl, 902.0, 35.0), 902.0);
}
