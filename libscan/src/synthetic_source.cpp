#include "sartor/scan/synthetic_source.hpp"

#include <cmath>
#include <string>
#include <thread>

#include "sartor/geom/error.hpp"
#include "sartor/scan/device_error.hpp"

namespace sartor::scan {
namespace {

const SyntheticSourceOptions& checked(const SyntheticSourceOptions& o) {
  (void)o.turntable.angle(0);  // throws for steps < 1
  if (o.framesPerView < 1) throw InvalidInput("synthetic source: framesPerView = " + std::to_string(o.framesPerView) + ", expected ≥ 1");
  if (!(o.framesPerSecond > 0.0) || !std::isfinite(o.framesPerSecond)) {
    throw InvalidInput("synthetic source: framesPerSecond = " + std::to_string(o.framesPerSecond) + ", expected > 0");
  }
  if (o.disconnectAfterFrames && *o.disconnectAfterFrames < 0) {
    throw InvalidInput("synthetic source: disconnectAfterFrames = " + std::to_string(*o.disconnectAfterFrames) + ", expected ≥ 0");
  }
  return o;
}

}  // namespace

SyntheticDepthSource::SyntheticDepthSource(const geom::TriangleMesh& subject, SyntheticSourceOptions options)
    : options_(checked(options)), subject_(prepareForRendering(subject, "synthetic source subject")), sensor_(options_.sensor) {}

void SyntheticDepthSource::start() {
  if (disconnected_) {
    throw DeviceError("the depth camera '" + uri() + "' was disconnected after " + std::to_string(next_) +
                      " frames and cannot be started: reconnect it");
  }
  running_ = true;
  firstFrameTime_ = std::chrono::steady_clock::now() -
                    std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(next_ / options_.framesPerSecond));
}

int SyntheticDepthSource::viewOf(std::int64_t frameIndex) const {
  return static_cast<int>((frameIndex / options_.framesPerView) % options_.turntable.steps);
}

Eigen::Isometry3d SyntheticDepthSource::cameraPoseInSubject(std::int64_t frameIndex) const {
  return options_.turntable.cameraPoseInSubject(viewOf(frameIndex), options_.sensorPose);
}

FrameRead SyntheticDepthSource::readFrame(std::chrono::milliseconds timeout) {
  if (disconnected_ || (options_.disconnectAfterFrames && next_ >= *options_.disconnectAfterFrames)) {
    disconnected_ = true;
    running_ = false;
    throw DeviceError("the depth camera '" + uri() + "' was disconnected after " + std::to_string(next_) +
                      " frames: check its cable and power; the frames read before are kept");
  }
  if (!running_) throw DeviceError("the depth source '" + uri() + "' is not started");
  if (!options_.loop && next_ >= nFramesPerPass()) return FrameRead::end();
  if (options_.paced) {
    const auto due = firstFrameTime_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                           std::chrono::duration<double>(next_ / options_.framesPerSecond));
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    if (due > deadline) {
      std::this_thread::sleep_until(deadline);
      return FrameRead::timeout();
    }
    std::this_thread::sleep_until(due);
  }
  const std::int64_t index = next_++;
  const auto timestamp = static_cast<std::int64_t>(std::llround(1e6 * static_cast<double>(index) / options_.framesPerSecond));
  return FrameRead::of(sensor_.render(subject_, cameraPoseInSubject(index), index, timestamp));
}

}  // namespace sartor::scan
