#pragma once

#include <Eigen/Core>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "sartor/geom/pattern/edge.hpp"
#include "sartor/geom/pattern/markings.hpp"

namespace sartor::geom::pattern {

/// Segments and edges must join within this distance (mm).
inline constexpr double kJoinToleranceMm = 0.01;

/// A pattern piece: the shape of one part of a garment as it is cut from flat cloth, in its
/// own plane (x, y in mm). Its outline is the seam line, a closed chain of edges running
/// counter-clockwise; each edge carries its seam allowance, and the cutting line
/// (cuttingLine()) runs that far outside it.
///
/// The outline is checked on construction and stays valid; the markings and cutting
/// instructions are plain data, checked against it by checkPattern().
class Piece {
 public:
  /// id: non-empty, names the piece in seams and messages. outline: its edges in order, the
  /// first starting where the last ends. Throws sartor::InvalidInput naming the piece and
  /// the edge when there is no edge or an edge has no segment; when segments (inside an edge,
  /// from one edge to the next, or from the last back to the first) do not join within
  /// kJoinToleranceMm; when the outline crosses or touches itself; when it runs clockwise
  /// (it is refused, not turned, since seams and notches refer to its edges by index and
  /// length: reverseOutline() gives the counter-clockwise outline and says how they move);
  /// when an allowance is negative or not finite; or when an edge on the fold is not
  /// straight or has an allowance.
  Piece(std::string id, std::vector<Edge> outline);

  [[nodiscard]] const std::string& id() const { return id_; }
  [[nodiscard]] const std::vector<Edge>& edges() const { return edges_; }
  [[nodiscard]] int nEdges() const { return static_cast<int>(edges_.size()); }
  /// Edge i; throws sartor::InvalidInput naming the piece for an index out of range.
  [[nodiscard]] const Edge& edge(int i) const;

  /// Sets edge i's seam allowance (mm, ≥ 0; 0 on a fold edge), checked as on construction.
  void setAllowance(int edge, double widthMm);
  /// Sets the style of the corner at the end of edge i.
  void setCornerStyle(int edge, CornerStyle style);

  /// The arc length of edge i's seam line (mm).
  [[nodiscard]] double edgeLength(int edge) const { return this->edge(edge).length(); }
  /// The length of the whole seam line (mm).
  [[nodiscard]] double perimeter() const;
  /// The area inside the seam line (mm², > 0), by Green's theorem: exact for lines, Gauss–
  /// Legendre quadrature on each curve's knot spans. Computed on construction.
  [[nodiscard]] double area() const { return area_; }
  /// The point at arc length s along edge i from its start (clamped to the edge).
  [[nodiscard]] Eigen::Vector2d pointOnEdge(int edge, double s) const;
  /// The seam line as a closed polygon (counter-clockwise, the last point not repeating the
  /// first), each curve sampled so that every chord lies within toleranceMm of it.
  [[nodiscard]] std::vector<Eigen::Vector2d> outlinePolyline(double toleranceMm = 0.01) const;
  /// True when an edge is on the fold.
  [[nodiscard]] bool isCutOnFold() const;

  /// What the piece is called on the pattern ("front", "sleeve"); may be empty.
  std::string name;
  std::vector<Notch> notches;
  std::optional<Grainline> grainline;
  std::vector<Dart> darts;
  std::vector<DrillHole> drillHoles;
  std::vector<InternalLine> internalLines;
  std::vector<Label> labels;
  /// How many are cut (≥ 1).
  int quantity = 1;
  /// Half of them are cut mirrored, as left and right pairs ("cut 2" of a sleeve, a pair):
  /// the quantity must then be even.
  bool mirrored = false;

 private:
  void checkAllowance(int edge, double widthMm) const;

  std::string id_;
  std::vector<Edge> edges_;
  double area_ = 0.0;
};

/// The signed area enclosed by a closed chain of edges (mm², positive counter-clockwise),
/// by Green's theorem as Piece::area(); for checking an outline before making a piece.
[[nodiscard]] double signedArea(std::span<const Edge> outline);

/// The same outline run the other way: edge i becomes edge n − 1 − i, each reversed, and the
/// corner styles move with their corners (MirroredFirst and MirroredSecond exchange). What
/// refers to the edges is the caller's to move: a notch at s on an edge of length L goes to
/// L − s on the new index, and a seam's side flips its direction.
[[nodiscard]] std::vector<Edge> reverseOutline(const std::vector<Edge>& outline);

/// An outline of straight edges through the corners in order (the last joins the first),
/// each with the same allowance and mitred corners.
[[nodiscard]] std::vector<Edge> straightOutline(std::span<const Eigen::Vector2d> corners, double allowanceMm = 10.0);

}  // namespace sartor::geom::pattern
