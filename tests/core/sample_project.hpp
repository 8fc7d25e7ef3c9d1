#pragma once
// A project as a technician's day leaves it, for the document's tests: a customer with
// consent, a calibration, a small capture, an imported body (the standard mannequin's mesh)
// with its landmarks and measurements.
#include <filesystem>
#include <random>
#include <string>

#include "sartor/core/edits.hpp"
#include "sartor/core/project_operations.hpp"
#include "sartor/geom/mannequin.hpp"
#include "sartor/geom/mesh_io.hpp"
#include "sartor/scan/calibration_file.hpp"
#include "sartor/scan/capture_session.hpp"

namespace sartor::test {

/// A fresh folder under the test output folder, removed first if it is there.
inline std::filesystem::path freshFolder(const std::string& name) {
  const std::filesystem::path folder = std::filesystem::path(SARTOR_TEST_OUTPUT_DIR) / "core" / name;
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

/// The standard female mannequin written as a PLY in `folder` (its path).
inline std::filesystem::path mannequinFile(const std::filesystem::path& folder) {
  static const geom::TriangleMesh body = geom::buildMannequin(geom::defaultMannequin(geom::Sex::Female));
  const auto file = folder / "mannequin.ply";
  geom::writeMesh(file, body);
  return file;
}

/// A calibration file of a 64 × 48 camera.
inline std::filesystem::path calibrationFile(const std::filesystem::path& folder) {
  scan::CameraCalibration c;
  c.intrinsics = {64, 48, 57.0, 57.5, 31.5, 23.5, {0.01, -0.02, 0.0, 0.0, 0.0}};
  c.rms = 0.21;
  c.sensorUri = "synth://test";
  c.sensorName = "test camera";
  const auto file = folder / "calibration.json";
  scan::saveCalibration(file, c);
  return file;
}

/// A capture session of two views, a 64 × 48 depth frame each (random depths).
inline std::filesystem::path captureFolder(const std::filesystem::path& folder) {
  const auto session = folder / "session";
  const scan::CameraIntrinsics camera{64, 48, 57.0, 57.5, 31.5, 23.5, {}};
  scan::SessionWriter writer(session, {"synth://test", "test camera", camera});
  std::mt19937 random(7);
  for (int v = 0; v < 2; ++v) {
    const int view = writer.addView({Eigen::Isometry3d::Identity(), 180.0 * v, "", {}});
    scan::DepthFrame frame;
    frame.intrinsics = camera;
    frame.depth = scan::DepthImage::filled(64, 48);
    for (auto& d : frame.depth.data) d = static_cast<std::uint16_t>(1000 + random() % 2000);
    frame.index = v;
    writer.addFrame(view, frame);
  }
  return session;
}

/// The sample project, built through commands on `stack` (so that each can be undone).
inline void buildSampleProject(core::Project& project, core::UndoStack& stack, const std::filesystem::path& folder) {
  stack.push(core::addCustomer(project, "Ann Example", core::Consent{"2026-12-14", "capture and keep body measurements"}));
  const std::string customer = project.objects().back().id;
  stack.push(core::addCalibration(project, calibrationFile(folder)));
  const std::string calibration = project.objects().back().id;
  stack.push(core::addCapture(project, captureFolder(folder), customer, calibration));
  core::BodyImportOptions import;
  import.customer = customer;
  import.name = "Ann's body";
  stack.push(core::importBody(project, mannequinFile(folder), import));
}

}  // namespace sartor::test
