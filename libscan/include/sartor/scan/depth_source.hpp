#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <utility>

#include "sartor/scan/camera_intrinsics.hpp"
#include "sartor/scan/depth_frame.hpp"

namespace sartor::scan {

/// What DepthSource::readFrame gives back: a frame, or why there is none this time.
/// A device that was lost is not a result but a DeviceError (see DepthSource::readFrame).
struct FrameRead {
  enum class Status {
    Frame,    ///< `frame` holds the next frame
    Timeout,  ///< no frame came within the timeout; the source is still running, try again
    End,      ///< a finite source (a recording played once, a turntable sequence) has no more frames
  };
  Status status = Status::Timeout;
  std::optional<DepthFrame> frame;  ///< set exactly when status is Frame

  [[nodiscard]] bool hasFrame() const { return status == Status::Frame; }
  [[nodiscard]] static FrameRead of(DepthFrame frame) { return {Status::Frame, std::move(frame)}; }
  [[nodiscard]] static FrameRead timeout() { return {Status::Timeout, std::nullopt}; }
  [[nodiscard]] static FrameRead end() { return {Status::End, std::nullopt}; }
};

/// A source of depth frames: an OpenNI2 device, an .oni recording, the synthetic sensor.
/// Capture code is written against this interface only. Sources are not thread-safe: one
/// thread starts, reads and stops a source.
class DepthSource {
 public:
  virtual ~DepthSource() = default;

  /// The source's identity: its URI ("synth://turntable", an OpenNI2 device URI, a file path).
  [[nodiscard]] virtual std::string uri() const = 0;
  /// A name for people ("Synthetic sensor", the device's vendor and name).
  [[nodiscard]] virtual std::string name() const = 0;
  /// The intrinsics of the depth images this source delivers.
  [[nodiscard]] virtual CameraIntrinsics intrinsics() const = 0;

  /// Starts the streams. Throws DeviceError when the device cannot start (it is gone).
  virtual void start() = 0;
  /// Stops the streams; a stopped source can be started again. Never throws.
  virtual void stop() = 0;
  [[nodiscard]] virtual bool isRunning() const = 0;

  /// Waits at most `timeout` for the next frame. Throws DeviceError, with a message a
  /// technician can act on, when the source is not running or its device was lost (unplugged,
  /// recording unreadable): the frames read before stay valid.
  [[nodiscard]] virtual FrameRead readFrame(std::chrono::milliseconds timeout) = 0;

 protected:
  DepthSource() = default;
  DepthSource(const DepthSource&) = default;
  DepthSource& operator=(const DepthSource&) = default;
};

}  // namespace sartor::scan
