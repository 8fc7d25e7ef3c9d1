#include "sartor/core/capture.hpp"

#include <chrono>

#include "sartor/geom/error.hpp"
#include "sartor/geom/mannequin.hpp"
#include "sartor/scan/calibration_file.hpp"
#include "sartor/scan/openni_source.hpp"
#include "sartor/scan/session_recording.hpp"
#include "sartor/scan/synthetic_capture.hpp"

namespace sartor::core {
namespace {

namespace fs = std::filesystem;

std::shared_ptr<const geom::TriangleMesh> subjectOf(const CaptureOptions& o) {
  if (o.subject) return o.subject;
  static const auto standard = std::make_shared<const geom::TriangleMesh>(geom::buildMannequin(geom::defaultMannequin(geom::Sex::Female)));
  return standard;
}

void check(const CaptureOptions& o) {
  if (o.turntableSteps < 1 || o.turntableSteps > 360) throw InvalidInput("capture: " + std::to_string(o.turntableSteps) + " turntable views; 1 to 360");
  if (o.sensors < 1 || o.sensors > 4) throw InvalidInput("capture: " + std::to_string(o.sensors) + " sensors in the column; 1 to 4");
}

scan::SyntheticSensorOptions sensorOptions() {
  scan::SyntheticSensorOptions s;
  s.colour = s.infrared = false;
  return s;
}

scan::CaptureSession synthetic(const CaptureOptions& o, const fs::path& folder, const geom::Progress& progress) {
  const auto subject = subjectOf(o);
  const scan::SyntheticSensorOptions sensor = sensorOptions();
  const scan::FramedTurntable framed = scan::framedTurntable(geom::boundingBox(*subject), sensor.intrinsics, o.turntableSteps, o.distanceMm, o.sensors);
  progress.report(0.05, "rendering the turntable's views");
  const auto views = scan::captureTurntable(sensor, scan::prepareForRendering(scan::standingOnFloor(*subject)), framed);
  scan::SessionWriter writer(folder, {kSyntheticTurntableUri, "synthetic turntable, " + std::to_string(o.sensors) + " sensors", sensor.intrinsics});
  for (size_t i = 0; i < views.size(); ++i) {
    const scan::TurntableView& v = views[i];
    progress.report(0.5 + 0.5 * static_cast<double>(i) / static_cast<double>(views.size()), "writing the frames");
    const int view = writer.addView({v.cameraPoseInSubject, v.angle * 180.0 / 3.14159265358979323846, "sensor " + std::to_string(v.sensor), {}});
    writer.addFrame(view, v.frame);
  }
  progress.report(1.0, "captured");
  return writer.session();
}

scan::CaptureSession device(const CaptureOptions& o, const fs::path& folder, const geom::Progress& progress) {
  scan::OpenNISource source(o.device);
  std::vector<scan::SessionView> views(static_cast<size_t>(o.turntableSteps));
  for (int k = 0; k < o.turntableSteps; ++k) views[static_cast<size_t>(k)].turntableAngleDeg = 360.0 * k / o.turntableSteps;
  if (o.turntableCalibration) views = scan::turntableViews(scan::loadTurntableCalibration(*o.turntableCalibration).axis, o.turntableSteps);
  scan::RecordingOptions recording;
  recording.beforeView = o.beforeView;
  recording.settleFrames = o.beforeView ? 5 : 0;
  const scan::Recording r = scan::recordSession(source, views, folder, recording, progress);
  if (r.stoppedEarly) throw InvalidInput("the capture stopped early: " + *r.stoppedEarly + " (the frames taken are kept in " + folder.string() + ")");
  return r.session;
}

}  // namespace

scan::CaptureSession captureSession(const CaptureOptions& options, const fs::path& folder, const geom::Progress& progress) {
  check(options);
  return options.device == kSyntheticTurntable ? synthetic(options, folder, progress) : device(options, folder, progress);
}

scan::DepthFrame previewFrame(const CaptureOptions& options) {
  check(options);
  if (options.device == kSyntheticTurntable) {
    const auto subject = subjectOf(options);
    const scan::SyntheticSensorOptions sensor = sensorOptions();
    // The middle sensor of the column at the first view.
    const scan::FramedTurntable framed = scan::framedTurntable(geom::boundingBox(*subject), sensor.intrinsics, 1, options.distanceMm, 1);
    return scan::captureTurntable(sensor, scan::prepareForRendering(scan::standingOnFloor(*subject)), framed).front().frame;
  }
  scan::OpenNISource source(options.device);
  source.start();
  for (int attempt = 0; attempt < 10; ++attempt) {
    scan::FrameRead read = source.readFrame(std::chrono::milliseconds(500));
    if (read.frame) return std::move(*read.frame);
  }
  throw InvalidInput(options.device + ": no depth frame came within 5 s");
}

struct PreviewStream::Device {
  scan::OpenNISource source;
  explicit Device(const std::string& uri) : source(uri) { source.start(); }
};

PreviewStream::PreviewStream(const CaptureOptions& options) {
  if (options.device == kSyntheticTurntable) still_ = previewFrame(options);
  else device_ = std::make_unique<Device>(options.device);
}

PreviewStream::~PreviewStream() = default;

std::optional<scan::DepthFrame> PreviewStream::next(int timeoutMs) {
  if (!device_) {
    if (given_) return std::nullopt;
    given_ = true;
    return still_;
  }
  scan::FrameRead read = device_->source.readFrame(std::chrono::milliseconds(timeoutMs));
  return read.hasFrame() ? std::move(read.frame) : std::nullopt;
}

}  // namespace sartor::core
