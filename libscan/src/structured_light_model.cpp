#include "sartor/scan/structured_light_model.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sartor/geom/error.hpp"

namespace sartor::scan {
namespace {

constexpr double kMetre = 1000.0;  // mm

void require(bool ok, const char* field, double value, const char* expected) {
  if (!ok) {
    throw InvalidInput(std::string("structured-light model: ") + field + " = " + std::to_string(value) + ", expected " + expected);
  }
}

}  // namespace

StructuredLightModel StructuredLightModel::noiseFree() {
  StructuredLightModel model;
  model.noiseAt1m = 0.0;
  return model;
}

StructuredLightModel StructuredLightModel::exact() {
  StructuredLightModel model;
  model.noiseAt1m = 0.0;
  model.quantisationAt1m = 0.0;
  model.maxIncidenceDeg = 90.0;
  model.silhouetteBandPx = 0;
  model.minRange = 0.0;
  model.maxRange = 65535.0;
  return model;
}

double StructuredLightModel::sigma(double z) const {
  const double r = z / kMetre;
  return noiseAt1m * r * r;
}

double StructuredLightModel::quantisationStep(double z) const {
  const double r = z / kMetre;
  return quantisationAt1m * std::max(1.0, r * r);
}

double StructuredLightModel::quantise(double z) const {
  if (quantisationAt1m <= 0.0) return z;
  if (z < kMetre) return std::round(z / quantisationAt1m) * quantisationAt1m;
  // Equal steps in 1/z of quantisationAt1m / (1 m)²: 1 m is a level, and the step in z is
  // quantisationAt1m·(z / 1 m)² there and beyond.
  const double inverseStep = kMetre * kMetre / quantisationAt1m;  // level n sits at inverseStep / n
  const double n = std::max(1.0, std::round(inverseStep / z));
  return inverseStep / n;
}

void checkModel(const StructuredLightModel& m) {
  require(m.noiseAt1m >= 0.0 && std::isfinite(m.noiseAt1m), "noiseAt1m", m.noiseAt1m, "≥ 0 mm");
  require(m.quantisationAt1m >= 0.0 && std::isfinite(m.quantisationAt1m), "quantisationAt1m", m.quantisationAt1m, "≥ 0 mm");
  require(m.maxIncidenceDeg > 0.0 && m.maxIncidenceDeg <= 90.0, "maxIncidenceDeg", m.maxIncidenceDeg, "in (0, 90] degrees");
  require(m.silhouetteBandPx >= 0 && m.silhouetteBandPx <= 64, "silhouetteBandPx", m.silhouetteBandPx, "in [0, 64] px");
  require(m.discontinuityRatio > 0.0, "discontinuityRatio", m.discontinuityRatio, "> 0");
  require(m.minRange >= 0.0, "minRange", m.minRange, "≥ 0 mm");
  require(m.maxRange > m.minRange && m.maxRange <= 65535.0, "maxRange", m.maxRange, "above minRange and at most 65535 mm");
}

}  // namespace sartor::scan
