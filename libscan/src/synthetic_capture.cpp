#include "sartor/scan/synthetic_capture.hpp"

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

}  // namespace sartor::scan
