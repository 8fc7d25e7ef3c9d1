// The four block drafts, one source file each, and what the sleeve takes from the bodice.
#pragma once

#include <vector>

#include "drafting_support.hpp"
#include "sartor/geom/pattern/pattern.hpp"

namespace sartor::geom::pattern::drafting {

/// The close-fitting bodice block's pieces and seams, and where its armholes are.
struct BodiceDraft {
  std::vector<Piece> pieces;  ///< back, front
  std::vector<Seam> seams;
  int backArmholeEdge = -1;   ///< runs from the underarm up to the shoulder point
  int frontArmholeEdge = -1;  ///< runs from the shoulder point down to the underarm
  /// The armhole notches' distance from the underarm point along each armhole (mm).
  double backNotchFromUnderarmMm = 0.0;
  double frontNotchFromUnderarmMm = 0.0;
  double rightmostX = 0.0;  ///< the largest x of the front piece (for placing the sleeve)
};

[[nodiscard]] BodiceDraft draftBodice(DraftInputs& in);
[[nodiscard]] Pattern draftBodicePattern(DraftInputs& in);
[[nodiscard]] Pattern draftSleevePattern(DraftInputs& in);
[[nodiscard]] Pattern draftSkirtPattern(DraftInputs& in);
[[nodiscard]] Pattern draftTrouserPattern(DraftInputs& in);

}  // namespace sartor::geom::pattern::drafting
