#pragma once
// The public human meshes of ../shared/data that the body measurement tests read (tests skip
// where they are absent): the GarmentCode mean bodies with their published measurements, and the ANSUR II survey.
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <map>
#include <sstream>
#include <vector>
#include <cstdlib>
#include <string>

#include "sartor/geom/mesh_io.hpp"

namespace sartor::testing {

inline const std::filesystem::path kSharedData = std::filesystem::path(SARTOR_SHARED_DATA_DIR);

/// A GarmentCode mean body ("mean_female", "mean_male"), read in metres.
inline geom::TriangleMesh garmentCodeBody(const std::string& name) {
  return geom::readMesh(kSharedData / "garmentcode" / "bodies" / (name + ".obj"), geom::InputFrame{.units = geom::LengthUnit::Metre}).mesh;
}

/// The published measurements in a GarmentCode body's yaml (cm), by their key.
inline std::map<std::string, double> published(const std::string& name) {
  std::ifstream in(kSharedData / "garmentcode" / "bodies" / (name + ".yaml"));
  std::map<std::string, double> values;
  for (std::string line; std::getline(in, line);) {
    const auto colon = line.find(':');
    if (colon == std::string::npos || line.rfind("  ", 0) != 0) continue;
    std::string key = line.substr(0, colon);
    key.erase(0, key.find_first_not_of(' '));
    try {
      values[key] = std::stod(line.substr(colon + 1));
    } catch (const std::exception&) {
    }
  }
  return values;
}

/// The columns `wanted` of an ANSUR II CSV, one value per subject (mm).
inline std::map<std::string, std::vector<double>> surveyColumns(const std::filesystem::path& csv, const std::vector<std::string>& wanted) {
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  std::vector<std::string> names;
  for (std::stringstream h(header); std::getline(h, names.emplace_back(), ',');) {
  }
  std::map<std::string, std::vector<double>> columns;
  for (std::string line; std::getline(in, line);) {
    std::stringstream row(line);
    std::string cell;
    for (size_t i = 0; std::getline(row, cell, ','); ++i) {
      if (i < names.size() && std::find(wanted.begin(), wanted.end(), names[i]) != wanted.end()) {
        columns[names[i]].push_back(std::atof(cell.c_str()));
      }
    }
  }
  return columns;
}

}  // namespace sartor::testing
