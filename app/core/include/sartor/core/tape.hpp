#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "sartor/geom/mesh.hpp"
#include "sartor/geom/surface_curve_length.hpp"

namespace sartor::core {

/// The tape tool between two points picked on a body: straight (as calipers read it) and over
/// the surface (the exact shortest path, CGAL's; seconds on a large patch).
struct PointTape {
  double straightMm = 0.0;
  geom::SurfaceCurve surface;
};
[[nodiscard]] PointTape tapeBetween(const geom::TriangleMesh& body, const Eigen::Vector3d& from, const Eigen::Vector3d& to);

/// The tape tool round a body at a plane: the section's loop nearest to `point` in the plane
/// through it (horizontal by default), its tape girth (the convex envelope of its NURBS fit, as
/// the measurement engine takes a girth) and its raw length.
struct GirthTape {
  double girthMm = 0.0;
  double rawMm = 0.0;
  std::vector<Eigen::Vector3d> tape;     ///< the envelope, closed
  std::vector<Eigen::Vector3d> section;  ///< the raw loop, closed
};
/// None where the plane cuts no closed loop near the point.
[[nodiscard]] std::optional<GirthTape> girthAround(const geom::TriangleMesh& body, const Eigen::Vector3d& point,
                                                   const Eigen::Vector3d& normal = Eigen::Vector3d::UnitY());

/// A section plane through the body: every loop the plane through `point` cuts (horizontal
/// by default), closed, with its raw length — what View ▸ Section draws.
struct SectionLoops {
  std::vector<std::vector<Eigen::Vector3d>> loops;
  std::vector<double> lengthsMm;
};
[[nodiscard]] SectionLoops sectionThrough(const geom::TriangleMesh& body, const Eigen::Vector3d& point,
                                          const Eigen::Vector3d& normal = Eigen::Vector3d::UnitY());

/// Each vertex of `body`'s distance (mm) to the surface of `other` (a scan against the last
/// one, a mannequin against the scan it was fitted to): for a colour map. O(#V log #F).
[[nodiscard]] std::vector<double> distancesBetween(const geom::TriangleMesh& body, const geom::TriangleMesh& other);

}  // namespace sartor::core
