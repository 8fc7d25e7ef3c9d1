#pragma once

#include <Eigen/Geometry>

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "sartor/geom/mesh.hpp"
#include "sartor/scan/depth_source.hpp"
#include "sartor/scan/synthetic_sensor.hpp"
#include "sartor/scan/turntable.hpp"

namespace sartor::scan {

struct SyntheticSourceOptions {
  std::string name = "turntable";  ///< the source's URI is "synth://" + name
  SyntheticSensorOptions sensor;
  /// Camera to world (mm): by default 2 m in front of a standing body, looking at it 1 m up.
  Eigen::Isometry3d sensorPose = lookAt({0.0, 1000.0, 2000.0}, {0.0, 1000.0, 0.0});
  Turntable turntable{Eigen::Vector3d::Zero(), 1};  ///< 1 step: a subject standing still
  int framesPerView = 1;       ///< frames at each turntable view (several for temporal averaging)
  bool loop = false;           ///< after the last view start again (a live preview) rather than end
  double framesPerSecond = 30.0;
  bool paced = false;          ///< deliver frames in real time at framesPerSecond, not as fast as read
  /// Fault injection: the device disappears once this many frames have been delivered;
  /// readFrame then throws DeviceError saying it was disconnected.
  std::optional<std::int64_t> disconnectAfterFrames;
};

/// The synthetic sensor as a depth source: frames of a subject on a turntable, view after
/// view (frame k shows view ⌊k / framesPerView⌋ mod steps), then FrameRead::End unless it loops.
/// Frame k's noise depends on k, so a source plays the same frames every time.
class SyntheticDepthSource final : public DepthSource {
 public:
  /// Throws sartor::InvalidInput for a bad mesh (see prepareForRendering), sensor options,
  /// turntable steps < 1, framesPerView < 1, a non-positive frame rate or a negative fault count.
  SyntheticDepthSource(const geom::TriangleMesh& subject, SyntheticSourceOptions options = {});

  [[nodiscard]] std::string uri() const override { return "synth://" + options_.name; }
  [[nodiscard]] std::string name() const override { return "Synthetic structured-light sensor (" + options_.name + ")"; }
  [[nodiscard]] CameraIntrinsics intrinsics() const override { return options_.sensor.intrinsics; }

  /// Throws DeviceError once the device was disconnected (fault injection).
  void start() override;
  void stop() override { running_ = false; }
  [[nodiscard]] bool isRunning() const override { return running_; }
  [[nodiscard]] FrameRead readFrame(std::chrono::milliseconds timeout) override;

  [[nodiscard]] const SyntheticSourceOptions& options() const { return options_; }
  /// Frames before the sequence ends (or starts again when it loops).
  [[nodiscard]] std::int64_t nFramesPerPass() const { return static_cast<std::int64_t>(options_.turntable.steps) * options_.framesPerView; }
  /// The turntable view frame k shows.
  [[nodiscard]] int viewOf(std::int64_t frameIndex) const;
  /// The sensor's pose in the subject's frame for frame k (see Turntable::cameraPoseInSubject).
  [[nodiscard]] Eigen::Isometry3d cameraPoseInSubject(std::int64_t frameIndex) const;

 private:
  SyntheticSourceOptions options_;
  RenderMesh subject_;
  SyntheticSensor sensor_;
  std::int64_t next_ = 0;  // index of the next frame
  bool running_ = false;
  bool disconnected_ = false;
  std::chrono::steady_clock::time_point firstFrameTime_;  // when frame 0 is due, if paced
};

}  // namespace sartor::scan
