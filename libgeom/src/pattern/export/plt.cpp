// Pattern pieces as HP-GL for cutting plotters.
#include "sartor/geom/pattern/plt.hpp"

#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include "piece_outline.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/pattern/seam_allowance.hpp"
#include "sartor/geom/pattern/sheet_layout.hpp"

namespace sartor::geom::pattern {
namespace {

using V = Eigen::Vector2d;

class Plotter {
 public:
  explicit Plotter(std::ostream& out) : out_(out) {}

  void pen(int number) {
    if (number != pen_) out_ << "SP" << number << ";\n";
    pen_ = number;
  }
  /// A polyline, closed back to its first point when asked.
  void path(const std::vector<V>& points, const V& offset, bool closed) {
    if (points.size() < 2) return;
    out_ << "PU" << unit(points[0].x() + offset.x()) << ',' << unit(points[0].y() + offset.y()) << ";\n";
    const size_t n = points.size() + (closed ? 1 : 0);
    for (size_t i = 1; i < n; i += kPointsPerCommand) {
      out_ << "PD";
      for (size_t k = i; k < std::min(n, i + kPointsPerCommand); ++k) {
        const V& p = points[k % points.size()];
        out_ << (k == i ? "" : ",") << unit(p.x() + offset.x()) << ',' << unit(p.y() + offset.y());
      }
      out_ << ";\n";
    }
  }

 private:
  static constexpr size_t kPointsPerCommand = 32;
  static long unit(double mm) { return std::lround(mm * kPltUnitsPerMm); }

  std::ostream& out_;
  int pen_ = 0;
};

}  // namespace

void writePlt(const GradedPattern& graded, std::ostream& out, const PltOptions& options) {
  SheetLayoutOptions layoutOptions;
  layoutOptions.widthMm = options.widthMm;
  const SheetLayout layout = layOutSheet(graded, layoutOptions);
  out << "IN;\n";
  Plotter plotter(out);
  plotter.pen(1);
  for (const SheetItem& item : layout.items) {
    const Piece& piece = graded.patterns[static_cast<size_t>(item.size)].pieces[static_cast<size_t>(item.piece)];
    if (options.seamLines) {
      plotter.pen(2);
      std::vector<V> seam;
      for (const detail::OutlineVertex& v : detail::seamLineVertices(piece)) seam.push_back(v.point);
      plotter.path(seam, item.offset, true);
    }
    plotter.pen(1);
    for (const Notch& notch : piece.notches) {
      for (const std::vector<V>& cut : detail::notchShape(piece, notch)) plotter.path(cut, item.offset, false);
    }
    plotter.path(cuttingLine(piece), item.offset, true);
  }
  out << "PU;SP0;\n";
  out.flush();
  if (!out) throw FileError("HP-GL: writing the pattern '" + graded.base().name + "' failed");
}

void writePlt(const Pattern& pattern, std::ostream& out, const PltOptions& options) {
  const auto size = pattern.metadata.find("size");
  writePlt(singleSize(pattern, size != pattern.metadata.end() && !size->second.empty() ? size->second : "base"), out, options);
}

}  // namespace sartor::geom::pattern
