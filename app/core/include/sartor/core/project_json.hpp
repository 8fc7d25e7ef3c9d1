#pragma once

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "sartor/core/project.hpp"

namespace sartor::core {

/// The version of project.json's schema (resources/project.schema.json) this program writes.
/// A file of an older minor or major version is migrated step by step; one of a newer minor
/// version is read with its unknown fields kept through a save; one of a newer major version
/// is refused.
inline constexpr int kSchemaMajor = 1;
inline constexpr int kSchemaMinor = 2;

/// A file of the project file besides project.json: its path in the archive and its bytes.
struct ArchiveFile {
  std::string path;
  std::shared_ptr<const std::string> bytes;
  bool compress = true;  ///< false for data that does not compress (PNG)
};

/// project.json of `project` (the meshes and files referenced by their paths in the archive).
[[nodiscard]] nlohmann::json projectJson(const Project& project);
/// Every file the archive holds beside project.json: bodies' meshes as binary PLY, the
/// calibrations' and captures' files as they are.
[[nodiscard]] std::vector<ArchiveFile> projectFiles(const Project& project);

/// Reads a file of the archive by its path; throws when it is not there.
using ArchiveReader = std::function<std::string(const std::string& path)>;

/// The project of project.json (any version this program can migrate), reading the files
/// it references through `read`. `name` names the file in messages. Throws
/// sartor::InvalidInput naming the object and the field for one that is missing or of the
/// wrong type, and naming both versions for a newer major version.
[[nodiscard]] Project projectFromJson(nlohmann::json json, const ArchiveReader& read, std::string_view name);

/// Brings project.json of an older version to the current one, step by step; returns the
/// minor version it was (for a newer minor version, kept). Throws sartor::InvalidInput
/// naming both versions for a newer major version or a version that is not "major.minor".
int migrateProjectJson(nlohmann::json& json, std::string_view name);

}  // namespace sartor::core
