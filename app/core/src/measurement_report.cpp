#include "sartor/core/measurement_report.hpp"

#include "sartor/geom/atomic_file.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/seamly_measurements.hpp"

#include <fstream>
#include <iomanip>
#include <sstream>

namespace sartor::core {

nlohmann::json measurementReportJson(const geom::LandmarkSet& landmarkSet, const Measurements& m) {
  nlohmann::json landmarks = nlohmann::json::object();
  for (const auto& [name, l] : landmarkSet.found) {
    landmarks[name] = {{"position", {l.position.x(), l.position.y(), l.position.z()}}, {"confidence", l.confidence}};
    if (!l.note.empty()) landmarks[name]["note"] = l.note;  // placed by a fallback, or by hand
  }
  nlohmann::json missing = nlohmann::json::array();
  for (const auto& [name, why] : landmarkSet.missing) missing.push_back({{"name", name}, {"reason", why}});
  nlohmann::json measurements = nlohmann::json::object();
  for (const auto& [key, value] : m.computed.values) {
    measurements[key] = {{"value_mm", value.valueMm}, {"method", std::string(geom::toString(value.method))}, {"landmarks", value.landmarks}, {"source", "computed"}};
  }
  nlohmann::json notMeasured = nlohmann::json::object();
  for (const auto& [key, why] : m.computed.notMeasured) notMeasured[key] = why;
  for (const auto& [key, value] : m.overrides) {
    nlohmann::json& entry = measurements[key];
    if (entry.contains("value_mm")) entry["computed_mm"] = entry["value_mm"];
    else if (const geom::MeasurementDefinition* d = geom::findMeasurement(key)) entry["method"] = std::string(geom::toString(d->method)), entry["landmarks"] = nlohmann::json::array();
    entry["value_mm"] = value;
    entry["source"] = "manual";
    notMeasured.erase(key);
  }
  return {{"units", "mm"}, {"landmarks", landmarks}, {"missing_landmarks", missing}, {"measurements", measurements}, {"not_measured", notMeasured}};
}

std::string measurementReportCsv(const Measurements& m, bool withSource) {
  std::ostringstream csv;
  csv << "key,value_mm,method,landmarks" << (withSource ? ",source" : "") << '\n' << std::fixed << std::setprecision(2);
  for (const geom::MeasurementDefinition& d : geom::bodyMeasurementKeys()) {
    const std::string key(d.key);
    const auto value = m.valueMm(key);
    if (!value) continue;
    const auto it = m.computed.values.find(key);
    std::string landmarks;
    if (it != m.computed.values.end()) {
      for (const auto& l : it->second.landmarks) landmarks += (landmarks.empty() ? "" : " ") + l;
    }
    const geom::MeasurementMethod method = it != m.computed.values.end() ? it->second.method : d.method;
    csv << key << ',' << *value << ',' << geom::toString(method) << ',' << landmarks;
    if (withSource) csv << ',' << (m.overrides.count(key) ? "manual" : "computed");
    csv << '\n';
  }
  return csv.str();
}

void writeMeasurementReport(const Project& project, const std::string& id, const std::filesystem::path& path, const std::string& notes) {
  const ProjectObject& set = project.at(id);
  const Measurements* m = set.as<Measurements>();
  if (!m) throw InvalidInput("'" + id + "' is not a measurement set");
  const std::string ext = path.extension().string();
  if (ext == ".vit") {
    geom::MeasurementSet values = m->computed;
    for (const auto& [key, v] : m->overrides) values.values[key].valueMm = v, values.notMeasured.erase(key);
    geom::VitWriteOptions vit;
    vit.notes = notes;
    geom::writeVit(path, values, vit);
    return;
  }
  if (ext != ".json" && ext != ".csv") throw InvalidInput(path.string() + ": measurements are written as .json, .csv or .vit");
  std::string text;
  if (ext == ".csv") {
    text = measurementReportCsv(*m, true);
  } else {
    const auto& sources = set.provenance.sources;
    const ProjectObject* landmarks = sources.size() > 1 ? project.find(sources[1]) : nullptr;
    const geom::LandmarkSet none;
    text = measurementReportJson(landmarks && landmarks->as<Landmarks>() ? landmarks->as<Landmarks>()->set : none, *m).dump(2) + "\n";
  }
  geom::writeFileAtomically(path, [&](const std::filesystem::path& temporary) {
    std::ofstream out(temporary);
    out << text;
    if (!out.flush()) throw FileError(path.string() + ": writing failed");
  });
}

}  // namespace sartor::core
