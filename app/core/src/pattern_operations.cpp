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

// A point's move in an edit: by [dx, dy] (mm) from where the draft puts it, so that it
// follows the draft when a measurement changes.
Eigen::Vector2d moveOf(const json& edit) {
  const json& by = edit.at("by");
  if (!by.is_array() || by.size() != 2 || !by[0].is_number() || !by[1].is_number()) throw InvalidInput("a pattern edit's move is not [dx, dy]: " + edit.dump());
  return {by[0].get<double>(), by[1].get<double>()};
}

void applyEdit(geom::pattern::Pattern& pattern, const json& edit) {
  if (!edit.is_object() || !edit.contains("piece") || !edit["piece"].is_string()) throw InvalidInput("a pattern edit names no piece: " + edit.dump());
  geom::pattern::Piece& piece = pieceNamed(pattern, edit["piece"].get<std::string>());
  const auto integer = [&](const char* key) {
    if (!edit.contains(key) || !edit[key].is_number_integer()) throw InvalidInput(std::string("a pattern edit has no whole '") + key + "': " + edit.dump());
    return edit[key].get<int>();
  };
  if (edit.contains("corner")) {
    const int corner = integer("corner");
    if (corner < 0 || corner >= piece.nEdges()) throw InvalidInput("piece '" + piece.id() + "' has no corner " + std::to_string(corner));
    piece = geom::pattern::withCornerMoved(piece, corner, piece.edge(corner).start() + moveOf(edit));
  } else if (edit.contains("point")) {
    const int e = integer("edge"), g = integer("segment"), k = integer("point");
    if (e < 0 || e >= piece.nEdges() || g < 0 || g >= static_cast<int>(piece.edge(e).segments.size()) || piece.edge(e).segments[static_cast<size_t>(g)].isLine()) {
      throw InvalidInput("piece '" + piece.id() + "' has no curve at edge " + std::to_string(e) + ", segment " + std::to_string(g));
    }
    const Eigen::MatrixXd& points = piece.edge(e).segments[static_cast<size_t>(g)].nurbs()->controlPoints();
    if (k < 1 || k > points.rows() - 2) throw InvalidInput("piece '" + piece.id() + "': edge " + std::to_string(e) + "'s curve has no inner control point " + std::to_string(k));
    piece = geom::pattern::withControlPointMoved(piece, e, g, k, Eigen::Vector2d(points.row(k).head<2>().transpose()) + moveOf(edit));
  } else if (edit.contains("notch")) {
    const int n = integer("notch");
    if (n < 0 || n >= static_cast<int>(piece.notches.size())) {
      throw InvalidInput("piece '" + piece.id() + "' has " + std::to_string(piece.notches.size()) + " notches, no notch " + std::to_string(n));
    }
    if (!edit.contains("by_mm") || !edit["by_mm"].is_number()) throw InvalidInput("a notch's edit has no 'by_mm': " + edit.dump());
    geom::pattern::Notch& notch = piece.notches[static_cast<size_t>(n)];
    notch.positionMm = std::clamp(notch.positionMm + edit["by_mm"].get<double>(), 0.0, piece.edgeLength(notch.edge));
  } else {
    throw InvalidInput("a pattern edit is neither a corner's, a control point's nor a notch's move: " + edit.dump());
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
  const geom::pattern::Piece* p = patternOf(project.at(pattern)).findPiece(piece);
  if (!p) throw InvalidInput("the pattern has no piece '" + piece + "'");
  if (corner < 0 || corner >= p->nEdges()) throw InvalidInput("piece '" + piece + "' has no corner " + std::to_string(corner));
  const Eigen::Vector2d by = to - p->edge(corner).start();
  return edited(project, pattern, {{"piece", piece}, {"corner", corner}, {"by", {by.x(), by.y()}}}, "Move corner " + std::to_string(corner) + " of " + piece);
}

std::unique_ptr<Command> moveControlPoint(const Project& project, const std::string& pattern, const std::string& piece, int edge, int segment,
                                          int point, const Eigen::Vector2d& to) {
  const geom::pattern::Piece* p = patternOf(project.at(pattern)).findPiece(piece);
  if (!p) throw InvalidInput("the pattern has no piece '" + piece + "'");
  if (edge < 0 || edge >= p->nEdges() || segment < 0 || segment >= static_cast<int>(p->edge(edge).segments.size()) ||
      p->edge(edge).segments[static_cast<size_t>(segment)].isLine()) {
    throw InvalidInput("piece '" + piece + "' has no curve at edge " + std::to_string(edge) + ", segment " + std::to_string(segment));
  }
  const Eigen::MatrixXd& points = p->edge(edge).segments[static_cast<size_t>(segment)].nurbs()->controlPoints();
  if (point < 1 || point > points.rows() - 2) throw InvalidInput("piece '" + piece + "': that curve has no inner control point " + std::to_string(point));
  const Eigen::Vector2d by = to - Eigen::Vector2d(points.row(point).head<2>().transpose());
  return edited(project, pattern, {{"piece", piece}, {"edge", edge}, {"segment", segment}, {"point", point}, {"by", {by.x(), by.y()}}},
                "Reshape edge " + std::to_string(edge) + " of " + piece);
}

std::unique_ptr<Command> moveNotch(const Project& project, const std::string& pattern, const std::string& piece, int notch, double positionMm) {
  const geom::pattern::Piece* p = patternOf(project.at(pattern)).findPiece(piece);
  if (!p) throw InvalidInput("the pattern has no piece '" + piece + "'");
  if (notch < 0 || notch >= static_cast<int>(p->notches.size())) {
    throw InvalidInput("piece '" + piece + "' has " + std::to_string(p->notches.size()) + " notches, no notch " + std::to_string(notch));
  }
  return edited(project, pattern, {{"piece", piece}, {"notch", notch}, {"by_mm", positionMm - p->notches[static_cast<size_t>(notch)].positionMm}},
                "Move notch " + std::to_string(notch) + " of " + piece);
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
