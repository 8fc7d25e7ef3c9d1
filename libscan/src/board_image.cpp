#include "sartor/scan/board_image.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "sartor/geom/atomic_file.hpp"
#include "sartor/geom/error.hpp"

namespace sartor::scan {

BoardImage readBoardImage(const std::filesystem::path& path) {
  // Checked first: OpenCV would print its own warning on stderr.
  if (!std::filesystem::is_regular_file(path)) throw FileError(path.string() + ": no such image file");
  cv::Mat image = cv::imread(path.string(), cv::IMREAD_ANYDEPTH | cv::IMREAD_GRAYSCALE);
  if (image.empty()) throw FileError(path.string() + ": not an image OpenCV can read");
  if (image.depth() != CV_8U) {
    cv::Mat scaled;
    cv::normalize(image, scaled, 0, 255, cv::NORM_MINMAX, CV_8U);
    image = scaled;
  }
  BoardImage out{path.filename().string(), image.cols, image.rows, {}};
  out.pixels.resize(static_cast<size_t>(image.cols) * static_cast<size_t>(image.rows));
  for (int r = 0; r < image.rows; ++r) std::copy_n(image.ptr<uint8_t>(r), image.cols, out.pixels.data() + static_cast<size_t>(r) * image.cols);
  return out;
}

void writeBoardImage(const std::filesystem::path& path, const BoardImage& image) {
  if (image.width <= 0 || image.height <= 0 || image.pixels.size() != static_cast<size_t>(image.width) * static_cast<size_t>(image.height)) {
    throw InvalidInput("image '" + image.name + "': its pixels do not match its size " + std::to_string(image.width) + "x" +
                       std::to_string(image.height));
  }
  const cv::Mat mat(image.height, image.width, CV_8UC1, const_cast<uint8_t*>(image.pixels.data()));
  geom::writeFileAtomically(path, [&mat, &path](const std::filesystem::path& temporary) {
    // The temporary file keeps the extension, by which imwrite chooses PNG.
    if (!cv::imwrite(temporary.string(), mat)) throw FileError(path.string() + ": OpenCV could not write the image");
  });
}

}  // namespace sartor::scan
