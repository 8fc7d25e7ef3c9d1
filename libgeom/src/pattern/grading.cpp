#include "sartor/geom/pattern/grading.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "sartor/geom/error.hpp"
#include "sartor/geom/pattern/pattern_json.hpp"
#include "sartor/geom/seamly_measurements.hpp"

namespace sartor::geom::pattern {
namespace {

using nlohmann::json;

// A size label as the table gives it: 36, not 36.000000; 36.5 where it has a half.
std::string label(double size) {
  std::ostringstream s;
  s << size;
  return s.str();
}

double metadataNumber(const Pattern& pattern, const std::string& key, double fallback) {
  const auto it = pattern.metadata.find(key);
  if (it == pattern.metadata.end()) return fallback;
  try {
    return std::stod(it->second);
  } catch (const std::exception&) {
    throw InvalidInput("pattern '" + pattern.name + "': its metadata '" + key + "' is '" + it->second + "', not a number");
  }
}

}  // namespace

GradedPattern gradeBlock(Block block, std::span<const SizeMeasurements> sizes, const std::string& baseSize, const DraftingOptions& options) {
  if (sizes.empty()) throw InvalidInput("grading: no sizes to draft");
  GradedPattern graded;
  graded.baseSize = baseSize;
  for (const SizeMeasurements& s : sizes) {
    try {
      graded.patterns.push_back(draftBlock(block, s.measurements, options));
    } catch (const InvalidInput& e) {
      throw InvalidInput("grading: size " + s.size + " cannot be drafted: " + e.what());
    }
    graded.patterns.back().metadata["size"] = s.size;
    graded.sizes.push_back(s.size);
  }
  checkGraded(graded);
  return graded;
}

std::vector<SizeMeasurements> sizeRunFromVst(const std::filesystem::path& vst, double from, double to, double step) {
  if (!(step > 0.0) || !std::isfinite(from) || !std::isfinite(to) || to < from) {
    throw InvalidInput("a size run from " + label(from) + " to " + label(to) + " in steps of " + label(step) + ": give from ≤ to and a positive step");
  }
  std::vector<SizeMeasurements> run;
  for (int k = 0;; ++k) {
    const double size = from + k * step;
    if (size > to + 1e-9) break;
    run.push_back({label(size), readVst(vst, size).set});
  }
  return run;
}

std::vector<SizeMeasurements> sizeRunFromJson(const std::filesystem::path& table, std::string* baseSize) {
  std::ifstream in(table);
  if (!in) throw FileError(table.string() + ": cannot be read");
  const json j = json::parse(in, nullptr, false);
  const std::string where = table.string();
  if (j.is_discarded()) throw InvalidInput(where + ": not JSON");
  if (!j.is_object() || j.value("format", "") != "sartor-size-table") throw InvalidInput(where + ": not a size table (its \"format\" is not \"sartor-size-table\")");
  if (!j.contains("sizes") || !j["sizes"].is_array() || j["sizes"].empty()) throw InvalidInput(where + ": no \"sizes\"");
  std::vector<SizeMeasurements> run;
  for (size_t i = 0; i < j["sizes"].size(); ++i) {
    const json& s = j["sizes"][i];
    const std::string at = where + ": sizes[" + std::to_string(i) + "]";
    if (!s.is_object() || !s.contains("size") || !s["size"].is_string() || s["size"].get<std::string>().empty()) throw InvalidInput(at + " has no \"size\" name");
    if (!s.contains("measurements") || !s["measurements"].is_object()) throw InvalidInput(at + " has no \"measurements\"");
    SizeMeasurements m{s["size"].get<std::string>(), {}};
    for (const auto& [key, value] : s["measurements"].items()) {
      const MeasurementDefinition* d = findMeasurement(key);
      if (!d) throw InvalidInput(at + ": '" + key + "' is not a body measurement key");
      if (!value.is_number() || !(value.get<double>() > 0.0)) throw InvalidInput(at + ": " + key + " is not a positive number of mm");
      m.measurements.values[key] = Measurement{value.get<double>(), d->method, {}, {}};
    }
    run.push_back(std::move(m));
  }
  if (baseSize) *baseSize = j.value("base_size", run.front().size);
  return run;
}

Block draftedBlockOf(const Pattern& pattern) {
  const auto it = pattern.metadata.find("block");
  const auto block = it == pattern.metadata.end() ? std::nullopt : parseBlock(it->second);
  if (!block) throw InvalidInput("pattern '" + pattern.name + "' was not drafted from a block (its metadata has no 'block'): it cannot be drafted in other sizes");
  return *block;
}

DraftingOptions draftingOptionsOf(const Pattern& pattern) {
  DraftingOptions o;
  for (const auto& [key, value] : pattern.metadata) {
    if (key.rfind("ease.", 0) == 0) o.easeMm[key.substr(5)] = metadataNumber(pattern, key, 0.0);
  }
  o.sleeveCapEaseMm = metadataNumber(pattern, "sleeve_cap_ease_mm", o.sleeveCapEaseMm);
  o.seamAllowanceMm = metadataNumber(pattern, "seam_allowance_mm", o.seamAllowanceMm);
  o.hemAllowanceMm = metadataNumber(pattern, "hem_allowance_mm", o.hemAllowanceMm);
  return o;
}

json gradedPatternJson(const GradedPattern& graded) {
  json patterns = json::array();
  for (const Pattern& p : graded.patterns) patterns.push_back(patternJson(p));
  json rules = json::array();
  for (const GradeRule& r : gradeRules(graded)) {
    json deltas = json::array();
    for (const Eigen::Vector2d& d : r.deltas) deltas.push_back({d.x(), d.y()});
    rules.push_back({{"piece", r.piece}, {"point", r.point}, {"deltas_mm", deltas}});
  }
  return {{"format", "sartor-graded-pattern"}, {"base_size", graded.baseSize}, {"sizes", graded.sizes}, {"patterns", patterns}, {"grade_rules", rules}};
}

GradedPattern gradedPatternFromJson(const json& j) {
  if (!j.is_object() || j.value("format", "") != "sartor-graded-pattern") throw InvalidInput("not a graded pattern (its \"format\" is not \"sartor-graded-pattern\")");
  if (!j.contains("base_size") || !j["base_size"].is_string()) throw InvalidInput("graded pattern: no \"base_size\"");
  if (!j.contains("sizes") || !j["sizes"].is_array()) throw InvalidInput("graded pattern: no \"sizes\" list");
  if (!j.contains("patterns") || !j["patterns"].is_array()) throw InvalidInput("graded pattern: no \"patterns\" list");
  GradedPattern graded;
  graded.baseSize = j["base_size"].get<std::string>();
  for (const json& s : j["sizes"]) {
    if (!s.is_string()) throw InvalidInput("graded pattern: a size that is not a name: " + s.dump());
    graded.sizes.push_back(s.get<std::string>());
  }
  for (size_t i = 0; i < j["patterns"].size(); ++i) {
    try {
      graded.patterns.push_back(patternFromJson(j["patterns"][i]));
    } catch (const InvalidInput& e) {
      throw InvalidInput("graded pattern: patterns[" + std::to_string(i) + "]: " + e.what());
    }
  }
  checkGraded(graded);
  return graded;
}

}  // namespace sartor::geom::pattern
