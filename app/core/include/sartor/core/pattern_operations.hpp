#pragma once
// Patterns in the project: drafted from a measurement set and kept linked to it (an override
// of a measurement makes the pattern stale, and recompute drafts it again), or read from a
// file; their drafting parameters changed as commands.

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "sartor/core/command.hpp"
#include "sartor/core/project.hpp"
#include "sartor/geom/pattern/drafting.hpp"

namespace sartor::core {

namespace operation {
inline constexpr const char* kDraft = "draft";  ///< measurements → pattern (parameters: block, ease, allowances)
}  // namespace operation

/// The drafting parameters as a pattern object's provenance keeps them, and back.
[[nodiscard]] nlohmann::json draftingParameters(geom::pattern::Block block, const geom::pattern::DraftingOptions& options);
/// Throws sartor::InvalidInput naming what is wrong (an unknown block, an ease that is not a number).
[[nodiscard]] geom::pattern::Block blockOf(const nlohmann::json& parameters);
[[nodiscard]] geom::pattern::DraftingOptions draftingOptionsOf(const nlohmann::json& parameters);

/// The pattern of `block` drafted from the measurement set `measurements` (its overrides in
/// place of the computed values), added as an object derived from it (operation draft).
/// Throws sartor::InvalidInput for a set that lacks what the block needs (naming every key).
[[nodiscard]] std::unique_ptr<Command> draftPattern(const Project& project, const std::string& measurements, geom::pattern::Block block,
                                                    const geom::pattern::DraftingOptions& options = {}, const std::string& name = {});

/// The drafted pattern `pattern` drafted again with other options (ease, allowances): one
/// command, undone as one.
[[nodiscard]] std::unique_ptr<Command> setDraftingOptions(const Project& project, const std::string& pattern, const geom::pattern::DraftingOptions& options);

/// Moves corner `corner` of piece `piece` of the pattern object `pattern` to `to` (mm), by
/// hand (geom::pattern::withCornerMoved). The edit is kept in the object's provenance
/// ("edits") as the move from where the draft put it, so that drafting again, after a
/// measurement changed, moves the new corner by as much. Throws sartor::InvalidInput when the
/// outline would cross itself.
[[nodiscard]] std::unique_ptr<Command> movePatternCorner(const Project& project, const std::string& pattern, const std::string& piece, int corner,
                                                         const Eigen::Vector2d& to);
/// Moves inner control point `point` of the curve `segment` of edge `edge` of piece `piece`
/// to `to` (mm), by hand (geom::pattern::withControlPointMoved), kept as movePatternCorner's
/// edits are.
[[nodiscard]] std::unique_ptr<Command> moveControlPoint(const Project& project, const std::string& pattern, const std::string& piece, int edge,
                                                        int segment, int point, const Eigen::Vector2d& to);
/// Moves notch `notch` of piece `piece` to `positionMm` along its edge (clamped to the
/// edge), by hand, kept as movePatternCorner's edits are (by how far it moved along the edge).
[[nodiscard]] std::unique_ptr<Command> moveNotch(const Project& project, const std::string& pattern, const std::string& piece, int notch,
                                                 double positionMm);
/// `pattern` with the edits made by hand (a provenance's "edits") made again, in order.
/// Throws sartor::InvalidInput naming an edit that no longer applies (its piece, corner or
/// notch gone).
[[nodiscard]] geom::pattern::Pattern withEdits(geom::pattern::Pattern pattern, const nlohmann::json& edits);

/// A pattern file kept in the project (operation import): a pattern's JSON (as `sartor-cli
/// pattern draft` writes it), a graded pattern's (its sample size) or a DXF-AAMA/ASTM (its
/// sample size; seams and edge names are not in a DXF).
[[nodiscard]] std::unique_ptr<Command> importPattern(const Project& project, const std::filesystem::path& file, const std::string& name = {});

/// The pattern an object holds; throws sartor::InvalidInput for another kind.
[[nodiscard]] const geom::pattern::Pattern& patternOf(const ProjectObject& object);

}  // namespace sartor::core
