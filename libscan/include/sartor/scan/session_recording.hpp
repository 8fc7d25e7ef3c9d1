#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sartor/geom/progress.hpp"
#include "sartor/scan/calibration_turntable.hpp"
#include "sartor/scan/capture_session.hpp"
#include "sartor/scan/depth_source.hpp"
#include "sartor/scan/turntable.hpp"

namespace sartor::scan {

struct RecordingOptions {
  int framesPerView = 1;  ///< frames kept at each view (several for temporal averaging)
  std::chrono::milliseconds timeout{3000};  ///< with no frame for this long the capture stops
  /// For an OpenNI2 source: also record an .oni of the streams into the session folder under
  /// this name (never the only copy: the frames are written too).
  std::optional<std::filesystem::path> oni;
  /// Called before each view after the first (its index, and the number of views), for the
  /// turntable to be turned to it: an operator's prompt, a motorised turntable's move. A
  /// source that turns by itself (the synthetic turntable) needs none. It may throw
  /// sartor::Cancelled to end the capture, the frames taken kept.
  std::function<void(int view, int views)> beforeView;
  /// Frames read and dropped once beforeView has returned, before the view's own: a camera's
  /// queue still holds frames taken while the turntable turned.
  int settleFrames = 0;
};

/// The views of a turntable capture with a sensor standing at `sensorPose` (camera to world):
/// view k at the turntable's angle k, its camera pose in the subject's frame.
[[nodiscard]] std::vector<SessionView> turntableViews(const Turntable& turntable, const Eigen::Isometry3d& sensorPose);

/// The views of a turntable capture with a still camera whose turntable axis was calibrated
/// (its frame: the depth frames'): view k at angle 360°·k / steps about the axis, its camera
/// pose in the turntable's frame (cameraPoseOnTurntable), so that every view's points land on
/// the subject as it stood at the first view. Throws sartor::InvalidInput when steps < 1.
[[nodiscard]] std::vector<SessionView> turntableViews(const TurntableAxis& axis, int steps);

/// How a recording ended.
struct Recording {
  CaptureSession session;  ///< as written: every frame taken is in it
  /// Why it stopped before every view had its frames (the device was lost, no frame came,
  /// the source ended); none when it is complete.
  std::optional<std::string> stoppedEarly;
};

/// Captures a session from `source` into `folder`: for each view in `views` (its pose from
/// calibration; its frames are ignored), `framesPerView` frames, read in order — a turntable
/// source turns between views itself. Every frame is written as it arrives. A lost device,
/// a source that ends early or no frame within the timeout stops the capture with the reason
/// in `stoppedEarly`, keeping what was taken. Cancelling through `progress` stops it too
/// (sartor::Cancelled, the frames taken kept). Throws what SessionWriter throws for the folder.
[[nodiscard]] Recording recordSession(DepthSource& source, const std::vector<SessionView>& views, const std::filesystem::path& folder,
                                      const RecordingOptions& options = {}, const geom::Progress& progress = {});

}  // namespace sartor::scan
