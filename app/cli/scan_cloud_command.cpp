// sartor-cli scan cloud: the point cloud of a capture session (every view's frames averaged,
// moved into the subject's frame by the view's pose, merged), or of one view, or of an .oni
// recording's frame in the camera's frame.
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/scan/capture_session.hpp"
#include "sartor/scan/device_error.hpp"
#include "sartor/scan/openni_source.hpp"
#include "sartor/scan/point_cloud.hpp"

namespace sartor::cli {

void addScanCloudCommand(CLI::App& scan, const Output& output, Action& action) {
  auto* command = scan.add_subcommand("cloud", "The point cloud of a capture session (merged in the subject's frame) or of an .oni recording");
  struct Args {
    std::string input;
    int view = -1;
    int frame = 0;
    double minDepth = 500.0, maxDepth = 3500.0;
    std::string output;
  };
  auto args = std::make_shared<Args>();
  command->add_option("input", args->input, "A session folder (scan record) or an .oni recording")->required();
  command->add_option("--view", args->view, "Only this view of a session, in the subject's frame")->check(CLI::NonNegativeNumber);
  command->add_option("--frame", args->frame, "The frame of an .oni recording (from 0)")->check(CLI::NonNegativeNumber)->capture_default_str();
  command->add_option("--min-depth", args->minDepth, "Nearer returns are left out (mm)")->capture_default_str();
  command->add_option("--max-depth", args->maxDepth, "Farther returns are left out (mm)")->capture_default_str();
  command->add_option("-o,--output", args->output, "The cloud to write (.ply, binary, mm)")->required();
  command->callback([&output, &action, args] {
    action = [&output, args] {
      scan::CloudOptions options;
      options.minDepth = args->minDepth, options.maxDepth = args->maxDepth;
      scan::OrganisedCloudBuilder builder(options);
      scan::OrganisedCloud organised;
      scan::PointCloud cloud;
      bool cameraFrame = false;  // an .oni's points stay in the camera's frame
      int views = 0;
      if (std::filesystem::is_directory(args->input)) {
        const scan::CaptureSession s = scan::readSession(args->input);
        if (args->view >= static_cast<int>(s.views.size())) {
          throw InvalidInput("scan cloud: the session has " + std::to_string(s.views.size()) + " views, no view " + std::to_string(args->view));
        }
        for (int v = 0; v < static_cast<int>(s.views.size()); ++v) {
          if (args->view >= 0 && v != args->view) continue;
          builder.build(scan::loadViewFrame(s, v), organised);
          scan::appendValidPoints(organised, s.views[static_cast<size_t>(v)].cameraToSubject, cloud);
          ++views;
        }
      } else {
        if (args->view >= 0) throw CLI::ValidationError("scan cloud", "--view is for a session folder; an .oni takes --frame");
        scan::OpenNISourceOptions o;
        scan::OpenNISource recording(args->input, o);
        // A frame the recording does not have is refused before its streams start.
        if (args->frame >= recording.nFrames()) {
          throw scan::DeviceError(args->input + ": no frame " + std::to_string(args->frame) + " in the recording (it has frames 0 to " +
                                  std::to_string(recording.nFrames() - 1) + ")");
        }
        recording.start();
        if (args->frame > 0) recording.seek(args->frame);
        const scan::FrameRead read = recording.readFrame(std::chrono::milliseconds(5000));
        if (!read.hasFrame()) throw scan::DeviceError(args->input + ": no frame " + std::to_string(args->frame) + " in the recording");
        builder.build(*read.frame, organised);
        scan::appendValidPoints(organised, Eigen::Isometry3d::Identity(), cloud);
        views = 1;
        cameraFrame = true;
      }
      scan::writePointCloudPly(args->output, cloud);
      std::ostringstream text;
      text << "wrote " << args->output << ": " << cloud.size() << " points from " << views << (views == 1 ? " view" : " views") << ", in "
           << (cameraFrame ? "the camera's frame" : "the subject's frame") << (cloud.normals.empty() ? "" : ", with normals") << (cloud.colours.empty() ? "" : ", with colour") << '\n';
      output.result(text.str(), {{"output", args->output},
                                 {"points", cloud.size()},
                                 {"views", views},
                                 {"frame", cameraFrame ? "camera" : "subject"},
                                 {"normals", !cloud.normals.empty()},
                                 {"colour", !cloud.colours.empty()}});
      return cloud.size() > 0 ? 0 : 1;
    };
  });
}

}  // namespace sartor::cli
