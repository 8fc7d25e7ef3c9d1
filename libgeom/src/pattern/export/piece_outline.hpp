// What the exporters share: a piece's seam line as vertices that know their corners, the
// cuts of its notches, and text made safe for the formats that carry it.
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "sartor/geom/pattern/piece.hpp"

namespace sartor::geom::pattern::detail {

/// Chordal tolerance (mm) at which the exporters sample curves: the written polylines lie
/// within it of the pieces' curves.
inline constexpr double kExportToleranceMm = 0.005;
/// How deep a notch is cut into a piece at an edge without seam allowance (mm).
inline constexpr double kNotchDepthOnSeamMm = 3.0;
/// The distance between the parallel cuts of a double or triple notch (mm).
inline constexpr double kSlitSpacingMm = 2.0;

/// One vertex of a sampled seam line: a corner (the start of an edge) or a point inside an
/// edge (a curve sample or the join of two segments).
struct OutlineVertex {
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  bool corner = false;
  int edge = 0;  ///< the edge the vertex starts or lies on
};

/// The seam line, edge 0's start first, counter-clockwise, the last vertex not repeating the
/// first; each curve sampled within toleranceMm.
[[nodiscard]] std::vector<OutlineVertex> seamLineVertices(const Piece& piece, double toleranceMm = kExportToleranceMm);

/// For each vertex of a closed polygon: whether the polygon turns there by more than
/// minAngleDeg (a corner, as opposed to a point of a sampled curve).
[[nodiscard]] std::vector<bool> turnPoints(const std::vector<Eigen::Vector2d>& polygon, double minAngleDeg = 20.0);

/// The point, unit tangent and outward unit normal at arc length s along an edge.
struct EdgeFrame {
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  Eigen::Vector2d tangent = Eigen::Vector2d::UnitX();
  Eigen::Vector2d normal = -Eigen::Vector2d::UnitY();
};
[[nodiscard]] EdgeFrame edgeFrame(const Edge& edge, double s);

/// One straight cut of a notch: from `outer` (on the cutting line, or on the seam line where
/// the edge has no allowance) to `inner` (on the seam line, or kNotchDepthOnSeamMm inside).
struct NotchCut {
  Eigen::Vector2d outer = Eigen::Vector2d::Zero();
  Eigen::Vector2d inner = Eigen::Vector2d::Zero();
};
/// The slits of a notch, across the allowance along the edge's normal: one for a slit, a V
/// or a T, two or three kSlitSpacingMm apart (centred on the notch, kept on the edge) for a
/// double or triple notch.
[[nodiscard]] std::vector<NotchCut> notchSlits(const Piece& piece, const Notch& notch);
/// The polylines that draw a notch: its slits, a V's two sides, a T's bar along the seam
/// line.
[[nodiscard]] std::vector<std::vector<Eigen::Vector2d>> notchShape(const Piece& piece, const Notch& notch);

/// An internal line's points from its first segment's start, each curve sampled.
[[nodiscard]] std::vector<Eigen::Vector2d> linePoints(const std::vector<Segment>& segments,
                                                      double toleranceMm = kExportToleranceMm);

/// The code points of UTF-8 text; a byte that does not start a valid sequence is U+FFFD.
[[nodiscard]] std::u32string decodeUtf8(std::string_view text);
/// Code points as UTF-8.
[[nodiscard]] std::string encodeUtf8(std::u32string_view text);
/// The text with invalid UTF-8 replaced by U+FFFD and control characters by spaces.
[[nodiscard]] std::string printableUtf8(std::string_view text);

/// What a piece is called on paper: its name, or its id where it has none.
[[nodiscard]] std::string displayName(const Piece& piece);

}  // namespace sartor::geom::pattern::detail
