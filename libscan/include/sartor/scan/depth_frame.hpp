#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "sartor/scan/camera_intrinsics.hpp"

namespace sartor::scan {

/// A row-major image of width × height pixels with `Channels` values each; pixel (u, v) —
/// column u, row v, OpenCV's pixel coordinates — starts at data[(v·width + u)·Channels].
/// Plain and cheap to move; empty (0 × 0, no data) where a frame has no such image.
template <typename T, int Channels>
struct Image {
  int width = 0;
  int height = 0;
  std::vector<T> data;  ///< width·height·Channels values

  [[nodiscard]] bool empty() const { return data.empty(); }
  [[nodiscard]] std::size_t nPixels() const { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height); }
  [[nodiscard]] T at(int u, int v, int channel = 0) const { return data[(static_cast<std::size_t>(v) * width + u) * Channels + channel]; }
  [[nodiscard]] T& at(int u, int v, int channel = 0) { return data[(static_cast<std::size_t>(v) * width + u) * Channels + channel]; }

  /// An image of the given size with every value `value`.
  [[nodiscard]] static Image filled(int width, int height, T value = T{}) {
    return Image{width, height, std::vector<T>(static_cast<std::size_t>(width) * height * Channels, value)};
  }
};

/// Depth (mm) along the camera's Z axis, not along the ray; 0 where the sensor had no return.
using DepthImage = Image<std::uint16_t, 1>;
/// Colour, three bytes per pixel in R, G, B order.
using ColourImage = Image<std::uint8_t, 3>;
/// Infrared intensity as the sensor reports it (PrimeSense: 10 significant bits).
using InfraredImage = Image<std::uint16_t, 1>;

/// One frame of a depth source: depth, and colour and infrared where the source gives them.
/// Colour and infrared, when present and `registered`, are pixel for pixel aligned with depth
/// (same size, pixel (u, v) sees what depth pixel (u, v) sees).
struct DepthFrame {
  DepthImage depth;
  ColourImage colour;        ///< empty when the source gives no colour
  InfraredImage infrared;    ///< empty when the source gives no infrared
  bool registered = true;    ///< colour and infrared aligned with depth
  CameraIntrinsics intrinsics;  ///< of the depth image; its size is the depth image's
  std::int64_t timestampUs = 0;  ///< µs since the source started
  std::int64_t index = 0;        ///< 0 for the first frame the source delivered

  [[nodiscard]] bool hasColour() const { return !colour.empty(); }
  [[nodiscard]] bool hasInfrared() const { return !infrared.empty(); }
};

/// Throws sartor::InvalidInput, naming the frame as `what`, when an image's data does not
/// match its size, the depth image's size is not the intrinsics', or a registered colour or
/// infrared image is not the depth image's size.
void checkFrame(const DepthFrame& frame, std::string_view what);

/// Number of depth pixels with a return (non-zero). O(#pixels).
[[nodiscard]] std::size_t nReturns(const DepthImage& depth);

}  // namespace sartor::scan
