#include "sartor/scan/session_recording.hpp"

#include <numbers>
#include <string>

#include "sartor/geom/error.hpp"
#include "sartor/scan/device_error.hpp"
#include "sartor/scan/openni_source.hpp"

namespace sartor::scan {

std::vector<SessionView> turntableViews(const Turntable& turntable, const Eigen::Isometry3d& sensorPose) {
  std::vector<SessionView> views;
  for (int k = 0; k < turntable.steps; ++k) {
    SessionView view;
    view.cameraToSubject = turntable.cameraPoseInSubject(k, sensorPose);
    view.turntableAngleDeg = turntable.angle(k) * 180.0 / std::numbers::pi;
    views.push_back(std::move(view));
  }
  return views;
}

std::vector<SessionView> turntableViews(const TurntableAxis& axis, int steps) {
  if (steps < 1) throw InvalidInput("turntable: " + std::to_string(steps) + " steps, expected at least 1");
  std::vector<SessionView> views;
  for (int k = 0; k < steps; ++k) {
    SessionView view;
    view.turntableAngleDeg = 360.0 * k / steps;
    view.cameraToSubject = cameraPoseOnTurntable(axis, *view.turntableAngleDeg);
    views.push_back(std::move(view));
  }
  return views;
}

Recording recordSession(DepthSource& source, const std::vector<SessionView>& views, const std::filesystem::path& folder,
                        const RecordingOptions& options, const geom::Progress& progress) {
  if (views.empty()) throw InvalidInput("recording: no views to capture");
  if (options.framesPerView < 1) throw InvalidInput("recording: at least one frame per view");
  if (options.settleFrames < 0) throw InvalidInput("recording: the frames to drop after a turn cannot be negative");
  auto* openni = dynamic_cast<OpenNISource*>(&source);
  if (options.oni && !openni) throw InvalidInput("recording: an .oni can be recorded from an OpenNI2 device only, not from " + source.uri());
  SessionWriter writer(folder, {source.uri(), source.name(), source.intrinsics()});
  Recording recording;
  // The streams stop before the recording closes: OpenNI2's recorder, taken apart while a
  // frame is being raised to it, deadlocked now and then.
  const auto finish = [&] {
    source.stop();
    if (openni && openni->isRecording()) openni->stopRecording();
  };
  const auto stop = [&](std::string why) {
    finish();
    recording.session = writer.session();
    recording.stoppedEarly = std::move(why) + "; the " + std::to_string(writer.session().nFrames()) + " frames taken are kept in " +
                             folder.string();
    return recording;
  };
  try {
    source.start();
    if (options.oni) {
      openni->startRecording(folder / *options.oni);
      writer.setOni(*options.oni);
    }
  } catch (const DeviceError& e) {
    return stop(std::string("the sensor could not start: ") + e.what());
  }
  const double total = static_cast<double>(views.size()) * options.framesPerView;
  // The next frame, or why there is none.
  const auto next = [&](FrameRead& read) -> std::optional<std::string> {
    try {
      read = source.readFrame(options.timeout);
    } catch (const DeviceError& e) {
      return std::string(e.what());
    }
    if (read.status == FrameRead::Status::Timeout) {
      return "no frame came from " + source.uri() + " within " + std::to_string(options.timeout.count()) + " ms";
    }
    if (read.status == FrameRead::Status::End) return source.uri() + " ended after " + std::to_string(writer.session().nFrames()) + " frames";
    return std::nullopt;
  };
  for (std::size_t v = 0; v < views.size(); ++v) {
    if (v > 0 && options.beforeView) {
      try {
        options.beforeView(static_cast<int>(v), static_cast<int>(views.size()));
      } catch (const Cancelled&) {
        finish();
        throw;
      }
      for (int k = 0; k < options.settleFrames; ++k) {
        FrameRead dropped;
        if (const auto why = next(dropped)) return stop(*why);
      }
    }
    const int view = writer.addView(views[v]);
    for (int k = 0; k < options.framesPerView; ++k) {
      progress.report((static_cast<double>(v) * options.framesPerView + k) / total, "capturing");
      FrameRead read;
      if (const auto why = next(read)) return stop(*why);
      writer.addFrame(view, *read.frame);
    }
  }
  finish();
  progress.report(1.0, "captured");
  recording.session = writer.session();
  return recording;
}

}  // namespace sartor::scan
