#pragma once
// A turntable's calibration made from images of a board fixed on it, and kept in the project
// as a calibration object for the captures made on that turntable.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sartor/core/command.hpp"
#include "sartor/core/project.hpp"
#include "sartor/geom/progress.hpp"
#include "sartor/scan/calibration_turntable.hpp"

namespace sartor::core {

/// The operation of a turntable's calibration object.
inline constexpr const char* kCalibrateTurntable = "calibrate_turntable";
/// Its file inside the object (saveTurntableCalibration's YAML).
inline constexpr const char* kTurntableCalibrationFile = "turntable.yml";

/// What a turntable is calibrated from: images of a board fixed on it, in the order it turned,
/// seen by the still depth camera (or by its colour camera, with the depth-to-colour
/// extrinsics).
struct TurntableCalibrationInput {
  std::vector<std::filesystem::path> images;
  std::filesystem::path camera;  ///< the camera's intrinsics (sartor-cli calibrate's file)
  scan::CalibrationBoard board;
  /// The images are the colour camera's: the axis goes into the depth camera's frame through
  /// these extrinsics (sartor-cli calibrate stereo's file), with its intrinsics.
  std::optional<std::filesystem::path> depthToColour;
  std::string sensorUri, sensorName;  ///< by default the camera file's
};

/// The turntable's axis from `input` (scan::calibrateTurntable), in the depth camera's frame,
/// stamped with the sensor and the time; images that cannot be read are listed first among
/// the rejected. Throws sartor::InvalidInput when fewer than 2 images show the whole board or
/// the board does not turn, sartor::FileError for a camera file that cannot be read.
[[nodiscard]] scan::TurntableCalibration calibrateTurntable(const TurntableCalibrationInput& input, const geom::Progress& progress = {});

/// A turntable calibration file (saveTurntableCalibration's) kept in the project as a
/// calibration object: operation calibrate_turntable, the axis's RMS (mm), its views and the
/// board as parameters. Throws what loadTurntableCalibration throws for a file that is not one.
[[nodiscard]] std::unique_ptr<Command> addTurntableCalibration(const Project& project, const std::filesystem::path& file, const std::string& name = {});

/// Whether `file` is a turntable's calibration (it has an axis) rather than a camera's.
[[nodiscard]] bool isTurntableCalibrationFile(const std::filesystem::path& file);

/// The turntable calibration an object holds, or none (a camera's calibration, another kind).
[[nodiscard]] std::optional<scan::TurntableCalibration> turntableCalibrationOf(const ProjectObject& object);

/// Writes the turntable calibration `object` holds to `file`, for a capture to read.
/// Throws sartor::InvalidInput for an object that holds none.
void writeTurntableCalibration(const ProjectObject& object, const std::filesystem::path& file);

}  // namespace sartor::core
