#include "sartor/geom/pattern/seam.hpp"

#include "sartor/geom/error.hpp"
#include "sartor/geom/pattern/pattern.hpp"

namespace sartor::geom::pattern {
namespace {

std::string seamText(const Seam& seam) {
  return seam.name.empty() ? "a seam" : "seam '" + seam.name + "'";
}

double sideLength(const Pattern& pattern, const Seam& seam, const SeamSide& side) {
  const Piece* piece = pattern.findPiece(side.piece);
  if (!piece) {
    std::string ids;
    for (const Piece& p : pattern.pieces) ids += (ids.empty() ? "" : ", ") + p.id();
    throw InvalidInput(seamText(seam) + " refers to piece '" + side.piece +
                       "', which the pattern does not have (its pieces: " + (ids.empty() ? "none" : ids) + ")");
  }
  if (side.edge < 0 || side.edge >= piece->nEdges()) {
    throw InvalidInput(seamText(seam) + " refers to edge " + std::to_string(side.edge) + " of piece '" + side.piece +
                       "', which has " + std::to_string(piece->nEdges()) + " edges (numbered from 0)");
  }
  return piece->edgeLength(side.edge);
}

}  // namespace

SeamReport seamReport(const Pattern& pattern, const Seam& seam) {
  SeamReport r;
  r.firstLengthMm = sideLength(pattern, seam, seam.first);
  r.secondLengthMm = sideLength(pattern, seam, seam.second);
  r.easeMm = r.firstLengthMm - r.secondLengthMm;
  return r;
}

}  // namespace sartor::geom::pattern
