#pragma once
// A pattern written for the cutting room or the print shop, in each format the CLI and the
// workstation offer, and read back from a DXF or a pattern JSON file.

#include <filesystem>
#include <optional>
#include <string_view>
#include <vector>

#include "sartor/geom/pattern/graded_pattern.hpp"
#include "sartor/geom/pattern/pdf.hpp"

namespace sartor::core {

enum class PatternFormat { DxfAama, DxfAstm, Svg, Pdf, Plt };
/// "dxf-aama", "dxf-astm", "svg", "pdf", "plt".
[[nodiscard]] std::string_view toString(PatternFormat format);
[[nodiscard]] std::optional<PatternFormat> parsePatternFormat(std::string_view name);

struct PatternExportOptions {
  geom::pattern::PrintOptions print;  ///< PDF: paper, overlap, tiled or one sheet
  /// SVG and PDF: the sizes of a graded pattern drawn over each other, piece by piece.
  bool nested = true;
};

/// What was written.
struct PatternExport {
  std::vector<std::filesystem::path> files;  ///< the file, and a DXF's companion .rul
  int pages = 0;                             ///< PDF: sheets
  int rows = 0, columns = 0;                 ///< PDF: how the sheets are assembled
};

/// Writes `graded` to `file` in `format`, atomically: DXF-AAMA (with its .rul grade rules
/// beside it when there is more than one size), DXF-ASTM (always with its .rul), SVG and PDF
/// at 1:1 (the PDF tiled with overlap, registration marks and a 10 cm test square, or one
/// sheet), HP-GL/PLT for cutting plotters. Throws what the writers throw: sartor::InvalidInput
/// for a pattern they refuse, sartor::FileError for a file that cannot be written.
PatternExport exportPattern(const geom::pattern::GradedPattern& graded, const std::filesystem::path& file, PatternFormat format,
                            const PatternExportOptions& options = {});

/// A pattern file read: a graded pattern JSON, one size's pattern JSON (its "size" metadata
/// naming it, else "base"), or a DXF-AAMA/ASTM. Throws sartor::FileError for a file that
/// cannot be read, sartor::InvalidInput naming the file for one that is not a pattern.
[[nodiscard]] geom::pattern::GradedPattern readPatternFile(const std::filesystem::path& file);

}  // namespace sartor::core
