// project.json of an older schema version brought to the current one a step at a time: each
// step takes one version to the next, so a file of any older version reads through the chain.
#include <charconv>
#include <functional>
#include <vector>

#include "sartor/core/project_json.hpp"
#include "sartor/geom/error.hpp"

namespace sartor::core {
namespace {

using nlohmann::json;

struct Version {
  int major = 0, minor = 0;
  auto operator<=>(const Version&) const = default;
  [[nodiscard]] std::string text() const { return std::to_string(major) + "." + std::to_string(minor); }
};

std::optional<Version> parseVersion(const std::string& s) {
  Version v;
  const auto dot = s.find('.');
  if (dot == std::string::npos) return std::nullopt;
  const auto a = std::from_chars(s.data(), s.data() + dot, v.major);
  const auto b = std::from_chars(s.data() + dot + 1, s.data() + s.size(), v.minor);
  if (a.ec != std::errc() || a.ptr != s.data() + dot || b.ec != std::errc() || b.ptr != s.data() + s.size()) return std::nullopt;
  if (v.major < 0 || v.minor < 0) return std::nullopt;
  return v;
}

struct Step {
  Version from, to;
  std::function<void(json&)> migrate;
};

// 1.0 → 1.1: customers' consent is recorded; a customer of 1.0 has none yet (null), and no
// capture of theirs may start until it is given.
void addConsent(json& j) {
  for (json& o : j["objects"]) {
    if (o.value("kind", "") == "customer" && o.contains("customer") && o["customer"].is_object() && !o["customer"].contains("consent")) {
      o["customer"]["consent"] = nullptr;
    }
  }
}

// 1.1 → 1.2: a project may hold patterns; a project of 1.1 has none, and nothing else changed.
void addPatterns(json&) {}

const std::vector<Step>& steps() {
  static const std::vector<Step> s{{{1, 0}, {1, 1}, addConsent}, {{1, 1}, {1, 2}, addPatterns}};
  return s;
}

}  // namespace

int migrateProjectJson(json& j, std::string_view name) {
  const std::string file(name);
  if (!j.is_object()) throw InvalidInput(file + ": project.json is not a JSON object");
  if (j.value("format", "") != "sartor-project") throw InvalidInput(file + ": project.json is not a Sartor project (its \"format\" is not \"sartor-project\")");
  if (!j.contains("schema_version") || !j["schema_version"].is_string()) throw InvalidInput(file + ": project.json has no \"schema_version\"");
  const std::string text = j["schema_version"].get<std::string>();
  const auto version = parseVersion(text);
  if (!version) throw InvalidInput(file + ": the schema version '" + text + "' is not of the form major.minor");
  const Version current{kSchemaMajor, kSchemaMinor};
  if (version->major > current.major) {
    throw InvalidInput(file + ": the project was written with schema version " + version->text() + ", newer than the " + current.text() +
                       " this program reads: open it with a newer Sartor");
  }
  if (version->major == current.major && version->minor >= current.minor) return version->minor;
  Version at = *version;
  for (const Step& s : steps()) {
    if (s.from == at) s.migrate(j), at = s.to;
  }
  if (at != current) throw InvalidInput(file + ": no migration from schema version " + at.text() + " to " + current.text());
  j["schema_version"] = current.text();
  return current.minor;
}

}  // namespace sartor::core
