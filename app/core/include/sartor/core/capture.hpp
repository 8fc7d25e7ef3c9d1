#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "sartor/geom/mesh.hpp"
#include "sartor/geom/progress.hpp"
#include "sartor/scan/capture_session.hpp"
#include "sartor/scan/depth_frame.hpp"

namespace sartor::core {

/// The device a capture uses: the built-in synthetic turntable, or a depth camera.
inline constexpr const char* kSyntheticTurntable = "synthetic";
/// The sensor URI its sessions record (what tells a capture needs no calibration).
inline constexpr const char* kSyntheticTurntableUri = "synth://turntable";

/// How the technician captures a customer.
struct CaptureOptions {
  /// kSyntheticTurntable, or an OpenNI2 device URI (or an .oni recording's path).
  std::string device = kSyntheticTurntable;
  int turntableSteps = 24;  ///< views a turn
  // The synthetic turntable:
  int sensors = 2;             ///< a column of sensors, each a view's frame
  double distanceMm = 1500.0;  ///< from the turntable's axis
  /// What stands on it; by default the standard mannequin (female).
  std::shared_ptr<const geom::TriangleMesh> subject;
  // A depth camera:
  /// Its turntable's axis (`sartor-cli calibrate turntable`'s file); without one the views'
  /// poses stay the identity and reconstruction cannot put them together.
  std::optional<std::filesystem::path> turntableCalibration;
  /// Called before each view after the first, for the technician to turn the turntable;
  /// may throw sartor::Cancelled to stop (the views taken are kept).
  std::function<void(int view, int views)> beforeView;
};

/// Captures a session into `folder` (created; a folder that holds one already is refused):
/// the synthetic turntable renders the subject standing on a floor from each view (exact
/// poses), a depth camera records through OpenNI2 with the technician turning the
/// turntable. Every frame is on disk as it arrives; cancelling through `progress` throws
/// sartor::Cancelled with the frames taken kept. Throws sartor::scan::DeviceError for a
/// device that cannot be opened.
scan::CaptureSession captureSession(const CaptureOptions& options, const std::filesystem::path& folder, const geom::Progress& progress = {});

/// One depth frame of the device as it looks now (the synthetic turntable at its first
/// view), for a live preview.
[[nodiscard]] scan::DepthFrame previewFrame(const CaptureOptions& options);

/// The device's depth as it streams, for a live preview: opened once, then the newest frame
/// on each call (the synthetic turntable's still view). Throws sartor::scan::DeviceError for a
/// device that cannot be opened.
class PreviewStream {
 public:
  explicit PreviewStream(const CaptureOptions& options);
  ~PreviewStream();
  PreviewStream(const PreviewStream&) = delete;
  PreviewStream& operator=(const PreviewStream&) = delete;
  /// The next frame within `timeoutMs`, or none (no new frame yet).
  [[nodiscard]] std::optional<scan::DepthFrame> next(int timeoutMs = 50);

 private:
  struct Device;
  std::unique_ptr<Device> device_;   // a camera, or none for the synthetic turntable
  std::optional<scan::DepthFrame> still_;  // the synthetic turntable's view, given once
  bool given_ = false;
};

}  // namespace sartor::core
