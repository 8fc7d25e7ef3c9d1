#include <sstream>

#include "commands.hpp"
#include "sartor/core/demo.hpp"

namespace sartor::cli {

void addDemoCommand(CLI::App& app, const Output& output, Action& action) {
  auto* demo = app.add_subcommand("demo", "Run the built-in sample end to end (no camera, no display) and write its outputs");
  auto folder = std::make_shared<std::string>("sartor-demo");
  auto noScan = std::make_shared<bool>(false);
  demo->add_option("-o,--output", *folder, "Folder for the outputs (created if missing)")->capture_default_str();
  demo->add_flag("--no-scan", *noScan, "Leave out the turntable capture and its reconstruction (about 10 s)");
  demo->callback([&output, &action, folder, noScan] {
    action = [&output, folder, noScan] {
      core::DemoOptions options;
      options.scan = !*noScan;
      const core::DemoReport report = core::runDemo(*folder, options, Output::progress());
      std::ostringstream text;
      text << "demo outputs in " << report.folder.string() << ":\n";
      nlohmann::json files = nlohmann::json::array();
      for (const core::DemoOutput& o : report.outputs) {
        text << "  " << o.path.filename().string() << "  " << o.description << '\n';
        files.push_back({{"path", o.path.string()}, {"description", o.description}});
      }
      text << "sample body: stature " << report.statureMm << " mm, " << report.nVertices << " vertices, " << report.nFaces
           << " triangles\n";
      if (report.scan.made) {
        std::ostringstream seconds, stature;
        seconds.precision(1), stature.precision(1);
        seconds << std::fixed << report.scan.seconds, stature << std::fixed << report.scan.statureMm;
        text << "its scan: " << report.scan.views << " turntable views reconstructed in " << seconds.str() << " s, stature " << stature.str() << " mm, "
             << report.scan.nFaces << " triangles\n";
      }
      output.result(text.str(), {{"folder", report.folder.string()},
                                 {"outputs", files},
                                 {"body", {{"stature_mm", report.statureMm},
                                           {"vertices", report.nVertices},
                                           {"faces", report.nFaces},
                                           {"surface_area_mm2", report.surfaceAreaMm2}}},
                                 {"scan", report.scan.made ? nlohmann::json{{"views", report.scan.views},
                                                                            {"faces", report.scan.nFaces},
                                                                            {"stature_mm", report.scan.statureMm},
                                                                            {"seconds", report.scan.seconds}}
                                                           : nlohmann::json()}});
      return 0;
    };
  });
}

}  // namespace sartor::cli
