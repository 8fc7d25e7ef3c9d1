#pragma once

#include <Eigen/Geometry>

#include <string>
#include <vector>

#include "sartor/scan/depth_frame.hpp"
#include "sartor/scan/synthetic_sensor.hpp"
#include "sartor/scan/turntable.hpp"

namespace sartor::scan {

/// One view of a turntable capture.
struct TurntableView {
  int view = 0;         ///< k, 0 to steps − 1
  double angle = 0.0;   ///< radians the subject has turned, 2π·k / steps
  /// The sensor's pose (camera to subject) in the subject's unturned frame: what reconstruction
  /// uses to put the view's points on the subject.
  Eigen::Isometry3d cameraPoseInSubject = Eigen::Isometry3d::Identity();
  DepthFrame frame;
};

/// A turntable under a subject and a sensor framing it: the axis through the subject's
/// middle, the sensor level with that middle in front of it (+Z), looking at it.
struct FramedTurntable {
  Turntable turntable;
  Eigen::Isometry3d sensorPose = Eigen::Isometry3d::Identity();  ///< camera to world
  double distance = 0.0;                                         ///< mm, from the axis to the sensor
};

/// The turntable of `steps` steps under the subject that fills `subjectBox` (project frame,
/// mm), and the sensor of `intrinsics` `distance` mm from its axis; by default (distance 0)
/// far enough that the subject's height fills 90 % of the view however it is turned, within
/// 500–3500 mm.
[[nodiscard]] FramedTurntable framedTurntable(const Eigen::AlignedBox3d& subjectBox, const CameraIntrinsics& intrinsics, int steps,
                                              double distance = 0.0);

/// Every view of `subject` (project frame) on `turntable`, seen by `sensor` at `sensorPose`
/// (camera to world); frame k has index k and a timestamp of k / framesPerSecond.
[[nodiscard]] std::vector<TurntableView> captureTurntable(SyntheticSensor& sensor, const RenderMesh& subject, const Turntable& turntable,
                                                          const Eigen::Isometry3d& sensorPose, double framesPerSecond = 30.0);

/// A sensor of a rig: where it stands and what it is.
struct RigSensor {
  std::string name;                                        ///< e.g. "front", "left"
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< camera to world (mm)
  SyntheticSensorOptions options;                          ///< its intrinsics and error model
};

/// Several sensors around a still subject, each giving one frame.
struct SyntheticRig {
  std::vector<RigSensor> sensors;
};

/// One frame per sensor of `rig`, in the rig's order, all at time 0 and index 0; sensor k's
/// noise uses its own model's seed plus k, so that identical sensors do not share their noise.
[[nodiscard]] std::vector<DepthFrame> captureRig(const SyntheticRig& rig, const RenderMesh& subject);

}  // namespace sartor::scan
