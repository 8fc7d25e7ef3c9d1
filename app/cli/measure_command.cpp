#include <fstream>
#include <iostream>
#include <iomanip>
#include <sstream>

#include "commands.hpp"
#include "sartor/core/measurement_report.hpp"
#include "input_frame_options.hpp"
#include "sartor/geom/body_measurement.hpp"
#include "sartor/geom/atomic_file.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/mesh_io.hpp"
#include "sartor/geom/seamly_measurements.hpp"

namespace sartor::cli {
namespace {

std::string toText(const geom::BodyMeasurement& body) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(1) << "measurements (mm):\n";
  for (const geom::MeasurementDefinition& d : geom::bodyMeasurementKeys()) {
    const std::string key(d.key);
    if (const auto it = body.measurements.values.find(key); it != body.measurements.values.end()) {
      text << "  " << std::left << std::setw(26) << key << std::right << std::setw(8) << it->second.valueMm << "  "
           << geom::toString(it->second.method) << '\n';
    }
  }
  text << "landmarks (mm):\n";
  for (const auto& [name, l] : body.landmarks.found) {
    text << "  " << std::left << std::setw(22) << name << std::right << " (" << l.position.x() << ", " << l.position.y() << ", "
         << l.position.z() << ")  confidence " << std::setprecision(2) << l.confidence << std::setprecision(1)
         << (l.note.empty() ? "" : "  (" + l.note + ")") << '\n';
  }
  text << body.measurements.notMeasured.size() << " measurements not taken and " << body.landmarks.missing.size()
       << " landmarks not found: --format json lists why\n";
  return text.str();
}

}  // namespace

void addMeasureCommand(CLI::App& app, const Output& output, Action& action) {
  auto* measure = app.add_subcommand("measure", "Find a body's landmarks and take its ISO 8559-1 measurements");
  struct Args {
    std::string file;
    std::string output;
    std::vector<std::string> groups;
    std::string format;
  };
  auto args = std::make_shared<Args>();
  measure->add_option("MESH", args->file, "The body mesh, standing, A-pose or arms slightly apart")->required();
  measure->add_option("-o,--output", args->output, "Write the result to this file instead of stdout");
  measure->add_option("--group", args->groups, "OBJ group to read (repeat for several)");
  measure->add_option("--format", args->format, "text, json, csv or vit (a Seamly2D individual measurements file; needs -o)")
      ->check(CLI::IsMember({"text", "json", "csv", "vit"}));
  auto frame = addInputFrameOptions(*measure);
  measure->callback([&output, &action, args, frame] {
    if (args->format == "vit" && args->output.empty()) throw CLI::ValidationError("--format vit", "writes a file: give it with -o FILE.vit");
    geom::MeshReadOptions options;
    options.frame = frame->resolve();
    options.groups = args->groups;
    action = [&output, args, options] {
      const geom::TriangleMesh mesh = readBodyMesh(args->file, options);
      const geom::BodyMeasurement body = geom::measureBody(mesh, {}, Output::progress());
      const std::string format = !args->format.empty() ? args->format : (output.format == Format::Json ? "json" : "text");
      if (format == "vit") {
        geom::VitWriteOptions vit;
        vit.notes = "measured by Sartor from " + args->file;
        geom::writeVit(args->output, body.measurements, vit);
        std::cerr << "wrote " << args->output << '\n';
        return 0;
      }
      const core::Measurements taken{body.measurements, {}};
      const std::string result = format == "json"  ? core::measurementReportJson(body.landmarks, taken).dump(2) + "\n"
                                 : format == "csv" ? core::measurementReportCsv(taken, false)
                                                   : toText(body);
      if (args->output.empty()) {
        std::cout << result;
      } else {
        geom::writeFileAtomically(args->output, [&](const std::filesystem::path& temporary) {
          std::ofstream out(temporary);
          out << result;
          if (!out.flush()) throw FileError(args->output + ": writing failed");
        });
        std::cerr << "wrote " << args->output << '\n';
      }
      return 0;
    };
  });
}

}  // namespace sartor::cli
