#include "sartor/scan/temporal_average.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "sartor/geom/error.hpp"

namespace sartor::scan {
namespace {

void checkInputs(std::span<const DepthImage> frames, const TemporalAverageOptions& options) {
  if (frames.empty()) throw InvalidInput("temporal average: no frame to average");
  if (!(options.minReturnShare > 0.0 && options.minReturnShare <= 1.0)) {
    throw InvalidInput("temporal average: minReturnShare is " + std::to_string(options.minReturnShare) + ", expected in (0, 1]");
  }
  if (!(options.rejectSigmas >= 0.0)) {
    throw InvalidInput("temporal average: rejectSigmas is " + std::to_string(options.rejectSigmas) + ", expected ≥ 0");
  }
  const DepthImage& first = frames.front();
  if (first.empty()) throw InvalidInput("temporal average: frame 0 has an empty depth image");
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const DepthImage& f = frames[k];
    if (f.width != first.width || f.height != first.height || f.data.size() != first.data.size() || f.data.size() != f.nPixels()) {
      throw InvalidInput("temporal average: frame " + std::to_string(k) + " is " + std::to_string(f.width) + "×" + std::to_string(f.height) +
                         " with " + std::to_string(f.data.size()) + " values, frame 0 " + std::to_string(first.width) + "×" +
                         std::to_string(first.height));
    }
  }
}

}  // namespace

FloatDepthImage averageDepth(std::span<const DepthImage> frames, const TemporalAverageOptions& options) {
  checkInputs(frames, options);
  const std::size_t n = frames.front().nPixels();
  std::vector<double> sum(n, 0.0), sum2(n, 0.0);
  std::vector<int> count(n, 0);
  for (const DepthImage& f : frames) {
    for (std::size_t i = 0; i < n; ++i) {
      const double z = f.data[i];
      if (z == 0.0) continue;
      sum[i] += z;
      sum2[i] += z * z;
      ++count[i];
    }
  }
  const double needed = options.minReturnShare * static_cast<double>(frames.size()) - 1e-9;
  FloatDepthImage out = FloatDepthImage::filled(frames.front().width, frames.front().height, 0.0f);
  if (options.rejectSigmas > 0.0) {
    // Bounds per pixel from all its returns, then the mean of the returns within them.
    std::vector<double> lo(n), hi(n), kept(n, 0.0), keptSum(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      if (count[i] < 3) {
        lo[i] = -INFINITY, hi[i] = INFINITY;
        continue;
      }
      const double mean = sum[i] / count[i];
      const double sd = std::sqrt(std::max(0.0, sum2[i] / count[i] - mean * mean));
      lo[i] = mean - options.rejectSigmas * sd, hi[i] = mean + options.rejectSigmas * sd;
    }
    for (const DepthImage& f : frames) {
      for (std::size_t i = 0; i < n; ++i) {
        const double z = f.data[i];
        if (z == 0.0 || z < lo[i] || z > hi[i]) continue;
        keptSum[i] += z;
        kept[i] += 1.0;
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (count[i] >= needed && count[i] > 0) {
        out.data[i] = static_cast<float>(kept[i] > 0.0 ? keptSum[i] / kept[i] : sum[i] / count[i]);
      }
    }
    return out;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (count[i] >= needed && count[i] > 0) out.data[i] = static_cast<float>(sum[i] / count[i]);
  }
  return out;
}

DepthFrame averageFrames(std::span<const DepthFrame> frames, const TemporalAverageOptions& options) {
  if (frames.empty()) throw InvalidInput("temporal average: no frame to average");
  std::vector<DepthImage> depths;
  depths.reserve(frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k) {
    checkFrame(frames[k], "temporal average, frame " + std::to_string(k));
    const CameraIntrinsics& a = frames[k].intrinsics;
    const CameraIntrinsics& b = frames.front().intrinsics;
    if (a.width != b.width || a.height != b.height || a.fx != b.fx || a.fy != b.fy || a.cx != b.cx || a.cy != b.cy ||
        a.distortion != b.distortion) {
      throw InvalidInput("temporal average: frame " + std::to_string(k) + " has other intrinsics than frame 0");
    }
  }
  // The depth images are copied once so that averageDepth's checks and loop serve both shapes.
  for (const DepthFrame& f : frames) depths.push_back(f.depth);
  const FloatDepthImage mean = averageDepth(depths, options);
  DepthFrame out = frames.front();
  for (std::size_t i = 0; i < mean.data.size(); ++i) {
    out.depth.data[i] = static_cast<std::uint16_t>(std::min(65535.0, std::floor(static_cast<double>(mean.data[i]) + 0.5)));
  }
  return out;
}

}  // namespace sartor::scan
