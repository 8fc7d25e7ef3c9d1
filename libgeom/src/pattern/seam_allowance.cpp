// The cutting line from per-edge seam allowances. Clipper offsets a whole path by one
// distance, so the allowance is built here stretch by stretch: each segment's band between
// the seam line and its exact offset, a join polygon at each convex corner in the corner's
// style, and at a mirrored corner the fold's wedge; Clipper then takes their union with the
// piece, which makes reflex corners the true offset (the bands overlap there).
#include "sartor/geom/pattern/seam_allowance.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <polyclipping/clipper.hpp>
#include <string>

#include "sartor/geom/error.hpp"

namespace sartor::geom::pattern {
namespace {

using ClipperLib::IntPoint;
using ClipperLib::Path;
using ClipperLib::Paths;

constexpr double kGridPerMm = 1e4;
// Vertices within this distance (grid units: 1e-3 mm) of the line through their neighbours
// are rounding, not shape.
constexpr double kCleanDistance = 10.0;
// Below this turn (the sine of the angle between the tangents) a corner is smooth.
constexpr double kSmoothTurn = 1e-9;
// A mirrored corner whose edges are this close to parallel has no fold line to speak of.
const double kParallelFold = std::sin(0.5 * std::numbers::pi / 180.0);

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

IntPoint onGrid(const Eigen::Vector2d& p) {
  return {static_cast<ClipperLib::cInt>(std::llround(p.x() * kGridPerMm)),
          static_cast<ClipperLib::cInt>(std::llround(p.y() * kGridPerMm))};
}

Path gridPath(const std::vector<Eigen::Vector2d>& points) {
  Path path;
  path.reserve(points.size());
  for (const Eigen::Vector2d& p : points) path.push_back(onGrid(p));
  return path;
}

// The inside of a polygon by the non-zero rule, as simple polygons oriented for union.
Paths filled(const std::vector<Eigen::Vector2d>& polygon) {
  Paths out;
  ClipperLib::SimplifyPolygon(gridPath(polygon), out, ClipperLib::pftNonZero);
  return out;
}

Paths clip(ClipperLib::ClipType type, const Paths& subject, const Paths& by) {
  ClipperLib::Clipper clipper;
  clipper.AddPaths(subject, ClipperLib::ptSubject, true);
  clipper.AddPaths(by, ClipperLib::ptClip, true);
  Paths out;
  clipper.Execute(type, out, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  return out;
}

void append(Paths& to, const Paths& more) {
  to.insert(to.end(), more.begin(), more.end());
}

// One segment of the outline with the allowance of its edge.
struct Stretch {
  const Segment* segment;
  double widthMm;
};

// Where stretch A ends and stretch B begins.
struct Corner {
  Eigen::Vector2d c;   // the seam line's corner
  Eigen::Vector2d dA;  // unit tangent arriving along A
  Eigen::Vector2d dB;  // unit tangent leaving along B
  Eigen::Vector2d nA;  // outward normals
  Eigen::Vector2d nB;
  double wA;
  double wB;
  Eigen::Vector2d eA;  // the end of A's offset
  Eigen::Vector2d sB;  // the start of B's offset
};

class AllowanceBuilder {
 public:
  AllowanceBuilder(const Piece& piece, const SeamAllowanceOptions& options) : piece_(piece), options_(options) {
    for (const Edge& e : piece.edges()) {
      for (const Segment& s : e.segments) stretches_.push_back({&s, e.onFold ? 0.0 : e.allowanceMm});
      // The style at the edge's end; corners inside an edge are mitred.
      for (size_t k = 1; k < e.segments.size(); ++k) styles_.push_back(CornerStyle::Mitred);
      styles_.push_back(e.endCorner);
    }
    cuts_.resize(stretches_.size());
  }

  std::vector<Eigen::Vector2d> build() {
    for (size_t j = 0; j < stretches_.size(); ++j) addCorner(j);
    Paths all = filled(piece_.outlinePolyline(options_.toleranceMm));
    for (size_t k = 0; k < stretches_.size(); ++k) {
      const Stretch& s = stretches_[k];
      if (!(s.widthMm > 0.0)) continue;
      std::vector<Eigen::Vector2d> band = s.segment->sample(options_.toleranceMm);
      const std::vector<Eigen::Vector2d> offset = s.segment->sampleOffset(s.widthMm, options_.toleranceMm);
      band.insert(band.end(), offset.rbegin(), offset.rend());
      Paths region = filled(band);
      if (!cuts_[k].empty()) region = clip(ClipperLib::ctDifference, region, cuts_[k]);
      append(all, region);
    }
    append(all, joins_);
    return outerBoundary(clip(ClipperLib::ctUnion, all, {}));
  }

 private:
  Corner cornerAt(size_t j) const {
    const Stretch& a = stretches_[j];
    const Stretch& b = stretches_[(j + 1) % stretches_.size()];
    Corner k;
    k.c = a.segment->end();
    k.dA = a.segment->tangent(1.0);
    k.dB = b.segment->tangent(0.0);
    k.nA = a.segment->outwardNormal(1.0);
    k.nB = b.segment->outwardNormal(0.0);
    k.wA = a.widthMm;
    k.wB = b.widthMm;
    k.eA = a.segment->offsetPoint(1.0, a.widthMm);
    k.sB = b.segment->offsetPoint(0.0, b.widthMm);
    return k;
  }

  void addCorner(size_t j) {
    const Corner k = cornerAt(j);
    if (std::max(k.wA, k.wB) <= 0.0) return;
    const double turn = cross(k.dA, k.dB);
    if (turn < -kSmoothTurn) return;  // reflex: the two bands overlap and their union is the true offset
    if (turn <= kSmoothTurn) {
      // Smooth: a step between two allowances of different widths.
      append(joins_, filled({k.c, k.eA, k.sB}));
      return;
    }
    switch (styles_[j]) {
      case CornerStyle::Mitred:
        append(joins_, filled(mitre(k)));
        return;
      case CornerStyle::Squared:
        append(joins_, filled({k.c, k.eA, k.eA + k.wA * k.dA, k.sB - k.wB * k.dB, k.sB}));
        return;
      case CornerStyle::MirroredFirst:
        fold(k, j, true);
        return;
      case CornerStyle::MirroredSecond:
        fold(k, (j + 1) % stretches_.size(), false);
        return;
    }
  }

  // The two offset lines extended to meet, cut square at the mitre limit.
  std::vector<Eigen::Vector2d> mitre(const Corner& k) const {
    const double turn = cross(k.dA, k.dB);
    const Eigen::Vector2d r = k.sB - k.eA;
    const double t = cross(r, k.dB) / turn;  // eA + t·dA = sB − s·dB
    const double s = cross(k.dA, r) / turn;
    if (t < 0.0 || s < 0.0) return {k.c, k.eA, k.sB};
    const Eigen::Vector2d p = k.eA + t * k.dA;
    const double limit = options_.mitreLimit * std::max(k.wA, k.wB);
    if ((p - k.c).norm() <= limit) return {k.c, k.eA, p, k.sB};
    // Cut by the line perpendicular to the mitre at the limit's distance from the corner.
    const Eigen::Vector2d u = (p - k.c).normalized();
    const double alongA = k.dA.dot(u);
    const double alongB = k.dB.dot(u);
    if (!(alongA > 0.0) || !(alongB < 0.0)) return {k.c, k.eA, k.sB};
    const double tA = (limit - (k.eA - k.c).dot(u)) / alongA;
    const double sB = ((k.sB - k.c).dot(u) - limit) / alongB;
    if (tA < 0.0 || sB < 0.0) return {k.c, k.eA, k.sB};
    return {k.c, k.eA, k.eA + tA * k.dA, k.sB - sB * k.dB, k.sB};
  }

  // A mirrored corner: the folding stretch's allowance ends on the mirror, across its seam
  // line (the tangent at the corner), of the other stretch's cutting line.
  void fold(const Corner& k, size_t folding, bool foldIsA) {
    const Eigen::Vector2d f = foldIsA ? k.dA : Eigen::Vector2d(-k.dB);  // along the fold line, away from the fold edge
    const Eigen::Vector2d nF = foldIsA ? k.nA : k.nB;
    const double wF = foldIsA ? k.wA : k.wB;
    const Eigen::Vector2d eF = foldIsA ? k.eA : k.sB;
    const Eigen::Vector2d sO = foldIsA ? k.sB : k.eA;  // the other's offset line passes here
    const Eigen::Vector2d l = foldIsA ? k.dB : k.dA;   // along it
    const double sine = cross(l, f);
    if (std::abs(sine) < kParallelFold) {
      append(joins_, filled(mitre(k)));
      return;
    }
    // X: where the other's cutting line meets the fold line; the mirrored line passes there too.
    const Eigen::Vector2d x = sO + (cross(k.c - sO, f) / sine) * l;
    append(joins_, filled({k.c, x, sO}));
    if (!(wF > 0.0)) return;
    // The mirrored line's direction; dividing by its component along nF below walks it into
    // the folded allowance whichever way it points.
    const Eigen::Vector2d mirrored = 2.0 * l.dot(f) * f - l;
    // The allowance beyond the corner along the fold line, less the wedge beyond the mirrored
    // line; the same wedge is cut from the folding stretch's own band.
    const double depth = 2.0 * wF + 1.0;
    const Eigen::Vector2d deep = x + (depth / mirrored.dot(nF)) * mirrored;
    const double far = std::max({(x - k.c).dot(f), (deep - k.c).dot(f), 0.0}) + wF + 1.0;
    const Paths wedge = filled({x, k.c + (far + 1.0) * f, k.c + (far + 1.0) * f + depth * nF, deep});
    append(joins_, clip(ClipperLib::ctDifference, filled({k.c, eF, eF + far * f, k.c + far * f}), wedge));
    append(cuts_[folding], wedge);
  }

  static std::vector<Eigen::Vector2d> outerBoundary(const Paths& united) {
    const Path* outer = nullptr;
    double best = 0.0;
    for (const Path& p : united) {
      const double a = ClipperLib::Area(p);
      if (a > best) best = a, outer = &p;
    }
    if (!outer) throw Error("the cutting line came out empty");
    Path cleaned;
    ClipperLib::CleanPolygon(*outer, cleaned, kCleanDistance);
    std::vector<Eigen::Vector2d> line;
    line.reserve(cleaned.size());
    for (const IntPoint& p : cleaned) line.emplace_back(p.X / kGridPerMm, p.Y / kGridPerMm);
    return line;
  }

  const Piece& piece_;
  const SeamAllowanceOptions& options_;
  std::vector<Stretch> stretches_;
  std::vector<CornerStyle> styles_;  // of the corner after each stretch
  std::vector<Paths> cuts_;          // per stretch: what a fold cuts from its band
  Paths joins_;                      // corner polygons
};

}  // namespace

std::vector<Eigen::Vector2d> cuttingLine(const Piece& piece, const SeamAllowanceOptions& options) {
  if (!(options.mitreLimit >= 1.0) || !std::isfinite(options.mitreLimit)) {
    throw InvalidInput("mitre limit " + std::to_string(options.mitreLimit) + "; expected a number ≥ 1");
  }
  if (!(options.toleranceMm > 0.0) || !std::isfinite(options.toleranceMm)) {
    throw InvalidInput("chordal tolerance " + std::to_string(options.toleranceMm) + " mm; expected a positive number");
  }
  return AllowanceBuilder(piece, options).build();
}

}  // namespace sartor::geom::pattern
