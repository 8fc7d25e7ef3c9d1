#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "sartor/geom/nurbs/curve.hpp"
#include "sartor/geom/section.hpp"

namespace sartor::geom {

/// Which curve the girth was measured on.
enum class GirthFit {
  Interpolation,  ///< a closed cubic through the type-value points
  Approximation,  ///< a periodic least-squares curve of the dense loop, for a noisy section
};
[[nodiscard]] std::string_view toString(GirthFit fit);

struct GirthOptions {
  /// Type-value points the loop is resampled to at equal arc length (the published method
  /// uses 30).
  int typeValuePoints = 30;
  /// RMS distance (mm) of the dense loop from the interpolated curve above which the section
  /// counts as noisy and the least-squares approximation is used instead.
  double noiseThreshold = 0.4;
  /// Control points of that approximation (the distinct ones of the periodic curve); at most
  /// a quarter of the loop's points, and at least 8.
  int approximationControlPoints = 30;
  /// Samples of the fitted curve that its convex envelope is taken over.
  int envelopeSamples = 2048;
  /// The two points (plane frame) where the split-and-integrate method cuts the loop into a
  /// front and a back curve; by default the loop's extreme points along the plane's u axis.
  std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> splitPoints;
};

/// A girth of a section loop by every method, in mm, with what each was measured on.
struct Girth {
  double rawLength = 0.0;     ///< the section polyline's length
  double nurbsLength = 0.0;   ///< the fitted closed NURBS curve's arc length
  double convexLength = 0.0;  ///< the tape girth: the convex envelope of the fitted curve
  std::optional<double> lsqLength{};  ///< least-squares split-and-integrate, where it applies
  double rawConvexLength = 0.0;     ///< the convex hull of the raw polyline, for comparison
  GirthFit fit = GirthFit::Interpolation;
  double fitRms = 0.0;  ///< RMS distance (mm) of the dense loop from the fitted curve
  nurbs::Curve curve;   ///< the fitted curve, 2D in the section plane's frame
  std::vector<Eigen::Vector2d> envelope{};  ///< the envelope's corners, plane frame
};

/// Measures a loop of `section` by the published method (type-value points, closed NURBS
/// with centripetal parameters and averaging knots, convex-hull correction) and by
/// split-and-integrate. Throws sartor::InvalidInput for an open contour or a loop with fewer
/// points than the fit needs.
[[nodiscard]] Girth measureGirth(const SectionContour& loop, const Plane& plane, const GirthOptions& options = {});

/// The same on a loop already in 2D (mm, counter-clockwise), e.g. an oblique contour
/// flattened by obliqueContourTo2d().
[[nodiscard]] Girth measureGirth2d(const std::vector<Eigen::Vector2d>& loop, const GirthOptions& options = {});

/// The published transform of a contour inclined across several horizontal sections (the
/// neck, an armscye) to a plane loop: x′ = x, y′ = ±√(z² + (y − y0)²) with the sign of z, in
/// our frame (the paper's section coordinate y is our z, its height z our y). y0 is the
/// height the contour is unrolled about, e.g. its lowest point's. The result is ordered
/// counter-clockwise.
[[nodiscard]] std::vector<Eigen::Vector2d> obliqueContourTo2d(const std::vector<Eigen::Vector3d>& contour, double y0);

/// Length of the least-squares split-and-integrate girth alone: the loop (plane frame,
/// counter-clockwise) is cut at the points nearest to `split` into two curves z = f(x), each
/// fitted by least squares with a cubic B-spline and its length ∫√(1 + f′²) dx integrated.
/// Empty when the loop does not split into two x-monotone-enough halves.
[[nodiscard]] std::optional<double> splitAndIntegrateLength(std::span<const Eigen::Vector2d> loop,
                                                            const std::pair<Eigen::Vector2d, Eigen::Vector2d>& split);

}  // namespace sartor::geom
