#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "sartor/geom/pattern/graded_pattern.hpp"

namespace sartor::geom::pattern {

/// One piece of one size placed on a sheet: drawn at its own coordinates plus `offset`.
struct SheetItem {
  int size = 0;   ///< index into GradedPattern::sizes
  int piece = 0;  ///< index into that size's Pattern::pieces
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();
  /// What the placed piece covers (mm, sheet coordinates): its cutting line and markings.
  Eigen::AlignedBox2d box;
};

/// Pieces laid out on a sheet without overlap. Sheet coordinates are mm, x to the right and
/// y up like the pieces' own, the sheet spanning [0, widthMm] × [0, heightMm]; the first
/// shelf is at the top.
struct SheetLayout {
  std::vector<SheetItem> items;
  /// The printed 10 cm test square, when asked for: at the top left, before the pieces.
  std::optional<Eigen::AlignedBox2d> testSquare;
  double widthMm = 0.0;
  double heightMm = 0.0;
};

struct SheetLayoutOptions {
  /// The width the shelves are filled to (mm); a piece wider than it gets a shelf of its own
  /// and widens the sheet.
  double widthMm = 1000.0;
  /// The space between pieces and around the sheet's border (mm).
  double gapMm = 10.0;
  /// Only the base size (a cutting room's DXF nest), or every size one after the other.
  bool baseSizeOnly = false;
  /// Reserve a 10 cm test square (and its caption) at the top left.
  bool testSquare = false;
  /// The graded nest: each piece placed once with every size drawn over each other at that
  /// place, stacked at their nestAnchor() (the fold, where the piece is cut on one), as a
  /// pattern maker checks a grade; otherwise every size of every piece has a place of its own.
  bool nested = false;
};

/// Where the sizes of a piece are stacked in a graded nest: the start of its first edge on
/// the fold (the centre line a cut-on-fold piece grows from), else the start of its first edge.
[[nodiscard]] Eigen::Vector2d nestAnchor(const Piece& piece);

/// The side of the test square (mm).
inline constexpr double kTestSquareMm = 100.0;

/// A shelf layout by bounding boxes: items in order (sizes in order, each size's pieces in
/// order) left to right on shelves, a new shelf below when the next piece does not fit the
/// width. Simple and predictable, not a marker: it does not rotate pieces nor fill gaps.
/// Throws sartor::InvalidInput for a width or gap that is not positive, or a graded pattern
/// that checkGraded() refuses. O(pieces × cutting-line points).
[[nodiscard]] SheetLayout layOutSheet(const GradedPattern& graded, const SheetLayoutOptions& options = {});

}  // namespace sartor::geom::pattern
