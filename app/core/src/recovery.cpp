#include "sartor/core/recovery.hpp"

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sartor/core/project_file.hpp"
#include "sartor/geom/atomic_file.hpp"
#include "sartor/geom/error.hpp"

namespace sartor::core {
namespace {

namespace fs = std::filesystem;

// A process's start time in clock ticks since boot (field 22 of /proc/<pid>/stat); empty for
// a process that is not running.
std::string startTimeOf(const std::string& pid) {
  std::ifstream in("/proc/" + pid + "/stat");
  std::string stat;
  if (!std::getline(in, stat)) return {};
  // The command name (field 2) is in parentheses and may hold spaces: count from after it.
  const auto close = stat.rfind(')');
  if (close == std::string::npos) return {};
  std::istringstream fields(stat.substr(close + 2));
  std::string field;
  for (int i = 3; i <= 22 && fields >> field; ++i) {
    if (i == 22) return field;
  }
  return {};
}

std::string ownerOfThisProcess() {
  const std::string pid = std::to_string(::getpid());
  return pid + "-" + startTimeOf(pid);
}

bool running(const std::string& owner) {
  const auto dash = owner.find('-');
  if (dash == std::string::npos) return false;
  const std::string start = startTimeOf(owner.substr(0, dash));
  return !start.empty() && start == owner.substr(dash + 1);
}

fs::path sidecarOf(const fs::path& copy) {
  fs::path s = copy;
  s.replace_extension(".json");
  return s;
}

}  // namespace

RecoveryStore::RecoveryStore(fs::path folder) : folder_(std::move(folder)), owner_(ownerOfThisProcess()) {}

fs::path RecoveryStore::ownFile() const { return folder_ / ("recovery-" + owner_ + ".sartor"); }

void RecoveryStore::write(const Project& project, const fs::path& original) {
  std::error_code ec;
  fs::create_directories(folder_, ec);
  if (ec) throw FileError(folder_.string() + ": cannot create the recovery folder: " + ec.message());
  Project copy = project;
  copy.purgeHistoryOnSave = true;  // a recovery copy keeps no backup of its own
  saveProject(copy, ownFile());
  const nlohmann::json about = {{"original", original.empty() ? "" : fs::absolute(original).string()}, {"saved_at", nowIso8601()}, {"owner", owner_}};
  geom::writeFileAtomically(sidecarOf(ownFile()), [&](const fs::path& temporary) {
    std::ofstream out(temporary);
    out << about.dump(2) << '\n';
    if (!out.flush()) throw FileError(sidecarOf(ownFile()).string() + ": cannot be written");
  });
}

void RecoveryStore::discardOwn() { discard({ownFile(), {}, {}}); }

std::vector<RecoveryCopy> RecoveryStore::orphans() const {
  std::vector<RecoveryCopy> out;
  std::error_code ec;
  if (!fs::is_directory(folder_, ec)) return out;
  for (const auto& entry : fs::directory_iterator(folder_, ec)) {
    const fs::path p = entry.path();
    const std::string name = p.filename().string();
    if (p.extension() != ".sartor" || name.rfind("recovery-", 0) != 0) continue;
    const std::string owner = p.stem().string().substr(9);
    if (running(owner)) continue;  // this program's or another running one's
    RecoveryCopy copy{p, {}, {}};
    std::ifstream in(sidecarOf(p));
    const nlohmann::json about = nlohmann::json::parse(in, nullptr, false);
    if (about.is_object()) {
      copy.original = about.value("original", "");
      copy.savedAt = about.value("saved_at", "");
    }
    out.push_back(std::move(copy));
  }
  std::sort(out.begin(), out.end(), [](const RecoveryCopy& a, const RecoveryCopy& b) { return a.savedAt > b.savedAt; });
  return out;
}

void RecoveryStore::discard(const RecoveryCopy& copy) {
  std::error_code ec;
  fs::remove(copy.file, ec);
  fs::remove(sidecarOf(copy.file), ec);
}

}  // namespace sartor::core
