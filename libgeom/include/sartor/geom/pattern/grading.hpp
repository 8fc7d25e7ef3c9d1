#pragma once
// A size run: a block drafted in every size of a multisize measurement table, as one graded
// pattern, and that graded pattern as JSON.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "sartor/geom/measurement_set.hpp"
#include "sartor/geom/pattern/drafting.hpp"
#include "sartor/geom/pattern/graded_pattern.hpp"

namespace sartor::geom::pattern {

/// One size of a size run: its name and its body measurements.
struct SizeMeasurements {
  std::string size;
  MeasurementSet measurements;
};

/// The block drafted in each size from that size's own measurements, by the same
/// construction and options: the grade follows the size table, as the drafting system grades
/// from its size chart. `baseSize` is the sample size the grade rules are relative to.
/// Throws sartor::InvalidInput naming the size that cannot be drafted (and why), for no sizes,
/// a base size that is not among them, or sizes whose patterns differ in structure
/// (checkGraded).
[[nodiscard]] GradedPattern gradeBlock(Block block, std::span<const SizeMeasurements> sizes, const std::string& baseSize,
                                       const DraftingOptions& options = {});

/// The sizes `from` to `to` in steps of `step` (the table's own size labels, e.g. 36 to 50 by
/// 2; a Seamly2D size is half the chest or bust girth in cm) of a Seamly2D / Valentina
/// multisize table (.vst) at its base height, named by their labels. Throws sartor::FileError
/// as readVst does, sartor::InvalidInput for an empty or reversed range or a step that is
/// not positive.
[[nodiscard]] std::vector<SizeMeasurements> sizeRunFromVst(const std::filesystem::path& vst, double from, double to, double step = 2.0);

/// The sizes of the project's own size table, JSON: {"format": "sartor-size-table",
/// "base_size": "40", "sizes": [{"size": "36", "measurements": {"bust_girth": 880, ...}}, ...]}
/// (mm, our measurement keys), in its order; `baseSize` gets the table's base size. Throws
/// sartor::FileError for a file that cannot be read, sartor::InvalidInput naming what is
/// wrong (not a size table, a size without a name, a value that is not a positive number, an
/// unknown key).
[[nodiscard]] std::vector<SizeMeasurements> sizeRunFromJson(const std::filesystem::path& table, std::string* baseSize = nullptr);

/// The block and drafting options a drafted pattern's metadata records ("block", "ease.<key>",
/// the allowances), to draft it again in other sizes. Throws sartor::InvalidInput for a
/// pattern that was not drafted (no "block").
[[nodiscard]] Block draftedBlockOf(const Pattern& pattern);
[[nodiscard]] DraftingOptions draftingOptionsOf(const Pattern& pattern);

/// A graded pattern as one JSON document: {"format": "sartor-graded-pattern", "base_size",
/// "sizes", "patterns" (each as patternJson), "grade_rules" (per piece and corner, each size's
/// move from the base size, mm)}, as resources/graded_pattern.schema.json publishes it.
[[nodiscard]] nlohmann::json gradedPatternJson(const GradedPattern& graded);
/// The inverse (the grade rules are derived, not read). Throws sartor::InvalidInput naming
/// what is wrong, as patternFromJson does, and what checkGraded refuses.
[[nodiscard]] GradedPattern gradedPatternFromJson(const nlohmann::json& json);

}  // namespace sartor::geom::pattern
