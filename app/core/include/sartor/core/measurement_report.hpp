#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "sartor/core/project_object.hpp"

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

}  // namespace sartor::core
