#pragma once

#include <iosfwd>

#include "sartor/geom/pattern/graded_pattern.hpp"

namespace sartor::geom::pattern {

struct PltOptions {
  /// The width of the plotter's or cutter's bed (mm): pieces are laid out on shelves across it
  /// (layOutSheet, every size).
  double widthMm = 1600.0;
  /// Draw each piece's seam line with pen 2 before it is cut.
  bool seamLines = true;
};

/// Plotter units per mm in HP-GL: 1 unit is 0.025 mm.
inline constexpr double kPltUnitsPerMm = 40.0;

/// Writes the pieces as HP-GL for cutting plotters: "IN;", then for each piece (placed as
/// layOutSheet places it with options.widthMm) its seam line with pen 2 ("SP2;"), its notches
/// as short cuts and its cutting line with pen 1 ("SP1;") last, so that the piece comes free
/// once everything on it is done; "PU;SP0;" ends. Coordinates are integer plotter units
/// (40 per mm, x to the right, y up as the pieces'), "PU x,y;" to move, "PD x,y,...;" to
/// cut or draw. Throws sartor::InvalidInput for a pattern that checkGraded() refuses,
/// sartor::FileError when the stream fails.
void writePlt(const GradedPattern& graded, std::ostream& out, const PltOptions& options = {});
/// The same for one size (named by the pattern's metadata "size", else "base").
void writePlt(const Pattern& pattern, std::ostream& out, const PltOptions& options = {});

}  // namespace sartor::geom::pattern
