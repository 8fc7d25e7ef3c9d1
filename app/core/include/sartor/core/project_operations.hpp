#pragma once

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sartor/core/command.hpp"
#include "sartor/geom/mannequin.hpp"
#include "sartor/geom/mesh_io.hpp"
#include "sartor/geom/progress.hpp"

namespace sartor::core {

// The work that brings new objects into a project. Each does the long part (reading,
// measuring, reconstructing) first, with progress and cancel, and returns the command that
// adds the result; the project is not changed until the command is pushed.

struct BodyImportOptions {
  std::string name;                      ///< default: the file's stem
  std::optional<std::string> customer;   ///< the customer's id, where the body is theirs
  geom::MeshReadOptions read;
};

/// A body read from a mesh file (operation import: the file and its frame as parameters),
/// its landmarks found and its measurements taken: three objects, each derived from the one
/// before. The reader's warnings go to `warnings`. Throws what readMesh and measureBody
/// throw (a file that is not a mesh, a mesh that is not a standing body).
[[nodiscard]] std::unique_ptr<Command> importBody(const Project& project, const std::filesystem::path& mesh, const BodyImportOptions& options,
                                                  std::vector<std::string>* warnings = nullptr, const geom::Progress& progress = {});

struct MannequinOptions {
  geom::Sex sex = geom::Sex::Female;
  /// The measurement set to fit (an id); none for the survey's standard body.
  std::optional<std::string> measurements;
  double edgeMm = 0.0;  ///< longest edge of the mesh; 0: as fine as the surface needs
  std::string name;     ///< default: "Mannequin" and the set's name
};

/// The standard mannequin, fitted to a measurement set's values (overrides included) where
/// one is given (operation mannequin, derived from the set: an override makes it stale),
/// with its landmarks and measurements.
[[nodiscard]] std::unique_ptr<Command> addMannequin(const Project& project, const MannequinOptions& options, const geom::Progress& progress = {});

/// A camera's calibration file (`sartor-cli calibrate`'s JSON) kept in the project.
[[nodiscard]] std::unique_ptr<Command> addCalibration(const Project& project, const std::filesystem::path& file, const std::string& name = {});

/// A capture session's folder (session.json and its frames) kept in the project as the
/// customer's, derived from the calibration where one is given. Refused (InvalidInput) for a
/// customer whose consent is not recorded.
[[nodiscard]] std::unique_ptr<Command> addCapture(const Project& project, const std::filesystem::path& session, const std::string& customer,
                                                  const std::optional<std::string>& calibration = std::nullopt, const std::string& name = {});

/// A capture reconstructed into a body (operation reconstruct; `parameters`: "voxel_mm",
/// "edge_mm", "method" tsdf or poisson), with its landmarks and measurements.
[[nodiscard]] std::unique_ptr<Command> reconstructCapture(const Project& project, const std::string& capture,
                                                          const nlohmann::json& parameters = nlohmann::json::object(),
                                                          const geom::Progress& progress = {});

}  // namespace sartor::core
