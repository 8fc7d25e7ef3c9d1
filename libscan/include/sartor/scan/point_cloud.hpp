#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "sartor/scan/organised_cloud.hpp"

namespace sartor::scan {

/// An unorganised point cloud (mm), with a normal and a colour per point where known.
struct PointCloud {
  std::vector<Eigen::Vector3f> points;
  std::vector<Eigen::Vector3f> normals;              ///< empty, or one per point
  std::vector<std::array<std::uint8_t, 3>> colours;  ///< empty, or one RGB per point

  [[nodiscard]] std::size_t size() const { return points.size(); }
};

/// Appends the valid points of `cloud` to `out`, moved by `pose` (e.g. camera to subject).
/// Normals and colours are kept when both have them (normals where undefined are zero).
void appendValidPoints(const OrganisedCloud& cloud, const Eigen::Isometry3d& pose, PointCloud& out);

/// Writes a binary little-endian PLY of vertices only: x y z (float, mm), and nx ny nz
/// (float) and red green blue (uchar) where the cloud has them. Written atomically. Throws
/// sartor::FileError when the file cannot be written.
void writePointCloudPly(const std::filesystem::path& path, const PointCloud& cloud);

}  // namespace sartor::scan
