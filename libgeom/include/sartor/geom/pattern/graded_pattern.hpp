#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sartor/geom/pattern/pattern.hpp"

namespace sartor::geom::pattern {

/// A pattern in several sizes, as a cutting room receives it: one Pattern per size, all of
/// the same structure (the same pieces by id, each with the same number of edges, and the
/// same seams), so that corner i of a piece in one size is corner i in every other.
struct GradedPattern {
  /// The size the pattern was drafted in (the sample size); one of `sizes`.
  std::string baseSize;
  /// The size names in grading order ("36", "38", …).
  std::vector<std::string> sizes;
  /// patterns[i] is the pattern of sizes[i].
  std::vector<Pattern> patterns;

  /// The index of baseSize in sizes. Throws sartor::InvalidInput when it is not there.
  [[nodiscard]] int baseIndex() const;
  /// The pattern of the base size. Throws sartor::InvalidInput when baseSize is not a size.
  [[nodiscard]] const Pattern& base() const;
};

/// A pattern of one size as a graded pattern of that size alone.
[[nodiscard]] GradedPattern singleSize(const Pattern& pattern, std::string size);

/// Checks that the sizes form one graded pattern: at least one size, size names non-empty
/// and unique, one pattern per size, the base size among them, and every size with the base
/// size's pieces (by id, in any order), each with the base's number of edges, and the base's
/// seams (the same sides in the same order). Throws sartor::InvalidInput naming the size and
/// the piece or seam where the structure differs. O(sizes × pieces²).
void checkGraded(const GradedPattern& graded);

/// How one corner of a piece moves from the base size to each size.
struct GradeRule {
  std::string piece;  ///< the piece's id
  /// The corner index: corner i is the start of edge i.
  int point = 0;
  /// Per size, in the order of GradedPattern::sizes (mm): the corner's position in that size
  /// minus its position in the base size; (0, 0) for the base size.
  std::vector<Eigen::Vector2d> deltas;
};

/// The grade rules of every corner of every piece, the base size's pieces in order and each
/// piece's corners in order. Checks the pattern first (checkGraded). O(sizes × corners).
[[nodiscard]] std::vector<GradeRule> gradeRules(const GradedPattern& graded);

}  // namespace sartor::geom::pattern
