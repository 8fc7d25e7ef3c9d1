#pragma once
// Private to libgeom's body measurement: the shoulders, the neck base and the armpit folds,
// and the measurements taken from them (shoulder width and length, across back and front,
// neck base and armscye girths, arm length, front neck to waist).

#include <optional>
#include <span>

#include "sartor/geom/surface_curve_length.hpp"
#include "upper_body.hpp"

namespace sartor::geom {

/// Acromions, side neck points, the front neck point and the armpit fold points. Needs the
/// armpits and the cervicale found before it; each landmark it cannot find is listed as
/// missing with the reason.
void findShoulderAndNeckLandmarks(const BodyInputs& body, BodyRecord& record);

/// The measurements that need those landmarks (and the arm's elbow and wrist).
void measureShoulderAndNeck(const BodyInputs& body, BodyRecord& record);

/// The tape girth (convex envelope) of the loop, in the plane fitted by least squares to
/// `points` (at least 3), that encloses their centroid: an oblique girth such as the neck
/// base's. Only faces within `radius` (mm) of the centroid are cut. Empty when no loop of
/// that section encloses the centroid.
[[nodiscard]] std::optional<Girth> obliqueGirthThrough(const MeshSlicer& slicer, std::span<const Eigen::Vector3d> points,
                                                       double radius, const GirthOptions& options);

/// A tape laid from `a` to `b` over a plane section that holds both points: at every `step`
/// mm along the chord, the contour crossing of the chord's normal nearest to the chord, then
/// the hull of those points on the `outward` side (the tape bridges hollows, follows bulges).
/// Empty when fewer than half of the samples meet the section.
[[nodiscard]] std::optional<SurfaceCurve> tapeOverSection(const Section& section, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                                          const Eigen::Vector3d& outward, double step = 2.0);

/// The length of a tape over a profile given as (s, t) points, s along the chord from the
/// first to the last point, t outward: the hull of the points on the +t side, from the first
/// to the last, with s increasing.
[[nodiscard]] double tapeOverProfile(std::vector<Eigen::Vector2d> profile);

}  // namespace sartor::geom
