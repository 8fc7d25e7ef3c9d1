#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "sartor/geom/pattern/piece.hpp"
#include "sartor/geom/pattern/seam.hpp"

namespace sartor::geom::pattern {

/// A garment's pattern: its pieces, the seams that join them, and free metadata (the
/// measurement set it was drafted from, the size, the drafting method), as text by key.
struct Pattern {
  std::string name;
  std::vector<Piece> pieces;
  std::vector<Seam> seams;
  std::map<std::string, std::string> metadata;

  /// The piece with this id, or null. O(pieces).
  [[nodiscard]] const Piece* findPiece(std::string_view id) const;
};

struct PatternCheckOptions {
  /// A seam whose two sides differ by more than this fraction of the shorter one is
  /// reported (a sleeve cap's ease is a few per cent).
  double easeWarningRatio = 0.10;
};

/// Checks what the pieces' constructors cannot: that piece ids are unique; that each
/// piece's markings fit it (a notch on an edge it has, within the edge's length; finite
/// coordinates; a grainline of non-zero length; drill holes of positive diameter; internal
/// lines whose segments join; a quantity ≥ 1, even when mirrored); and that every seam joins
/// two distinct edges that exist and are not on the fold. Throws sartor::InvalidInput
/// naming the piece, edge or seam for the first failure.
/// Returns warnings, one sentence each: a seam whose sides differ by more than
/// options.easeWarningRatio (both lengths given), an edge sewn in two seams, a piece
/// without a grainline.
[[nodiscard]] std::vector<std::string> checkPattern(const Pattern& pattern, const PatternCheckOptions& options = {});

}  // namespace sartor::geom::pattern
