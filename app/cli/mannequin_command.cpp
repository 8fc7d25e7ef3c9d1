// sartor-cli mannequin: the standard mannequin, deformed to a measurement file when one is
// given, written as a mesh; prints what was asked next to what the body measures.
#include <iomanip>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "sartor/core/measurement_request.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/mannequin_fit.hpp"
#include "sartor/geom/mesh_io.hpp"

namespace sartor::cli {

void addMannequinCommand(CLI::App& app, const Output& output, Action& action) {
  auto* command = app.add_subcommand("mannequin", "Write the standard mannequin, deformed to a set of body measurements");
  struct Args {
    std::string sex = "female";
    std::string measurements;
    double edge = 0.0;
    std::string output;
  };
  auto args = std::make_shared<Args>();
  command->add_option("--sex", args->sex, "female or male")->check(CLI::IsMember({"female", "male"}))->capture_default_str();
  command->add_option("--measurements", args->measurements,
                      "Measurements to fit (mm): JSON as `measure --format json` prints, or a Seamly2D .vit; the others follow "
                      "from the survey table");
  command->add_option("--edge", args->edge, "Longest edge of the body's mesh (mm); default: as fine as the surface needs")
      ->check(CLI::NonNegativeNumber);
  command->add_option("-o,--output", args->output, "The body mesh to write: .ply, .obj, .off, .stl, .glb or .gltf")->required();
  command->callback([&output, &action, args] {
    action = [&output, args] {
      const geom::Sex sex = args->sex == "male" ? geom::Sex::Male : geom::Sex::Female;
      std::map<std::string, double> request;
      if (!args->measurements.empty()) {
        core::MeasurementRequest read = core::readMeasurementRequest(args->measurements);
        for (const auto& w : read.warnings) Output::warning(args->measurements + ": " + w);
        request = std::move(read.values);
      }
      geom::MannequinFitOptions options;
      options.maxEdgeLength = args->edge;
      const geom::MannequinFit fit = geom::fitMannequin(sex, request, options, Output::progress());
      geom::writeMesh(args->output, fit.mesh);
      std::cerr << "wrote " << args->output << " (" << fit.mesh.nFaces() << " triangles)\n";

      std::ostringstream text;
      text << std::fixed << std::setprecision(1) << args->sex << " mannequin, " << fit.builds << (fit.builds == 1 ? " build" : " builds")
           << (request.empty() ? "" : fit.converged ? ", every fitted measurement within tolerance" : ", NOT every fitted measurement within tolerance")
           << "\n  " << std::left << std::setw(26) << "key" << std::right << std::setw(10) << "requested" << std::setw(10) << "achieved"
           << std::setw(9) << "diff" << '\n';
      nlohmann::json measurements = nlohmann::json::object();
      for (const geom::MeasurementDefinition& d : geom::bodyMeasurementKeys()) {
        const auto it = fit.measurements.find(std::string(d.key));
        if (it == fit.measurements.end()) continue;
        const geom::FittedMeasurement& m = it->second;
        nlohmann::json entry = nlohmann::json::object();
        text << "  " << std::left << std::setw(26) << d.key << std::right;
        text << std::setw(10) << (m.requestedMm ? (std::ostringstream() << std::fixed << std::setprecision(1) << *m.requestedMm).str() : "-");
        text << std::setw(10) << (m.achievedMm ? (std::ostringstream() << std::fixed << std::setprecision(1) << *m.achievedMm).str() : "-");
        if (m.requestedMm && m.achievedMm) text << std::showpos << std::setw(9) << *m.achievedMm - *m.requestedMm << std::noshowpos;
        if (!m.notMeasured.empty()) text << "  (not measured on the mannequin: " << m.notMeasured << ")";
        else if (!m.unreachable.empty()) text << "  (out of the mannequin's reach: " << m.unreachable << ")";
        else if (m.requestedMm && !m.steered) text << "  (not fitted: follows from the others)";
        text << '\n';
        if (m.requestedMm) entry["requested_mm"] = *m.requestedMm;
        if (m.achievedMm) entry["value_mm"] = *m.achievedMm;
        entry["fitted"] = m.steered;
        if (!m.notMeasured.empty()) entry["not_measured"] = m.notMeasured;
        if (!m.unreachable.empty()) entry["unreachable"] = m.unreachable;
        measurements[std::string(d.key)] = entry;
      }
      output.result(text.str(), {{"units", "mm"},
                                 {"sex", args->sex},
                                 {"output", args->output},
                                 {"builds", fit.builds},
                                 {"converged", fit.converged},
                                 {"stopped", fit.stopped.empty() ? nlohmann::json() : nlohmann::json(fit.stopped)},
                                 {"triangles", fit.mesh.nFaces()},
                                 {"measurements", measurements}});
      if (!fit.stopped.empty()) Output::warning("the fit stopped early, at " + fit.stopped);
      if (!request.empty() && !fit.converged) Output::warning("some fitted measurements are outside their tolerance (2 mm girths, 3 mm lengths): see the table");
      for (const auto& [key, m] : fit.measurements) {
        if (!m.notMeasured.empty()) Output::warning(key + " was not fitted: the standard mannequin does not give it (" + m.notMeasured + ")");
        if (!m.unreachable.empty()) Output::warning(key + " is out of the mannequin's reach: " + m.unreachable);
      }
      return 0;
    };
  });
}

}  // namespace sartor::cli
