#include "sartor/scan/depth_frame.hpp"

#include <algorithm>
#include <string>

#include "sartor/geom/error.hpp"

namespace sartor::scan {
namespace {

std::string sizeText(int width, int height) { return std::to_string(width) + "×" + std::to_string(height); }

template <typename T, int Channels>
void checkImage(const Image<T, Channels>& image, std::string_view what, std::string_view name) {
  if (image.width < 0 || image.height < 0 || image.data.size() != image.nPixels() * Channels) {
    throw InvalidInput(std::string(what) + ": the " + std::string(name) + " image of " + sizeText(image.width, image.height) +
                       " pixels holds " + std::to_string(image.data.size()) + " values, expected " +
                       std::to_string(image.nPixels() * Channels));
  }
}

template <typename T, int Channels>
void checkAligned(const Image<T, Channels>& image, const DepthImage& depth, std::string_view what, std::string_view name) {
  if (!image.empty() && (image.width != depth.width || image.height != depth.height)) {
    throw InvalidInput(std::string(what) + ": the registered " + std::string(name) + " image is " +
                       sizeText(image.width, image.height) + ", the depth image " + sizeText(depth.width, depth.height));
  }
}

}  // namespace

void checkFrame(const DepthFrame& frame, std::string_view what) {
  checkImage(frame.depth, what, "depth");
  checkImage(frame.colour, what, "colour");
  checkImage(frame.infrared, what, "infrared");
  if (frame.depth.width != frame.intrinsics.width || frame.depth.height != frame.intrinsics.height) {
    throw InvalidInput(std::string(what) + ": the depth image is " + sizeText(frame.depth.width, frame.depth.height) +
                       ", its intrinsics are for " + sizeText(frame.intrinsics.width, frame.intrinsics.height));
  }
  if (frame.registered) {
    checkAligned(frame.colour, frame.depth, what, "colour");
    checkAligned(frame.infrared, frame.depth, what, "infrared");
  }
}

std::size_t nReturns(const DepthImage& depth) {
  return static_cast<std::size_t>(std::count_if(depth.data.begin(), depth.data.end(), [](std::uint16_t z) { return z != 0; }));
}

}  // namespace sartor::scan
