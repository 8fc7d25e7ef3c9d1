#pragma once
// Edits of a piece by hand: a corner moved, a point of an edge found from where the mouse is.

#include <Eigen/Core>

#include "sartor/geom/pattern/piece.hpp"

namespace sartor::geom::pattern {

/// The piece with corner `corner` (where edge `corner` starts and the edge before it ends)
/// moved to `to` (mm): a line's end moves there; a curve's end moves with the control point
/// next to it, so that the curve leaves the corner in the same direction. Markings stay as
/// they are (a notch keeps its arc length along its edge, clamped to the edge's new length).
/// Throws sartor::InvalidInput naming the piece and corner for a corner it does not have, or
/// (as Piece's constructor does) when the outline would cross itself or turn clockwise.
[[nodiscard]] Piece withCornerMoved(const Piece& piece, int corner, const Eigen::Vector2d& to);

/// The piece with control point `point` of segment `segment` of edge `edge` moved to `to`
/// (mm): a NURBS curve's inner control point (neither end: the ends are where the segment
/// meets its neighbours), which reshapes the curve between its ends. Throws
/// sartor::InvalidInput naming the piece for an edge, segment or point it does not have, a
/// straight segment (it has no inner control point), or an outline that would cross itself.
[[nodiscard]] Piece withControlPointMoved(const Piece& piece, int edge, int segment, int point, const Eigen::Vector2d& to);

/// The arc length along `edge` of its point nearest `point` (mm, sampled to 0.01 mm).
[[nodiscard]] double arcLengthNearest(const Edge& edge, const Eigen::Vector2d& point);

}  // namespace sartor::geom::pattern
