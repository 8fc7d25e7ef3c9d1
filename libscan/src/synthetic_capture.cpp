#include "sartor/scan/synthetic_capture.hpp"

#include <algorithm>

#include <cmath>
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

FramedTurntable framedTurntable(const Eigen::AlignedBox3d& box, const CameraIntrinsics& k, int steps, double distance) {
  const Eigen::Vector3d centre = box.center();
  if (!(distance > 0.0)) {
    const double halfView = std::min(0.5 * k.height / k.fy, 0.5 * k.width / k.fx);  // tan of the half angle
    const double radius = 0.5 * std::hypot(box.sizes().x(), box.sizes().z());
    distance = std::clamp(0.5 * box.sizes().y() / 0.9 / halfView + radius, 500.0, 3500.0);
  }
  return {Turntable{{centre.x(), 0.0, centre.z()}, steps}, lookAt(centre + Eigen::Vector3d(0.0, 0.0, distance), centre), distance};
}

}  // namespace sartor::scan
