// A shelf layout of pattern pieces by their bounding boxes, for printing, plotting and the
// insertion points of a DXF.
#include "sartor/geom/pattern/sheet_layout.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

#include "piece_outline.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/pattern/seam_allowance.hpp"

namespace sartor::geom::pattern {
namespace {

using V = Eigen::Vector2d;

/// Room left around what a piece covers for line widths and text (mm).
constexpr double kPadMm = 2.0;
/// The test square's caption below it (mm).
constexpr double kCaptionMm = 12.0;

Eigen::AlignedBox2d pieceBox(const Piece& piece) {
  Eigen::AlignedBox2d box;
  for (const V& p : cuttingLine(piece)) box.extend(p);
  for (const detail::OutlineVertex& v : detail::seamLineVertices(piece, 0.05)) box.extend(v.point);
  if (piece.grainline) {
    box.extend(piece.grainline->start);
    box.extend(piece.grainline->end);
  }
  for (const DrillHole& h : piece.drillHoles) {
    box.extend(h.position + V::Constant(h.diameterMm));
    box.extend(h.position - V::Constant(h.diameterMm));
  }
  for (const InternalLine& line : piece.internalLines) {
    for (const V& p : detail::linePoints(line.segments, 0.05)) box.extend(p);
  }
  for (const Dart& d : piece.darts) {
    box.extend(d.firstLeg);
    box.extend(d.secondLeg);
    box.extend(d.apex);
  }
  for (const Label& label : piece.labels) box.extend(label.position);
  box.min() -= V::Constant(kPadMm);
  box.max() += V::Constant(kPadMm);
  return box;
}

}  // namespace

Eigen::Vector2d nestAnchor(const Piece& piece) {
  for (const Edge& e : piece.edges()) {
    if (e.onFold) return e.start();
  }
  return piece.edge(0).start();
}

SheetLayout layOutSheet(const GradedPattern& graded, const SheetLayoutOptions& options) {
  if (!(options.widthMm > 0.0) || !std::isfinite(options.widthMm)) {
    throw InvalidInput("sheet layout: width " + std::to_string(options.widthMm) + " mm; expected > 0");
  }
  if (!(options.gapMm >= 0.0) || !std::isfinite(options.gapMm)) {
    throw InvalidInput("sheet layout: gap " + std::to_string(options.gapMm) + " mm; expected ≥ 0");
  }
  checkGraded(graded);
  struct Placed {
    int size;
    int piece;
    Eigen::AlignedBox2d own;  // in the piece's coordinates
    double x;                 // left (mm)
    double down;              // top, measured down from the sheet's top (mm)
  };
  std::vector<Placed> placed;
  const double gap = options.gapMm;
  double cursor = gap;
  double shelfTop = gap;
  double shelfHeight = 0.0;
  double right = 0.0;
  auto place = [&](double w, double h) {
    if (cursor > gap && cursor + w + gap > options.widthMm) {
      shelfTop += shelfHeight + gap;
      cursor = gap;
      shelfHeight = 0.0;
    }
    const std::pair<double, double> at{cursor, shelfTop};
    cursor += w + gap;
    shelfHeight = std::max(shelfHeight, h);
    right = std::max(right, cursor);
    return at;
  };
  std::optional<std::pair<double, double>> square;
  if (options.testSquare) square = place(kTestSquareMm, kTestSquareMm + kCaptionMm);
  const int base = graded.baseIndex();
  std::vector<V> shifts;  // per placed item: the size's move onto the sample size's anchor
  if (options.nested && !options.baseSizeOnly) {
    // Each piece of the base size once, as large as all its sizes stacked at their anchors.
    const Pattern& sample = graded.patterns[static_cast<size_t>(base)];
    for (size_t i = 0; i < sample.pieces.size(); ++i) {
      std::vector<std::tuple<int, int, V>> sizes;  // (size, piece index in that size, shift)
      Eigen::AlignedBox2d all;
      const V anchor = nestAnchor(sample.pieces[i]);
      for (size_t s = 0; s < graded.sizes.size(); ++s) {
        const auto& pieces = graded.patterns[s].pieces;
        for (size_t j = 0; j < pieces.size(); ++j) {
          if (pieces[j].id() != sample.pieces[i].id()) continue;
          const V shift = anchor - nestAnchor(pieces[j]);
          const Eigen::AlignedBox2d own = pieceBox(pieces[j]);
          all.extend(Eigen::AlignedBox2d(own.min() + shift, own.max() + shift));
          sizes.emplace_back(static_cast<int>(s), static_cast<int>(j), shift);
        }
      }
      const auto [x, down] = place(all.sizes().x(), all.sizes().y());
      for (const auto& [s, j, shift] : sizes) placed.push_back({s, j, all, x, down}), shifts.push_back(shift);
    }
  }
  for (size_t s = 0; s < graded.sizes.size() && !(options.nested && !options.baseSizeOnly); ++s) {
    if (options.baseSizeOnly && static_cast<int>(s) != base) continue;
    const Pattern& pattern = graded.patterns[s];
    for (size_t i = 0; i < pattern.pieces.size(); ++i) {
      const Eigen::AlignedBox2d own = pieceBox(pattern.pieces[i]);
      const auto [x, down] = place(own.sizes().x(), own.sizes().y());
      placed.push_back({static_cast<int>(s), static_cast<int>(i), own, x, down});
    }
  }
  SheetLayout layout;
  layout.widthMm = std::max(options.widthMm, right);
  layout.heightMm = shelfTop + shelfHeight + gap;
  const double height = layout.heightMm;
  if (square) {
    const V min(square->first, height - square->second - kTestSquareMm);
    layout.testSquare = Eigen::AlignedBox2d(min, min + V::Constant(kTestSquareMm));
  }
  for (size_t k = 0; k < placed.size(); ++k) {
    const Placed& p = placed[k];
    SheetItem item;
    item.size = p.size;
    item.piece = p.piece;
    const V min(p.x, height - p.down - p.own.sizes().y());
    item.offset = min - p.own.min() + (k < shifts.size() ? shifts[k] : V::Zero());
    item.box = Eigen::AlignedBox2d(min, min + p.own.sizes());
    layout.items.push_back(item);
  }
  return layout;
}

}  // namespace sartor::geom::pattern
