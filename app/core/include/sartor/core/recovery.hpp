#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "sartor/core/project.hpp"

namespace sartor::core {

/// A copy of unsaved work that a program wrote and did not remove: it crashed.
struct RecoveryCopy {
  std::filesystem::path file;      ///< the copy (a .sartor)
  std::filesystem::path original;  ///< the project file it was of; empty for a new project
  std::string savedAt;             ///< ISO 8601, UTC
};

/// The autosave folder: every few minutes the workstation writes its unsaved work here
/// (atomically, as a project file), and removes it when the work is saved or the program
/// closes normally. What is left belongs to a program that died, and the next start offers it.
/// Each running program has its own copy, told apart by its process and the process's start
/// time (a process id is reused).
class RecoveryStore {
 public:
  /// `folder` is created when first written.
  explicit RecoveryStore(std::filesystem::path folder);

  /// Writes this program's copy of `project`, replacing its last one; `original` is the file
  /// the project belongs to (empty for one never saved). Throws sartor::FileError.
  void write(const Project& project, const std::filesystem::path& original);
  /// Removes this program's copy (the work was saved, or the program closes).
  void discardOwn();
  /// The copies left by programs that are no longer running, newest first.
  [[nodiscard]] std::vector<RecoveryCopy> orphans() const;
  /// Removes a copy (recovered, or declined).
  static void discard(const RecoveryCopy& copy);

  [[nodiscard]] const std::filesystem::path& folder() const { return folder_; }

 private:
  std::filesystem::path ownFile() const;

  std::filesystem::path folder_;
  std::string owner_;  // "<pid>-<start time>"
};

}  // namespace sartor::core
