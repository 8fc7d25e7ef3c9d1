#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "sartor/geom/progress.hpp"

namespace sartor::core {

/// One file the demo wrote, and what it holds.
struct DemoOutput {
  std::filesystem::path path;
  std::string description;
};

/// What the demo does besides the built-in body.
struct DemoOptions {
  /// Capture the body standing on a turntable with two synthetic sensors (24 views, the
  /// default error model) and reconstruct it (about 10 s).
  bool scan = true;
};

/// What `sartor-cli demo` did; it grows with each capability of the workstation.
struct DemoReport {
  std::filesystem::path folder;
  std::vector<DemoOutput> outputs;
  double statureMm = 0.0;
  long long nVertices = 0;
  long long nFaces = 0;
  double surfaceAreaMm2 = 0.0;
  int nSections = 0;
  /// The reconstruction of the body's capture, where the demo made one.
  struct Scan {
    bool made = false;
    double statureMm = 0.0;
    long long nFaces = 0;
    int views = 0;   ///< turntable views
    int frames = 0;  ///< depth frames fused (each view's sensors)
    double seconds = 0.0;
  } scan;
};

/// Runs the built-in sample end to end with no camera and no display, writing every output
/// into `folder` (created if missing): now the built-in body as glTF and OFF, its sections
/// every 50 mm with their girths, its capture on a turntable reconstructed (scan.ply) with the
/// same sections of it, and a JSON report. Throws sartor::Error naming the folder when it
/// cannot be written.
DemoReport runDemo(const std::filesystem::path& folder, const DemoOptions& options = {}, const geom::Progress& progress = {});

}  // namespace sartor::core
