#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include <filesystem>

#include "sartor/core/project.hpp"

namespace sartor::core {

/// A body's landmarks and measurements as `sartor-cli measure --format json` prints them:
/// {"units":"mm","landmarks":{...},"missing_landmarks":[...],"measurements":{key:{"value_mm",
/// "method","landmarks"}},"not_measured":{...}}. A value entered by hand is given as the
/// value, with "source":"manual" and the engine's "computed_mm" beside it; others have
/// "source":"computed".
[[nodiscard]] nlohmann::json measurementReportJson(const geom::LandmarkSet& landmarks, const Measurements& measurements);

/// The measurements as CSV, in the order of bodyMeasurementKeys(): the columns
/// key,value_mm,method,landmarks, and with `withSource` a fifth, source (computed or manual).
[[nodiscard]] std::string measurementReportCsv(const Measurements& measurements, bool withSource);

/// Writes the measurement set `measurements` of `project` (overrides included) to `path`,
/// by its extension: .json (as measureReportJson, with the set's landmarks), .csv (with the
/// source column) or .vit (a Seamly2D individual measurements file; `notes` in it). Written
/// atomically. Throws sartor::InvalidInput for another extension or an id that is not a
/// measurement set, sartor::FileError when the file cannot be written.
void writeMeasurementReport(const Project& project, const std::string& measurements, const std::filesystem::path& path,
                            const std::string& notes = {});

}  // namespace sartor::core
