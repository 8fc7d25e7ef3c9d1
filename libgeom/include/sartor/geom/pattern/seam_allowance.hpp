#pragma once

#include <Eigen/Core>
#include <vector>

#include "sartor/geom/pattern/piece.hpp"

namespace sartor::geom::pattern {

struct SeamAllowanceOptions {
  /// A mitred corner whose point would lie further from the seam line's corner than
  /// mitreLimit × the wider of its two allowances is cut square at that distance,
  /// perpendicular to the mitre (≥ 1; Clipper's and SVG's convention).
  double mitreLimit = 2.0;
  /// Chordal tolerance (mm) of curved seam lines and of their offsets.
  double toleranceMm = 0.01;
};

/// The cutting line of a piece: the closed polygon (mm, counter-clockwise, the last point
/// not repeating the first) that runs outside the seam line at each edge's own allowance.
///
/// Each segment is offset outward by its edge's allowance along its exact normals; at a
/// convex corner the two offsets are joined in the corner's style (CornerStyle); at a
/// reflex corner the offsets are cut where they cross, the true offset, with no loop. The
/// union of the piece and these bands is taken with Clipper on a grid of 1e-4 mm, and
/// vertices within 1e-3 mm of the line through their neighbours are dropped. Allowance 0
/// (and an edge on the fold) cuts on the seam line. A mirrored corner takes the fold line as
/// the folding edge's tangent at the corner, and falls back to a mitre where the two edges
/// are within 0.5° of parallel.
///
/// Throws sartor::InvalidInput for a mitre limit below 1 or a tolerance that is not positive.
/// O(n log n) in the number of sampled points.
[[nodiscard]] std::vector<Eigen::Vector2d> cuttingLine(const Piece& piece, const SeamAllowanceOptions& options = {});

}  // namespace sartor::geom::pattern
