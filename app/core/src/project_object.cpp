#include "sartor/core/project_object.hpp"

#include <array>
#include <chrono>
#include <ctime>

#include "sartor/geom/pattern/pattern_json.hpp"

namespace sartor::core {
namespace {

constexpr std::array<std::string_view, 7> kKindNames{"customer", "calibration", "capture_session", "body", "landmark_set", "measurement_set", "pattern"};
constexpr std::array<std::string_view, 7> kKindLabels{"Customer", "Calibration", "Capture session", "Body", "Landmarks", "Measurements", "Pattern"};
constexpr std::array<std::string_view, 3> kBodyKindNames{"scan", "reconstruction", "mannequin"};

bool sameLandmark(const geom::Landmark& a, const geom::Landmark& b) {
  return a.position == b.position && a.confidence == b.confidence && a.note == b.note;
}

bool sameMeasurement(const geom::Measurement& a, const geom::Measurement& b) {
  return a.valueMm == b.valueMm && a.method == b.method && a.landmarks == b.landmarks && a.path == b.path;
}

template <class Map, class Same>
bool sameMaps(const Map& a, const Map& b, Same same) {
  if (a.size() != b.size()) return false;
  for (auto i = a.begin(), j = b.begin(); i != a.end(); ++i, ++j) {
    if (i->first != j->first || !same(i->second, j->second)) return false;
  }
  return true;
}

}  // namespace

std::string_view toString(ObjectKind kind) { return kKindNames[static_cast<size_t>(kind)]; }
std::string_view labelOf(ObjectKind kind) { return kKindLabels[static_cast<size_t>(kind)]; }

std::optional<ObjectKind> parseObjectKind(std::string_view name) {
  for (size_t i = 0; i < kKindNames.size(); ++i) {
    if (kKindNames[i] == name) return static_cast<ObjectKind>(i);
  }
  return std::nullopt;
}

std::string_view toString(BodyKind kind) { return kBodyKindNames[static_cast<size_t>(kind)]; }

std::optional<BodyKind> parseBodyKind(std::string_view name) {
  for (size_t i = 0; i < kBodyKindNames.size(); ++i) {
    if (kBodyKindNames[i] == name) return static_cast<BodyKind>(i);
  }
  return std::nullopt;
}

bool sameFiles(const ObjectFiles& a, const ObjectFiles& b) {
  return sameMaps(a, b, [](const auto& x, const auto& y) { return x == y || (x && y && *x == *y); });
}

bool Pattern::operator==(const Pattern& o) const {
  if (pattern == o.pattern) return true;
  return pattern && o.pattern && geom::pattern::patternJson(*pattern) == geom::pattern::patternJson(*o.pattern);
}

geom::MeasurementSet Measurements::withOverrides() const {
  geom::MeasurementSet set = computed;
  for (const auto& [key, value] : overrides) {
    auto it = set.values.find(key);
    if (it == set.values.end()) {
      const geom::MeasurementDefinition* d = geom::findMeasurement(key);
      it = set.values.emplace(key, geom::Measurement{value, d ? d->method : geom::MeasurementMethod::Height, {}, {}}).first;
      set.notMeasured.erase(key);
    }
    it->second.valueMm = value;
  }
  return set;
}

bool Body::operator==(const Body& o) const {
  if (kind != o.kind) return false;
  if (mesh == o.mesh) return true;
  if (!mesh || !o.mesh) return false;
  return mesh->vertices == o.mesh->vertices && mesh->faces == o.mesh->faces && mesh->colours == o.mesh->colours;
}

bool Landmarks::operator==(const Landmarks& o) const {
  return moved == o.moved && set.missing == o.set.missing && sameMaps(set.found, o.set.found, sameLandmark);
}

std::optional<double> Measurements::valueMm(const std::string& key) const {
  if (const auto it = overrides.find(key); it != overrides.end()) return it->second;
  return computed.valueMm(key);
}

bool Measurements::operator==(const Measurements& o) const {
  return overrides == o.overrides && computed.notMeasured == o.computed.notMeasured &&
         sameMaps(computed.values, o.computed.values, sameMeasurement);
}

bool ProjectObject::operator==(const ProjectObject& o) const {
  return id == o.id && name == o.name && created == o.created && provenance == o.provenance && stale == o.stale &&
         error == o.error && data == o.data && unknown == o.unknown && unknownData == o.unknownData;
}

std::string nowIso8601() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

}  // namespace sartor::core
