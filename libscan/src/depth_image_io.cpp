#include "sartor/scan/depth_image_io.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "sartor/geom/error.hpp"

namespace sartor::scan {
namespace {

std::string depthName(int depth) {
  switch (depth) {
    case CV_8U: return "8-bit unsigned";
    case CV_8S: return "8-bit signed";
    case CV_16U: return "16-bit unsigned";
    case CV_16S: return "16-bit signed";
    case CV_32S: return "32-bit integer";
    case CV_32F: return "32-bit float";
    case CV_64F: return "64-bit float";
    default: return "unknown-type";
  }
}

std::string number(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

}  // namespace

DepthImage readDepthImage(const std::filesystem::path& file, double unitsPerMetre) {
  if (!(unitsPerMetre > 0.0) || !std::isfinite(unitsPerMetre)) {
    throw InvalidInput(file.string() + ": the depth scale is " + number(unitsPerMetre) + " units per metre, expected a positive number");
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw FileError(file.string() + ": no such file");
  const cv::Mat image = cv::imread(file.string(), cv::IMREAD_ANYDEPTH | cv::IMREAD_ANYCOLOR);
  if (image.empty()) throw FileError(file.string() + ": not an image OpenCV can read (expected a 16-bit PNG or TIFF)");
  if (image.depth() != CV_16U || image.channels() != 1) {
    throw FileError(file.string() + ": holds " + std::to_string(image.channels()) + " channel(s) of " + depthName(image.depth()) +
                    " values, expected a 16-bit single-channel depth image");
  }
  DepthImage depth = DepthImage::filled(image.cols, image.rows);
  const double toMm = 1000.0 / unitsPerMetre;
  const bool identity = toMm == 1.0;
  for (int v = 0; v < image.rows; ++v) {
    const std::uint16_t* row = image.ptr<std::uint16_t>(v);
    std::uint16_t* out = depth.data.data() + static_cast<std::size_t>(v) * image.cols;
    if (identity) {
      std::copy(row, row + image.cols, out);
      continue;
    }
    for (int u = 0; u < image.cols; ++u) {
      const double mm = std::round(row[u] * toMm);
      if (mm > 65535.0) {
        throw FileError(file.string() + ": pixel (" + std::to_string(u) + ", " + std::to_string(v) + ") holds " + std::to_string(row[u]) +
                        ", which at " + number(unitsPerMetre) + " units per metre is " + number(mm) +
                        " mm, beyond the 65535 mm a depth image holds");
      }
      out[u] = static_cast<std::uint16_t>(mm);
    }
  }
  return depth;
}

void writeDepthPng(const std::filesystem::path& file, const DepthImage& depth) {
  if (depth.empty() || depth.width <= 0 || depth.height <= 0 || depth.data.size() != depth.nPixels()) {
    throw InvalidInput(file.string() + ": the depth image of " + std::to_string(depth.width) + "×" + std::to_string(depth.height) +
                       " pixels holding " + std::to_string(depth.data.size()) + " values cannot be written");
  }
  const cv::Mat image(depth.height, depth.width, CV_16UC1, const_cast<std::uint16_t*>(depth.data.data()));
  std::vector<std::uint8_t> bytes;
  if (!cv::imencode(".png", image, bytes)) throw FileError(file.string() + ": OpenCV could not encode the depth image as PNG");
  std::filesystem::path partial = file;
  partial += ".partial";
  {
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(partial, ignored);
      throw FileError(file.string() + ": cannot be written");
    }
  }
  std::error_code ec;
  std::filesystem::rename(partial, file, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(partial, ignored);
    throw FileError(file.string() + ": cannot be written (" + ec.message() + ")");
  }
}

}  // namespace sartor::scan
