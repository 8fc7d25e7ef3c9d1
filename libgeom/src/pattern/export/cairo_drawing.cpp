// Pattern pieces drawn with Cairo: cutting line, seam line, markings and text.
#include "cairo_drawing.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include "piece_outline.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/pattern/seam_allowance.hpp"

namespace sartor::geom::pattern::detail {
namespace {

using V = Eigen::Vector2d;

void polyline(cairo_t* cr, const std::vector<V>& points, const V& offset, bool closed) {
  if (points.empty()) return;
  cairo_move_to(cr, points[0].x() + offset.x(), points[0].y() + offset.y());
  for (size_t i = 1; i < points.size(); ++i) cairo_line_to(cr, points[i].x() + offset.x(), points[i].y() + offset.y());
  if (closed) cairo_close_path(cr);
}

void stroke(cairo_t* cr, double widthMm, std::vector<double> dashes = {}) {
  cairo_set_line_width(cr, widthMm);
  cairo_set_dash(cr, dashes.data(), static_cast<int>(dashes.size()), 0.0);
  cairo_stroke(cr);
}

/// An open arrowhead at `tip` pointing along `direction`.
void arrowhead(cairo_t* cr, const V& tip, const V& direction) {
  constexpr double kLength = 6.0;
  constexpr double kSpread = 25.0 * std::numbers::pi / 180.0;
  const V back = -direction.normalized();
  const Eigen::Rotation2Dd left(kSpread);
  const Eigen::Rotation2Dd right(-kSpread);
  const V a = tip + kLength * (left * back);
  const V b = tip + kLength * (right * back);
  cairo_move_to(cr, a.x(), a.y());
  cairo_line_to(cr, tip.x(), tip.y());
  cairo_line_to(cr, b.x(), b.y());
}

void drawPiece(cairo_t* cr, const Piece& piece, const std::string& size, const V& o) {
  cairo_set_source_rgb(cr, 0.0, 0.0, 0.0);
  polyline(cr, cuttingLine(piece), o, true);
  stroke(cr, 0.5);

  std::vector<V> seam;
  for (const OutlineVertex& v : seamLineVertices(piece, 0.02)) seam.push_back(v.point);
  polyline(cr, seam, o, true);
  stroke(cr, 0.25, {3.0, 2.0});

  for (const Edge& edge : piece.edges()) {
    if (!edge.onFold) continue;
    polyline(cr, {edge.start(), edge.end()}, o, false);
    stroke(cr, 0.35, {8.0, 2.0, 1.0, 2.0});
  }
  if (piece.grainline) {
    const V a = piece.grainline->start + o;
    const V b = piece.grainline->end + o;
    cairo_move_to(cr, a.x(), a.y());
    cairo_line_to(cr, b.x(), b.y());
    arrowhead(cr, b, b - a);
    arrowhead(cr, a, a - b);
    stroke(cr, 0.35);
  }
  if (!piece.notches.empty()) {
    for (const Notch& notch : piece.notches) {
      for (const std::vector<V>& cut : notchShape(piece, notch)) polyline(cr, cut, o, false);
    }
    stroke(cr, 0.35);
  }
  for (const InternalLine& line : piece.internalLines) {
    polyline(cr, linePoints(line.segments, 0.02), o, false);
    stroke(cr, 0.25);
  }
  for (const Dart& dart : piece.darts) {
    polyline(cr, {dart.firstLeg, dart.apex, dart.secondLeg}, o, false);
    stroke(cr, 0.25);
  }
  for (const DrillHole& hole : piece.drillHoles) {
    const V c = hole.position + o;
    const double r = hole.diameterMm / 2.0;
    cairo_new_sub_path(cr);
    cairo_arc(cr, c.x(), c.y(), r, 0.0, 2.0 * std::numbers::pi);
    cairo_move_to(cr, c.x() - 2.0 * r, c.y());
    cairo_line_to(cr, c.x() + 2.0 * r, c.y());
    cairo_move_to(cr, c.x(), c.y() - 2.0 * r);
    cairo_line_to(cr, c.x(), c.y() + 2.0 * r);
    stroke(cr, 0.25);
  }

  // Name, size and what to cut, at the middle of the piece.
  Eigen::AlignedBox2d box;
  for (const V& p : seam) box.extend(p + o);
  std::vector<std::pair<std::string, double>> lines{{displayName(piece), 5.0}, {"Size " + size, 4.0}};
  std::string cut = "Cut " + std::to_string(piece.quantity);
  if (piece.mirrored) cut += " (" + std::to_string(piece.quantity / 2) + " pairs, mirrored)";
  lines.push_back({cut, 4.0});
  if (piece.isCutOnFold()) lines.push_back({"Cut on fold", 4.0});
  double y = box.center().y() + 3.0 * static_cast<double>(lines.size());
  for (const auto& [text, height] : lines) {
    cairo_text_extents_t extents;
    cairo_set_font_size(cr, height);
    cairo_text_extents(cr, printableUtf8(text).c_str(), &extents);
    drawText(cr, V(box.center().x() - extents.x_advance / 2.0, y), height, text);
    y -= 1.5 * height;
  }
  for (const Label& label : piece.labels) drawText(cr, label.position + o, 4.0, label.text, label.rotationDeg);
}

}  // namespace

void drawText(cairo_t* cr, const V& at, double sizeMm, const std::string& text, double rotationDeg) {
  cairo_save(cr);
  cairo_translate(cr, at.x(), at.y());
  cairo_scale(cr, 1.0, -1.0);
  cairo_rotate(cr, -rotationDeg * std::numbers::pi / 180.0);
  cairo_set_font_size(cr, sizeMm);
  cairo_move_to(cr, 0.0, 0.0);
  cairo_show_text(cr, printableUtf8(text).c_str());
  cairo_new_path(cr);
  cairo_restore(cr);
}

void drawSheet(cairo_t* cr, const GradedPattern& graded, const SheetLayout& layout, const Eigen::AlignedBox2d& window) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  if (layout.testSquare && window.intersects(*layout.testSquare)) {
    const Eigen::AlignedBox2d& s = *layout.testSquare;
    cairo_set_source_rgb(cr, 0.0, 0.0, 0.0);
    cairo_rectangle(cr, s.min().x(), s.min().y(), s.sizes().x(), s.sizes().y());
    cairo_fill(cr);
    drawText(cr, V(s.min().x(), s.min().y() - 5.0), 3.5, "Test square 10 cm x 10 cm: measure it before cutting");
  }
  for (const SheetItem& item : layout.items) {
    if (!window.intersects(item.box)) continue;
    const Piece& piece = graded.patterns[static_cast<size_t>(item.size)].pieces[static_cast<size_t>(item.piece)];
    drawPiece(cr, piece, graded.sizes[static_cast<size_t>(item.size)], item.offset);
  }
}

void finishCairo(cairo_t* cr, cairo_surface_t* surface, const std::string& file) {
  const cairo_status_t drawn = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  const cairo_status_t finished = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  checkCairo(drawn, file);
  checkCairo(finished, file);
}

void checkCairo(cairo_status_t status, const std::string& file) {
  if (status != CAIRO_STATUS_SUCCESS) throw FileError(file + ": drawing failed: " + cairo_status_to_string(status));
}

}  // namespace sartor::geom::pattern::detail
