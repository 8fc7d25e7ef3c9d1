// A stretch of seam line: a straight line or a 2D NURBS curve, with its arc length, normals,
// offset points and adaptive chordal sampling.
#include "sartor/geom/pattern/segment.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sartor/geom/error.hpp"
#include "sartor/geom/nurbs/arc_length.hpp"
#include "sartor/geom/nurbs/reverse_curve.hpp"

namespace sartor::geom::pattern {
namespace {

constexpr double kShortestMm = 1e-9;
// Bisections of one piece of a knot span at most: 2^-24 of a span is below any tolerance.
constexpr int kMaxDepth = 24;
// Each knot span starts as this many pieces, so that an S-bend inside one span is seen.
constexpr int kPiecesPerSpan = 4;

std::string pointText(const Eigen::Vector2d& p) {
  return "(" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ")";
}

double distanceToChord(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// Bisects [a, b] (midpoint pm already known) until the midpoint and both quarter points lie
// within tolerance of the chord; appends the points after pa, up to and including pb.
template <class F>
void refine(const F& f, double a, double b, const Eigen::Vector2d& pa, const Eigen::Vector2d& pm,
            const Eigen::Vector2d& pb, double tolerance, int depth, std::vector<Eigen::Vector2d>& out) {
  const double m = 0.5 * (a + b);
  const Eigen::Vector2d q1 = f(0.5 * (a + m));
  const Eigen::Vector2d q3 = f(0.5 * (m + b));
  const bool flat = distanceToChord(pm, pa, pb) <= tolerance && distanceToChord(q1, pa, pb) <= tolerance &&
                    distanceToChord(q3, pa, pb) <= tolerance;
  if (flat || depth >= kMaxDepth) {
    out.push_back(pb);
    return;
  }
  refine(f, a, m, pa, q1, pm, tolerance, depth + 1, out);
  refine(f, m, b, pm, q3, pb, tolerance, depth + 1, out);
}

// The distinct knots of the curve's range as parameters t ∈ [0, 1].
std::vector<double> spanBreaks(const nurbs::Curve& c) {
  const double a = c.firstParameter();
  const double b = c.lastParameter();
  std::vector<double> breaks{0.0};
  for (const double k : c.knots()) {
    if (k > a && k < b) {
      const double t = (k - a) / (b - a);
      if (t > breaks.back()) breaks.push_back(t);
    }
  }
  breaks.push_back(1.0);
  return breaks;
}

void checkTolerance(double tolerance) {
  if (!(tolerance > 0.0) || !std::isfinite(tolerance)) {
    throw InvalidInput("chordal tolerance " + std::to_string(tolerance) + " mm, expected a positive number");
  }
}

template <class F>
std::vector<Eigen::Vector2d> sampleFunction(const F& f, const std::vector<double>& breaks, double tolerance) {
  std::vector<Eigen::Vector2d> out{f(0.0)};
  for (size_t s = 0; s + 1 < breaks.size(); ++s) {
    for (int k = 0; k < kPiecesPerSpan; ++k) {
      const double a = breaks[s] + (breaks[s + 1] - breaks[s]) * k / kPiecesPerSpan;
      const double b =
          k + 1 == kPiecesPerSpan ? breaks[s + 1] : breaks[s] + (breaks[s + 1] - breaks[s]) * (k + 1) / kPiecesPerSpan;
      const Eigen::Vector2d pa = out.back();
      refine(f, a, b, pa, f(0.5 * (a + b)), f(b), tolerance, 0, out);
    }
  }
  return out;
}

Eigen::Vector2d toPoint(const Eigen::VectorXd& v) {
  return {v(0), v(1)};
}

}  // namespace

Segment::Segment(const Eigen::Vector2d& start, const Eigen::Vector2d& end, std::optional<nurbs::Curve> curve)
    : start_(start), end_(end), curve_(std::move(curve)) {
  length_ = curve_ ? nurbs::arcLength(*curve_) : (end_ - start_).norm();
  if (!(length_ >= kShortestMm)) {
    throw InvalidInput("a segment from " + pointText(start_) + " to " + pointText(end_) + " has length " +
                       std::to_string(length_) + " mm; expected a segment longer than 1e-9 mm");
  }
}

Segment Segment::line(const Eigen::Vector2d& start, const Eigen::Vector2d& end) {
  if (!start.allFinite() || !end.allFinite()) {
    throw InvalidInput("a line from " + pointText(start) + " to " + pointText(end) +
                       ": coordinates must be finite numbers");
  }
  return {start, end, std::nullopt};
}

Segment Segment::curve(const nurbs::Curve& curve) {
  const int dim = curve.dimension();
  if (dim != 2 && dim != 3) {
    throw InvalidInput("a NURBS segment has " + std::to_string(dim) +
                       " coordinates; expected 2 (x, y) or 3 with z = 0");
  }
  nurbs::Curve planar = curve;
  if (dim == 3) {
    const double zMax = curve.controlPoints().col(2).cwiseAbs().maxCoeff();
    if (zMax > kShortestMm) {
      throw InvalidInput("a NURBS segment has a control point at z = " + std::to_string(zMax) +
                         " mm; pattern pieces are flat (z = 0)");
    }
    planar = nurbs::Curve(curve.degree(), curve.knots(), curve.controlPoints().leftCols(2), curve.weights());
  }
  const Eigen::Vector2d a = toPoint(planar.point(planar.firstParameter()));
  const Eigen::Vector2d b = toPoint(planar.point(planar.lastParameter()));
  return {a, b, std::move(planar)};
}

double Segment::curveParameter(double t) const {
  const double a = curve_->firstParameter();
  const double b = curve_->lastParameter();
  t = std::clamp(t, 0.0, 1.0);
  return t >= 1.0 ? b : a + t * (b - a);
}

Eigen::Vector2d Segment::point(double t) const {
  if (!curve_) {
    t = std::clamp(t, 0.0, 1.0);
    return t >= 1.0 ? end_ : start_ + t * (end_ - start_);
  }
  if (t <= 0.0) return start_;
  if (t >= 1.0) return end_;
  return toPoint(curve_->point(curveParameter(t)));
}

Eigen::Vector2d Segment::tangent(double t) const {
  if (!curve_) return (end_ - start_) / length_;
  const Eigen::MatrixXd d = curve_->derivatives(curveParameter(t), 1);
  const Eigen::Vector2d v(d(1, 0), d(1, 1));
  if (v.norm() > kShortestMm * std::max(1.0, length_)) return v.normalized();
  // A vanishing derivative (a repeated control point): the direction of a nearby chord.
  t = std::clamp(t, 0.0, 1.0);
  for (double h = 1e-7; h <= 0.5; h *= 10.0) {
    const Eigen::Vector2d chord = point(std::min(t + h, 1.0)) - point(std::max(t - h, 0.0));
    if (chord.norm() > 0.0) return chord.normalized();
  }
  return (end_ - start_).normalized();
}

Eigen::Vector2d Segment::outwardNormal(double t) const {
  const Eigen::Vector2d d = tangent(t);
  return {d.y(), -d.x()};
}

Eigen::Vector2d Segment::offsetPoint(double t, double widthMm) const {
  return point(t) + widthMm * outwardNormal(t);
}

Eigen::Vector2d Segment::pointAtLength(double s) const {
  if (!(s > 0.0)) return start_;
  if (s >= length_) return end_;
  if (!curve_) return start_ + (s / length_) * (end_ - start_);
  return toPoint(curve_->point(nurbs::parameterAtLength(*curve_, s)));
}

Segment Segment::reversed() const {
  if (!curve_) return {end_, start_, std::nullopt};
  return {end_, start_, nurbs::reverseCurve(*curve_)};
}

std::vector<Eigen::Vector2d> Segment::sample(double toleranceMm) const {
  checkTolerance(toleranceMm);
  if (!curve_) return {start_, end_};
  return sampleFunction([this](double t) { return point(t); }, spanBreaks(*curve_), toleranceMm);
}

std::vector<Eigen::Vector2d> Segment::sampleOffset(double widthMm, double toleranceMm) const {
  checkTolerance(toleranceMm);
  if (!curve_) return {offsetPoint(0.0, widthMm), offsetPoint(1.0, widthMm)};
  return sampleFunction([this, widthMm](double t) { return offsetPoint(t, widthMm); }, spanBreaks(*curve_),
                        toleranceMm);
}

}  // namespace sartor::geom::pattern
