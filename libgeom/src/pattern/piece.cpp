// A pattern piece: its outline checked on construction (joined, simple, counter-clockwise),
// its area by Green's theorem, its seam line sampled as a polygon.
#include "sartor/geom/pattern/piece.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "sartor/geom/error.hpp"
#include "sartor/geom/pattern/polygon.hpp"

namespace sartor::geom::pattern {
namespace {

std::string mm(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", v);
  return text;
}

std::string pointText(const Eigen::Vector2d& p) {
  return "(" + mm(p.x()) + ", " + mm(p.y()) + ")";
}

std::string edgeText(int i, const Edge& e) {
  return "edge " + std::to_string(i) + (e.name.empty() ? "" : " ('" + e.name + "')");
}

// Gauss–Legendre, 8 points on [-1, 1].
constexpr std::array<double, 4> kNodes{0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
constexpr std::array<double, 4> kWeights{0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                         0.1012285362903763};
// Each knot span is cut into this many pieces for the quadrature.
constexpr int kQuadraturePieces = 8;

// ∫ (x dy − y dx) along the segment: twice its contribution to the enclosed area.
double greenTerm(const Segment& s) {
  if (s.isLine()) return s.start().x() * s.end().y() - s.end().x() * s.start().y();
  const nurbs::Curve& c = *s.nurbs();
  std::vector<double> breaks{c.firstParameter()};
  for (const double k : c.knots()) {
    if (k > breaks.back() && k < c.lastParameter()) breaks.push_back(k);
  }
  breaks.push_back(c.lastParameter());
  auto integrand = [&](double u) {
    const Eigen::MatrixXd d = c.derivatives(u, 1);
    return d(0, 0) * d(1, 1) - d(0, 1) * d(1, 0);
  };
  double sum = 0.0;
  for (size_t k = 0; k + 1 < breaks.size(); ++k) {
    const double h = (breaks[k + 1] - breaks[k]) / kQuadraturePieces;
    for (int piece = 0; piece < kQuadraturePieces; ++piece) {
      const double mid = breaks[k] + (piece + 0.5) * h;
      for (size_t q = 0; q < kNodes.size(); ++q) {
        sum += 0.5 * h * kWeights[q] * (integrand(mid - 0.5 * h * kNodes[q]) + integrand(mid + 0.5 * h * kNodes[q]));
      }
    }
  }
  return sum;
}

// The chain's polygon and, for each of its sides, the edge it belongs to.
std::vector<Eigen::Vector2d> chainPolygon(const std::vector<Edge>& edges, double tolerance,
                                          std::vector<int>* edgeOfSide) {
  std::vector<Eigen::Vector2d> polygon;
  for (size_t e = 0; e < edges.size(); ++e) {
    for (const Segment& s : edges[e].segments) {
      const std::vector<Eigen::Vector2d> points = s.sample(tolerance);
      // The first point is the previous segment's last (within the join tolerance).
      for (size_t k = polygon.empty() ? 0 : 1; k < points.size(); ++k) {
        polygon.push_back(points[k]);
        if (edgeOfSide) edgeOfSide->push_back(static_cast<int>(e));
      }
    }
  }
  // The last point closes on the first. Each point was tagged with the edge of the side
  // that ends there, so side k (from point k to k + 1) has the tag of point k + 1.
  polygon.pop_back();
  if (edgeOfSide) edgeOfSide->erase(edgeOfSide->begin());
  return polygon;
}

}  // namespace

Piece::Piece(std::string id, std::vector<Edge> outline) : id_(std::move(id)), edges_(std::move(outline)) {
  if (id_.empty()) throw InvalidInput("a piece needs an id (it names the piece in seams)");
  const std::string piece = "piece '" + id_ + "'";
  if (edges_.empty()) throw InvalidInput(piece + " has no outline edge");
  for (int i = 0; i < nEdges(); ++i) {
    const Edge& e = edges_[static_cast<size_t>(i)];
    if (e.segments.empty()) throw InvalidInput(piece + ", " + edgeText(i, e) + " has no segment");
    checkAllowance(i, e.allowanceMm);
    for (size_t k = 0; k + 1 < e.segments.size(); ++k) {
      const double gap = (e.segments[k].end() - e.segments[k + 1].start()).norm();
      if (gap > kJoinToleranceMm) {
        throw InvalidInput(piece + ", " + edgeText(i, e) + ": segment " + std::to_string(k) + " ends at " +
                           pointText(e.segments[k].end()) + " but segment " + std::to_string(k + 1) + " starts at " +
                           pointText(e.segments[k + 1].start()) + ", " + mm(gap) +
                           " mm apart; segments must join within 0.01 mm");
      }
    }
  }
  for (int i = 0; i < nEdges(); ++i) {
    const int next = (i + 1) % nEdges();
    const Edge& e = edges_[static_cast<size_t>(i)];
    const Edge& f = edges_[static_cast<size_t>(next)];
    const double gap = (e.end() - f.start()).norm();
    if (gap > kJoinToleranceMm) {
      throw InvalidInput(piece + ": the outline is open: " + edgeText(i, e) + " ends at " + pointText(e.end()) +
                         " but " + edgeText(next, f) + " starts at " + pointText(f.start()) + ", " + mm(gap) +
                         " mm apart; edges must join within 0.01 mm");
    }
  }
  for (int i = 0; i < nEdges(); ++i) {
    const Edge& e = edges_[static_cast<size_t>(i)];
    if (!e.onFold) continue;
    const Eigen::Vector2d a = e.start();
    const Eigen::Vector2d d = (e.end() - a).normalized();
    double worst = 0.0;
    for (const Segment& s : e.segments) {
      for (const Eigen::Vector2d& p : s.sample(0.1 * kJoinToleranceMm)) {
        const Eigen::Vector2d r = p - a;
        worst = std::max(worst, std::abs(r.x() * d.y() - r.y() * d.x()));
      }
    }
    if (!(worst <= kJoinToleranceMm)) {
      throw InvalidInput(piece + ", " + edgeText(i, e) + " is on the fold but is not straight: it passes " + mm(worst) +
                         " mm from the line through its ends");
    }
  }
  std::vector<int> edgeOfSide;
  const std::vector<Eigen::Vector2d> polygon = chainPolygon(edges_, kJoinToleranceMm, &edgeOfSide);
  if (const auto crossing = findSelfCrossing(polygon)) {
    const int a = edgeOfSide[crossing->first];
    const int b = edgeOfSide[crossing->second];
    const std::string where = a == b ? edgeText(a, edges_[static_cast<size_t>(a)]) + " crosses itself"
                                     : edgeText(a, edges_[static_cast<size_t>(a)]) + " crosses " +
                                           edgeText(b, edges_[static_cast<size_t>(b)]);
    throw InvalidInput(piece + ": the outline crosses itself: " + where + " at " + pointText(crossing->point) +
                       "; a seam line must be a simple closed curve");
  }
  area_ = signedArea(edges_);
  if (area_ < 0.0) {
    throw InvalidInput(piece + ": the outline runs clockwise (signed area " + mm(area_) +
                       " mm²); outlines run counter-clockwise (reverseOutline turns one)");
  }
  if (!(area_ > 0.0)) throw InvalidInput(piece + ": the outline encloses no area");
}

const Edge& Piece::edge(int i) const {
  if (i < 0 || i >= nEdges()) {
    throw InvalidInput("piece '" + id_ + "' has no edge " + std::to_string(i) + " (it has " + std::to_string(nEdges()) +
                       " edges, numbered from 0)");
  }
  return edges_[static_cast<size_t>(i)];
}

void Piece::checkAllowance(int i, double widthMm) const {
  const Edge& e = edges_[static_cast<size_t>(i)];
  const std::string where = "piece '" + id_ + "', " + edgeText(i, e);
  if (!std::isfinite(widthMm) || widthMm < 0.0) {
    throw InvalidInput(where + ": seam allowance " + std::to_string(widthMm) + " mm; expected a width ≥ 0 mm");
  }
  if (e.onFold && widthMm != 0.0) {
    throw InvalidInput(where +
                       " is on the fold, where the cloth is folded, not cut: its seam allowance must be 0, not " +
                       mm(widthMm) + " mm");
  }
}

void Piece::setAllowance(int i, double widthMm) {
  (void)edge(i);
  checkAllowance(i, widthMm);
  edges_[static_cast<size_t>(i)].allowanceMm = widthMm;
}

void Piece::setCornerStyle(int i, CornerStyle style) {
  (void)edge(i);
  edges_[static_cast<size_t>(i)].endCorner = style;
}

double Piece::perimeter() const {
  double sum = 0.0;
  for (const Edge& e : edges_) sum += e.length();
  return sum;
}

Eigen::Vector2d Piece::pointOnEdge(int i, double s) const {
  return edge(i).pointAtLength(s);
}

std::vector<Eigen::Vector2d> Piece::outlinePolyline(double toleranceMm) const {
  return chainPolygon(edges_, toleranceMm, nullptr);
}

bool Piece::isCutOnFold() const {
  for (const Edge& e : edges_) {
    if (e.onFold) return true;
  }
  return false;
}

double signedArea(std::span<const Edge> outline) {
  double twice = 0.0;
  for (const Edge& e : outline) {
    for (const Segment& s : e.segments) twice += greenTerm(s);
  }
  return 0.5 * twice;
}

std::vector<Edge> reverseOutline(const std::vector<Edge>& outline) {
  const size_t n = outline.size();
  std::vector<Edge> reversed;
  reversed.reserve(n);
  for (size_t k = 0; k < n; ++k) {
    Edge e = outline[n - 1 - k].reversed();
    // The new edge k ends where old edge n − 1 − k started: the corner after old edge n − 2 − k.
    const CornerStyle old = outline[(2 * n - 2 - k) % n].endCorner;
    e.endCorner = old == CornerStyle::MirroredFirst    ? CornerStyle::MirroredSecond
                  : old == CornerStyle::MirroredSecond ? CornerStyle::MirroredFirst
                                                       : old;
    reversed.push_back(std::move(e));
  }
  return reversed;
}

std::vector<Edge> straightOutline(std::span<const Eigen::Vector2d> corners, double allowanceMm) {
  std::vector<Edge> edges;
  for (size_t i = 0; i < corners.size(); ++i) {
    Edge e;
    e.segments.push_back(Segment::line(corners[i], corners[(i + 1) % corners.size()]));
    e.allowanceMm = allowanceMm;
    edges.push_back(std::move(e));
  }
  return edges;
}

}  // namespace sartor::geom::pattern
