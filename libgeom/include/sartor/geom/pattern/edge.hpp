#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sartor/geom/pattern/segment.hpp"

namespace sartor::geom::pattern {

/// How the seam allowances of two edges are joined at the convex corner where they meet
/// (at a reflex corner the allowance is always the true offset: the two cutting lines meet).
/// "First" is the edge that ends at the corner, "second" the one that starts there.
/// Stored values in files: see toString(); don't change them.
enum class CornerStyle {
  /// The two cutting lines extended until they meet; a mitre reaching further from the
  /// corner than the mitre limit is cut square there.
  Mitred,
  /// Each cutting line extended straight past the corner by its own allowance, the two
  /// ends joined by a straight line.
  Squared,
  /// The first edge's allowance is folded back along its seam line (a hem at the end of the
  /// side seam, a dart): its end is the mirror, across the first edge's seam line, of the
  /// second edge's cutting line, so that folded it lies along that edge's allowance
  /// (Seamly2D's "by first edge symmetry").
  MirroredFirst,
  /// The same with the roles exchanged: the second edge's allowance folds back along its
  /// seam line (Seamly2D's "by second edge symmetry").
  MirroredSecond,
};
/// "mitred", "squared", "mirrored_first", "mirrored_second".
[[nodiscard]] std::string_view toString(CornerStyle style);
/// The inverse of toString; empty for an unknown name.
[[nodiscard]] std::optional<CornerStyle> parseCornerStyle(std::string_view name);

/// One edge of a piece's outline: the seam line from one corner to the next, a chain of
/// segments each starting where the previous one ends, with the seam allowance that is cut
/// beyond it.
struct Edge {
  std::vector<Segment> segments;
  /// Seam allowance width (mm), ≥ 0: how far outside the seam line the cutting line runs.
  /// 0 cuts on the seam line.
  double allowanceMm = 10.0;
  /// The corner at the end of this edge, where the next edge starts.
  CornerStyle endCorner = CornerStyle::Mitred;
  /// The piece is cut on a fold of the cloth along this edge: it must be straight and has no
  /// allowance (the cloth is folded there, not cut).
  bool onFold = false;
  /// What the edge is called on the pattern ("side seam", "hem"); may be empty.
  std::string name;

  /// Arc length of the seam line (mm): the sum of its segments'. Needs a segment.
  [[nodiscard]] double length() const;
  /// The edge's first and last points. Need a segment.
  [[nodiscard]] Eigen::Vector2d start() const { return segments.front().start(); }
  [[nodiscard]] Eigen::Vector2d end() const { return segments.back().end(); }
  /// The point at arc length s from the edge's start (clamped to [0, length()]).
  [[nodiscard]] Eigen::Vector2d pointAtLength(double s) const;
  /// The edge run backwards (segments reversed, in reverse order); the allowance, fold flag
  /// and name are kept, the corner style too (it is the caller's to move to the other end).
  [[nodiscard]] Edge reversed() const;
};

}  // namespace sartor::geom::pattern
