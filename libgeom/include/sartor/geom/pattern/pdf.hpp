#pragma once

#include <filesystem>

#include "sartor/geom/pattern/sheet_layout.hpp"

namespace sartor::geom::pattern {

/// Paper: A4 (210 × 297 mm) and Letter (215.9 × 279.4 mm) for home and office printers, A0
/// (841 × 1189 mm) and a roll for large-format plotters.
enum class Paper { A4, Letter, A0, Roll };

struct PrintOptions {
  Paper paper = Paper::A4;
  /// How far neighbouring sheets of a tiled print overlap (mm, ≥ 0).
  double overlapMm = 10.0;
  /// Tile the layout over sheets of the paper (A4, Letter, A0), or print it on one page as
  /// large as the layout (a roll is never tiled: its width is rollWidthMm, its length the
  /// layout's; A0 untiled is one A0 sheet, which the layout must fit).
  bool tiled = true;
  /// The width of the roll (mm); 914 mm is 36 inches.
  double rollWidthMm = 914.0;
  /// The margin the printer cannot print in, on every side of a sheet (mm, ≥ 0).
  double marginMm = 10.0;
  /// The width the pieces are laid out to (mm); 0 chooses it: four sheets across when tiled,
  /// the printable width of the roll or the A0 sheet otherwise.
  double layoutWidthMm = 0.0;
  /// The sizes of a graded pattern drawn over each other, piece by piece (SheetLayoutOptions::nested).
  bool nested = false;
};

/// What writePdf printed.
struct PdfReport {
  SheetLayout layout;
  int rows = 1;     ///< of sheets (1 untiled)
  int columns = 1;  ///< of sheets (1 untiled)
  double pageWidthMm = 0.0;
  double pageHeightMm = 0.0;
};

/// Writes the pieces (every size) as a PDF at 1:1, laid out by layOutSheet with a 10 cm test
/// square at the top left (on the first page) to check the printer's scale. Tiled, the layout
/// is cut into sheets row by row from the top left; sheets overlap by overlapMm, crossed
/// circles in the overlaps are registration marks that meet when the sheets are assembled,
/// and each sheet says its row and column in its margin. Each piece is drawn with its cutting
/// line (solid), seam line (dashed), fold line (dash-dot, "cut on fold"), grainline with
/// arrows, notches, internal lines, darts, drill holes, labels, and its name, size and
/// quantity. Drawn with Cairo; the file is written atomically.
/// Throws sartor::InvalidInput for a pattern that checkGraded() refuses, a negative overlap
/// or margin, an overlap or margin that leaves no room on the sheet, a layout larger than an
/// untiled A0 sheet, or a page beyond PDF's 5080 mm; sartor::FileError when the file cannot be
/// written.
PdfReport writePdf(const GradedPattern& graded, const std::filesystem::path& file, const PrintOptions& options = {});

}  // namespace sartor::geom::pattern
