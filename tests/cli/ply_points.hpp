#pragma once
// The points of a binary PLY that sartor-cli scan cloud writes, for the CLI tests.
#include <Eigen/Core>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace sartor::testing {

/// A binary PLY of float x y z (and whatever follows per vertex, `stride` bytes in all).
inline std::vector<Eigen::Vector3f> readPlyPoints(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string line;
  size_t n = 0, stride = 0;
  while (std::getline(in, line) && line != "end_header") {
    if (line.rfind("element vertex ", 0) == 0) n = std::stoul(line.substr(15));
    if (line.rfind("property float", 0) == 0) stride += 4;
    if (line.rfind("property uchar", 0) == 0) stride += 1;
  }
  std::vector<Eigen::Vector3f> points(n);
  std::vector<char> record(stride);
  for (size_t i = 0; i < n && in.read(record.data(), static_cast<std::streamsize>(stride)); ++i) std::memcpy(points[i].data(), record.data(), 12);
  return points;
}

}  // namespace sartor::testing
