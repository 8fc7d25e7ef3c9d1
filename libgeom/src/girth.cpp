// Girths after the published method of digital anthropometry: the section loop represented by
// type-value points, a closed NURBS curve through them (centripetal parameterization,
// averaging knots), corrected with a convex hull so that concavities are spanned as a tape
// measure spans them.
#include "sartor/geom/girth.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "sartor/geom/convex_envelope.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/nurbs/approximation.hpp"
#include "sartor/geom/nurbs/arc_length.hpp"
#include "sartor/geom/nurbs/conics.hpp"
#include "sartor/geom/nurbs/interpolation.hpp"

namespace sartor::geom {
namespace {

// The loop resampled at `count` points equally spaced along its length, from point `start`.
Eigen::MatrixXd resampleLoop(const std::vector<Eigen::Vector2d>& q, size_t start, int count) {
  const size_t n = q.size();
  std::vector<double> cumulative(n + 1, 0.0);
  for (size_t k = 0; k < n; ++k) cumulative[k + 1] = cumulative[k] + (q[(start + k + 1) % n] - q[(start + k) % n]).norm();
  const double total = cumulative[n];
  Eigen::MatrixXd out(count, 2);
  size_t k = 0;
  for (int i = 0; i < count; ++i) {
    const double s = total * i / count;
    while (k + 1 < n && cumulative[k + 1] <= s) ++k;
    const double span = cumulative[k + 1] - cumulative[k];
    const double t = span > 0 ? (s - cumulative[k]) / span : 0.0;
    const Eigen::Vector2d p = (1 - t) * q[(start + k) % n] + t * q[(start + k + 1) % n];
    out.row(i) = p.transpose();
  }
  return out;
}

// RMS distance of the dense loop from the curve, the curve taken as a fine polyline and each
// loop point searched for near where its share of the length puts it.
double rmsDistance(const std::vector<Eigen::Vector2d>& q, size_t start, const nurbs::Curve& curve) {
  const int m = std::max<int>(256, 8 * static_cast<int>(q.size() / 8));
  std::vector<Eigen::Vector2d> c(static_cast<size_t>(m));
  const double a = curve.firstParameter(), b = curve.lastParameter();
  std::vector<double> cumulative(static_cast<size_t>(m) + 1, 0.0);
  std::array<double, 2> xy{};
  for (int i = 0; i < m; ++i) {
    curve.point(a + (b - a) * i / m, xy);
    c[static_cast<size_t>(i)] = {xy[0], xy[1]};
  }
  for (int i = 0; i < m; ++i) cumulative[static_cast<size_t>(i) + 1] = cumulative[static_cast<size_t>(i)] + (c[static_cast<size_t>((i + 1) % m)] - c[static_cast<size_t>(i)]).norm();
  const size_t n = q.size();
  double loopLength = 0.0;
  for (size_t k = 0; k < n; ++k) loopLength += (q[(k + 1) % n] - q[k]).norm();
  // The loop and the curve run alike, so each point's foot lies near where its share of the
  // length puts it: a small window keeps this O(n).
  const int window = std::max(12, m / 48);
  double sumSq = 0.0, along = 0.0;
  size_t guess = 0;
  for (size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d& p = q[(start + k) % n];
    const double share = along / loopLength * cumulative.back();
    while (guess + 1 < static_cast<size_t>(m) && cumulative[guess + 1] < share) ++guess;
    double best = std::numeric_limits<double>::infinity();
    for (int d = -window; d <= window; ++d) {
      const auto i = static_cast<size_t>(((static_cast<int>(guess) + d) % m + m) % m);
      const Eigen::Vector2d& s0 = c[i];
      const Eigen::Vector2d& s1 = c[(i + 1) % static_cast<size_t>(m)];
      const Eigen::Vector2d e = s1 - s0;
      const double t = e.squaredNorm() > 0 ? std::clamp((p - s0).dot(e) / e.squaredNorm(), 0.0, 1.0) : 0.0;
      best = std::min(best, (s0 + t * e - p).squaredNorm());
    }
    sumSq += best;
    along += (q[(start + k + 1) % n] - p).norm();
  }
  return std::sqrt(sumSq / static_cast<double>(n));
}

}  // namespace

std::string_view toString(GirthFit fit) { return fit == GirthFit::Interpolation ? "interpolation" : "approximation"; }

Girth measureGirth(const SectionContour& loop, const Plane& plane, const GirthOptions& options) {
  if (!loop.isLoop()) throw InvalidInput("girth: the contour is open (no bridging within the gap limit closes it)");
  return measureGirth2d(contourInPlane(loop, plane), options);
}

std::vector<Eigen::Vector2d> obliqueContourTo2d(const std::vector<Eigen::Vector3d>& contour, double y0) {
  std::vector<Eigen::Vector2d> q;
  q.reserve(contour.size());
  for (const Eigen::Vector3d& p : contour) {
    const double r = std::hypot(p.z(), p.y() - y0);
    q.emplace_back(p.x(), p.z() >= 0.0 ? r : -r);
  }
  double twice = 0.0;
  for (size_t i = 0; i < q.size(); ++i) twice += q[i].x() * q[(i + 1) % q.size()].y() - q[(i + 1) % q.size()].x() * q[i].y();
  if (twice < 0.0) std::reverse(q.begin(), q.end());
  return q;
}

Girth measureGirth2d(const std::vector<Eigen::Vector2d>& loop, const GirthOptions& options) {
  // A point repeated next to itself (two of a mesh's vertices at one place, as a filled hole's
  // patch may leave them) is one point: the fits' chords between points must not be zero.
  std::vector<Eigen::Vector2d> q;
  q.reserve(loop.size());
  for (const Eigen::Vector2d& p : loop) {
    if (q.empty() || (p - q.back()).norm() > 1e-9) q.push_back(p);
  }
  while (q.size() > 1 && (q.front() - q.back()).norm() <= 1e-9) q.pop_back();
  if (static_cast<int>(q.size()) < 8 || options.typeValuePoints < 4) {
    throw InvalidInput("girth: a loop of " + std::to_string(q.size()) + " points and " + std::to_string(options.typeValuePoints) +
                       " type-value points; expected at least 8 and 4");
  }
  Girth girth{.curve = nurbs::circle(Eigen::Vector2d::Zero(), 1.0)};
  for (size_t k = 0; k < q.size(); ++k) girth.rawLength += (q[(k + 1) % q.size()] - q[k]).norm();

  // Start at the frontmost point, as the envelope scan does, so results do not depend on
  // where the mesh's chaining began.
  size_t start = 0;
  for (size_t k = 1; k < q.size(); ++k) {
    if (q[k].y() > q[start].y() || (q[k].y() == q[start].y() && q[k].x() < q[start].x())) start = k;
  }
  const Eigen::MatrixXd typeValues = resampleLoop(q, start, options.typeValuePoints);
  girth.curve = nurbs::interpolateClosed(typeValues, 3, nurbs::Parameterization::Centripetal).curve;
  girth.fitRms = rmsDistance(q, start, girth.curve);
  // At least four of the loop's points to a control point: with 30 control points on a
  // limb's loop of 60 points (a wrist, the armscye) the least-squares curve still followed a
  // scan's noise from point to point, and its envelope rode the noise's peaks (+4 mm).
  const int nControl = std::min(options.approximationControlPoints, std::max(8, static_cast<int>(q.size()) / 4));
  if (girth.fitRms > options.noiseThreshold && static_cast<int>(q.size()) > nControl + 3) {
    // A noisy section: a periodic least-squares curve of the whole dense loop smooths it.
    Eigen::MatrixXd dense(static_cast<Eigen::Index>(q.size()), 2);
    for (size_t k = 0; k < q.size(); ++k) dense.row(static_cast<Eigen::Index>(k)) = q[(start + k) % q.size()].transpose();
    nurbs::ApproximationOptions approx;
    approx.closed = true;
    approx.nControlPoints = nControl;
    girth.curve = nurbs::approximate(dense, approx).curve;
    girth.fit = GirthFit::Approximation;
    girth.fitRms = rmsDistance(q, start, girth.curve);
  }
  girth.nurbsLength = nurbs::arcLength(girth.curve, 1e-10);

  // The tape: the convex envelope of the fitted curve, sampled finely.
  std::vector<Eigen::Vector2d> samples(static_cast<size_t>(options.envelopeSamples));
  const double a = girth.curve.firstParameter(), b = girth.curve.lastParameter();
  std::array<double, 2> xy{};
  for (int i = 0; i < options.envelopeSamples; ++i) {
    girth.curve.point(a + (b - a) * i / options.envelopeSamples, xy);
    samples[static_cast<size_t>(i)] = {xy[0], xy[1]};
  }
  ConvexEnvelope envelope = convexEnvelope(samples);
  girth.convexLength = envelope.length;
  girth.envelope = std::move(envelope.points);
  girth.rawConvexLength = convexEnvelope(q).length;

  std::pair<Eigen::Vector2d, Eigen::Vector2d> split;
  if (options.splitPoints) {
    split = *options.splitPoints;
  } else {
    const auto [lo, hi] = std::minmax_element(q.begin(), q.end(), [](const auto& p, const auto& r) { return p.x() < r.x(); });
    split = {*hi, *lo};
  }
  girth.lsqLength = splitAndIntegrateLength(q, split);
  return girth;
}

}  // namespace sartor::geom
