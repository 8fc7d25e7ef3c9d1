#include "sartor/scan/floor_plane.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "sartor/geom/error.hpp"

namespace sartor::scan {
namespace {

Eigen::Vector3d at(const OrganisedCloud& cloud, std::size_t i) { return cloud.points[i].cast<double>(); }

// The least-squares plane of the points: through their centroid, normal to their covariance's
// least axis.
Plane leastSquaresPlane(const OrganisedCloud& cloud, const std::vector<std::size_t>& indices, const Eigen::Vector3d& orientAs) {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (std::size_t i : indices) centroid += at(cloud, i);
  centroid /= static_cast<double>(indices.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (std::size_t i : indices) {
    const Eigen::Vector3d d = at(cloud, i) - centroid;
    covariance += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  Eigen::Vector3d normal = solver.eigenvectors().col(0).normalized();
  if (normal.dot(orientAs) < 0.0) normal = -normal;
  return {normal, -normal.dot(centroid)};
}

std::vector<std::size_t> inliersOf(const OrganisedCloud& cloud, const std::vector<std::size_t>& candidates, const Plane& plane, double distance,
                                   double* rms) {
  std::vector<std::size_t> inliers;
  double sum2 = 0.0;
  for (std::size_t i : candidates) {
    const double d = plane.signedDistance(at(cloud, i));
    if (std::abs(d) <= distance) {
      inliers.push_back(i);
      sum2 += d * d;
    }
  }
  if (rms != nullptr) *rms = inliers.empty() ? 0.0 : std::sqrt(sum2 / static_cast<double>(inliers.size()));
  return inliers;
}

void checkOptions(const RansacOptions& o) {
  if (!(o.inlierDistance > 0.0) || o.iterations < 1 || o.maxScored < 3) {
    throw InvalidInput("RANSAC options: inlierDistance " + std::to_string(o.inlierDistance) + " mm, iterations " + std::to_string(o.iterations) +
                       ", maxScored " + std::to_string(o.maxScored) + "; expected a positive distance, at least 1 iteration and 3 points");
  }
}

}  // namespace

std::optional<PlaneFit> fitPlaneRansac(const OrganisedCloud& cloud, const RansacOptions& options, std::span<const std::uint8_t> consider) {
  checkOptions(options);
  if (!consider.empty() && consider.size() != cloud.points.size()) {
    throw InvalidInput("RANSAC: the mask has " + std::to_string(consider.size()) + " entries, the cloud " + std::to_string(cloud.points.size()) +
                       " points");
  }
  std::vector<std::size_t> candidates;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    if (cloud.valid(i) && (consider.empty() || consider[i] != 0)) candidates.push_back(i);
  }
  if (candidates.size() < 3) return std::nullopt;
  std::vector<Eigen::Vector3d> scored;
  const std::size_t stride = (candidates.size() + options.maxScored - 1) / options.maxScored;
  for (std::size_t k = 0; k < candidates.size(); k += stride) scored.push_back(at(cloud, candidates[k]));

  std::mt19937_64 rng(options.seed);
  const auto pick = [&] { return at(cloud, candidates[rng() % candidates.size()]); };
  Plane best;
  std::size_t bestCount = 0;
  for (int it = 0; it < options.iterations; ++it) {
    const Eigen::Vector3d a = pick(), b = pick(), c = pick();
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double length = n.norm();
    if (!(length > 1e-9 * (b - a).norm() * (c - a).norm()) || length == 0.0) continue;  // collinear
    const Plane plane{n / length, -(n / length).dot(a)};
    std::size_t count = 0;
    for (const Eigen::Vector3d& p : scored) count += std::abs(plane.signedDistance(p)) <= options.inlierDistance;
    if (count > bestCount) {
      bestCount = count;
      best = plane;
    }
  }
  if (bestCount < 3) return std::nullopt;
  PlaneFit fit;
  fit.plane = best;
  for (int round = 0; round < 2; ++round) {
    fit.inliers = inliersOf(cloud, candidates, fit.plane, options.inlierDistance, nullptr);
    if (fit.inliers.size() < 3) return std::nullopt;
    fit.plane = leastSquaresPlane(cloud, fit.inliers, best.normal);
  }
  fit.inliers = inliersOf(cloud, candidates, fit.plane, options.inlierDistance, &fit.rms);
  return fit;
}

std::optional<PlaneFit> findFloor(const OrganisedCloud& cloud, const FloorOptions& options) {
  Eigen::Vector3d up = options.up.value_or(-Eigen::Vector3d::UnitY());
  if (!(up.norm() > 0.0) || !up.allFinite()) throw InvalidInput("floor: the up direction must be a non-zero vector");
  up.normalize();
  const double maxTilt = (options.up ? options.maxTiltDeg : options.unknownUpTiltDeg) * std::numbers::pi / 180.0;
  std::vector<std::uint8_t> consider(cloud.points.size(), 1);
  for (int k = 0; k < options.maxPlanes; ++k) {
    RansacOptions ransac = options.ransac;
    ransac.seed = options.ransac.seed + static_cast<std::uint64_t>(k);
    std::optional<PlaneFit> fit = fitPlaneRansac(cloud, ransac, consider);
    if (!fit || fit->inliers.size() < options.minInliers) return std::nullopt;
    Plane& plane = fit->plane;
    if (plane.normal.dot(up) < 0.0) plane.normal = -plane.normal, plane.offset = -plane.offset;
    const double tilt = std::acos(std::min(1.0, plane.normal.dot(up)));
    if (tilt <= maxTilt) {
      // The rest of the scene stands on a floor: most other points are above it.
      std::size_t above = 0, others = 0;
      std::vector<std::uint8_t> onPlane(cloud.points.size(), 0);
      for (std::size_t i : fit->inliers) onPlane[i] = 1;
      for (std::size_t i = 0; i < cloud.points.size(); ++i) {
        if (!cloud.valid(i) || onPlane[i]) continue;
        ++others;
        above += plane.signedDistance(at(cloud, i)) > 0.0;
      }
      if (others == 0 || 2 * above >= others) return fit;
    }
    for (std::size_t i : fit->inliers) consider[i] = 0;
  }
  return std::nullopt;
}

std::vector<std::uint8_t> aboveFloor(const OrganisedCloud& cloud, const Plane& floor, double distance) {
  std::vector<std::uint8_t> keep(cloud.points.size(), 0);
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    keep[i] = cloud.valid(i) && floor.signedDistance(at(cloud, i)) > distance;
  }
  return keep;
}

}  // namespace sartor::scan
