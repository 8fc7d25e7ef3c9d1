#include "sartor/core/pattern_operations.hpp"

#include <algorithm>
#include <fstream>

#include "sartor/core/derivation.hpp"
#include "sartor/core/pattern_export.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/pattern/pattern_json.hpp"
#include "sartor/geom/pattern/piece_edit.hpp"

namespace sartor::core {
namespace {

using nlohmann::json;

const ProjectObject& measurementSet(const Project& project, const std::string& id) {
  const ProjectObject& o = project.at(id);
  if (!o.as<Measurements>()) throw InvalidInput("'" + id + "' is a " + std::string(toString(o.kind())) + ", not a measurement set");
  return o;
}

double number(const json& parameters, const char* key, double fallback) {
  if (!parameters.contains(key)) return fallback;
  if (!parameters[key].is_number()) throw InvalidInput(std::string("drafting parameter '") + key + "' is not a number");
  return parameters[key].get<double>();
}

geom::pattern::Piece& pieceNamed(geom::pattern::Pattern& pattern, const std::string& id) {
  for (geom::pattern::Piece& p : pattern.pieces) {
    if (p.id() == id) return p;
  }
  throw InvalidInput("the pattern has no piece '" + id + "'");
}

void applyEdit(geom::pattern::Pattern& pattern, const json& edit) {
  if (!edit.is_object() || !edit.contains("piece") || !edit["piece"].is_string()) throw InvalidInput("a pattern edit names no piece: " + edit.dump());
  geom::pattern::Piece& piece = pieceNamed(pattern, edit["piece"].get<std::string>());
  if (edit.contains("corner") && edit["corner"].is_number_integer() && edit.contains("to") && edit["to"].is_array() && edit["to"].size() == 2) {
    piece = geom::pattern::withCornerMoved(piece, edit["corner"].get<int>(), {edit["to"][0].get<double>(), edit["to"][1].get<double>()});
  } else if (edit.contains("notch") && edit["notch"].is_number_integer() && edit.contains("position_mm") && edit["position_mm"].is_number()) {
    const int n = edit["notch"].get<int>();
    if (n < 0 || n >= static_cast<int>(piece.notches.size())) {
      throw InvalidInput("piece '" + piece.id() + "' has " + std::to_string(piece.notches.size()) + " notches, no notch " + std::to_string(n));
    }
    geom::pattern::Notch& notch = piece.notches[static_cast<size_t>(n)];
    notch.positionMm = std::clamp(edit["position_mm"].get<double>(), 0.0, piece.edgeLength(notch.edge));
  } else {
    throw InvalidInput("a pattern edit is neither a corner's move nor a notch's: " + edit.dump());
  }
}

// The pattern object with `edit` made and kept in its provenance.
std::unique_ptr<Command> edited(const Project& project, const std::string& id, json edit, std::string text) {
  ProjectObject o = project.at(id);
  geom::pattern::Pattern pattern = patternOf(o);
  applyEdit(pattern, edit);
  json& edits = o.provenance.parameters["edits"];
  if (!edits.is_array()) edits = json::array();
  edits.push_back(std::move(edit));
  o.data = Pattern{std::make_shared<const geom::pattern::Pattern>(std::move(pattern))};
  return ObjectsEdit::make(std::move(text), project, [&](Project& p) {
    p.replace(o);
    p.markDependentsStale(o.id);
  });
}

}  // namespace

geom::pattern::Pattern withEdits(geom::pattern::Pattern pattern, const json& edits) {
  if (edits.is_array()) {
    for (const json& e : edits) applyEdit(pattern, e);
  }
  return pattern;
}

std::unique_ptr<Command> movePatternCorner(const Project& project, const std::string& pattern, const std::string& piece, int corner,
                                           const Eigen::Vector2d& to) {
  return edited(project, pattern, {{"piece", piece}, {"corner", corner}, {"to", {to.x(), to.y()}}},
                "Move corner " + std::to_string(corner) + " of " + piece);
}

std::unique_ptr<Command> moveNotch(const Project& project, const std::string& pattern, const std::string& piece, int notch, double positionMm) {
  return edited(project, pattern, {{"piece", piece}, {"notch", notch}, {"position_mm", positionMm}}, "Move notch " + std::to_string(notch) + " of " + piece);
}

json draftingParameters(geom::pattern::Block block, const geom::pattern::DraftingOptions& options) {
  return {{"block", std::string(geom::pattern::toString(block))},
          {"ease_mm", options.easeMm},
          {"sleeve_cap_ease_mm", options.sleeveCapEaseMm},
          {"seam_allowance_mm", options.seamAllowanceMm},
          {"hem_allowance_mm", options.hemAllowanceMm}};
}

geom::pattern::Block blockOf(const json& parameters) {
  const std::string name = parameters.value("block", "");
  const auto block = geom::pattern::parseBlock(name);
  if (!block) throw InvalidInput("'" + name + "' is not a block: bodice, sleeve, skirt or trousers");
  return *block;
}

geom::pattern::DraftingOptions draftingOptionsOf(const json& parameters) {
  geom::pattern::DraftingOptions o;
  if (parameters.contains("ease_mm")) {
    if (!parameters["ease_mm"].is_object()) throw InvalidInput("drafting parameter 'ease_mm' is not an object of girth → ease");
    for (const auto& [key, value] : parameters["ease_mm"].items()) {
      if (!value.is_number()) throw InvalidInput("the ease of " + key + " is not a number");
      o.easeMm[key] = value.get<double>();
    }
  }
  o.sleeveCapEaseMm = number(parameters, "sleeve_cap_ease_mm", o.sleeveCapEaseMm);
  o.seamAllowanceMm = number(parameters, "seam_allowance_mm", o.seamAllowanceMm);
  o.hemAllowanceMm = number(parameters, "hem_allowance_mm", o.hemAllowanceMm);
  return o;
}

std::unique_ptr<Command> draftPattern(const Project& project, const std::string& measurements, geom::pattern::Block block,
                                      const geom::pattern::DraftingOptions& options, const std::string& name) {
  const ProjectObject& set = measurementSet(project, measurements);
  ProjectObject o;
  o.name = name.empty() ? std::string(geom::pattern::toString(block)) + " of " + set.name : name;
  o.created = nowIso8601();
  o.provenance = {operation::kDraft, {measurements}, draftingParameters(block, options)};
  o.data = Pattern{std::make_shared<const geom::pattern::Pattern>(geom::pattern::draftBlock(block, set.as<Measurements>()->withOverrides(), options))};
  return ObjectsEdit::make("Draft " + o.name, project, [&](Project& p) {
    o.id = p.newId(ObjectKind::Pattern);
    p.insert(o);
  });
}

std::unique_ptr<Command> setDraftingOptions(const Project& project, const std::string& pattern, const geom::pattern::DraftingOptions& options) {
  ProjectObject o = project.at(pattern);
  if (!o.as<Pattern>() || o.provenance.operation != operation::kDraft) throw InvalidInput("'" + pattern + "' is not a drafted pattern");
  const geom::pattern::Block block = blockOf(o.provenance.parameters);
  const json edits = o.provenance.parameters.value("edits", json::array());
  o.provenance.parameters = draftingParameters(block, options);
  if (!edits.empty()) o.provenance.parameters["edits"] = edits;
  DerivationCache cache;
  o.data = derive(project, o, cache);
  o.stale = false, o.error.reset();
  return ObjectsEdit::make("Change the drafting of " + o.name, project, [&](Project& p) {
    p.replace(o);
    p.markDependentsStale(o.id);
  });
}

std::unique_ptr<Command> importPattern(const Project& project, const std::filesystem::path& file, const std::string& name) {
  const geom::pattern::GradedPattern read = readPatternFile(file);
  auto pattern = std::make_shared<const geom::pattern::Pattern>(read.base());
  ProjectObject o;
  o.name = !name.empty() ? name : !pattern->name.empty() ? pattern->name : file.stem().string();
  o.created = nowIso8601();
  o.provenance = {operation::kImport, {}, {{"file", std::filesystem::absolute(file).string()}, {"size", read.baseSize}}};
  o.data = Pattern{std::move(pattern)};
  return ObjectsEdit::make("Import pattern " + o.name, project, [&](Project& p) {
    o.id = p.newId(ObjectKind::Pattern);
    p.insert(o);
  });
}

const geom::pattern::Pattern& patternOf(const ProjectObject& object) {
  const Pattern* p = object.as<Pattern>();
  if (!p || !p->pattern) throw InvalidInput("'" + object.id + "' is a " + std::string(toString(object.kind())) + ", not a pattern");
  return *p->pattern;
}

}  // namespace sartor::core
