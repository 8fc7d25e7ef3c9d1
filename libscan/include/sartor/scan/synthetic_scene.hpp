#pragma once

#include <Eigen/Geometry>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "sartor/geom/input_frame.hpp"
#include "sartor/geom/mesh.hpp"
#include "sartor/scan/synthetic_source.hpp"

namespace sartor::scan {

/// What the synthetic sensor sees when it is opened as a device (the OpenNI2 driver
/// synth://0): a subject on a turntable in front of a PrimeSense-like sensor. Written as a small
/// text file of `key = value` lines ('#' starts a comment), every key optional:
///
///     mesh = /path/to/body.ply     # OBJ, PLY, STL, glTF (Y up); default: the standard woman
///     mesh_units = mm              # of an OBJ, PLY or STL: mm, cm, m, in
///     turntable_steps = 8          # views per turn; default 1 (the subject stands still)
///     frames_per_view = 1          # frames at each view before the turntable steps on
///     distance_mm = 1500           # from the turntable axis to the sensor
///     height_mm = 1000             # of the sensor, looking level at the axis
///     seed = 1                     # of the noise
///     disconnect_after_frames = 30 # fault injection: the device disappears after 30 frames
///     freeze_after_frames = 30     # fault injection: it stops giving frames, saying nothing
struct SyntheticScene {
  std::filesystem::path mesh;  ///< empty: the standard female mannequin (defaultMannequin)
  geom::LengthUnit meshUnits = geom::LengthUnit::Millimetre;
  int turntableSteps = 1;
  int framesPerView = 1;
  double distance = 1500.0;  ///< mm
  double height = 1000.0;    ///< mm
  std::uint64_t seed = 1;
  /// Fault injection: the device disappears (OpenNI2 is told it was disconnected) once this
  /// many frames were delivered since its streams started.
  std::optional<std::int64_t> disconnectAfterFrames;
  /// Fault injection: the device stops delivering frames after this many, without OpenNI2
  /// being told (a camera that hangs, or whose cable is pulled where the driver does not notice).
  std::optional<std::int64_t> freezeAfterFrames;

  /// The sensor's pose (camera to world): at (0, height, distance) looking at (0, height, 0).
  [[nodiscard]] Eigen::Isometry3d sensorPose() const;
  /// The subject: the mesh file read in mm, or the standard woman (about a second to build).
  /// Throws sartor::FileError for a mesh that cannot be read.
  [[nodiscard]] geom::TriangleMesh loadSubject() const;
  /// The options of a looping SyntheticDepthSource named `name` that delivers what the driver
  /// delivers: frame k of both is the same image, byte for byte.
  [[nodiscard]] SyntheticSourceOptions sourceOptions(const std::string& name = "0") const;
};

/// Reads a scene file (see SyntheticScene). Throws sartor::FileError naming the file and line
/// for an unknown key, a value that is not a number or is out of range, or a missing file.
[[nodiscard]] SyntheticScene readSyntheticScene(const std::filesystem::path& file);

/// The environment variable that names the scene file the synthetic driver renders.
inline constexpr const char* kSyntheticSceneVariable = "SARTOR_SYNTH_SCENE";

/// The scene of the file $SARTOR_SYNTH_SCENE names, or the default scene where it is unset or
/// empty. Throws as readSyntheticScene.
[[nodiscard]] SyntheticScene syntheticSceneFromEnvironment();

}  // namespace sartor::scan
