#pragma once

#include <span>

#include "sartor/scan/depth_frame.hpp"
#include "sartor/scan/organised_cloud.hpp"

namespace sartor::scan {

struct TemporalAverageOptions {
  /// A pixel has a depth in the average only when it has a return in at least this share of
  /// the frames, in (0, 1].
  double minReturnShare = 0.5;
  /// When positive, a pixel's returns farther than rejectSigmas · σ from their mean (σ the
  /// standard deviation of that pixel's returns) are left out of its average, once; pixels with
  /// fewer than 3 returns keep them all. 0: no rejection.
  double rejectSigmas = 0.0;
};

/// The per-pixel average depth (mm) of K depth images of a still pose: the mean of each pixel's
/// returns (after the optional rejection), 0 where it has returns in under minReturnShare of
/// the frames. Noise falls as 1/√(returns). Throws sartor::InvalidInput when there is no frame,
/// the images differ in size (naming the first that differs) or an option is out of range.
/// O(K · #pixels).
[[nodiscard]] FloatDepthImage averageDepth(std::span<const DepthImage> frames, const TemporalAverageOptions& options = {});

/// The same on frames: a DepthFrame whose depth is the average rounded to the nearest
/// millimetre (halves up), with the first frame's colour, infrared, intrinsics, timestamp and
/// index. Throws sartor::InvalidInput as averageDepth does, and when the frames' intrinsics
/// differ or a frame fails checkFrame.
[[nodiscard]] DepthFrame averageFrames(std::span<const DepthFrame> frames, const TemporalAverageOptions& options = {});

}  // namespace sartor::scan
