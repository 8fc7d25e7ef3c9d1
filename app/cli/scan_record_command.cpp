// sartor-cli scan record: a capture session from a depth camera or from the synthetic sensor
// looking at a mesh on a turntable, written frame by frame into a session folder.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <chrono>
#include <cstdlib>
#include <sstream>
#include <thread>
#include <unistd.h>

#include "commands.hpp"
#include "sartor/scan/synthetic_capture.hpp"
#include "input_frame_options.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/mannequin.hpp"
#include "sartor/scan/calibration_file.hpp"
#include "sartor/scan/device_error.hpp"
#include "sartor/scan/openni_runtime.hpp"
#include "sartor/scan/openni_source.hpp"
#include "sartor/scan/session_recording.hpp"
#include "sartor/scan/synthetic_source.hpp"

namespace sartor::cli {
namespace {

scan::RecordingOptions perView(int frames) {
  scan::RecordingOptions options;
  options.framesPerView = frames;
  return options;
}

// What was captured, and exit 1 when it stopped before the end (the frames taken are kept).
int report(const Output& output, const scan::Recording& r, const std::string& folder) {
  std::ostringstream text;
  text << "session " << folder << ": " << r.session.views.size() << " views, " << r.session.nFrames() << " frames from " << r.session.sensor.uri
       << " (" << r.session.sensor.intrinsics.width << "×" << r.session.sensor.intrinsics.height << ")"
       << (r.session.oni ? ", and " + r.session.oni->string() : std::string()) << '\n';
  if (r.stoppedEarly) text << "stopped early: " << *r.stoppedEarly << '\n';
  nlohmann::json json{{"session", folder},
                      {"sensor", r.session.sensor.uri},
                      {"views", r.session.views.size()},
                      {"frames", r.session.nFrames()},
                      {"complete", !r.stoppedEarly}};
  if (r.session.oni) json["oni"] = r.session.oni->string();
  if (r.stoppedEarly) json["stopped_early"] = *r.stoppedEarly;
  output.result(text.str(), json);
  if (r.stoppedEarly) Output::warning(*r.stoppedEarly);
  return r.stoppedEarly ? 1 : 0;
}

// How the turntable gets to the next view with a camera: "prompt" (the technician turns it and
// presses Enter), "none" (views back to back: it turns on its own as fast as frames come), or
// a time to wait ("3s", "2500ms": a motorised turntable's step).
struct TurnBetweenViews {
  enum class Kind { Prompt, None, Wait } kind = Kind::None;
  std::chrono::milliseconds wait{0};
};

TurnBetweenViews parseTurn(const std::string& text) {
  if (text == "prompt") return {TurnBetweenViews::Kind::Prompt, {}};
  if (text == "none") return {TurnBetweenViews::Kind::None, {}};
  const bool ms = text.size() > 2 && text.ends_with("ms"), s = !ms && text.size() > 1 && text.ends_with('s');
  if (ms || s) {
    const std::string number = text.substr(0, text.size() - (ms ? 2 : 1));
    char* end = nullptr;
    const double value = std::strtod(number.c_str(), &end);
    if (end == number.c_str() + number.size() && value >= 0.0 && value <= (ms ? 600000.0 : 600.0)) {
      return {TurnBetweenViews::Kind::Wait, std::chrono::milliseconds(static_cast<long long>(std::llround(ms ? value : 1000.0 * value)))};
    }
  }
  throw CLI::ValidationError("--turn", "expected prompt, none or a time up to 600 s such as 3s or 2500ms, not \"" + text + "\"");
}

// Frames dropped after each turn: those the camera queued while the turntable moved.
constexpr int kSettleFrames = 5;

// The turn before view `view` as `turn` says: asked on the terminal and answered on the
// standard input (no answer, its end, stops the capture with what was taken), or waited for.
void turnTo(const TurnBetweenViews& turn, const std::vector<scan::SessionView>& views, int view) {
  if (turn.kind == TurnBetweenViews::Kind::Wait) {
    std::this_thread::sleep_for(turn.wait);
    return;
  }
  if (turn.kind != TurnBetweenViews::Kind::Prompt) return;
  std::cerr << "Turn the turntable to view " << view + 1 << " of " << views.size();
  if (const auto angle = views[static_cast<size_t>(view)].turntableAngleDeg) std::cerr << " (" << std::lround(*angle) << "°)";
  std::cerr << " and press Enter" << std::endl;
  std::string line;
  if (!std::getline(std::cin, line)) throw Cancelled();
}

}  // namespace

void addScanRecordCommand(CLI::App& scan, const Output& output, Action& action) {
  auto* command = scan.add_subcommand("record", "Capture a session: every frame written as it arrives into a session folder");
  struct Args {
    std::string device;
    std::string synthetic;
    int turntable = 8;
    int frames = 1;
    double distance = 0.0;
    bool oni = false;
    std::string turntableCalibration;
    std::string turn;
    std::string output;
  };
  auto args = std::make_shared<Args>();
  auto* device = command->add_option("--device", args->device,
                                     "The depth camera's OpenNI2 URI (sartor-cli scan devices lists them); alone, the first camera connected")
                     ->expected(0, 1);
  auto* synthetic = command->add_option("--synthetic", args->synthetic,
                                        "Capture this mesh (in mm, Y up, facing +Z) with the synthetic sensor instead; `mannequin` for the "
                                        "standard mannequin");
  device->excludes(synthetic);
  const auto frame = addInputFrameOptions(*command);
  command->add_option("--turntable", args->turntable, "Turntable views (the subject turns in this many equal steps)")
      ->check(CLI::Range(1, 720))
      ->capture_default_str();
  command->add_option("--frames", args->frames, "Frames at each view (several for averaging)")->check(CLI::Range(1, 1000))->capture_default_str();
  command->add_option("--distance", args->distance,
                      "The synthetic sensor's distance from the turntable's axis (mm); by default where the whole subject is in view")
      ->check(CLI::Range(500.0, 3500.0));
  command->add_option("--turntable-calibration", args->turntableCalibration,
                      "With --device: the turntable's axis in the depth camera's frame (sartor-cli calibrate turntable); each view's pose "
                      "then turns about it, and scan cloud merges the views")
      ->check(CLI::ExistingFile);
  command->add_option("--turn", args->turn,
                      "With --device: how the turntable reaches each next view — prompt (turned by hand, Enter when it is there; "
                      "the default at a terminal), none (views back to back; the default otherwise) or a wait such as 3s for a "
                      "motorised turntable");
  command->add_flag("--oni", args->oni, "With --device: record an .oni of the streams too (never the only copy)");
  command->add_option("-o,--output", args->output, "The session folder to write (must not hold a session already)")->required();
  command->callback([&output, &action, args, frame, command] {
    const bool fromDevice = command->count("--device") > 0;
    if (fromDevice == !args->synthetic.empty()) throw CLI::ValidationError("scan record", "give --device [URI] or --synthetic MESH");
    // Checked here, while parsing, so that they are bad usage (exit 2).
    if (!fromDevice && args->oni) throw CLI::ValidationError("scan record", "--oni records an OpenNI2 device's streams: it needs --device");
    if (!fromDevice && !args->turn.empty()) throw CLI::ValidationError("scan record", "--turn is for a device; the synthetic turntable turns itself");
    if (!args->turn.empty()) (void)parseTurn(args->turn);
    if (!fromDevice && !args->turntableCalibration.empty()) {
      throw CLI::ValidationError("scan record", "--turntable-calibration is for a device; the synthetic sensor's turntable is known exactly");
    }
    action = [&output, args, frame, fromDevice] {
      if (fromDevice) {
        if (args->device.empty()) {
          // The first real camera; none connected is said so (the synthetic one is not taken).
          const scan::OpenNIRuntime runtime;
          args->device = scan::openAndDescribe(runtime).uri;
        }
        // The technician turns the turntable between views, the way it turned for its
        // calibration; each view records its angle, and its pose turns about the calibrated
        // axis (without a calibration the pose stays the identity).
        scan::OpenNISource source(args->device);
        std::vector<scan::SessionView> views(static_cast<size_t>(args->turntable));
        for (int k = 0; k < args->turntable; ++k) views[static_cast<size_t>(k)].turntableAngleDeg = 360.0 * k / args->turntable;
        if (!args->turntableCalibration.empty()) {
          const scan::TurntableCalibration turntable = scan::loadTurntableCalibration(args->turntableCalibration);
          views = scan::turntableViews(turntable.axis, args->turntable);
          const scan::CameraIntrinsics& depth = source.intrinsics();
          if (turntable.camera.width > 0 && (turntable.camera.width != depth.width || turntable.camera.height != depth.height)) {
            Output::warning(args->turntableCalibration + " was calibrated with " + std::to_string(turntable.camera.width) + "x" +
                            std::to_string(turntable.camera.height) + " images, the depth frames are " + std::to_string(depth.width) + "x" +
                            std::to_string(depth.height) + ": its axis must be in the depth camera's frame");
          }
          if (!turntable.sensorUri.empty() && turntable.sensorUri != source.uri()) {
            Output::warning(args->turntableCalibration + " is of " + turntable.sensorUri + ", not of " + source.uri());
          }
        }
        scan::RecordingOptions options;
        options.framesPerView = args->frames;
        if (args->oni) options.oni = "capture.oni";
        const TurnBetweenViews turn = args->turn.empty() ? TurnBetweenViews{isatty(STDIN_FILENO) ? TurnBetweenViews::Kind::Prompt : TurnBetweenViews::Kind::None, {}}
                                                         : parseTurn(args->turn);
        if (turn.kind != TurnBetweenViews::Kind::None) {
          options.beforeView = [&turn, &views](int view, int) { turnTo(turn, views, view); };
          options.settleFrames = kSettleFrames;
        }
        try {
          return report(output, scan::recordSession(source, views, args->output, options, Output::progress()), args->output);
        } catch (const Cancelled&) {
          // No answer to the prompt: what was taken is kept, and said so.
          const scan::CaptureSession taken = scan::readSession(args->output);
          return report(output,
                        scan::Recording{taken, "the capture was stopped before view " + std::to_string(taken.views.size() + 1) +
                                                   " (no answer on the standard input); the " + std::to_string(taken.nFrames()) +
                                                   " frames taken are kept in " + args->output},
                        args->output);
        }
      }
      const geom::TriangleMesh subject = args->synthetic == "mannequin" ? geom::buildMannequin(geom::defaultMannequin(geom::Sex::Female))
                                                                         : readBodyMesh(args->synthetic, {.frame = frame->resolve(), .groups = {}});
      // The subject stands on the turntable's axis; the sensor looks at its middle from the front.
      scan::SyntheticSourceOptions options;
      options.name = "turntable";
      const scan::FramedTurntable framed = scan::framedTurntable(geom::boundingBox(subject), options.sensor.intrinsics, args->turntable, args->distance);
      options.turntable = framed.turntable;
      options.framesPerView = args->frames;
      options.sensorPose = framed.sensorPoses.front();
      scan::SyntheticDepthSource source(subject, options);
      return report(output,
                    scan::recordSession(source, scan::turntableViews(options.turntable, options.sensorPose), args->output,
                                        perView(args->frames),
                                        Output::progress()),
                    args->output);
    };
  });
}

}  // namespace sartor::cli
