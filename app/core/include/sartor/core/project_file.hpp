#pragma once

#include <filesystem>

#include "sartor/core/project.hpp"
#include "sartor/core/zip_archive.hpp"
#include "sartor/geom/progress.hpp"

namespace sartor::core {

/// The backup a save keeps of the file it replaces: "P.sartor.bak" beside "P.sartor".
[[nodiscard]] std::filesystem::path backupPathOf(const std::filesystem::path& file);

/// What a save did besides writing the file.
struct SaveReport {
  bool backupKept = false;   ///< the previous version is in backupPathOf(file)
  bool historyPurged = false;  ///< the backup was removed: it held a deleted customer's data
};

/// Writes the project file `.sartor`: a zip of project.json and the objects' files (meshes
/// as binary PLY, a capture's frames and a calibration's file as they were). Atomic: the
/// archive is written to a temporary file in the same folder, flushed to disk, then renamed
/// over `file`, so that a crash at any moment leaves the previous file whole; the previous
/// version is kept as backupPathOf(file) unless project.purgeHistoryOnSave, when the backup
/// is removed instead (the caller then clears the flag and discards recovery copies).
/// Throws sartor::FileError naming the file when it cannot be written; the previous file is
/// then untouched.
SaveReport saveProject(const Project& project, const std::filesystem::path& file, const geom::Progress& progress = {});

/// Reads a project file, trusting nothing in it: the archive's entries and sizes are checked
/// before anything is read (`limits`), project.json is migrated from an older schema, read
/// with a newer minor version's unknown fields kept, and refused for a newer major version;
/// every file it names must be in the archive. Throws sartor::FileError (missing, not a zip,
/// truncated, damaged) or sartor::InvalidInput (a hostile entry, a bad project.json), each
/// naming the file and what is wrong.
[[nodiscard]] Project loadProject(const std::filesystem::path& file, const geom::Progress& progress = {}, const ArchiveLimits& limits = {});

}  // namespace sartor::core
