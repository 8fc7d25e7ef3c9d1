// Pattern pieces as a PDF at 1:1: tiled over office sheets, or on one large-format page.
#include "sartor/geom/pattern/pdf.hpp"

#include <cairo/cairo-pdf.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "cairo_drawing.hpp"
#include "piece_outline.hpp"
#include "sartor/geom/atomic_file.hpp"
#include "sartor/geom/error.hpp"

namespace sartor::geom::pattern {
namespace {

using V = Eigen::Vector2d;

constexpr double kPointsPerMm = 72.0 / 25.4;
/// The largest page PDF readers accept (200 inches).
constexpr double kMaxPageMm = 5080.0;
/// Sheets across that an automatic layout width fills when tiling.
constexpr int kTiledColumns = 4;
/// The automatic layout width of an untiled page of office paper's kind (mm).
constexpr double kUntiledWidthMm = 1000.0;

V paperSize(Paper paper) {
  switch (paper) {
    case Paper::A4: return {210.0, 297.0};
    case Paper::Letter: return {215.9, 279.4};
    case Paper::A0: return {841.0, 1189.0};
    case Paper::Roll: break;
  }
  return {0.0, 0.0};
}

std::string mm(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f mm", v);
  return text;
}

/// A registration mark: a circle crossed by two lines, centred at p (sheet coordinates).
void registrationMark(cairo_t* cr, const V& p) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, p.x(), p.y(), 3.0, 0.0, 2.0 * std::numbers::pi);
  cairo_move_to(cr, p.x() - 6.0, p.y());
  cairo_line_to(cr, p.x() + 6.0, p.y());
  cairo_move_to(cr, p.x(), p.y() - 6.0);
  cairo_line_to(cr, p.x(), p.y() + 6.0);
}

}  // namespace

PdfReport writePdf(const GradedPattern& graded, const std::filesystem::path& file, const PrintOptions& options) {
  const std::string where = "PDF " + file.string();
  if (!(options.overlapMm >= 0.0) || !(options.marginMm >= 0.0)) {
    throw InvalidInput(where + ": overlap " + mm(options.overlapMm) + " and margin " + mm(options.marginMm) + "; expected ≥ 0");
  }
  const bool roll = options.paper == Paper::Roll;
  const bool tiled = options.tiled && !roll;
  const double m = options.marginMm;
  if (roll && !(options.rollWidthMm > 2.0 * m)) {
    throw InvalidInput(where + ": a roll " + mm(options.rollWidthMm) + " wide leaves nothing to print between margins of " + mm(m));
  }
  const V paper = roll ? V(options.rollWidthMm, 0.0) : paperSize(options.paper);
  const V window = paper - V::Constant(2.0 * m);  // printable area of a sheet
  const V step = window - V::Constant(options.overlapMm);
  if (tiled && (step.x() <= 0.0 || step.y() <= 0.0)) {
    throw InvalidInput(where + ": margins of " + mm(m) + " and an overlap of " + mm(options.overlapMm) +
                       " leave no room on a " + mm(paper.x()) + " × " + mm(paper.y()) + " sheet");
  }

  SheetLayoutOptions layoutOptions;
  layoutOptions.testSquare = true;
  layoutOptions.nested = options.nested;
  layoutOptions.widthMm = options.layoutWidthMm > 0.0 ? options.layoutWidthMm
                          : tiled                     ? kTiledColumns * step.x() + options.overlapMm
                          : roll || options.paper == Paper::A0 ? window.x()
                                                               : kUntiledWidthMm;
  PdfReport report;
  report.layout = layOutSheet(graded, layoutOptions);
  const SheetLayout& layout = report.layout;
  const double width = layout.widthMm;
  const double height = layout.heightMm;

  if (tiled) {
    report.columns = std::max(1, static_cast<int>(std::ceil((width - options.overlapMm) / step.x() - 1e-9)));
    report.rows = std::max(1, static_cast<int>(std::ceil((height - options.overlapMm) / step.y() - 1e-9)));
    report.pageWidthMm = paper.x();
    report.pageHeightMm = paper.y();
  } else if (options.paper == Paper::A0) {
    if (width > window.x() + 1e-9 || height > window.y() + 1e-9) {
      throw InvalidInput(where + ": the layout is " + mm(width) + " × " + mm(height) + ", larger than an A0 sheet's " +
                         mm(window.x()) + " × " + mm(window.y()) + " between its margins; print it tiled or on a roll");
    }
    report.pageWidthMm = paper.x();
    report.pageHeightMm = paper.y();
  } else {
    report.pageWidthMm = roll ? paper.x() : width + 2.0 * m;
    report.pageHeightMm = height + 2.0 * m;
  }
  if (report.pageWidthMm > kMaxPageMm || report.pageHeightMm > kMaxPageMm) {
    throw InvalidInput(where + ": a page of " + mm(report.pageWidthMm) + " × " + mm(report.pageHeightMm) +
                       " is beyond PDF's " + mm(kMaxPageMm) + "; print it tiled");
  }

  const std::string title = graded.base().name;
  writeFileAtomically(file, [&](const std::filesystem::path& temporary) {
    cairo_surface_t* surface = cairo_pdf_surface_create(temporary.c_str(), report.pageWidthMm * kPointsPerMm,
                                                        report.pageHeightMm * kPointsPerMm);
    cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_TITLE, title.c_str());
    cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATOR, "Sartor");
    cairo_t* cr = cairo_create(surface);
    const int pages = report.rows * report.columns;
    for (int r = 0; r < report.rows; ++r) {
      for (int c = 0; c < report.columns; ++c) {
        // The part of the sheet this page shows: [x0, x0 + w] × [yTop − h, yTop].
        const double x0 = tiled ? c * step.x() : 0.0;
        const double yTop = tiled ? height - r * step.y() : height;
        const V shown = tiled ? window : V(width, height);
        cairo_identity_matrix(cr);
        cairo_scale(cr, kPointsPerMm, kPointsPerMm);
        cairo_save(cr);
        cairo_rectangle(cr, m, m, shown.x(), shown.y());
        cairo_clip(cr);
        cairo_translate(cr, m - x0, m + yTop);
        cairo_scale(cr, 1.0, -1.0);
        const Eigen::AlignedBox2d visible(V(x0, yTop - shown.y()), V(x0 + shown.x(), yTop));
        detail::drawSheet(cr, graded, layout, visible);
        if (tiled) {
          // Marks in the overlaps, where this sheet and its neighbour both print them.
          cairo_set_source_rgb(cr, 0.0, 0.0, 0.0);
          const double half = options.overlapMm / 2.0;
          for (int k = 1; k < report.columns; ++k) {
            for (const double f : {0.25, 0.75}) registrationMark(cr, V(k * step.x() + half, yTop - f * shown.y()));
          }
          for (int k = 1; k < report.rows; ++k) {
            for (const double f : {0.25, 0.75}) registrationMark(cr, V(x0 + f * shown.x(), height - k * step.y() - half));
          }
          cairo_set_line_width(cr, 0.2);
          cairo_set_dash(cr, nullptr, 0, 0.0);
          cairo_stroke(cr);
        }
        cairo_restore(cr);
        if (tiled) {
          // The printable frame and the sheet's place in the assembly.
          cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
          cairo_rectangle(cr, m, m, shown.x(), shown.y());
          cairo_set_line_width(cr, 0.1);
          cairo_stroke(cr);
          cairo_set_source_rgb(cr, 0.0, 0.0, 0.0);
          cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
          cairo_set_font_size(cr, 3.0);
          const std::string label = "Row " + std::to_string(r + 1) + ", column " + std::to_string(c + 1) + " (sheet " +
                                    std::to_string(r * report.columns + c + 1) + " of " + std::to_string(pages) +
                                    "). Print at 100 %; overlap the sheets by " + mm(options.overlapMm) + ", marks on marks.";
          cairo_move_to(cr, m, report.pageHeightMm - m / 2.0 + 1.0);
          cairo_show_text(cr, detail::printableUtf8(label).c_str());
          const std::string corner = "R" + std::to_string(r + 1) + " C" + std::to_string(c + 1);
          cairo_move_to(cr, m, m / 2.0 + 1.0);
          cairo_show_text(cr, corner.c_str());
          cairo_new_path(cr);
        }
        cairo_show_page(cr);
      }
    }
    detail::finishCairo(cr, surface, file.string());
  });
  return report;
}

}  // namespace sartor::geom::pattern
