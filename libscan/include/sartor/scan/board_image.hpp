#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace sartor::scan {

/// An 8-bit grey image as calibration reads it: row by row, `width` × `height` pixels.
struct BoardImage {
  std::string name;  ///< how messages and results name it: the file name, or a frame's label
  int width = 0;
  int height = 0;
  std::vector<uint8_t> pixels;
};

/// Reads an image file (any format OpenCV reads: PNG, JPEG, ...) as grey; 16-bit images (an
/// infrared frame) are scaled to 8 bits by their own range. The image is named by its file name.
/// Throws sartor::FileError naming the file when it cannot be read as an image.
[[nodiscard]] BoardImage readBoardImage(const std::filesystem::path& path);

/// Writes an image, atomically, in the format its extension names (.png: lossless).
/// Throws sartor::FileError naming the file.
void writeBoardImage(const std::filesystem::path& path, const BoardImage& image);

}  // namespace sartor::scan
