#pragma once

#include <filesystem>

#include "sartor/scan/depth_frame.hpp"

namespace sartor::scan {

/// Reads a 16-bit single-channel depth image (PNG or TIFF, anything OpenCV's imgcodecs reads)
/// whose values are `unitsPerMetre` to the metre (1000: millimetres, as OpenNI and PCL write
/// them; 5000: the TUM RGB-D benchmark), into a DepthImage in millimetres. A value v becomes
/// round(v · 1000 / unitsPerMetre) mm, halves away from zero (TUM's 12077 → 2415 mm); 0 stays
/// 0 (no return), and a non-zero value that rounds to 0 mm becomes 0 too.
/// Throws sartor::FileError naming the file when it cannot be read, when it is not 16-bit
/// single-channel (saying what it is), or when a value overflows 65535 mm after scaling (naming
/// the pixel and the value); sartor::InvalidInput when unitsPerMetre is not positive and finite.
[[nodiscard]] DepthImage readDepthImage(const std::filesystem::path& file, double unitsPerMetre = 1000.0);

/// Writes a DepthImage (mm) as a lossless 16-bit grey PNG, atomically (a temporary file beside
/// it, then a rename). Read back with readDepthImage(file, 1000) it is identical. Throws
/// sartor::InvalidInput for an empty image or one whose data does not match its size,
/// sartor::FileError when the file cannot be written.
void writeDepthPng(const std::filesystem::path& file, const DepthImage& depth);

}  // namespace sartor::scan
