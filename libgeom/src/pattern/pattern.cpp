// A pattern's consistency: unique pieces, markings that fit their piece, seams that join
// existing edges, and warnings for what is allowed but suspicious.
#include "sartor/geom/pattern/pattern.hpp"

#include <cmath>
#include <cstdio>
#include <set>
#include <utility>

#include "sartor/geom/error.hpp"

namespace sartor::geom::pattern {
namespace {

std::string mm(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", v);
  return text;
}

class PieceChecker {
 public:
  explicit PieceChecker(const Piece& piece) : piece_(piece), where_("piece '" + piece.id() + "'") {}

  void check() const {
    for (size_t i = 0; i < piece_.notches.size(); ++i) checkNotch(i, piece_.notches[i]);
    if (piece_.grainline) {
      point(piece_.grainline->start, "the grainline's start");
      point(piece_.grainline->end, "the grainline's end");
      if ((piece_.grainline->end - piece_.grainline->start).norm() < kJoinToleranceMm) {
        fail("the grainline has no length");
      }
    }
    for (size_t i = 0; i < piece_.darts.size(); ++i) {
      const Dart& d = piece_.darts[i];
      const std::string name = "dart " + std::to_string(i);
      point(d.firstLeg, name + "'s first leg");
      point(d.secondLeg, name + "'s second leg");
      point(d.apex, name + "'s apex");
      if ((d.apex - d.firstLeg).norm() < kJoinToleranceMm || (d.apex - d.secondLeg).norm() < kJoinToleranceMm) {
        fail(name + " has a leg of no length");
      }
    }
    for (size_t i = 0; i < piece_.drillHoles.size(); ++i) {
      const DrillHole& h = piece_.drillHoles[i];
      point(h.position, "drill hole " + std::to_string(i));
      if (!(h.diameterMm > 0.0) || !std::isfinite(h.diameterMm)) {
        fail("drill hole " + std::to_string(i) + " has diameter " + std::to_string(h.diameterMm) + " mm; expected > 0");
      }
    }
    for (size_t i = 0; i < piece_.internalLines.size(); ++i) checkInternalLine(i, piece_.internalLines[i]);
    for (size_t i = 0; i < piece_.labels.size(); ++i) {
      point(piece_.labels[i].position, "label " + std::to_string(i));
      if (!std::isfinite(piece_.labels[i].rotationDeg)) {
        fail("label " + std::to_string(i) + " has a rotation that is not a number");
      }
    }
    if (piece_.quantity < 1) fail("is cut " + std::to_string(piece_.quantity) + " times; expected at least once");
    if (piece_.mirrored && piece_.quantity % 2 != 0) {
      fail("is cut in mirrored pairs but " + std::to_string(piece_.quantity) + " times; a pair needs an even quantity");
    }
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw InvalidInput(where_ + ": " + what); }

  void point(const Eigen::Vector2d& p, const std::string& what) const {
    if (!p.allFinite()) fail(what + " has a coordinate that is not a finite number");
  }

  void checkNotch(size_t i, const Notch& n) const {
    const std::string name = "notch " + std::to_string(i);
    if (n.edge < 0 || n.edge >= piece_.nEdges()) {
      fail(name + " is on edge " + std::to_string(n.edge) + ", which the piece does not have (it has " +
           std::to_string(piece_.nEdges()) + " edges, numbered from 0)");
    }
    const double length = piece_.edgeLength(n.edge);
    if (!std::isfinite(n.positionMm) || n.positionMm < 0.0 || n.positionMm > length + kJoinToleranceMm) {
      fail(name + " is at " + std::to_string(n.positionMm) + " mm along edge " + std::to_string(n.edge) +
           ", which is " + mm(length) + " mm long");
    }
  }

  void checkInternalLine(size_t i, const InternalLine& line) const {
    const std::string name = "internal line " + std::to_string(i) + (line.name.empty() ? "" : " ('" + line.name + "')");
    if (line.segments.empty()) fail(name + " has no segment");
    for (size_t k = 0; k + 1 < line.segments.size(); ++k) {
      const double gap = (line.segments[k].end() - line.segments[k + 1].start()).norm();
      if (gap > kJoinToleranceMm) {
        fail(name + ": segment " + std::to_string(k) + " and segment " + std::to_string(k + 1) + " are " + mm(gap) +
             " mm apart; segments must join within 0.01 mm");
      }
    }
  }

  const Piece& piece_;
  std::string where_;
};

std::string seamText(const Seam& seam, size_t index) {
  return "seam " + std::to_string(index) + (seam.name.empty() ? "" : " ('" + seam.name + "')");
}

std::string sideText(const SeamSide& side) {
  return "piece '" + side.piece + "' edge " + std::to_string(side.edge);
}

}  // namespace

const Piece* Pattern::findPiece(std::string_view id) const {
  for (const Piece& p : pieces) {
    if (p.id() == id) return &p;
  }
  return nullptr;
}

std::vector<std::string> checkPattern(const Pattern& pattern, const PatternCheckOptions& options) {
  std::vector<std::string> warnings;
  std::set<std::string> ids;
  for (const Piece& piece : pattern.pieces) {
    if (!ids.insert(piece.id()).second) throw InvalidInput("the pattern has two pieces with id '" + piece.id() + "'");
    PieceChecker(piece).check();
    if (!piece.grainline) warnings.push_back("piece '" + piece.id() + "' has no grainline");
  }
  std::set<std::pair<std::string, int>> sewn;
  for (size_t i = 0; i < pattern.seams.size(); ++i) {
    const Seam& seam = pattern.seams[i];
    const SeamReport report = seamReport(pattern, seam);
    for (const SeamSide* side : {&seam.first, &seam.second}) {
      if (pattern.findPiece(side->piece)->edge(side->edge).onFold) {
        throw InvalidInput(seamText(seam, i) + ": " + sideText(*side) + " is on the fold; a fold is not sewn");
      }
    }
    if (seam.first.piece == seam.second.piece && seam.first.edge == seam.second.edge) {
      throw InvalidInput(seamText(seam, i) + " sews " + sideText(seam.first) + " to itself");
    }
    for (const SeamSide* side : {&seam.first, &seam.second}) {
      if (!sewn.insert({side->piece, side->edge}).second) {
        warnings.push_back(seamText(seam, i) + ": " + sideText(*side) + " is sewn in another seam too");
      }
    }
    const double shorter = std::min(report.firstLengthMm, report.secondLengthMm);
    if (std::abs(report.easeMm) > options.easeWarningRatio * shorter) {
      warnings.push_back(seamText(seam, i) + ": " + sideText(seam.first) + " is " + mm(report.firstLengthMm) +
                         " mm but " + sideText(seam.second) + " is " + mm(report.secondLengthMm) + " mm, " +
                         mm(std::abs(report.easeMm)) + " mm apart (" + mm(100.0 * std::abs(report.easeMm) / shorter) +
                         " % of the shorter); are these the edges meant to be sewn together?");
    }
  }
  return warnings;
}

}  // namespace sartor::geom::pattern
