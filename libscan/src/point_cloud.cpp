#include "sartor/scan/point_cloud.hpp"

#include <fstream>
#include <string>

#include "sartor/geom/atomic_file.hpp"
#include "sartor/geom/error.hpp"

namespace sartor::scan {

void appendValidPoints(const OrganisedCloud& cloud, const Eigen::Isometry3d& pose, PointCloud& out) {
  const bool normals = cloud.hasNormals() && (out.points.empty() || !out.normals.empty());
  const bool colours = !cloud.colour.empty() && (out.points.empty() || !out.colours.empty());
  if (!normals) out.normals.clear();
  if (!colours) out.colours.clear();
  const Eigen::Isometry3f p = pose.cast<float>();
  for (std::size_t i = 0; i < cloud.nPixels(); ++i) {
    if (!cloud.valid(i)) continue;
    out.points.push_back(p * cloud.points[i]);
    if (normals) {
      const Eigen::Vector3f& n = cloud.normals[i];
      out.normals.push_back(n.allFinite() ? Eigen::Vector3f(p.linear() * n) : Eigen::Vector3f::Zero());
    }
    if (colours) out.colours.push_back({cloud.colour.data[3 * i], cloud.colour.data[3 * i + 1], cloud.colour.data[3 * i + 2]});
  }
}

void writePointCloudPly(const std::filesystem::path& path, const PointCloud& cloud) {
  const bool normals = cloud.normals.size() == cloud.size() && !cloud.points.empty();
  const bool colours = cloud.colours.size() == cloud.size() && !cloud.points.empty();
  geom::writeFileAtomically(path, [&](const std::filesystem::path& temporary) {
    std::ofstream out(temporary, std::ios::binary);
    out << "ply\nformat binary_little_endian 1.0\ncomment units mm\nelement vertex " << cloud.size()
        << "\nproperty float x\nproperty float y\nproperty float z\n";
    if (normals) out << "property float nx\nproperty float ny\nproperty float nz\n";
    if (colours) out << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
    out << "end_header\n";
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      out.write(reinterpret_cast<const char*>(cloud.points[i].data()), 3 * sizeof(float));
      if (normals) out.write(reinterpret_cast<const char*>(cloud.normals[i].data()), 3 * sizeof(float));
      if (colours) out.write(reinterpret_cast<const char*>(cloud.colours[i].data()), 3);
    }
    if (!out) throw FileError(path.string() + ": cannot write the point cloud");
  });
}

}  // namespace sartor::scan
