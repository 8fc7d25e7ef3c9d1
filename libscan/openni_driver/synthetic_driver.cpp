// The synthetic structured-light sensor as an OpenNI2 driver (libSartorSynth.so.0): OpenNI2
// enumerates it as the device synth://0, and its depth and colour streams deliver the frames
// SyntheticSensor renders of the scene $SARTOR_SYNTH_SCENE names (see synthetic_scene.hpp;
// the standard woman 1.5 m away by default), 30 times a second, frame k showing what
// SyntheticDepthSource shows as its frame k.
//
// Streams: depth (DEPTH_1_MM 640×480 or 320×240 at 30 fps) and colour (RGB888 640×480 at 30 fps).
// Properties: video mode (get, set, list), mirroring (off only), cropping (off, reported:
// OpenNI2's .oni player drops the frames of a stream recorded without it), horizontal and
// vertical field of view from the intrinsics, the depth range (min/max value), stride; on the
// device, depth-to-colour registration (the frames are registered already) and frame sync.
// Fault injection: the scene key disconnect_after_frames makes the device disappear after that
// many frames, as an unplugged camera does; freeze_after_frames makes it stop giving frames
// without a word.
#define XN_NEW(type, ...) new type(__VA_ARGS__)
#define XN_DELETE(p) delete (p)
#include <Driver/OniDriverAPI.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "sartor/scan/synthetic_scene.hpp"
#include "sartor/scan/synthetic_sensor.hpp"

namespace sartor::scan::synth_driver {
namespace {

constexpr const char* kUri = "synth://0";
constexpr const char* kVendor = "Sartor";
constexpr const char* kName = "Synthetic structured-light sensor";
constexpr int kFps = 30;
constexpr int kMaxDepth = 10000;  // mm, as PS1080 reports; the recorder's depth codec needs it

std::vector<OniVideoMode> depthModes() {
  return {{ONI_PIXEL_FORMAT_DEPTH_1_MM, 640, 480, kFps}, {ONI_PIXEL_FORMAT_DEPTH_1_MM, 320, 240, kFps}};
}
std::vector<OniVideoMode> colourModes() { return {{ONI_PIXEL_FORMAT_RGB888, 640, 480, kFps}}; }

bool sameMode(const OniVideoMode& a, const OniVideoMode& b) {
  return a.pixelFormat == b.pixelFormat && a.resolutionX == b.resolutionX && a.resolutionY == b.resolutionY && a.fps == b.fps;
}

/// The PrimeSense-like intrinsics at another resolution (the same field of view).
CameraIntrinsics intrinsicsAt(int width, int height) {
  CameraIntrinsics k = primeSenseIntrinsics();
  const double sx = static_cast<double>(width) / k.width, sy = static_cast<double>(height) / k.height;
  k.fx *= sx;
  k.fy *= sy;
  k.cx = (k.cx + 0.5) * sx - 0.5;
  k.cy = (k.cy + 0.5) * sy - 0.5;
  k.width = width;
  k.height = height;
  return k;
}

template <typename T>
OniStatus put(void* data, int* size, const T& value) {
  if (data == nullptr || size == nullptr || *size < static_cast<int>(sizeof(T))) return ONI_STATUS_BAD_PARAMETER;
  std::memcpy(data, &value, sizeof(T));
  *size = static_cast<int>(sizeof(T));
  return ONI_STATUS_OK;
}

template <typename T>
std::optional<T> take(const void* data, int size) {
  if (data == nullptr || size != static_cast<int>(sizeof(T))) return std::nullopt;
  T value;
  std::memcpy(&value, data, sizeof(T));
  return value;
}

class Device;

class Stream final : public oni::driver::StreamBase {
 public:
  Stream(Device& device, OniSensorType type)
      : device_(device), type_(type), modes_(type == ONI_SENSOR_DEPTH ? depthModes() : colourModes()), mode_(modes_.front()) {}

  OniStatus start() override;
  void stop() override;

  OniBool isPropertySupported(int id) override {
    switch (id) {
      case ONI_STREAM_PROPERTY_VIDEO_MODE:
      case ONI_STREAM_PROPERTY_MIRRORING:
      case ONI_STREAM_PROPERTY_CROPPING:
      case ONI_STREAM_PROPERTY_HORIZONTAL_FOV:
      case ONI_STREAM_PROPERTY_VERTICAL_FOV:
      case ONI_STREAM_PROPERTY_STRIDE:
        return TRUE;
      case ONI_STREAM_PROPERTY_MAX_VALUE:
      case ONI_STREAM_PROPERTY_MIN_VALUE:
        return type_ == ONI_SENSOR_DEPTH;
      default:
        return FALSE;
    }
  }

  OniStatus getProperty(int id, void* data, int* size) override;
  OniStatus setProperty(int id, const void* data, int size) override;

  void notifyAllProperties() override {
    const OniVideoMode m = mode();
    raisePropertyChanged(ONI_STREAM_PROPERTY_VIDEO_MODE, &m, sizeof(m));
    const OniBool mirror = FALSE;
    raisePropertyChanged(ONI_STREAM_PROPERTY_MIRRORING, &mirror, sizeof(mirror));
  }

  [[nodiscard]] OniSensorType type() const { return type_; }
  [[nodiscard]] const std::vector<OniVideoMode>& modes() const { return modes_; }
  [[nodiscard]] OniVideoMode mode() const;

  /// Hands one rendered frame in `mode` to OpenNI2 (called by the device's thread holding its
  /// delivery lock, not its mutex: OpenNI2's listeners, its recorder among them, call back
  /// into the stream's properties while a frame is raised).
  void deliver(const DepthFrame& frame, std::int64_t index, std::uint64_t timestampUs, const OniVideoMode& mode);

 private:
  friend class Device;
  Device& device_;
  OniSensorType type_;
  std::vector<OniVideoMode> modes_;
  OniVideoMode mode_;     // guarded by the device's mutex
  bool started_ = false;  // guarded by the device's mutex
};

class Driver;

/// One open synth://0: the scene, its streams, and the thread that renders and delivers frames.
class Device final : public oni::driver::DeviceBase {
 public:
  Device(Driver& driver, SyntheticScene scene, std::shared_ptr<const RenderMesh> subject)
      : driver_(driver), scene_(std::move(scene)), subject_(std::move(subject)) {
    for (const auto& [type, modes] : {std::pair{ONI_SENSOR_DEPTH, depthModes()}, std::pair{ONI_SENSOR_COLOR, colourModes()}}) {
      modeLists_.push_back(modes);
      sensors_.push_back(OniSensorInfo{type, static_cast<int>(modeLists_.back().size()), modeLists_.back().data()});
    }
    thread_ = std::thread([this] { run(); });
  }

  ~Device() override {
    {
      const std::lock_guard lock(mutex_);
      quit_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  OniStatus getSensorInfoList(OniSensorInfo** infos, int* count) override {
    *infos = sensors_.data();
    *count = static_cast<int>(sensors_.size());
    return ONI_STATUS_OK;
  }

  oni::driver::StreamBase* createStream(OniSensorType type) override {
    if (type != ONI_SENSOR_DEPTH && type != ONI_SENSOR_COLOR) return nullptr;
    auto* stream = new Stream(*this, type);
    const std::lock_guard lock(mutex_);
    streams_.push_back(stream);
    return stream;
  }

  void destroyStream(oni::driver::StreamBase* base) override {
    auto* stream = static_cast<Stream*>(base);
    {
      const std::lock_guard lock(mutex_);
      std::erase(streams_, stream);
    }
    const std::lock_guard delivering(delivery_);  // not while a frame is being delivered to it
    delete stream;
  }

  OniBool isPropertySupported(int id) override {
    return id == ONI_DEVICE_PROPERTY_IMAGE_REGISTRATION || id == ONI_DEVICE_PROPERTY_SERIAL_NUMBER ||
           id == ONI_DEVICE_PROPERTY_FIRMWARE_VERSION || id == ONI_DEVICE_PROPERTY_DRIVER_VERSION;
  }
  OniBool isImageRegistrationModeSupported(OniImageRegistrationMode mode) override {
    return mode == ONI_IMAGE_REGISTRATION_OFF || mode == ONI_IMAGE_REGISTRATION_DEPTH_TO_COLOR;
  }

  OniStatus getProperty(int id, void* data, int* size) override {
    switch (id) {
      case ONI_DEVICE_PROPERTY_IMAGE_REGISTRATION: {
        const std::lock_guard lock(mutex_);
        return put(data, size, registration_);
      }
      case ONI_DEVICE_PROPERTY_DRIVER_VERSION:
        return put(data, size, OniVersion{0, 1, 0, 0});
      case ONI_DEVICE_PROPERTY_SERIAL_NUMBER:
      case ONI_DEVICE_PROPERTY_FIRMWARE_VERSION: {
        const std::string text = id == ONI_DEVICE_PROPERTY_SERIAL_NUMBER ? "SYNTH-0" : "sartor-synth-1";
        if (data == nullptr || size == nullptr || *size < static_cast<int>(text.size()) + 1) return ONI_STATUS_BAD_PARAMETER;
        std::memcpy(data, text.c_str(), text.size() + 1);
        *size = static_cast<int>(text.size()) + 1;
        return ONI_STATUS_OK;
      }
      default:
        return ONI_STATUS_NOT_SUPPORTED;
    }
  }

  OniStatus setProperty(int id, const void* data, int size) override {
    if (id != ONI_DEVICE_PROPERTY_IMAGE_REGISTRATION) return ONI_STATUS_NOT_SUPPORTED;
    const auto mode = take<OniImageRegistrationMode>(data, size);
    if (!mode || !isImageRegistrationModeSupported(*mode)) return ONI_STATUS_BAD_PARAMETER;
    // The synthetic colour is rendered from the depth camera itself: registered either way.
    const std::lock_guard lock(mutex_);
    registration_ = *mode;
    return ONI_STATUS_OK;
  }

  [[nodiscard]] const SyntheticScene& scene() const { return scene_; }
  std::mutex& mutex() { return mutex_; }
  /// Held while frames are raised to OpenNI2; taken alone, never with the mutex held.
  std::recursive_mutex& delivery() { return delivery_; }
  void wake() { wake_.notify_all(); }
  [[nodiscard]] bool isDisconnected() const { return disconnected_; }  // mutex held

 private:
  void run();
  DepthFrame render(const CameraIntrinsics& intrinsics, bool colour, std::int64_t index, std::int64_t timestampUs);

  Driver& driver_;
  SyntheticScene scene_;
  std::shared_ptr<const RenderMesh> subject_;
  std::vector<std::vector<OniVideoMode>> modeLists_;
  std::vector<OniSensorInfo> sensors_;
  std::map<std::tuple<int, int, bool>, SyntheticSensor> renderers_;  // by width, height, colour

  std::mutex mutex_;
  std::recursive_mutex delivery_;  // (recursive: a listener may stop a stream from its callback)
  std::condition_variable wake_;
  std::vector<Stream*> streams_;
  OniImageRegistrationMode registration_ = ONI_IMAGE_REGISTRATION_DEPTH_TO_COLOR;
  bool quit_ = false;
  bool disconnected_ = false;
  std::thread thread_;
};

class Driver final : public oni::driver::DriverBase {
 public:
  explicit Driver(OniDriverServices* services) : DriverBase(services) {
    std::strncpy(info_.uri, kUri, ONI_MAX_STR - 1);
    std::strncpy(info_.vendor, kVendor, ONI_MAX_STR - 1);
    std::strncpy(info_.name, kName, ONI_MAX_STR - 1);
  }

  OniStatus initialize(oni::driver::DeviceConnectedCallback connected, oni::driver::DeviceDisconnectedCallback disconnected,
                       oni::driver::DeviceStateChangedCallback stateChanged, void* cookie) override {
    DriverBase::initialize(connected, disconnected, stateChanged, cookie);
    deviceConnected(&info_);
    return ONI_STATUS_OK;
  }

  OniStatus tryDevice(const char* uri) override {
    if (uri == nullptr || std::strcmp(uri, kUri) != 0) return ONI_STATUS_ERROR;
    if (!connected_) {  // asked for again after an injected disconnection: plugged back in
      connected_ = true;
      deviceConnected(&info_);
    }
    return ONI_STATUS_OK;
  }

  oni::driver::DeviceBase* deviceOpen(const char* uri, const char* /*mode*/) override {
    if (uri == nullptr || std::strcmp(uri, kUri) != 0) {
      getServices().errorLoggerAppend("the synthetic sensor's driver has no device '%s' (it has %s)", uri ? uri : "(null)", kUri);
      return nullptr;
    }
    try {
      SyntheticScene scene = syntheticSceneFromEnvironment();
      const std::string key = scene.mesh.string() + "|" + std::to_string(static_cast<int>(scene.meshUnits));
      std::shared_ptr<const RenderMesh>& subject = subjects_[key];
      if (!subject) subject = std::make_shared<const RenderMesh>(prepareForRendering(scene.loadSubject(), "synthetic scene subject"));
      return new Device(*this, std::move(scene), subject);
    } catch (const std::exception& e) {
      getServices().errorLoggerAppend("the synthetic sensor %s cannot show its scene: %s", kUri, e.what());
      return nullptr;
    }
  }

  void deviceClose(oni::driver::DeviceBase* device) override { delete device; }
  void shutdown() override {}

  void* enableFrameSync(oni::driver::StreamBase** /*streams*/, int /*count*/) override {
    return this;  // depth and colour of frame k are rendered together, with one index and timestamp
  }
  void disableFrameSync(void* /*group*/) override {}

  /// The device went away (fault injection): OpenNI2 drops it from its list and tells listeners.
  void unplug() {
    connected_ = false;
    deviceDisconnected(&info_);
  }

 private:
  OniDeviceInfo info_{};
  std::atomic<bool> connected_{true};  // unplugged by a device's thread, plugged in again by tryDevice
  std::map<std::string, std::shared_ptr<const RenderMesh>> subjects_;
};

// --- Stream ---

OniStatus Stream::start() {
  {
    const std::lock_guard lock(device_.mutex());
    if (device_.isDisconnected()) return ONI_STATUS_ERROR;
    started_ = true;
  }
  device_.wake();
  return ONI_STATUS_OK;
}

void Stream::stop() {
  {
    const std::lock_guard lock(device_.mutex());
    started_ = false;
  }
  // Once stopped, no frame of this stream is still being raised: OpenNI2 takes a recorder
  // apart after its streams stop, and a frame raised meanwhile deadlocked the two.
  { const std::lock_guard delivering(device_.delivery()); }
  device_.wake();
}

OniVideoMode Stream::mode() const {
  const std::lock_guard lock(device_.mutex());
  return mode_;
}

OniStatus Stream::getProperty(int id, void* data, int* size) {
  const OniVideoMode m = mode();
  const CameraIntrinsics k = intrinsicsAt(m.resolutionX, m.resolutionY);
  switch (id) {
    case ONI_STREAM_PROPERTY_VIDEO_MODE:
      return put(data, size, m);
    case ONI_STREAM_PROPERTY_MIRRORING:
      return put(data, size, OniBool{FALSE});
    case ONI_STREAM_PROPERTY_CROPPING:
      return put(data, size, OniCropping{FALSE, 0, 0, m.resolutionX, m.resolutionY});
    case ONI_STREAM_PROPERTY_HORIZONTAL_FOV:
      return put(data, size, static_cast<float>(2.0 * std::atan(k.width / (2.0 * k.fx))));
    case ONI_STREAM_PROPERTY_VERTICAL_FOV:
      return put(data, size, static_cast<float>(2.0 * std::atan(k.height / (2.0 * k.fy))));
    case ONI_STREAM_PROPERTY_STRIDE:
      return put(data, size, m.resolutionX * (type_ == ONI_SENSOR_DEPTH ? 2 : 3));
    case ONI_STREAM_PROPERTY_MAX_VALUE:
      if (type_ == ONI_SENSOR_DEPTH) return put(data, size, kMaxDepth);
      return ONI_STATUS_NOT_SUPPORTED;
    case ONI_STREAM_PROPERTY_MIN_VALUE:
      if (type_ == ONI_SENSOR_DEPTH) return put(data, size, 0);
      return ONI_STATUS_NOT_SUPPORTED;
    default:
      return ONI_STATUS_NOT_SUPPORTED;
  }
}

OniStatus Stream::setProperty(int id, const void* data, int size) {
  switch (id) {
    case ONI_STREAM_PROPERTY_VIDEO_MODE: {
      const auto wanted = take<OniVideoMode>(data, size);
      if (!wanted) return ONI_STATUS_BAD_PARAMETER;
      if (std::none_of(modes_.begin(), modes_.end(), [&](const OniVideoMode& m) { return sameMode(m, *wanted); })) {
        return ONI_STATUS_NOT_SUPPORTED;
      }
      {
        const std::lock_guard lock(device_.mutex());
        mode_ = *wanted;
      }
      raisePropertyChanged(ONI_STREAM_PROPERTY_VIDEO_MODE, &*wanted, sizeof(OniVideoMode));
      return ONI_STATUS_OK;
    }
    case ONI_STREAM_PROPERTY_MIRRORING: {
      const auto mirror = take<OniBool>(data, size);
      if (!mirror) return ONI_STATUS_BAD_PARAMETER;
      return *mirror ? ONI_STATUS_NOT_SUPPORTED : ONI_STATUS_OK;
    }
    case ONI_STREAM_PROPERTY_CROPPING: {
      const auto cropping = take<OniCropping>(data, size);
      if (!cropping) return ONI_STATUS_BAD_PARAMETER;
      return cropping->enabled ? ONI_STATUS_NOT_SUPPORTED : ONI_STATUS_OK;
    }
    default:
      return ONI_STATUS_NOT_SUPPORTED;
  }
}

void Stream::deliver(const DepthFrame& frame, std::int64_t index, std::uint64_t timestampUs, const OniVideoMode& mode) {
  OniFrame* out = getServices().acquireFrame();
  if (out == nullptr) return;
  const bool depth = type_ == ONI_SENSOR_DEPTH;
  const int width = depth ? frame.depth.width : frame.colour.width;
  const int height = depth ? frame.depth.height : frame.colour.height;
  const std::size_t bytes = depth ? frame.depth.data.size() * sizeof(std::uint16_t) : frame.colour.data.size();
  if (bytes > static_cast<std::size_t>(out->dataSize)) {
    getServices().releaseFrame(out);
    return;
  }
  std::memcpy(out->data, depth ? static_cast<const void*>(frame.depth.data.data()) : static_cast<const void*>(frame.colour.data.data()), bytes);
  out->dataSize = static_cast<int>(bytes);
  out->sensorType = type_;
  out->timestamp = timestampUs;
  out->frameIndex = static_cast<int>(index + 1);  // OpenNI2's devices count frames from 1
  out->width = width;
  out->height = height;
  out->videoMode = mode;
  out->croppingEnabled = FALSE;
  out->cropOriginX = 0;
  out->cropOriginY = 0;
  out->stride = width * (depth ? 2 : 3);
  raiseNewFrame(out);
  getServices().releaseFrame(out);
}

// --- Device ---

DepthFrame Device::render(const CameraIntrinsics& intrinsics, bool colour, std::int64_t index, std::int64_t timestampUs) {
  const auto key = std::make_tuple(intrinsics.width, intrinsics.height, colour);
  auto it = renderers_.find(key);
  if (it == renderers_.end()) {
    SyntheticSensorOptions options = scene_.sourceOptions().sensor;
    options.intrinsics = intrinsics;
    options.colour = colour;
    options.infrared = false;
    it = renderers_.emplace(key, SyntheticSensor(options)).first;
  }
  const SyntheticSourceOptions source = scene_.sourceOptions();
  const int view = static_cast<int>((index / source.framesPerView) % source.turntable.steps);
  return it->second.render(*subject_, source.turntable.cameraPoseInSubject(view, source.sensorPose), index, timestampUs);
}

void Device::run() {
  using Clock = std::chrono::steady_clock;
  std::unique_lock lock(mutex_);
  while (!quit_) {
    const auto anyStarted = [this] { return std::any_of(streams_.begin(), streams_.end(), [](const Stream* s) { return s->started_; }); };
    wake_.wait(lock, [&] { return quit_ || (anyStarted() && !disconnected_); });
    if (quit_) break;
    // A new run of frames. Like a camera warming up, wait a frame period first, so that
    // streams an application starts one after the other (depth, then colour) all get frame 0.
    wake_.wait_for(lock, std::chrono::microseconds(1000000 / kFps), [this] { return quit_; });
    if (quit_) break;
    // Frame 0 now, frame k at k / 30 s.
    const Clock::time_point start = Clock::now();
    for (std::int64_t k = 0; !quit_ && anyStarted(); ++k) {
      if (scene_.disconnectAfterFrames && k >= *scene_.disconnectAfterFrames) {
        disconnected_ = true;
        for (Stream* s : streams_) s->started_ = false;
        lock.unlock();
        driver_.unplug();
        lock.lock();
        break;
      }
      if (scene_.freezeAfterFrames && k >= *scene_.freezeAfterFrames) {  // hangs until its streams stop
        wake_.wait(lock, [&] { return quit_ || !anyStarted(); });
        break;
      }
      std::optional<OniVideoMode> depthMode, colourMode;
      for (const Stream* s : streams_) {
        if (!s->started_) continue;
        (s->type_ == ONI_SENSOR_DEPTH ? depthMode : colourMode) = s->mode_;
      }
      const auto timestamp = static_cast<std::int64_t>(std::llround(1e6 * static_cast<double>(k) / kFps));
      lock.unlock();
      std::optional<DepthFrame> depthFrame, colourFrame;
      try {
        if (depthMode && colourMode && depthMode->resolutionX == colourMode->resolutionX &&
            depthMode->resolutionY == colourMode->resolutionY) {
          depthFrame = render(intrinsicsAt(depthMode->resolutionX, depthMode->resolutionY), true, k, timestamp);
        } else {
          if (depthMode) depthFrame = render(intrinsicsAt(depthMode->resolutionX, depthMode->resolutionY), false, k, timestamp);
          if (colourMode) colourFrame = render(intrinsicsAt(colourMode->resolutionX, colourMode->resolutionY), true, k, timestamp);
        }
      } catch (const std::exception&) {
        depthFrame.reset();  // a frame that cannot be rendered is not delivered
        colourFrame.reset();
      }
      lock.lock();
      wake_.wait_until(lock, start + std::chrono::microseconds(timestamp), [this] { return quit_; });
      if (quit_) break;
      // The frames go out without the mutex (a listener reads the stream's properties, which
      // take it: held here, that deadlocked now and then); the delivery lock keeps the streams
      // from being destroyed meanwhile, and each is checked again under it.
      lock.unlock();
      {
        const std::lock_guard delivering(delivery_);
        std::vector<std::tuple<Stream*, const DepthFrame*, OniVideoMode>> out;
        {
          const std::lock_guard again(mutex_);
          for (Stream* s : streams_) {
            if (!s->started_) continue;
            const DepthFrame* frame = nullptr;
            if (s->type_ == ONI_SENSOR_DEPTH && depthMode && sameMode(s->mode_, *depthMode)) frame = depthFrame ? &*depthFrame : nullptr;
            if (s->type_ == ONI_SENSOR_COLOR && colourMode && sameMode(s->mode_, *colourMode)) {
              frame = colourFrame ? &*colourFrame : (depthFrame ? &*depthFrame : nullptr);
            }
            if (frame != nullptr && (s->type_ == ONI_SENSOR_DEPTH || frame->hasColour())) out.emplace_back(s, frame, s->mode_);
          }
        }
        for (const auto& [s, frame, mode] : out) s->deliver(*frame, k, static_cast<std::uint64_t>(timestamp), mode);
      }
      lock.lock();
    }
  }
}

}  // namespace
}  // namespace sartor::scan::synth_driver

ONI_EXPORT_DRIVER(sartor::scan::synth_driver::Driver)
