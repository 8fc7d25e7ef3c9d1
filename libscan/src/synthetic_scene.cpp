#include "sartor/scan/synthetic_scene.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <string_view>

#include "sartor/geom/error.hpp"
#include "sartor/geom/mannequin.hpp"
#include "sartor/geom/mesh_io.hpp"

namespace sartor::scan {
namespace {

std::string trimmed(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t\r");
  return std::string(text.substr(first, last - first + 1));
}

double number(const std::string& value, const std::string& where, double low, double high) {
  std::size_t used = 0;
  double x = std::numeric_limits<double>::quiet_NaN();
  try {
    x = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != value.size() || !std::isfinite(x) || x < low || x > high) {
    throw FileError(where + ": '" + value + "' is not a number from " + std::to_string(low) + " to " + std::to_string(high));
  }
  return x;
}

int integer(const std::string& value, const std::string& where, int low, int high) {
  const double x = number(value, where, low, high);
  if (x != std::floor(x)) throw FileError(where + ": '" + value + "' is not a whole number");
  return static_cast<int>(x);
}

}  // namespace

Eigen::Isometry3d SyntheticScene::sensorPose() const { return lookAt({0.0, height, distance}, {0.0, height, 0.0}); }

geom::TriangleMesh SyntheticScene::loadSubject() const {
  if (mesh.empty()) return geom::buildMannequin(geom::defaultMannequin(geom::Sex::Female));
  return geom::readMesh(mesh, geom::InputFrame{.units = meshUnits}).mesh;
}

SyntheticSourceOptions SyntheticScene::sourceOptions(const std::string& name) const {
  SyntheticSourceOptions options;
  options.name = name;
  options.sensor.model.seed = seed;
  options.sensorPose = sensorPose();
  options.turntable = Turntable{Eigen::Vector3d::Zero(), turntableSteps};
  options.framesPerView = framesPerView;
  options.loop = true;
  return options;
}

SyntheticScene readSyntheticScene(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw FileError("synthetic scene " + file.string() + ": cannot be read");
  SyntheticScene scene;
  int lineNumber = 0;
  for (std::string line; std::getline(in, line);) {
    ++lineNumber;
    const std::string where = file.string() + ":" + std::to_string(lineNumber);
    const std::string content = trimmed(std::string_view(line).substr(0, line.find('#')));
    if (content.empty()) continue;
    const auto equals = content.find('=');
    if (equals == std::string::npos) throw FileError(where + ": expected 'key = value', got '" + content + "'");
    const std::string key = trimmed(std::string_view(content).substr(0, equals));
    const std::string value = trimmed(std::string_view(content).substr(equals + 1));
    if (key == "mesh") {
      const std::filesystem::path path(value);
      scene.mesh = path.is_relative() ? file.parent_path() / path : path;
    } else if (key == "mesh_units") {
      try {
        scene.meshUnits = geom::parseLengthUnit(value);
      } catch (const InvalidInput& e) {
        throw FileError(where + ": " + e.what());
      }
    } else if (key == "turntable_steps") {
      scene.turntableSteps = integer(value, where + " turntable_steps", 1, 3600);
    } else if (key == "frames_per_view") {
      scene.framesPerView = integer(value, where + " frames_per_view", 1, 100000);
    } else if (key == "distance_mm") {
      scene.distance = number(value, where + " distance_mm", 100.0, 10000.0);
    } else if (key == "height_mm") {
      scene.height = number(value, where + " height_mm", -5000.0, 5000.0);
    } else if (key == "seed") {
      scene.seed = static_cast<std::uint64_t>(number(value, where + " seed", 0.0, 9.0e15));
    } else if (key == "disconnect_after_frames") {
      scene.disconnectAfterFrames = integer(value, where + " disconnect_after_frames", 0, 1000000000);
    } else if (key == "freeze_after_frames") {
      scene.freezeAfterFrames = integer(value, where + " freeze_after_frames", 0, 1000000000);
    } else {
      throw FileError(where + ": unknown key '" + key +
                      "' (expected mesh, mesh_units, turntable_steps, frames_per_view, distance_mm, height_mm, seed, "
                      "disconnect_after_frames, freeze_after_frames)");
    }
  }
  return scene;
}

SyntheticScene syntheticSceneFromEnvironment() {
  const char* file = std::getenv(kSyntheticSceneVariable);
  if (file == nullptr || *file == '\0') return {};
  return readSyntheticScene(file);
}

}  // namespace sartor::scan
