#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace sartor::core {

/// A set of body measurements asked of the mannequin, read from a file: JSON in the shape
/// that `sartor-cli measure --format json` prints (a "measurements" object of
/// {"value_mm": v}), or a Seamly2D individual measurements file (.vit). Keys are ours
/// (Seamly2D names mapped); values in mm.
struct MeasurementRequest {
  std::map<std::string, double> values;
  std::vector<std::string> warnings;  ///< what a .vit held that has no key of ours, and the like
};

/// Throws sartor::FileError naming the file for one that cannot be read or is not in either shape.
[[nodiscard]] MeasurementRequest readMeasurementRequest(const std::filesystem::path& path);

}  // namespace sartor::core
