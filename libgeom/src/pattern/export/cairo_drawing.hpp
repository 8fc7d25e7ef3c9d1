// Drawing pattern pieces with Cairo, shared by the SVG and PDF writers.
#pragma once

#include <cairo/cairo.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "sartor/geom/pattern/sheet_layout.hpp"

namespace sartor::geom::pattern::detail {

/// Draws the items of `layout` whose boxes meet `window` (sheet coordinates, mm), and the
/// test square. The caller's transformation maps sheet coordinates (mm, y up) to the page.
void drawSheet(cairo_t* cr, const GradedPattern& graded, const SheetLayout& layout, const Eigen::AlignedBox2d& window);

/// Text at `at` (current user coordinates, y up), upright, rotated counter-clockwise.
void drawText(cairo_t* cr, const Eigen::Vector2d& at, double sizeMm, const std::string& text, double rotationDeg = 0.0);

/// Throws sartor::FileError naming the file and what went wrong when Cairo failed.
void checkCairo(cairo_status_t status, const std::string& file);
/// Destroys the drawing context and finishes and destroys its surface (which writes the
/// file), then throws sartor::FileError naming `file` if drawing or writing failed.
void finishCairo(cairo_t* cr, cairo_surface_t* surface, const std::string& file);

}  // namespace sartor::geom::pattern::detail
