// Running an Open3D peer script of the benchmarks: the venv made once, the script's one JSON
// line read back.
#pragma once

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <numbers>
#include <string>
#include <vector>

#include "sartor/scan/capture_session.hpp"
#include "sartor/scan/synthetic_capture.hpp"

namespace sartor::bench {

/// Makes (once) the Open3D venv in `work`/venv and runs peers/`script` `arguments` with it,
/// its stdout into `work`/`script`.json; the JSON it printed, or none (saying why on stdout)
/// where the venv cannot be made here or the script fails.
inline std::optional<nlohmann::json> runOpen3dPeer(const std::filesystem::path& work, const std::string& script, const std::string& arguments) {
  const std::filesystem::path venv = work / "venv";
  const std::string make = std::string("bash ") + SARTOR_PEERS_DIR + "/make_open3d_venv.sh " + venv.string() + " > /dev/null";
  if (std::system(make.c_str()) != 0) {
    std::printf("peer: could not make the Python venv with Open3D (no package index?); peer figures skipped\n");
    return std::nullopt;
  }
  const std::filesystem::path result = work / (script + ".json");
  const std::string run = (venv / "bin" / "python").string() + " " + SARTOR_PEERS_DIR + "/" + script + " " + arguments + " > " + result.string();
  if (std::system(run.c_str()) != 0) {
    std::printf("peer: %s failed; peer figures skipped\n", script.c_str());
    return std::nullopt;
  }
  std::ifstream in(result);
  return nlohmann::json::parse(in);
}

/// The folder the Open3D peers work in (its venv, their inputs and outputs), made where missing.
inline std::filesystem::path peerWorkDir() {
  const std::filesystem::path work = std::filesystem::path(SARTOR_BENCH_WORK_DIR) / "open3d_peer";
  std::filesystem::create_directories(work);
  return work;
}

/// Writes turntable views as a capture session in `folder` (emptied first) for a peer to read:
/// each view's frame, its true pose and angle, and its sensor ("lower", "upper" of a column).
inline void writeTurntableSession(const std::filesystem::path& folder, const std::string& name, const std::vector<scan::TurntableView>& views) {
  std::filesystem::remove_all(folder);
  scan::SessionWriter writer(folder, scan::SessionSensor{"synth://turntable", name, views.front().frame.intrinsics});
  const bool column = std::any_of(views.begin(), views.end(), [](const scan::TurntableView& v) { return v.sensor > 0; });
  for (const auto& v : views) {
    scan::SessionView view;
    view.cameraToSubject = v.cameraPoseInSubject;
    view.turntableAngleDeg = v.angle * 180.0 / std::numbers::pi;
    if (column) view.sensor = v.sensor == 0 ? "lower" : "upper";
    writer.addFrame(writer.addView(view), v.frame);
  }
}

}  // namespace sartor::bench
