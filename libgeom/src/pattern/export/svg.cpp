// Pattern pieces as an SVG at 1:1 (mm), drawn with Cairo.
#include "sartor/geom/pattern/svg.hpp"

#include <cairo/cairo-svg.h>

#include "cairo_drawing.hpp"
#include "sartor/geom/atomic_file.hpp"

namespace sartor::geom::pattern {

void writeSvg(const GradedPattern& graded, const std::filesystem::path& file, const SheetLayoutOptions& layoutOptions) {
  const SheetLayout layout = layOutSheet(graded, layoutOptions);
  writeFileAtomically(file, [&](const std::filesystem::path& temporary) {
    // With the document unit mm, Cairo's "points" of the surface are the SVG's mm.
    cairo_surface_t* surface = cairo_svg_surface_create(temporary.c_str(), layout.widthMm, layout.heightMm);
    cairo_svg_surface_set_document_unit(surface, CAIRO_SVG_UNIT_MM);
    cairo_t* cr = cairo_create(surface);
    cairo_translate(cr, 0.0, layout.heightMm);
    cairo_scale(cr, 1.0, -1.0);
    detail::drawSheet(cr, graded, layout, Eigen::AlignedBox2d(Eigen::Vector2d::Zero(), Eigen::Vector2d(layout.widthMm, layout.heightMm)));
    detail::finishCairo(cr, surface, file.string());
  });
}

}  // namespace sartor::geom::pattern
