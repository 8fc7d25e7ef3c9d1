#include "sartor/scan/synthetic_capture.hpp"

#include <algorithm>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include "sartor/geom/error.hpp"

namespace sartor::scan {

std::vector<TurntableView> captureTurntable(SyntheticSensor& sensor, const RenderMesh& subject, const Turntable& turntable,
                                            const Eigen::Isometry3d& sensorPose, double framesPerSecond) {
  if (!(framesPerSecond > 0.0)) throw InvalidInput("turntable capture: " + std::to_string(framesPerSecond) + " frames per second, expected > 0");
  std::vector<TurntableView> views;
  views.reserve(static_cast<std::size_t>(std::max(0, turntable.steps)));
  for (int k = 0; k < turntable.steps; ++k) {
    TurntableView view;
    view.view = k;
    view.angle = turntable.angle(k);
    view.cameraPoseInSubject = turntable.cameraPoseInSubject(k, sensorPose);
    view.frame = sensor.render(subject, view.cameraPoseInSubject, k, std::llround(1e6 * k / framesPerSecond));
    views.push_back(std::move(view));
  }
  if (views.empty()) (void)turntable.angle(0);  // throws for steps < 1
  return views;
}

std::vector<DepthFrame> captureRig(const SyntheticRig& rig, const RenderMesh& subject) {
  std::vector<DepthFrame> frames;
  frames.reserve(rig.sensors.size());
  for (std::size_t k = 0; k < rig.sensors.size(); ++k) {
    SyntheticSensorOptions options = rig.sensors[k].options;
    options.model.seed += k;
    SyntheticSensor sensor(std::move(options));
    frames.push_back(sensor.render(subject, rig.sensors[k].pose));
  }
  return frames;
}

FramedTurntable framedTurntable(const Eigen::AlignedBox3d& box, const CameraIntrinsics& k, int steps, double distance, int sensors) {
  if (sensors < 1) throw InvalidInput("turntable: " + std::to_string(sensors) + " sensors, expected at least 1");
  const Eigen::Vector3d centre = box.center();
  const double halfView = 0.5 * k.height / k.fy;  // tan of the half angle, vertically
  const double radius = 0.5 * std::hypot(box.sizes().x(), box.sizes().z());
  const double band = box.sizes().y() / sensors;  // the height each sensor covers
  if (!(distance > 0.0)) {
    const double fit = std::min(halfView, 0.5 * k.width / k.fx);  // the whole subject, however turned
    distance = std::clamp(0.5 * band / 0.9 / (sensors == 1 ? fit : halfView) + radius, 500.0, 3500.0);
  }
  FramedTurntable out{Turntable{{centre.x(), 0.0, centre.z()}, steps}, {}, distance};
  // Each sensor level with the middle of its band; of a column, the top one raised above the
  // subject by three tenths of the distance, looking down at its band's middle, so that it
  // sees the crown (level with the head, the top of the head is seen at grazing incidence or
  // not at all, and filled as a hole: 2 mm too high from 1.5 m; from a fifth above, 2.4 mm
  // once the views' outliers are left out).
  std::vector<double> tilts;  // down from level (radians)
  for (int s = 0; s < sensors; ++s) {
    const Eigen::Vector3d level(centre.x(), box.min().y() + (s + 0.5) * band, centre.z());
    const double height = sensors > 1 && s == sensors - 1 ? box.max().y() + 0.3 * distance : level.y();
    out.sensorPoses.push_back(lookAt(Eigen::Vector3d(centre.x(), height, centre.z() + distance), level));
    tilts.push_back(std::atan2(height - level.y(), distance));
  }
  // On the subject's front (half its smaller breadth nearer than the axis: a body's depth, its
  // arms aside), each sensor's view must reach the next one's.
  const double front = distance - 0.5 * std::min(box.sizes().x(), box.sizes().z()), half = std::atan(halfView);
  for (int s = 0; s + 1 < sensors; ++s) {
    const double top = out.sensorPoses[static_cast<size_t>(s)].translation().y() - front * std::tan(tilts[static_cast<size_t>(s)] - half);
    const double bottom = out.sensorPoses[static_cast<size_t>(s) + 1].translation().y() - front * std::tan(tilts[static_cast<size_t>(s) + 1] + half);
    if (bottom > top) {
      std::ostringstream why;
      why.precision(0);
      why << std::fixed << "turntable: " << sensors << " sensors " << distance << " mm from the axis leave " << bottom - top
          << " mm of the subject's front unseen between sensors " << s + 1 << " and " << s + 2 << ": stand them further away or add one";
      throw InvalidInput(why.str());
    }
  }
  return out;
}

geom::TriangleMesh standingOnFloor(const geom::TriangleMesh& subject, double radius) {
  if (!(radius > 0.0)) throw InvalidInput("floor: the radius must be positive");
  const Eigen::Vector3d c = geom::boundingBox(subject).center();
  constexpr int kSides = 64;
  geom::TriangleMesh out = subject;
  const Eigen::Index nv = out.nVertices(), nf = out.nFaces();
  out.vertices.conservativeResize(nv + kSides + 1, 3);
  out.faces.conservativeResize(nf + kSides, 3);
  out.vertices.row(nv) << c.x(), 0.0, c.z();
  for (int i = 0; i < kSides; ++i) {
    const double a = 2.0 * std::numbers::pi * i / kSides;
    out.vertices.row(nv + 1 + i) << c.x() + radius * std::cos(a), 0.0, c.z() + radius * std::sin(a);
    // (centre, next, this): with a turning from +X towards +Z, the face's normal is +Y.
    out.faces.row(nf + i) << static_cast<int>(nv), static_cast<int>(nv + 1 + (i + 1) % kSides), static_cast<int>(nv + 1 + i);
  }
  out.normals.resize(0, 3);
  out.colours.resize(0, 3);
  return out;
}

std::vector<TurntableView> captureTurntable(const SyntheticSensorOptions& options, const RenderMesh& subject, const FramedTurntable& framed,
                                            double framesPerSecond) {
  std::vector<std::vector<TurntableView>> bySensor;
  for (std::size_t s = 0; s < framed.sensorPoses.size(); ++s) {
    SyntheticSensorOptions own = options;
    own.model.seed += s;
    SyntheticSensor sensor(std::move(own));
    bySensor.push_back(captureTurntable(sensor, subject, framed.turntable, framed.sensorPoses[s], framesPerSecond));
    for (TurntableView& v : bySensor.back()) v.sensor = static_cast<int>(s);
  }
  std::vector<TurntableView> views;
  for (int k = 0; k < framed.turntable.steps; ++k) {
    for (auto& sensor : bySensor) views.push_back(std::move(sensor[static_cast<std::size_t>(k)]));
  }
  return views;
}

}  // namespace sartor::scan
