#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "sartor/geom/nurbs/curve.hpp"

namespace sartor::geom::pattern {

/// One stretch of a seam line in the plane of its piece (x, y in mm): a straight line or a
/// NURBS curve. A value type, checked on construction. Its parameter t runs from 0 at the
/// start to 1 at the end, whatever the curve's own parameter range.
///
/// "Outward" is the right-hand side of the direction of travel: the outside of a piece whose
/// outline runs counter-clockwise (x to the right, y up).
class Segment {
 public:
  /// The straight line from start to end. Throws sartor::InvalidInput for a NaN or infinite
  /// coordinate, or a line shorter than 1e-9 mm.
  [[nodiscard]] static Segment line(const Eigen::Vector2d& start, const Eigen::Vector2d& end);
  /// A NURBS curve of dimension 2, or of dimension 3 with every z = 0 (z is dropped).
  /// Throws sartor::InvalidInput for another dimension or a z ≠ 0.
  [[nodiscard]] static Segment curve(const nurbs::Curve& curve);

  [[nodiscard]] bool isLine() const { return !curve_; }
  /// The NURBS curve (2D), or none for a straight line.
  [[nodiscard]] const std::optional<nurbs::Curve>& nurbs() const { return curve_; }
  [[nodiscard]] const Eigen::Vector2d& start() const { return start_; }
  [[nodiscard]] const Eigen::Vector2d& end() const { return end_; }
  /// Arc length (mm), computed once on construction.
  [[nodiscard]] double length() const { return length_; }

  /// The point at t ∈ [0, 1] (clamped).
  [[nodiscard]] Eigen::Vector2d point(double t) const;
  /// The unit tangent at t, in the direction of travel. Where a curve's derivative
  /// vanishes, the direction towards a nearby point.
  [[nodiscard]] Eigen::Vector2d tangent(double t) const;
  /// The unit normal at t on the right of travel (outward on a counter-clockwise outline).
  [[nodiscard]] Eigen::Vector2d outwardNormal(double t) const;
  /// point(t) + widthMm · outwardNormal(t): a point of the segment's offset curve.
  [[nodiscard]] Eigen::Vector2d offsetPoint(double t, double widthMm) const;
  /// The point at arc length s from the start, 0 ≤ s ≤ length() (clamped).
  [[nodiscard]] Eigen::Vector2d pointAtLength(double s) const;

  /// The same segment run from end to start.
  [[nodiscard]] Segment reversed() const;

  /// Points from start to end (both included) such that every chord lies within
  /// toleranceMm of the segment (adaptive bisection of each knot span; a line gives its two
  /// ends). O(length / sqrt(tolerance)) points for a curve.
  [[nodiscard]] std::vector<Eigen::Vector2d> sample(double toleranceMm) const;
  /// The offset curve at widthMm outward, sampled so that its own chords lie within
  /// toleranceMm of it; its first and last points are offsetPoint(0, w) and offsetPoint(1, w).
  [[nodiscard]] std::vector<Eigen::Vector2d> sampleOffset(double widthMm, double toleranceMm) const;

 private:
  Segment(const Eigen::Vector2d& start, const Eigen::Vector2d& end, std::optional<nurbs::Curve> curve);

  [[nodiscard]] double curveParameter(double t) const;

  Eigen::Vector2d start_;
  Eigen::Vector2d end_;
  std::optional<nurbs::Curve> curve_;
  double length_ = 0.0;
};

}  // namespace sartor::geom::pattern
