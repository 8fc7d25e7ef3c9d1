#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "sartor/geom/mesh.hpp"
#include "sartor/geom/progress.hpp"

namespace sartor::geom {

/// A scan's points (mm, project frame) with their surface normals.
struct OrientedPoints {
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3d> normals;  ///< unit, one per point and pointing out of the body, or empty
};

/// 1 for each point kept, 0 for an outlier, by statistical outlier removal as PCL and Open3D
/// define it (Rusu et al. 2008): a point's mean distance to its `neighbours` nearest other
/// points, d̄ᵢ, is compared with the mean μ and standard deviation σ of those means over all
/// points, and the point is kept when d̄ᵢ ≤ μ + `sigmas`·σ. The neighbours come from CGAL's
/// k-d tree (Orthogonal_k_neighbor_search); CGAL's own remove_outliers is not used because it
/// ranks points by the root of the mean squared distance against a fixed percentage or
/// distance, not against the statistics of the cloud. O(n k log n).
/// Throws sartor::InvalidInput for no points, a non-finite point, `neighbours` < 1 or not fewer
/// than the points, or `sigmas` not positive.
[[nodiscard]] std::vector<std::uint8_t> statisticalInliers(std::span<const Eigen::Vector3d> points, int neighbours = 16, double sigmas = 2.0);

/// Unit normals of `points` by principal component analysis of each point with its `neighbours`
/// nearest others (the eigenvector of the least eigenvalue of their covariance; Hoppe et al.
/// 1992), by CGAL's pca_estimate_normals, each then turned towards the point's viewpoint (the
/// scanner that saw it): flipped where n·(viewpoint − p) < 0. `viewpoints` holds one entry per
/// point, or exactly one for all of them. O(n k log n).
/// Throws sartor::InvalidInput for fewer than 3 points, a non-finite point or viewpoint, a
/// viewpoint count other than 1 or #points, or `neighbours` < 3 or not fewer than the points.
[[nodiscard]] std::vector<Eigen::Vector3d> estimateNormals(std::span<const Eigen::Vector3d> points, std::span<const Eigen::Vector3d> viewpoints,
                                                          int neighbours = 16);

/// Indices (ascending) of the points kept by CGAL's grid_simplify_point_set: space cut into
/// cubes of side `cell` (mm) aligned on the origin, one point kept per occupied cube. O(n)
/// expected. Throws sartor::InvalidInput for a non-finite point or a `cell` not positive.
[[nodiscard]] std::vector<std::size_t> gridSimplify(std::span<const Eigen::Vector3d> points, double cell);

/// Indices (ascending) of at most `budget` points, as evenly spread as gridSimplify spreads
/// them: the cell size found by bisection (on its logarithm, at most about 24 rounds of
/// gridSimplify) for the largest count not above the budget; stops early once within 2 % of
/// it. All points when there are no more than `budget`. O(n) expected per round.
/// Throws sartor::InvalidInput for a non-finite point or a budget of 0.
[[nodiscard]] std::vector<std::size_t> thinToBudget(std::span<const Eigen::Vector3d> points, std::size_t budget);

/// Parameters of poissonSurface, as CGAL names them for its surface mesher.
struct PoissonOptions {
  double spacing = 0.0;     ///< mm; 0: the points' average spacing (CGAL's compute_average_spacing over 6 neighbours)
  double angle = 20.0;      ///< degrees, lower bound of the output triangles' angles, at most 30
  double radius = 30.0;     ///< × spacing, upper bound of the triangles' surface Delaunay ball radii
  double distance = 0.375;  ///< × spacing, upper bound of a triangle's distance to the implicit surface
};

/// A closed surface through the oriented points by Poisson surface reconstruction (Kazhdan,
/// Bolitho and Hoppe 2006) as CGAL implements it: the indicator function whose gradient best
/// matches the normals solved on an adaptive 3D Delaunay mesh of the points (Jacobi-
/// preconditioned conjugate gradients, CGAL's default solver and tolerance), its level set
/// through the points' median value then meshed by CGAL's surface mesher (Boissonnat and
/// Oudot 2005) with the criteria of `options`. The faces are counter-clockwise seen from the
/// side the normals point to. Regions that were never sampled are closed over smoothly:
/// trimFarFromPoints cuts them away again.
/// Normals need not be exactly unit; they are normalised. Progress is reported at the start
/// and end of each stage (spacing, implicit function, meshing), through the insertion of the
/// points and through the solve, with cancellation checked at each report; the Delaunay
/// refinement after the insertion (a third of the time) reports nothing.
/// Roughly O(n log n) in time and memory: about 2 s for 20,000 points, 40 s and 1 GB for
/// 300,000 (thin them first: thinToBudget).
/// Throws sartor::InvalidInput for fewer than 100 points, normals missing or not one per
/// point, a non-finite value or zero normal, options out of range, or when the solver or the
/// mesher fails; sartor::Cancelled when cancelled.
[[nodiscard]] TriangleMesh poissonSurface(const OrientedPoints& input, const PoissonOptions& options = {}, const Progress& progress = {});

/// The mesh without the faces whose centroid lies farther than `maxDistance` (mm) from every
/// one of `points`, unused vertices removed and indices compacted (vertex order kept; normals
/// and colours kept with their vertices). The nearest points come from CGAL's k-d tree.
/// O((#F + #points) log #points).
/// Throws sartor::InvalidInput for no points, a non-finite point, a bad face index or a
/// `maxDistance` not positive.
[[nodiscard]] TriangleMesh trimFarFromPoints(const TriangleMesh& mesh, std::span<const Eigen::Vector3d> points, double maxDistance);

}  // namespace sartor::geom
