#pragma once

#include <filesystem>

#include "sartor/geom/pattern/sheet_layout.hpp"

namespace sartor::geom::pattern {

/// Writes the pieces (every size, laid out by layOutSheet with `layout`) as an SVG at 1:1:
/// width and height in mm, user units of the viewBox in mm. Each piece is drawn as in the
/// PDF (see writePdf): its cutting line, seam line (dashed), fold line, grainline with
/// arrows, notches, internal lines, darts, drill holes, its labels and its name, size and
/// quantity. Drawn with Cairo; the file is written atomically. Throws sartor::InvalidInput
/// for a pattern that checkGraded() refuses, sartor::FileError when the file cannot be
/// written.
void writeSvg(const GradedPattern& graded, const std::filesystem::path& file, const SheetLayoutOptions& layout = {});

}  // namespace sartor::geom::pattern
