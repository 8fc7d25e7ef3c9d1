#pragma once

#include <string>

namespace sartor::geom::pattern {

struct Pattern;

/// One side of a seam: an edge of a piece, sewn from its start to its end, or reversed from
/// its end to its start.
struct SeamSide {
  std::string piece;  ///< the piece's id
  int edge = 0;       ///< the edge's index in the piece's outline
  bool reversed = false;
};

/// Two edges, of two pieces (or two edges of one piece), sewn together: the first side's
/// start is sewn to the second side's start, in the directions each side gives.
struct Seam {
  std::string name;  ///< what the seam is called ("side seam"); may be empty
  SeamSide first;
  SeamSide second;
};

/// The lengths of the two sides of a seam and their difference.
struct SeamReport {
  double firstLengthMm = 0.0;
  double secondLengthMm = 0.0;
  /// first − second (mm): the ease, how much longer the first side is (and is eased in).
  double easeMm = 0.0;
};

/// The lengths of the two edges of `seam` in `pattern`. Throws sartor::InvalidInput naming
/// the seam when it refers to a piece the pattern does not have or an edge the piece does
/// not have.
[[nodiscard]] SeamReport seamReport(const Pattern& pattern, const Seam& seam);

}  // namespace sartor::geom::pattern
