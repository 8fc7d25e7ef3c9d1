#pragma once

#include <Eigen/Geometry>

#include <string>
#include <vector>

#include "sartor/geom/mesh.hpp"
#include "sartor/scan/depth_frame.hpp"
#include "sartor/scan/synthetic_sensor.hpp"
#include "sartor/scan/turntable.hpp"

namespace sartor::scan {

/// One view of a turntable capture.
struct TurntableView {
  int view = 0;         ///< k, 0 to steps − 1
  int sensor = 0;       ///< of a column of sensors, 0 the lowest
  double angle = 0.0;   ///< radians the subject has turned, 2π·k / steps
  /// The sensor's pose (camera to subject) in the subject's unturned frame: what reconstruction
  /// uses to put the view's points on the subject.
  Eigen::Isometry3d cameraPoseInSubject = Eigen::Isometry3d::Identity();
  DepthFrame frame;
};

/// A turntable under a subject and a column of sensors framing it: the axis through the
/// subject's middle, the sensors in front of it (+Z), one above the other.
struct FramedTurntable {
  Turntable turntable;
  std::vector<Eigen::Isometry3d> sensorPoses;  ///< camera to world, the lowest first
  double distance = 0.0;                       ///< mm, from the axis to the sensors
};

/// The turntable of `steps` steps under the subject that fills `subjectBox` (project frame,
/// mm), and a column of `sensors` sensors of `intrinsics` `distance` mm from its axis, each
/// looking at the middle of the k-th of `sensors` equal bands of the subject's height: level
/// with it, but for a column's top sensor, which stands three tenths of the distance above
/// the subject and looks down, so that it sees the crown. By default (distance 0) far enough that
/// each band fills 90 % of a sensor's view however the subject is turned, within 500–3500 mm. A
/// column nearer than that sees the subject with less noise (σ grows as the depth squared):
/// two sensors at 1.5 m see a standing adult whole, as one sees it from 2.8 m.
/// Throws sartor::InvalidInput for fewer than 1 sensor, or sensors at `distance` whose views
/// leave a gap between them on the subject's front (half its smaller breadth nearer than the
/// axis: a body's chest, its arms aside).
[[nodiscard]] FramedTurntable framedTurntable(const Eigen::AlignedBox3d& subjectBox, const CameraIntrinsics& intrinsics, int steps,
                                              double distance = 0.0, int sensors = 1);

/// A floor under `subject` (project frame, mm): a level disc of `radius` mm at Y = 0 about the
/// subject's middle, its faces up, added to the subject's faces (the synthetic sensor sees the
/// subject standing on it, as a camera in a room does).
[[nodiscard]] geom::TriangleMesh standingOnFloor(const geom::TriangleMesh& subject, double radius = 2500.0);

/// Every view of `subject` on `framed`'s turntable from each of its sensors (views in order,
/// each view's sensors from the lowest up); sensor k renders with `options` and its noise
/// seed plus k, so that its noise is its own. Frame index and timestamp are the view's.
[[nodiscard]] std::vector<TurntableView> captureTurntable(const SyntheticSensorOptions& options, const RenderMesh& subject,
                                                          const FramedTurntable& framed, double framesPerSecond = 30.0);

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
