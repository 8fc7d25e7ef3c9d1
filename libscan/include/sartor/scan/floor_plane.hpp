#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "sartor/scan/organised_cloud.hpp"

namespace sartor::scan {

/// The plane normal · x + offset = 0 (camera frame, mm), normal a unit vector.
struct Plane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0.0;
  /// Signed distance (mm) of a point: positive on the side the normal points to.
  [[nodiscard]] double signedDistance(const Eigen::Vector3d& p) const { return normal.dot(p) + offset; }
};

/// A plane found in a cloud and the points on it.
struct PlaneFit {
  Plane plane;                       ///< least squares on the inliers
  std::vector<std::size_t> inliers;  ///< indices of the cloud's points within inlierDistance of plane
  double rms = 0.0;                  ///< of the inliers' distances to plane (mm)
};

struct RansacOptions {
  double inlierDistance = 20.0;   ///< mm; a point is on a candidate plane within this distance
  int iterations = 300;           ///< candidate planes, each through three random points
  std::size_t maxScored = 20000;  ///< candidates are scored on at most this many points, evenly spread
  std::uint64_t seed = 1;         ///< the same seed, the same plane
};

/// The dominant plane of a cloud by RANSAC (Fischler and Bolles 1981): of `iterations` planes
/// through three random valid points, the one with the most points within inlierDistance (on
/// an even subset of at most maxScored points), then refined twice by least squares on its
/// inliers (the plane through their centroid normal to their covariance's least axis) and its
/// inliers taken again. Only points with consider[i] != 0 count when `consider` is given (its
/// size is the cloud's). Deterministic for a seed. nullopt when fewer than 3 points count.
/// Throws sartor::InvalidInput for a consider mask of the wrong size or options out of range.
/// O(iterations · maxScored + #points).
[[nodiscard]] std::optional<PlaneFit> fitPlaneRansac(const OrganisedCloud& cloud, const RansacOptions& options = {},
                                                     std::span<const std::uint8_t> consider = {});

struct FloorOptions {
  RansacOptions ransac;
  /// The world's up in the camera frame, when known (e.g. from a calibrated pose); else the
  /// camera's image up, −Y, stands for it with the wider unknownUpTiltDeg.
  std::optional<Eigen::Vector3d> up;
  double maxTiltDeg = 10.0;        ///< the floor's normal within this of a given up
  double unknownUpTiltDeg = 45.0;  ///< ... or of the camera's −Y when up is not given
  int maxPlanes = 4;               ///< planes tried, the most supported first
  std::size_t minInliers = 1000;   ///< a smaller plane is not a floor
};

/// The floor: of the dominant planes (found one after another by fitPlaneRansac, each without
/// the inliers of those before), the first whose normal is within the tilt of up and which has
/// most of the other points (at least half) on its up side. Its normal is oriented up.
/// nullopt when no such plane is found among maxPlanes. O(maxPlanes · RANSAC).
[[nodiscard]] std::optional<PlaneFit> findFloor(const OrganisedCloud& cloud, const FloorOptions& options = {});

/// Mask of the points kept when the floor is removed: 1 for a valid point more than `distance`
/// (mm) above the floor (on its normal's side), 0 for points on it, below it, or without return.
[[nodiscard]] std::vector<std::uint8_t> aboveFloor(const OrganisedCloud& cloud, const Plane& floor, double distance = 20.0);

}  // namespace sartor::scan
