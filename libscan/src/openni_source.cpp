#include "sartor/scan/openni_source.hpp"

#include <OpenNI.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>

#include "sartor/scan/device_error.hpp"
#include "sartor/scan/synthetic_sensor.hpp"

namespace sartor::scan {
namespace {

VideoMode::Format formatOf(openni::PixelFormat f) {
  switch (f) {
    case openni::PIXEL_FORMAT_DEPTH_1_MM: return VideoMode::Format::Depth1mm;
    case openni::PIXEL_FORMAT_DEPTH_100_UM: return VideoMode::Format::Depth100um;
    case openni::PIXEL_FORMAT_SHIFT_9_2:
    case openni::PIXEL_FORMAT_SHIFT_9_3: return VideoMode::Format::Shift;
    case openni::PIXEL_FORMAT_RGB888: return VideoMode::Format::Rgb888;
    case openni::PIXEL_FORMAT_YUV422: return VideoMode::Format::Yuv422;
    case openni::PIXEL_FORMAT_GRAY8: return VideoMode::Format::Gray8;
    case openni::PIXEL_FORMAT_GRAY16: return VideoMode::Format::Gray16;
    case openni::PIXEL_FORMAT_JPEG: return VideoMode::Format::Jpeg;
    default: return VideoMode::Format::Other;
  }
}

VideoMode modeOf(const openni::VideoMode& m) {
  return VideoMode{formatOf(m.getPixelFormat()), m.getResolutionX(), m.getResolutionY(), m.getFps()};
}

std::vector<VideoMode> modesOf(const openni::SensorInfo* info) {
  std::vector<VideoMode> modes;
  if (info == nullptr) return modes;
  const openni::Array<openni::VideoMode>& list = info->getSupportedVideoModes();
  for (int i = 0; i < list.getSize(); ++i) modes.push_back(modeOf(list[i]));
  return modes;
}

std::string listOf(const std::vector<VideoMode>& modes) {
  std::string text;
  for (const VideoMode& m : modes) text += (text.empty() ? "" : ", ") + toString(m);
  return text.empty() ? "none" : text;
}

std::string oniError() {
  const char* e = openni::OpenNI::getExtendedError();
  return (e != nullptr && *e != '\0') ? std::string(e) : std::string("OpenNI2 gave no reason");
}

bool isDepthInMillimetres(const VideoMode& m) { return m.format == VideoMode::Format::Depth1mm; }

}  // namespace

std::string toString(const VideoMode& mode) {
  static constexpr const char* kNames[] = {"depth 1 mm", "depth 100 µm", "shift", "RGB888", "YUV422", "gray 8", "gray 16", "JPEG", "other"};
  return std::to_string(mode.width) + "×" + std::to_string(mode.height) + " @" + std::to_string(mode.fps) + " " +
         kNames[static_cast<int>(mode.format)];
}

struct OpenNISource::Impl : openni::OpenNI::DeviceDisconnectedListener {
  OpenNIRuntime runtime;
  OpenNISourceOptions options;
  std::string uri;
  DeviceInfo info;
  openni::Device device;
  openni::VideoStream depth;
  openni::VideoStream colour;
  bool hasColour = false;
  bool registered = false;
  bool synced = false;
  bool running = false;
  std::atomic<bool> disconnected{false};
  std::int64_t framesRead = 0;
  openni::Recorder recorder;
  bool recording = false;
  std::int64_t nFrames = 0;
  int lastDepthIndex = 0;  // OpenNI2's 1-based index of the last depth frame read (playback)
  std::optional<DepthFrame> pendingDepth;
  std::chrono::steady_clock::time_point pendingSince;
  std::optional<ColourImage> latestColour;
  std::uint64_t latestColourTimestamp = 0;
  CameraIntrinsics intrinsics;
  std::optional<FrameRead> stashed;  // the frame a seek stopped at, for the next readFrame
  std::chrono::steady_clock::time_point lastFrameAt;  // of the last frame of any stream, or of start
  /// A live device that gives no frame for this long is taken for gone, told or not.
  static constexpr std::chrono::seconds kSilenceIsLoss{5};

  Impl(std::string target, OpenNISourceOptions o) : options(std::move(o)), uri(std::move(target)) {}

  ~Impl() override { close(); }

  void close() {
    openni::OpenNI::removeDeviceDisconnectedListener(this);
    if (recording) {
      recorder.stop();
      recorder.destroy();
      recording = false;
    }
    depth.stop();
    colour.stop();
    if (synced) device.setDepthColorSyncEnabled(false);
    depth.destroy();
    colour.destroy();
    device.close();
    running = false;
    hasColour = registered = synced = false;
    pendingDepth.reset();
    latestColour.reset();
    lastDepthIndex = 0;
  }

  /// Closes and opens the recording again, at its first frame, stopped.
  void reopen() {
    close();
    open();
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  void onDeviceDisconnected(const openni::DeviceInfo* lost) override {
    if (lost != nullptr && uri == lost->getUri()) disconnected = true;
  }

  [[nodiscard]] bool isPlayback() const { return device.isFile(); }

  [[noreturn]] void throwDisconnected() {
    running = false;
    throw DeviceError("the depth camera '" + uri + "' was disconnected after " + std::to_string(framesRead) +
                      " frames: check its cable and power; the frames read before are kept");
  }

  openni::PlaybackControl& playback(const char* what) {
    if (!isPlayback() || device.getPlaybackControl() == nullptr) {
      throw DeviceError(std::string(what) + ": '" + uri + "' is a live device, not an .oni recording");
    }
    return *device.getPlaybackControl();
  }

  void applyPlayback() {
    openni::PlaybackControl& p = playback("playback speed");
    const float speed = options.speed > 0.0 ? static_cast<float>(options.speed) : -1.0f;  // -1: OpenNI2's manual mode
    if (p.setSpeed(speed) != openni::STATUS_OK) throw DeviceError("the recording '" + uri + "' refused the speed: " + oniError());
    // The file device always repeats and the source ends a single pass itself: a player
    // that reached the end of its file refuses to seek.
    if (p.setRepeatEnabled(true) != openni::STATUS_OK) {
      throw DeviceError("the recording '" + uri + "' refused looping: " + oniError());
    }
  }

  void open() {
    if (device.open(uri.c_str()) != openni::STATUS_OK) {
      const std::string reason = oniError();
      if (std::filesystem::path(uri).extension() == ".oni") {
        throw DeviceError("the recording '" + uri + "' could not be opened (" + reason +
                          "): it is missing, truncated or corrupt (an .oni its recorder did not close is unreadable)");
      }
      throw DeviceError("the depth camera '" + uri + "' could not be opened: " + reason);
    }
    const openni::DeviceInfo& d = device.getDeviceInfo();
    info = DeviceInfo{isPlayback() ? uri : std::string(d.getUri()), d.getVendor(), d.getName(), d.getUsbVendorId(), d.getUsbProductId()};
    openni::OpenNI::addDeviceDisconnectedListener(this);

    openDepth();
    if (options.colour) openColour();
    if (hasColour && options.registration && device.isImageRegistrationModeSupported(openni::IMAGE_REGISTRATION_DEPTH_TO_COLOR)) {
      if (device.setImageRegistrationMode(openni::IMAGE_REGISTRATION_DEPTH_TO_COLOR) == openni::STATUS_OK) {
        registered = device.getImageRegistrationMode() == openni::IMAGE_REGISTRATION_DEPTH_TO_COLOR;
      }
    }
    if (isPlayback()) {
      // A recording made with registration on keeps it; the file device has no property for it.
      registered = hasColour;
      nFrames = device.getPlaybackControl()->getNumberOfFrames(depth);
      if (nFrames <= 0) throw DeviceError("the recording '" + uri + "' has no depth frames: " + oniError());
      applyPlayback();
    } else if (hasColour && options.frameSync) {
      synced = device.setDepthColorSyncEnabled(true) == openni::STATUS_OK;
    }
    intrinsics = intrinsicsOf(depth);
  }

  void openDepth() {
    if (!device.hasSensor(openni::SENSOR_DEPTH) || depth.create(device, openni::SENSOR_DEPTH) != openni::STATUS_OK) {
      throw DeviceError("'" + uri + "' has no depth stream that opens: " + oniError());
    }
    const std::vector<VideoMode> modes = modesOf(device.getSensorInfo(openni::SENSOR_DEPTH));
    if (!isPlayback()) {
      VideoMode wanted;
      if (options.depthMode) {
        wanted = *options.depthMode;
      } else {
        const auto vga = std::find_if(modes.begin(), modes.end(), [](const VideoMode& m) { return isDepthInMillimetres(m) && m.width == 640 && m.height == 480; });
        const auto mm = std::find_if(modes.begin(), modes.end(), isDepthInMillimetres);
        if (vga == modes.end() && mm == modes.end()) throw DeviceError("'" + uri + "' has no depth mode in millimetres; it has " + listOf(modes));
        wanted = vga != modes.end() ? *vga : *mm;
      }
      setMode(depth, wanted, modes, "depth");
    }
    if (!isDepthInMillimetres(modeOf(depth.getVideoMode()))) {
      throw DeviceError("'" + uri + "' gives depth as " + toString(modeOf(depth.getVideoMode())) + ", expected millimetres");
    }
    if (depth.isPropertySupported(openni::STREAM_PROPERTY_MIRRORING)) depth.setMirroringEnabled(false);
  }

  void openColour() {
    if (!device.hasSensor(openni::SENSOR_COLOR)) return;
    const std::vector<VideoMode> modes = modesOf(device.getSensorInfo(openni::SENSOR_COLOR));
    if (colour.create(device, openni::SENSOR_COLOR) != openni::STATUS_OK) return;
    if (!isPlayback()) {
      const VideoMode d = modeOf(depth.getVideoMode());
      std::optional<VideoMode> wanted = options.colourMode;
      if (!wanted) {
        for (const VideoMode& m : modes) {
          if (m.format == VideoMode::Format::Rgb888 && (!wanted || (m.width == d.width && m.height == d.height))) wanted = m;
        }
      }
      if (!wanted) {  // no RGB888 mode: depth alone
        colour.destroy();
        return;
      }
      setMode(colour, *wanted, modes, "colour");
    }
    if (modeOf(colour.getVideoMode()).format != VideoMode::Format::Rgb888) {
      colour.destroy();
      return;
    }
    if (colour.isPropertySupported(openni::STREAM_PROPERTY_MIRRORING)) colour.setMirroringEnabled(false);
    hasColour = true;
  }

  void setMode(openni::VideoStream& stream, const VideoMode& wanted, const std::vector<VideoMode>& modes, const char* what) {
    const openni::SensorInfo& sensor = stream.getSensorInfo();
    const openni::Array<openni::VideoMode>& list = sensor.getSupportedVideoModes();
    for (int i = 0; i < list.getSize(); ++i) {
      if (modeOf(list[i]) == wanted) {
        if (stream.setVideoMode(list[i]) != openni::STATUS_OK) {
          throw DeviceError("'" + uri + "' refused the " + what + " mode " + toString(wanted) + ": " + oniError());
        }
        return;
      }
    }
    throw DeviceError("'" + uri + "' has no " + what + " mode " + toString(wanted) + "; it has " + listOf(modes));
  }

  static CameraIntrinsics intrinsicsOf(const openni::VideoStream& stream) {
    const openni::VideoMode m = stream.getVideoMode();
    CameraIntrinsics k;
    k.width = m.getResolutionX();
    k.height = m.getResolutionY();
    const float h = stream.getHorizontalFieldOfView(), v = stream.getVerticalFieldOfView();
    if (h > 0.0f && v > 0.0f && h < 3.1f && v < 3.1f) {
      k.fx = k.width / (2.0 * std::tan(0.5 * static_cast<double>(h)));
      k.fy = k.height / (2.0 * std::tan(0.5 * static_cast<double>(v)));
    } else {
      const CameraIntrinsics p = primeSenseIntrinsics();
      k.fx = p.fx * k.width / p.width;
      k.fy = p.fy * k.height / p.height;
    }
    k.cx = 0.5 * k.width - 0.5;
    k.cy = 0.5 * k.height - 0.5;
    return k;
  }

  [[nodiscard]] double framePeriodUs() const {
    const int fps = depth.getVideoMode().getFps();
    return 1e6 / (fps > 0 ? fps : 30);
  }

  [[nodiscard]] bool playedOut() const { return isPlayback() && !options.loop && lastDepthIndex >= nFrames; }

  DepthFrame toDepthFrame(const openni::VideoFrameRef& f) {
    DepthFrame frame;
    frame.depth = DepthImage::filled(f.getWidth(), f.getHeight());
    const auto* bytes = static_cast<const std::uint8_t*>(f.getData());
    const std::size_t row = static_cast<std::size_t>(f.getWidth()) * sizeof(std::uint16_t);
    for (int v = 0; v < f.getHeight(); ++v) {
      std::memcpy(frame.depth.data.data() + static_cast<std::size_t>(v) * f.getWidth(), bytes + static_cast<std::size_t>(v) * f.getStrideInBytes(), row);
    }
    frame.intrinsics = intrinsics;
    if (frame.intrinsics.width != f.getWidth() || frame.intrinsics.height != f.getHeight()) frame.intrinsics = intrinsicsOf(depth);
    frame.timestampUs = static_cast<std::int64_t>(f.getTimestamp());
    frame.index = f.getFrameIndex() - 1;
    frame.registered = registered;
    return frame;
  }

  static ColourImage toColour(const openni::VideoFrameRef& f) {
    ColourImage image = ColourImage::filled(f.getWidth(), f.getHeight());
    const auto* bytes = static_cast<const std::uint8_t*>(f.getData());
    const std::size_t row = static_cast<std::size_t>(f.getWidth()) * 3;
    for (int v = 0; v < f.getHeight(); ++v) {
      std::memcpy(image.data.data() + static_cast<std::size_t>(v) * row, bytes + static_cast<std::size_t>(v) * f.getStrideInBytes(), row);
    }
    return image;
  }

  /// The pending depth frame with the colour of its time, if it is complete.
  std::optional<DepthFrame> completed(bool force) {
    if (!pendingDepth) return std::nullopt;
    const double half = 0.5 * framePeriodUs();
    const auto depthTs = static_cast<double>(pendingDepth->timestampUs);
    bool matched = false;
    if (hasColour && latestColour) {
      const double dt = static_cast<double>(latestColourTimestamp) - depthTs;
      matched = std::abs(dt) <= half;
      if (!matched && dt < half && !force) return std::nullopt;  // its colour may come next
    } else if (hasColour && !force) {
      return std::nullopt;
    }
    DepthFrame frame = std::move(*pendingDepth);
    pendingDepth.reset();
    if (matched) {
      frame.colour = *latestColour;
      frame.registered = registered && frame.colour.width == frame.depth.width && frame.colour.height == frame.depth.height;
    }
    ++framesRead;
    return frame;
  }

  FrameRead read(std::chrono::milliseconds timeout) {
    using Clock = std::chrono::steady_clock;
    const Clock::time_point deadline = Clock::now() + timeout;
    const auto colourWait = std::chrono::microseconds(static_cast<std::int64_t>(framePeriodUs()));
    for (;;) {
      if (disconnected) throwDisconnected();
      if (!running) throw DeviceError("the depth source '" + uri + "' is not started");
      if (pendingDepth && (!hasColour || Clock::now() > pendingSince + colourWait)) return FrameRead::of(*completed(true));
      if (!pendingDepth && playedOut()) return FrameRead::end();
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
      openni::VideoStream* streams[2] = {&depth, &colour};
      int ready = -1;
      const openni::Status status =
          openni::OpenNI::waitForAnyStream(streams, hasColour ? 2 : 1, &ready, static_cast<int>(std::max<std::int64_t>(0, left.count())));
      if (status == openni::STATUS_TIME_OUT) {
        if (disconnected) throwDisconnected();
        if (!isPlayback() && Clock::now() - lastFrameAt > kSilenceIsLoss) {
          running = false;
          throw DeviceError("the depth camera '" + uri + "' gave no frame for " + std::to_string(kSilenceIsLoss.count()) + " s after " +
                            std::to_string(framesRead) + " frames: it is taken for disconnected; check its cable and power; the frames "
                            "read before are kept");
        }
        if (pendingDepth) return FrameRead::of(*completed(true));
        if (playedOut()) return FrameRead::end();
        return FrameRead::timeout();
      }
      if (status != openni::STATUS_OK) throw DeviceError("reading '" + uri + "' failed: " + oniError());
      openni::VideoFrameRef f;
      if (streams[ready]->readFrame(&f) != openni::STATUS_OK || !f.isValid()) {
        throw DeviceError("reading a frame of '" + uri + "' failed: " + oniError());
      }
      lastFrameAt = Clock::now();
      if (ready == 0) {
        if (isPlayback() && f.getFrameIndex() <= lastDepthIndex && lastDepthIndex < nFrames && options.speed > 0.0) {
          // In real time the player started a new pass while the last frames were not read
          // (it drops frames that are read late): this pass is over.
          if (!options.loop) {
            lastDepthIndex = static_cast<int>(nFrames);
            return pendingDepth ? FrameRead::of(*completed(true)) : FrameRead::end();
          }
        } else if (isPlayback() && f.getFrameIndex() <= lastDepthIndex && lastDepthIndex < nFrames) {
          // Frame by frame nothing is dropped: the player started again before the last frame
          // its header promises.
          running = false;
          throw DeviceError("the recording '" + uri + "' ends after frame " + std::to_string(lastDepthIndex) + " of the " +
                            std::to_string(nFrames) + " its header promises: it is truncated or corrupt (an .oni its recorder did not "
                            "close is unreadable); the frames read before are kept");
        }
        if (pendingDepth) {  // its colour never came: deliver it alone, keep this one
          DepthFrame alone = *completed(true);
          pendingDepth = toDepthFrame(f);
          pendingSince = Clock::now();
          lastDepthIndex = f.getFrameIndex();
          return FrameRead::of(std::move(alone));
        }
        pendingDepth = toDepthFrame(f);
        pendingSince = Clock::now();
        lastDepthIndex = f.getFrameIndex();
      } else {
        latestColour = toColour(f);
        latestColourTimestamp = f.getTimestamp();
      }
      if (auto frame = completed(false)) return FrameRead::of(std::move(*frame));
    }
  }
};

OpenNISource::OpenNISource(const std::string& uri, OpenNISourceOptions options) : impl_(std::make_unique<Impl>(uri, std::move(options))) {
  impl_->open();
}

OpenNISource::~OpenNISource() = default;

std::string OpenNISource::uri() const { return impl_->uri; }
std::string OpenNISource::name() const {
  return impl_->isPlayback() ? "Recording " + impl_->uri + " (" + impl_->info.vendor + " " + impl_->info.name + ")"
                             : impl_->info.vendor + " " + impl_->info.name;
}
CameraIntrinsics OpenNISource::intrinsics() const { return impl_->intrinsics; }

void OpenNISource::start() {
  if (impl_->running) return;
  if (impl_->disconnected) impl_->throwDisconnected();
  if (impl_->depth.start() != openni::STATUS_OK) throw DeviceError("the depth stream of '" + impl_->uri + "' did not start: " + oniError());
  if (impl_->hasColour && impl_->colour.start() != openni::STATUS_OK) {
    impl_->depth.stop();
    throw DeviceError("the colour stream of '" + impl_->uri + "' did not start: " + oniError());
  }
  impl_->running = true;
  impl_->lastFrameAt = std::chrono::steady_clock::now();
}

void OpenNISource::stop() {
  if (!impl_->running) return;
  impl_->depth.stop();
  if (impl_->hasColour) impl_->colour.stop();
  impl_->pendingDepth.reset();
  impl_->latestColour.reset();
  impl_->running = false;
}

bool OpenNISource::isRunning() const { return impl_->running; }
FrameRead OpenNISource::readFrame(std::chrono::milliseconds timeout) {
  if (impl_->stashed) {  // the frame a seek stopped at
    FrameRead r = std::move(*impl_->stashed);
    impl_->stashed.reset();
    return r;
  }
  return impl_->read(timeout);
}

const DeviceInfo& OpenNISource::info() const { return impl_->info; }
std::vector<VideoMode> OpenNISource::depthModes() const { return modesOf(impl_->device.getSensorInfo(openni::SENSOR_DEPTH)); }
std::vector<VideoMode> OpenNISource::colourModes() const { return modesOf(impl_->device.getSensorInfo(openni::SENSOR_COLOR)); }
VideoMode OpenNISource::depthMode() const { return modeOf(impl_->depth.getVideoMode()); }
std::optional<VideoMode> OpenNISource::colourMode() const {
  if (!impl_->hasColour) return std::nullopt;
  return modeOf(impl_->colour.getVideoMode());
}
bool OpenNISource::isRegistered() const { return impl_->registered; }
bool OpenNISource::isFrameSynced() const { return impl_->synced; }

bool OpenNISource::isPlayback() const { return impl_->isPlayback(); }
std::int64_t OpenNISource::nFrames() const {
  (void)impl_->playback("the number of frames");
  return impl_->nFrames;
}
void OpenNISource::setSpeed(double speed) {
  (void)impl_->playback("playback speed");
  impl_->options.speed = speed;
  impl_->applyPlayback();
}
void OpenNISource::setLoop(bool loop) {
  (void)impl_->playback("looping");
  impl_->options.loop = loop;
  impl_->applyPlayback();
}

void OpenNISource::seek(std::int64_t index) {
  (void)impl_->playback("seeking");
  if (index < 0 || index >= impl_->nFrames) {
    throw DeviceError("cannot seek '" + impl_->uri + "' to frame " + std::to_string(index) + ": it has frames 0 to " +
                      std::to_string(impl_->nFrames - 1));
  }
  if (impl_->recording) throw DeviceError("cannot seek '" + impl_->uri + "' while it is being recorded");
  impl_->stashed.reset();
  if (index < impl_->lastDepthIndex || !impl_->running) impl_->reopen();  // from the start again
  start();
  // Frame by frame while passing over frames, whatever the speed asked for.
  const double speed = impl_->options.speed;
  impl_->options.speed = 0.0;
  impl_->applyPlayback();
  const bool loop = impl_->options.loop;
  impl_->options.loop = true;  // never end in the middle of a seek
  try {
    for (;;) {
      FrameRead r = impl_->read(std::chrono::milliseconds(5000));
      if (!r.hasFrame()) {
        throw DeviceError("cannot seek '" + impl_->uri + "' to frame " + std::to_string(index) + ": the recording stopped giving frames");
      }
      if (r.frame->index >= index) {
        impl_->stashed = std::move(r);
        break;
      }
    }
  } catch (...) {
    impl_->options.speed = speed;
    impl_->options.loop = loop;
    throw;
  }
  impl_->options.speed = speed;
  impl_->options.loop = loop;
  impl_->applyPlayback();
}

void OpenNISource::startRecording(const std::filesystem::path& oni, bool lossyColour) {
  if (impl_->recording) throw DeviceError("'" + impl_->uri + "' is already being recorded");
  openni::Recorder& r = impl_->recorder;
  if (r.create(oni.c_str()) != openni::STATUS_OK) {
    throw DeviceError("the recording " + oni.string() + " cannot be written: " + oniError());
  }
  if (r.attach(impl_->depth, false) != openni::STATUS_OK ||
      (impl_->hasColour && r.attach(impl_->colour, lossyColour) != openni::STATUS_OK) || r.start() != openni::STATUS_OK) {
    const std::string reason = oniError();
    r.destroy();
    throw DeviceError("the streams of '" + impl_->uri + "' cannot be recorded into " + oni.string() + ": " + reason);
  }
  impl_->recording = true;
}

void OpenNISource::stopRecording() {
  if (!impl_->recording) return;
  // No frame may be raised to the recorder while it is taken apart (OpenNI2 deadlocks between
  // the two now and then): running streams pause for it.
  const bool running = impl_->running;
  if (running) stop();
  impl_->recorder.stop();
  impl_->recorder.destroy();  // writes the seek tables and the end record
  impl_->recording = false;
  if (running) start();
}

bool OpenNISource::isRecording() const { return impl_->recording; }

}  // namespace sartor::scan
