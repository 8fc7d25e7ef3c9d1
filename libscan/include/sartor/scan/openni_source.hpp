#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sartor/scan/depth_source.hpp"
#include "sartor/scan/openni_runtime.hpp"

namespace sartor::scan {

/// A video mode of an OpenNI2 stream.
struct VideoMode {
  enum class Format { Depth1mm, Depth100um, Shift, Rgb888, Yuv422, Gray8, Gray16, Jpeg, Other };
  Format format = Format::Other;
  int width = 0;
  int height = 0;
  int fps = 0;

  friend bool operator==(const VideoMode&, const VideoMode&) = default;
};

/// "640×480 @30 depth 1 mm", for messages and listings.
[[nodiscard]] std::string toString(const VideoMode& mode);

/// How an OpenNISource opens its device or recording.
struct OpenNISourceOptions {
  /// The depth mode; by default the device's 640×480 mode in millimetres (else its first
  /// millimetre mode). Throws DeviceError at opening when the device does not offer it.
  std::optional<VideoMode> depthMode;
  /// Open the colour stream too, where the device has an RGB888 one.
  bool colour = true;
  std::optional<VideoMode> colourMode;  ///< by default the mode of the depth image's size, else the first RGB888 one
  /// Turn on depth-to-colour registration and depth/colour frame sync where the device supports them.
  bool registration = true;
  bool frameSync = true;

  // .oni recordings only:
  /// Playback speed: 0 plays frame by frame, as fast as frames are read, none dropped; 1 in
  /// real time (2 twice as fast, ...), where OpenNI2's player drops the frames read late.
  double speed = 0.0;
  /// Play again from the start after the last frame rather than end.
  bool loop = false;
};

/// A depth camera opened through OpenNI2 (a PrimeSense-based sensor, the synthetic driver's
/// synth://0, any device a loaded driver enumerates), or an .oni recording played through
/// OpenNI2's file device. Depth in millimetres; colour (RGB888) with each depth frame where
/// the device has a colour stream, paired by timestamp (within half a frame period); mirroring
/// off. A frame's index is the device's (or the recording's) own frame number counted from 0,
/// so a gap shows a dropped frame; its timestamp is the device's, in µs.
class OpenNISource final : public DepthSource {
 public:
  /// Opens `uri`: a device URI as OpenNIRuntime::enumerateDevices lists them, or the path of
  /// an .oni file. Throws DeviceError with OpenNI2's reason when it cannot be opened (no such
  /// device, a missing, truncated or corrupt recording), has no depth stream, or lacks the
  /// asked mode (the message lists the modes it has).
  explicit OpenNISource(const std::string& uri, OpenNISourceOptions options = {});
  ~OpenNISource() override;
  OpenNISource(const OpenNISource&) = delete;
  OpenNISource& operator=(const OpenNISource&) = delete;

  [[nodiscard]] std::string uri() const override;
  [[nodiscard]] std::string name() const override;
  /// From the depth stream's fields of view (OpenNI2 gives no more), principal point at the
  /// image centre, no distortion; a recording without them gets PrimeSense's at its size.
  [[nodiscard]] CameraIntrinsics intrinsics() const override;

  void start() override;
  void stop() override;
  [[nodiscard]] bool isRunning() const override;
  /// Waits at most `timeout` for the next depth frame (with its colour). End only for a
  /// recording played once past its last frame. Throws DeviceError when the device was
  /// disconnected (OpenNI2 told so, or it gave no frame for 5 s) or the recording cannot be
  /// read (frame by frame, a recording that starts again before its last frame is truncated).
  [[nodiscard]] FrameRead readFrame(std::chrono::milliseconds timeout) override;

  [[nodiscard]] const DeviceInfo& info() const;
  [[nodiscard]] std::vector<VideoMode> depthModes() const;
  [[nodiscard]] std::vector<VideoMode> colourModes() const;  ///< empty without a colour stream
  [[nodiscard]] VideoMode depthMode() const;
  [[nodiscard]] std::optional<VideoMode> colourMode() const;  ///< when the colour stream is open
  [[nodiscard]] bool isRegistered() const;  ///< depth-to-colour registration is on
  [[nodiscard]] bool isFrameSynced() const;

  // --- .oni playback (throw DeviceError on a live device) ---
  [[nodiscard]] bool isPlayback() const;  ///< the source plays an .oni file
  /// The number of depth frames in the recording.
  [[nodiscard]] std::int64_t nFrames() const;
  void setSpeed(double speed);  ///< see OpenNISourceOptions::speed
  void setLoop(bool loop);
  /// The next frame read is frame `index` (0-based) of the recording; the source is running
  /// afterwards. Throws DeviceError for an index outside [0, nFrames).
  /// Debian's OpenNI2 2.2 player crashes when asked to seek (OpenNI/OpenNI2 issue 51, a fault
  /// of its optimised build), so the source never asks it: it plays the file from its start
  /// (reopening it when going back) and passes over the frames before `index`. O(index) frames
  /// decoded.
  void seek(std::int64_t index);

  // --- recording with OpenNI2's recorder ---
  /// Records the streams into `oni` from now on (depth losslessly; colour losslessly too
  /// unless `lossyColour`, JPEG then). Throws DeviceError when the file cannot be written or a
  /// recording is already on. An .oni is complete only once stopRecording has returned.
  void startRecording(const std::filesystem::path& oni, bool lossyColour = false);
  /// Closes the recording: the file is complete and playable. Nothing when none is on.
  /// Running streams pause while the recorder closes (a frame raised to it meanwhile could
  /// deadlock OpenNI2) and start again after.
  void stopRecording();
  [[nodiscard]] bool isRecording() const;  ///< startRecording was called, stopRecording not yet

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sartor::scan
