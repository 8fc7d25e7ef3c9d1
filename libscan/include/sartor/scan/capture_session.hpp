#pragma once

#include <Eigen/Geometry>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sartor/scan/camera_intrinsics.hpp"
#include "sartor/scan/depth_frame.hpp"

namespace sartor::scan {

/// One frame of a view as it lies in the session folder: lossless 16-bit PNG depth (mm), and
/// PNG colour and infrared where the source gave them. Paths are relative to the folder.
struct SessionFrame {
  std::filesystem::path depth;
  std::optional<std::filesystem::path> colour;
  std::optional<std::filesystem::path> infrared;
  std::int64_t timestampUs = 0;
  std::int64_t index = 0;  ///< the source's frame index
};

/// Where a view was taken from, as calibration gives it: the camera's pose in the subject's
/// frame (the project frame, mm; camera axes as OpenCV's: X right, Y down, Z forward), and
/// the turntable's angle or the rig sensor's name that pose came from.
struct SessionView {
  Eigen::Isometry3d cameraToSubject = Eigen::Isometry3d::Identity();
  std::optional<double> turntableAngleDeg;
  std::string sensor;  ///< the rig sensor's name; empty for a single sensor
  std::vector<SessionFrame> frames;
};

/// The sensor a session was captured with.
struct SessionSensor {
  std::string uri;   ///< "synth://turntable", an OpenNI2 device URI
  std::string name;  ///< for people
  CameraIntrinsics intrinsics;  ///< of the depth frames
};

/// A capture session: a folder holding `session.json` and `frames/`. Device and synthetic
/// captures have the same layout, and reconstruction reads only this.
struct CaptureSession {
  std::filesystem::path folder;
  SessionSensor sensor;
  std::string created;  ///< ISO 8601, UTC
  std::optional<std::filesystem::path> oni;  ///< an .oni recording beside the frames, if one was made
  std::vector<SessionView> views;

  [[nodiscard]] std::size_t nFrames() const;
};

/// Writes a session as its frames arrive, so that nothing captured is lost when a camera or
/// the program dies: each frame's images are written first, then session.json is rewritten
/// atomically (a reader sees the old or the new one, never half of one) listing every frame
/// written so far.
class SessionWriter {
 public:
  /// Creates `folder` and `folder/frames`. Throws sartor::FileError when the folder holds a
  /// session already (nothing is overwritten) or cannot be written.
  SessionWriter(std::filesystem::path folder, SessionSensor sensor);

  /// A new view (its frames empty); returns its index.
  int addView(SessionView view);
  /// Writes the frame's images and records them under view `view`. Throws
  /// sartor::InvalidInput for a frame whose size is not the sensor's or a view that does not
  /// exist, sartor::FileError when an image cannot be written.
  void addFrame(int view, const DepthFrame& frame);
  /// Records an .oni recording (a path in the folder) beside the frames.
  void setOni(const std::filesystem::path& relative);

  [[nodiscard]] const CaptureSession& session() const { return session_; }

 private:
  void save() const;

  CaptureSession session_;
};

/// Reads a session folder's session.json. Throws sartor::FileError when the folder or
/// session.json is missing, sartor::InvalidInput naming the field when session.json is not a
/// session (bad JSON, a field missing or of the wrong kind) or a frame file it lists is missing.
[[nodiscard]] CaptureSession readSession(const std::filesystem::path& folder);

/// The frame `k` of view `view` read back from its files. Throws sartor::InvalidInput for an
/// index out of range, sartor::FileError naming the file when an image cannot be read or
/// is not the sensor's size.
[[nodiscard]] DepthFrame loadFrame(const CaptureSession& session, int view, int k);

/// View `view`'s frames read back and averaged per pixel (averageFrames: a still pose, less
/// noise than any one frame); its one frame where it has one. Throws sartor::InvalidInput for
/// a view out of range or without frames, and as loadFrame.
[[nodiscard]] DepthFrame loadViewFrame(const CaptureSession& session, int view);

}  // namespace sartor::scan
