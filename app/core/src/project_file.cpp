#include "sartor/core/project_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <set>
#include <system_error>

#include "sartor/core/project_json.hpp"
#include "sartor/geom/atomic_file.hpp"
#include "sartor/geom/error.hpp"

namespace sartor::core {
namespace {

namespace fs = std::filesystem;

constexpr const char* kProjectJson = "project.json";

// The rename is durable only once the folder's entry is on disk too.
void flushFolder(const fs::path& file) {
  const fs::path folder = file.has_parent_path() ? file.parent_path() : fs::path(".");
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

// The file as it is now becomes the backup, replacing the last one atomically: a hard link
// (no copy of a large project), or a copy where the file system has none.
bool keepBackup(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) return false;
  const fs::path backup = backupPathOf(file);
  fs::path staging = backup;
  staging += ".tmp";
  fs::remove(staging, ec);
  fs::create_hard_link(file, staging, ec);
  if (ec) {
    ec.clear();
    fs::copy_file(file, staging, fs::copy_options::overwrite_existing, ec);
    if (ec) throw FileError(backup.string() + ": cannot keep the previous version as a backup: " + ec.message());
  }
  fs::rename(staging, backup, ec);
  if (ec) throw FileError(backup.string() + ": cannot keep the previous version as a backup: " + ec.message());
  return true;
}

// Temporary files a killed save left beside the file (".P.tmp<n>.sartor"), once they are old
// enough not to be another program's save in progress.
void removeStaleTemporaries(const fs::path& file) {
  std::error_code ec;
  const fs::path folder = file.has_parent_path() ? file.parent_path() : fs::path(".");
  const std::string prefix = "." + file.stem().string() + ".tmp";
  const auto old = fs::file_time_type::clock::now() - std::chrono::minutes(10);
  for (const auto& e : fs::directory_iterator(folder, ec)) {
    const std::string name = e.path().filename().string();
    // Ours, and libzip's own beside it (".P.tmp<n>.sartor.<random>").
    if (name.rfind(prefix, 0) == 0 && name.find(file.extension().string()) != std::string::npos && e.last_write_time(ec) < old) fs::remove(e.path(), ec);
  }
}

}  // namespace

fs::path backupPathOf(const fs::path& file) {
  fs::path backup = file;
  backup += ".bak";
  return backup;
}

SaveReport saveProject(const Project& project, const fs::path& file, const geom::Progress& progress) {
  progress.report(0.0, "preparing the project");
  const std::string json = projectJson(project).dump(2) + "\n";
  const std::vector<ArchiveFile> files = projectFiles(project);
  SaveReport report;
  if (!project.purgeHistoryOnSave) report.backupKept = keepBackup(file);
  geom::writeFileAtomically(file, [&](const fs::path& temporary) {
    ZipWriter zip(temporary);
    zip.add(kProjectJson, json);
    for (size_t i = 0; i < files.size(); ++i) {
      progress.report(0.1 + 0.6 * static_cast<double>(i) / static_cast<double>(files.size()), "writing the project");
      // Meshes deflate fast at level 1 and hardly smaller at 6.
      zip.add(files[i].path, *files[i].bytes, files[i].compress, 1);
    }
    for (const auto& [path, bytes] : project.extraFiles) zip.add(path, *bytes, true, 1);
    progress.report(0.7, "writing the project");
    zip.close();
  });
  flushFolder(file);
  removeStaleTemporaries(file);
  if (project.purgeHistoryOnSave) {
    std::error_code ec;
    report.historyPurged = true;
    fs::remove(backupPathOf(file), ec);
    if (ec) throw FileError(backupPathOf(file).string() + ": cannot remove the backup, which holds deleted data: " + ec.message());
  }
  progress.report(1.0, "saved");
  return report;
}

Project loadProject(const fs::path& file, const geom::Progress& progress, const ArchiveLimits& limits) {
  progress.report(0.0, "opening the project");
  const ZipReader zip(file, limits);
  if (!zip.contains(kProjectJson)) throw InvalidInput(file.string() + ": not a Sartor project (the archive has no project.json)");
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(zip.read(kProjectJson));
  } catch (const nlohmann::json::parse_error& e) {
    throw InvalidInput(file.string() + ": project.json is not valid JSON (" + e.what() + ")");
  }
  std::set<std::string> referenced{kProjectJson};
  const size_t n = zip.entries().size();
  Project project = projectFromJson(std::move(json), [&](const std::string& path) {
    if (!zip.contains(path)) throw InvalidInput(file.string() + ": project.json names '" + path + "', which the archive does not have");
    referenced.insert(path);
    progress.report(0.1 + 0.85 * static_cast<double>(referenced.size()) / static_cast<double>(n), "reading the project");
    return zip.read(path);
  }, file.string());
  // Files a newer version wrote beside what this one reads: kept through a save.
  for (const ZipEntry& e : zip.entries()) {
    if (!referenced.count(e.name) && !e.name.ends_with('/')) project.extraFiles[e.name] = std::make_shared<const std::string>(zip.read(e.name));
  }
  progress.report(1.0, "opened");
  return project;
}

}  // namespace sartor::core
