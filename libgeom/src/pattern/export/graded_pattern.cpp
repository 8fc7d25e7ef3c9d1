// A pattern in several sizes: its consistency and its grade rules.
#include "sartor/geom/pattern/graded_pattern.hpp"

#include <set>
#include <utility>

#include "sartor/geom/error.hpp"

namespace sartor::geom::pattern {
namespace {

std::string side(const SeamSide& s) {
  return "'" + s.piece + "' edge " + std::to_string(s.edge) + (s.reversed ? " reversed" : "");
}

bool sameSide(const SeamSide& a, const SeamSide& b) {
  return a.piece == b.piece && a.edge == b.edge && a.reversed == b.reversed;
}

}  // namespace

int GradedPattern::baseIndex() const {
  for (size_t i = 0; i < sizes.size(); ++i) {
    if (sizes[i] == baseSize) return static_cast<int>(i);
  }
  throw InvalidInput("graded pattern '" + (patterns.empty() ? std::string() : patterns.front().name) +
                     "': the base size '" + baseSize + "' is not one of its " + std::to_string(sizes.size()) +
                     " sizes");
}

const Pattern& GradedPattern::base() const {
  const int i = baseIndex();
  if (static_cast<size_t>(i) >= patterns.size()) {
    throw InvalidInput("graded pattern: the base size '" + baseSize + "' has no pattern (" +
                       std::to_string(patterns.size()) + " patterns for " + std::to_string(sizes.size()) + " sizes)");
  }
  return patterns[static_cast<size_t>(i)];
}

GradedPattern singleSize(const Pattern& pattern, std::string size) {
  GradedPattern graded;
  graded.baseSize = size;
  graded.sizes.push_back(std::move(size));
  graded.patterns.push_back(pattern);
  return graded;
}

void checkGraded(const GradedPattern& graded) {
  if (graded.sizes.empty()) throw InvalidInput("graded pattern: it has no size");
  if (graded.patterns.size() != graded.sizes.size()) {
    throw InvalidInput("graded pattern: " + std::to_string(graded.patterns.size()) + " patterns for " +
                       std::to_string(graded.sizes.size()) + " sizes; expected one pattern per size");
  }
  std::set<std::string> seen;
  for (const std::string& size : graded.sizes) {
    if (size.empty()) throw InvalidInput("graded pattern: a size has an empty name");
    if (!seen.insert(size).second) throw InvalidInput("graded pattern: size '" + size + "' is listed twice");
  }
  const Pattern& base = graded.base();
  for (size_t s = 0; s < graded.sizes.size(); ++s) {
    const Pattern& p = graded.patterns[s];
    const std::string where = "graded pattern, size '" + graded.sizes[s] + "'";
    if (p.pieces.size() != base.pieces.size()) {
      throw InvalidInput(where + ": " + std::to_string(p.pieces.size()) + " pieces; the base size '" +
                         graded.baseSize + "' has " + std::to_string(base.pieces.size()));
    }
    for (const Piece& b : base.pieces) {
      const Piece* piece = p.findPiece(b.id());
      if (piece == nullptr) throw InvalidInput(where + ": piece '" + b.id() + "' of the base size is missing");
      if (piece->nEdges() != b.nEdges()) {
        throw InvalidInput(where + ", piece '" + b.id() + "': " + std::to_string(piece->nEdges()) +
                           " edges; the base size has " + std::to_string(b.nEdges()));
      }
    }
    if (p.seams.size() != base.seams.size()) {
      throw InvalidInput(where + ": " + std::to_string(p.seams.size()) + " seams; the base size has " +
                         std::to_string(base.seams.size()));
    }
    for (size_t i = 0; i < base.seams.size(); ++i) {
      const Seam& a = p.seams[i];
      const Seam& b = base.seams[i];
      if (!sameSide(a.first, b.first) || !sameSide(a.second, b.second)) {
        throw InvalidInput(where + ", seam " + std::to_string(i) + " ('" + a.name + "'): joins " + side(a.first) +
                           " and " + side(a.second) + "; in the base size it joins " + side(b.first) + " and " +
                           side(b.second));
      }
    }
  }
}

std::vector<GradeRule> gradeRules(const GradedPattern& graded) {
  checkGraded(graded);
  const Pattern& base = graded.base();
  std::vector<GradeRule> rules;
  for (const Piece& b : base.pieces) {
    for (int i = 0; i < b.nEdges(); ++i) {
      GradeRule rule;
      rule.piece = b.id();
      rule.point = i;
      const Eigen::Vector2d origin = b.edge(i).start();
      for (const Pattern& p : graded.patterns) rule.deltas.push_back(p.findPiece(b.id())->edge(i).start() - origin);
      rules.push_back(std::move(rule));
    }
  }
  return rules;
}

}  // namespace sartor::geom::pattern
