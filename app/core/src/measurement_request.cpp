#include "sartor/core/measurement_request.hpp"

#include <fstream>
#include <nlohmann/json.hpp>

#include "sartor/geom/error.hpp"
#include "sartor/geom/seamly_measurements.hpp"

namespace sartor::core {

MeasurementRequest readMeasurementRequest(const std::filesystem::path& path) {
  MeasurementRequest request;
  const std::string name = path.string();
  if (path.extension() == ".vit" || path.extension() == ".smis") {
    const geom::MeasurementFile file = geom::readVit(path);
    request.warnings = file.warnings;
    for (const auto& [key, m] : file.set.values) request.values[key] = m.valueMm;
    return request;
  }
  std::ifstream in(path);
  if (!in) throw FileError(name + ": cannot open");
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw FileError(name + ": not valid JSON: " + e.what());
  }
  if (!doc.is_object() || !doc.contains("measurements") || !doc["measurements"].is_object()) {
    throw FileError(name + ": expected {\"measurements\": {key: {\"value_mm\": v}}}, as `sartor-cli measure --format json` prints");
  }
  for (const auto& [key, m] : doc["measurements"].items()) {
    if (!m.is_object() || !m.contains("value_mm") || !m["value_mm"].is_number()) {
      throw FileError(name + ": measurements." + key + " has no number \"value_mm\"");
    }
    request.values[key] = m["value_mm"].get<double>();
  }
  return request;
}

}  // namespace sartor::core
