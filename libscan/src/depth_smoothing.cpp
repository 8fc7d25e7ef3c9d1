#include "sartor/scan/depth_smoothing.hpp"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <string>

#include "sartor/geom/error.hpp"

namespace sartor::scan {

DepthFrame smoothDepth(const DepthFrame& frame, double rangeMm, int radiusPx) {
  checkFrame(frame, "the frame to smooth");
  if (radiusPx < 1 || radiusPx > 15) throw InvalidInput("depth smoothing: a radius of " + std::to_string(radiusPx) + " px, expected 1–15");
  if (!(rangeMm > 0.0)) throw InvalidInput("depth smoothing: the depth range must be positive");
  const int w = frame.depth.width, h = frame.depth.height;
  cv::Mat depth(h, w, CV_32F);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) depth.at<float>(v, u) = frame.depth.at(u, v);
  }
  // A pixel without a return is 0 mm: thousands of σ from any return, it weighs nothing in
  // their means, and they nothing in its own.
  cv::Mat smooth;
  cv::bilateralFilter(depth, smooth, 2 * radiusPx + 1, rangeMm, 0.5 * radiusPx, cv::BORDER_REPLICATE);
  DepthFrame out = frame;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      if (frame.depth.at(u, v) == 0) continue;
      out.depth.at(u, v) = static_cast<std::uint16_t>(std::lround(smooth.at<float>(v, u)));
    }
  }
  return out;
}

}  // namespace sartor::scan
