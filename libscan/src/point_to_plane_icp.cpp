#include "sartor/scan/point_to_plane_icp.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>

#include "point_tree.hpp"
#include "sartor/geom/error.hpp"

namespace sartor::scan {
namespace {

// The rotation of the small angles a (rad) about x, y, z.
Eigen::Matrix3d rotationOf(const Eigen::Vector3d& a) {
  const double angle = a.norm();
  return angle > 0.0 ? Eigen::AngleAxisd(angle, a / angle).toRotationMatrix() : Eigen::Matrix3d::Identity();
}

}  // namespace

IcpResult pointToPlaneIcp(const PointCloud& source, const PointCloud& target, const Eigen::Isometry3d& initial, const IcpOptions& options) {
  if (source.points.empty() || target.points.empty()) throw InvalidInput("ICP: a cloud to register has no points");
  if (target.normals.size() != target.points.size()) throw InvalidInput("ICP: the target cloud needs a normal per point (point-to-plane)");
  const PointsAdaptor adaptor{target.points};
  const PointTree tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  const bool sourceNormals = source.normals.size() == source.points.size();
  IcpResult result;
  result.motion = initial;
  double reach = options.maxPairDistance;
  for (int iteration = 0; iteration < options.maxIterations; ++iteration) {
    Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
    double sum = 0.0;
    std::size_t pairs = 0;
    const Eigen::Matrix3d R = result.motion.linear();
    for (std::size_t i = 0; i < source.points.size(); i += static_cast<std::size_t>(std::max(1, options.sampleEvery))) {
      const Eigen::Vector3d p = result.motion * source.points[i].cast<double>();
      const Eigen::Vector3f query = p.cast<float>();
      std::size_t j = 0;
      float d2 = 0.0f;
      if (tree.knnSearch(query.data(), 1, &j, &d2) != 1 || !(std::sqrt(d2) <= reach)) continue;
      const Eigen::Vector3d n = target.normals[j].cast<double>();
      if (!n.allFinite() || n.squaredNorm() < 0.5) continue;
      if (sourceNormals && !((R * source.normals[i].cast<double>()).dot(n) >= options.minNormalCos)) continue;
      const double r = (p - target.points[j].cast<double>()).dot(n);
      Eigen::Matrix<double, 6, 1> J;
      J << p.cross(n), n;
      A += J * J.transpose(), b -= J * r, sum += r * r, ++pairs;
    }
    if (pairs < 6) throw InvalidInput("ICP: fewer than six pairs of points within " + std::to_string(reach) + " mm (the clouds do not overlap)");
    result.pairs = pairs, result.rms = std::sqrt(sum / static_cast<double>(pairs)), result.iterations = iteration + 1;
    const Eigen::Matrix<double, 6, 1> x = A.ldlt().solve(b);
    Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
    step.linear() = rotationOf(x.head<3>()), step.translation() = x.tail<3>();
    result.motion = step * result.motion;
    reach = std::min(options.maxPairDistance, std::max(options.rejectBeyondRms * result.rms, 1.0));
    if (x.head<3>().norm() < options.converged && x.tail<3>().norm() < 1000.0 * options.converged) {
      result.converged = true;
      break;
    }
  }
  return result;
}

}  // namespace sartor::scan
