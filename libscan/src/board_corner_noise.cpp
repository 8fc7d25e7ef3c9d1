#include "sartor/scan/board_corner_noise.hpp"

#include <cmath>
#include <random>

#include "sartor/geom/error.hpp"

namespace sartor::scan {

std::vector<BoardObservation> withCornerNoise(std::span<const BoardObservation> observations, double rmsPx, unsigned seed) {
  if (!(rmsPx >= 0.0) || !std::isfinite(rmsPx)) throw InvalidInput("corner noise must be a non-negative number of pixels, is " + std::to_string(rmsPx));
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0.0, rmsPx / std::sqrt(2.0));
  std::vector<BoardObservation> out(observations.begin(), observations.end());
  for (BoardObservation& o : out) {
    for (Eigen::Vector2d& p : o.pixels) p += Eigen::Vector2d(noise(random), noise(random));
  }
  return out;
}

}  // namespace sartor::scan
