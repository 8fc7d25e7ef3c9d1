// sartor-cli scan record: a capture session from a depth camera or from the synthetic sensor
// looking at a mesh on a turntable, written frame by frame into a session folder.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <sstream>

#include "commands.hpp"
#include "input_frame_options.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/mannequin.hpp"
#include "sartor/scan/device_error.hpp"
#include "sartor/scan/openni_runtime.hpp"
#include "sartor/scan/session_recording.hpp"
#include "sartor/scan/synthetic_source.hpp"

namespace sartor::cli {

void addScanRecordCommand(CLI::App& scan, const Output& output, Action& action) {
  auto* command = scan.add_subcommand("record", "Capture a session: every frame written as it arrives into a session folder");
  struct Args {
    std::string device;
    std::string synthetic;
    int turntable = 8;
    int frames = 1;
    double distance = 0.0;
    std::string output;
  };
  auto args = std::make_shared<Args>();
  auto* device = command->add_option("--device", args->device, "The depth camera's OpenNI2 URI (sartor-cli scan devices lists them)");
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
  command->add_option("-o,--output", args->output, "The session folder to write (must not hold a session already)")->required();
  command->callback([&output, &action, args, frame] {
    if (args->device.empty() == args->synthetic.empty()) throw CLI::ValidationError("scan record", "give --device URI or --synthetic MESH");
    action = [&output, args, frame] {
      if (!args->device.empty()) {
        // Fails with the reason when the camera is not there (no camera is connected).
        const scan::OpenNIRuntime runtime;
        (void)scan::openAndDescribe(runtime, args->device);
        throw scan::DeviceError("recording from an OpenNI2 device is not available in this version; the device " + args->device +
                                " answers, but only --synthetic captures can be recorded");
      }
      const geom::TriangleMesh subject = args->synthetic == "mannequin" ? geom::buildMannequin(geom::defaultMannequin(geom::Sex::Female))
                                                                         : readBodyMesh(args->synthetic, {.frame = frame->resolve(), .groups = {}});
      // The subject stands on the turntable's axis; the sensor looks at its middle from the front.
      const Eigen::AlignedBox3d box = geom::boundingBox(subject);
      const Eigen::Vector3d centre = box.center();
      scan::SyntheticSourceOptions options;
      options.name = "turntable";
      // By default far enough that the subject's height fills 90 % of the view, turned any way.
      const scan::CameraIntrinsics& k = options.sensor.intrinsics;
      const double halfView = std::min(0.5 * k.height / k.fy, 0.5 * k.width / k.fx);  // tan of the half angle
      const double radius = 0.5 * std::hypot(box.sizes().x(), box.sizes().z());
      const double distance = args->distance > 0.0 ? args->distance : std::clamp(0.5 * box.sizes().y() / 0.9 / halfView + radius, 500.0, 3500.0);
      options.turntable = scan::Turntable{{centre.x(), 0.0, centre.z()}, args->turntable};
      options.framesPerView = args->frames;
      options.sensorPose = scan::lookAt({centre.x(), centre.y(), centre.z() + distance}, centre);
      scan::SyntheticDepthSource source(subject, options);
      const scan::Recording r = scan::recordSession(source, scan::turntableViews(options.turntable, options.sensorPose), args->output,
                                                    {.framesPerView = args->frames}, Output::progress());
      std::ostringstream text;
      text << "session " << args->output << ": " << r.session.views.size() << " views, " << r.session.nFrames() << " frames from "
           << r.session.sensor.uri << " (" << r.session.sensor.intrinsics.width << "×" << r.session.sensor.intrinsics.height << ")\n";
      if (r.stoppedEarly) text << "stopped early: " << *r.stoppedEarly << '\n';
      nlohmann::json json{{"session", args->output},
                          {"sensor", r.session.sensor.uri},
                          {"views", r.session.views.size()},
                          {"frames", r.session.nFrames()},
                          {"complete", !r.stoppedEarly}};
      if (r.stoppedEarly) json["stopped_early"] = *r.stoppedEarly;
      output.result(text.str(), json);
      if (r.stoppedEarly) Output::warning(*r.stoppedEarly);
      return r.stoppedEarly ? 1 : 0;
    };
  });
}

}  // namespace sartor::cli
