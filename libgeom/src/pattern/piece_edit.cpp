#include "sartor/geom/pattern/piece_edit.hpp"

#include <algorithm>
#include <limits>
#include <string>

#include "sartor/geom/error.hpp"

namespace sartor::geom::pattern {
namespace {

// The segment with its start (atStart) or its end moved by `by`.
Segment moved(const Segment& s, bool atStart, const Eigen::Vector2d& by) {
  if (s.isLine()) return atStart ? Segment::line(s.start() + by, s.end()) : Segment::line(s.start(), s.end() + by);
  const nurbs::Curve& c = *s.nurbs();
  Eigen::MatrixXd points = c.controlPoints();
  const Eigen::Index n = points.rows();
  // The end point and its neighbour (when the curve has more than two points): the
  // direction the curve leaves the corner in stays.
  const Eigen::Index end = atStart ? 0 : n - 1, next = atStart ? 1 : n - 2;
  points.row(end).head<2>() += by.transpose();
  if (n > 2) points.row(next).head<2>() += by.transpose();
  return Segment::curve(nurbs::Curve(c.degree(), c.knots(), points, c.weights()));
}

// The piece with these edges and `piece`'s markings and cutting instructions.
Piece withEdges(const Piece& piece, std::vector<Edge> edges) {
  Piece out(piece.id(), std::move(edges));
  out.name = piece.name;
  out.notches = piece.notches;
  for (Notch& notch : out.notches) {
    if (notch.edge >= 0 && notch.edge < out.nEdges()) notch.positionMm = std::clamp(notch.positionMm, 0.0, out.edgeLength(notch.edge));
  }
  out.grainline = piece.grainline;
  out.darts = piece.darts;
  out.drillHoles = piece.drillHoles;
  out.internalLines = piece.internalLines;
  out.labels = piece.labels;
  out.quantity = piece.quantity;
  out.mirrored = piece.mirrored;
  return out;
}

}  // namespace

Piece withControlPointMoved(const Piece& piece, int edge, int segment, int point, const Eigen::Vector2d& to) {
  const std::string where = "piece '" + piece.id() + "', edge " + std::to_string(edge) + ", segment " + std::to_string(segment);
  if (edge < 0 || edge >= piece.nEdges()) throw InvalidInput("piece '" + piece.id() + "' has no edge " + std::to_string(edge));
  std::vector<Edge> edges = piece.edges();
  auto& segments = edges[static_cast<size_t>(edge)].segments;
  if (segment < 0 || segment >= static_cast<int>(segments.size())) throw InvalidInput(where + ": the edge has " + std::to_string(segments.size()) + " segments");
  const Segment& s = segments[static_cast<size_t>(segment)];
  if (s.isLine()) throw InvalidInput(where + " is straight: it has no control point to move (move a corner)");
  const nurbs::Curve& c = *s.nurbs();
  Eigen::MatrixXd points = c.controlPoints();
  if (point < 1 || point > points.rows() - 2) {
    throw InvalidInput(where + ": its inner control points are 1 to " + std::to_string(points.rows() - 2) + ", not " + std::to_string(point));
  }
  if (!to.allFinite()) throw InvalidInput(where + ": a control point moved to a point that is not finite");
  points.row(point).head<2>() = to.transpose();
  segments[static_cast<size_t>(segment)] = Segment::curve(nurbs::Curve(c.degree(), c.knots(), points, c.weights()));
  return withEdges(piece, std::move(edges));
}

Piece withCornerMoved(const Piece& piece, int corner, const Eigen::Vector2d& to) {
  const int n = piece.nEdges();
  if (corner < 0 || corner >= n) {
    throw InvalidInput("piece '" + piece.id() + "' has corners 0 to " + std::to_string(n - 1) + ", not " + std::to_string(corner));
  }
  if (!to.allFinite()) throw InvalidInput("piece '" + piece.id() + "': corner " + std::to_string(corner) + " moved to a point that is not finite");
  std::vector<Edge> edges = piece.edges();
  const Eigen::Vector2d by = to - edges[static_cast<size_t>(corner)].start();
  Edge& starting = edges[static_cast<size_t>(corner)];
  starting.segments.front() = moved(starting.segments.front(), true, by);
  Edge& ending = edges[static_cast<size_t>((corner + n - 1) % n)];
  ending.segments.back() = moved(ending.segments.back(), false, by);
  return withEdges(piece, std::move(edges));
}

double arcLengthNearest(const Edge& edge, const Eigen::Vector2d& point) {
  // The nearest of the edge's chords (sampled to 0.1 mm), then the arc length refined on the
  // edge itself by a ternary search of the distance either side (unimodal so near), so that
  // edge.pointAtLength() of the result is the nearest point.
  double best = std::numeric_limits<double>::infinity(), at = 0.0, along = 0.0, step = 0.0;
  for (const Segment& s : edge.segments) {
    const std::vector<Eigen::Vector2d> p = s.sample(0.1);
    for (size_t i = 0; i + 1 < p.size(); ++i) {
      const Eigen::Vector2d d = p[i + 1] - p[i];
      const double l = d.norm();
      const double t = l > 0.0 ? std::clamp((point - p[i]).dot(d) / (l * l), 0.0, 1.0) : 0.0;
      const double dist = (p[i] + t * d - point).norm();
      if (dist < best) best = dist, at = along + t * l, step = l;
      along += l;
    }
  }
  const double length = edge.length();
  if (!(along > 0.0)) return 0.0;
  at *= length / along;  // (the chords are a little shorter than the curve)
  double lo = std::max(0.0, at - 2.0 * step - 0.1), hi = std::min(length, at + 2.0 * step + 0.1);
  const auto distance = [&](double s) { return (edge.pointAtLength(s) - point).norm(); };
  for (int k = 0; k < 60 && hi - lo > 1e-6; ++k) {
    const double a = lo + (hi - lo) / 3.0, b = hi - (hi - lo) / 3.0;
    (distance(a) < distance(b) ? hi : lo) = distance(a) < distance(b) ? b : a;
  }
  return std::clamp(0.5 * (lo + hi), 0.0, length);
}

}  // namespace sartor::geom::pattern
