#pragma once

#include <Eigen/Core>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "sartor/geom/pattern/graded_pattern.hpp"

namespace sartor::geom::pattern {

/// Writes the grade rule table of the pattern in the ASTM D6673 / AAMA RUL text format, the
/// companion of writeDxf's file: a header (the table's name, "NUMBER OF SIZES:", "SIZE
/// LIST:", "SAMPLE SIZE:", "UNITS: METRIC"), then for each corner of each piece, in the order
/// of gradeRules() and numbered from 1 as the DXF's "# n" texts, "RULE: DELTA n" and one
/// line "dx,dy" per size in mm, relative to the sample size; "END" closes it. ASCII, CRLF.
/// Throws sartor::InvalidInput for a pattern that checkGraded() refuses, sartor::FileError
/// when the stream fails.
void writeRul(const GradedPattern& graded, std::ostream& out);

/// A grade rule table as read from a RUL file.
struct RuleTable {
  std::string name;
  std::vector<std::string> sizes;
  std::string sampleSize;
  /// Rule number → its delta per size (mm, in the order of sizes).
  std::map<int, std::vector<Eigen::Vector2d>> rules;
};

/// Reads a RUL file as writeRul writes it (inch tables, "UNITS: ENGLISH", scaled to mm).
/// Throws sartor::InvalidInput naming the line for a size count that does not match the
/// size list, a rule with another number of deltas than sizes, or a delta that is not a
/// pair of numbers.
[[nodiscard]] RuleTable readRul(std::istream& in);

}  // namespace sartor::geom::pattern
