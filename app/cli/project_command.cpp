// sartor-cli project: build and inspect a project file headless — new, add (a scan, a
// mannequin, a calibration, a capture), info, export (a body's measurements), recompute,
// and a customer's data (export, delete).
#include <iomanip>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "input_frame_options.hpp"
#include "sartor/core/customer_data.hpp"
#include "sartor/core/derivation.hpp"
#include "sartor/core/edits.hpp"
#include "sartor/core/measurement_report.hpp"
#include "sartor/core/project_file.hpp"
#include "sartor/core/pattern_operations.hpp"
#include "sartor/core/project_operations.hpp"
#include "sartor/core/recompute.hpp"
#include "sartor/core/turntable_calibration.hpp"
#include "sartor/core/workflow.hpp"
#include "sartor/geom/error.hpp"

namespace sartor::cli {
namespace {

namespace fs = std::filesystem;

// A project opened for a change: each change is a command, the file saved once at the end.
struct OpenProject {
  explicit OpenProject(const std::string& file) : path(file), project(core::loadProject(file)), undo(project) {}
  void apply(std::unique_ptr<core::Command> command) { undo.push(std::move(command)); }
  void save() {
    const core::SaveReport r = core::saveProject(project, path);
    project.purgeHistoryOnSave = false;
    if (r.historyPurged) std::cerr << "removed the backup " << core::backupPathOf(path) << ": it held deleted data\n";
    std::cerr << "saved " << path.string() << "\n";
  }
  fs::path path;
  core::Project project;
  core::UndoStack undo;
};

const core::ProjectObject& customerNamed(const core::Project& p, const std::string& name) {
  if (const core::ProjectObject* c = p.findByName(core::ObjectKind::Customer, name)) return *c;
  if (const core::ProjectObject* c = p.find(name); c && c->kind() == core::ObjectKind::Customer) return *c;
  throw InvalidInput("the project has no customer '" + name + "'");
}

// A body by name or id; the newest body where none is named.
const core::ProjectObject& bodyNamed(const core::Project& p, const std::string& name) {
  const auto bodies = p.ofKind(core::ObjectKind::Body);
  if (name.empty()) {
    if (bodies.empty()) throw InvalidInput("the project has no body");
    return *bodies.back();
  }
  for (const core::ProjectObject* b : bodies) {
    if (b->name == name || b->id == name) return *b;
  }
  throw InvalidInput("the project has no body '" + name + "'");
}

std::string stateOf(const core::ProjectObject& o) { return o.error ? "failed" : o.stale ? "stale" : "up to date"; }

nlohmann::json objectJson(const core::Project& p, const core::ProjectObject& o) {
  nlohmann::json j = {{"id", o.id},
                      {"kind", std::string(core::toString(o.kind()))},
                      {"name", o.name},
                      {"created", o.created},
                      {"state", stateOf(o)},
                      {"operation", o.provenance.operation},
                      {"sources", o.provenance.sources}};
  if (o.error) j["error"] = *o.error;
  if (const core::Body* b = o.as<core::Body>(); b && b->mesh) {
    j["body_kind"] = std::string(core::toString(b->kind));
    j["vertices"] = b->mesh->nVertices(), j["faces"] = b->mesh->nFaces();
    j["height_mm"] = geom::boundingBox(*b->mesh).sizes().y();
  }
  if (const core::Landmarks* l = o.as<core::Landmarks>()) j["landmarks"] = l->set.found.size(), j["moved"] = l->moved;
  if (const core::Measurements* m = o.as<core::Measurements>()) j["measurements"] = m->computed.values.size(), j["overrides"] = m->overrides.size();
  if (const core::Customer* c = o.as<core::Customer>()) j["consent"] = c->consent ? nlohmann::json{{"date", c->consent->date}, {"scope", c->consent->scope}} : nlohmann::json();
  if (const core::CaptureSession* s = o.as<core::CaptureSession>()) j["views"] = s->views, j["frames"] = s->frames;
  if (const core::ProjectObject* c = p.customerOf(o.id); c && c->id != o.id) j["customer"] = c->id;
  return j;
}

std::string infoText(const core::Project& p, const fs::path& file) {
  std::ostringstream text;
  text << file.string() << ": " << p.objects().size() << " objects\n";
  for (const core::ProjectObject& o : p.objects()) {
    text << "  " << std::left << std::setw(20) << o.id << std::setw(18) << std::string(core::labelOf(o.kind())) << o.name << "  [" << stateOf(o) << "]";
    if (!o.provenance.operation.empty()) {
      text << "  " << o.provenance.operation;
      if (!o.provenance.sources.empty()) {
        text << " of";
        for (const auto& s : o.provenance.sources) text << ' ' << s;
      }
    }
    if (const core::Body* b = o.as<core::Body>(); b && b->mesh) text << "  " << b->mesh->nFaces() << " triangles";
    if (const core::Measurements* m = o.as<core::Measurements>()) {
      text << "  " << m->computed.values.size() << " measured";
      if (!m->overrides.empty()) text << ", " << m->overrides.size() << " entered by hand";
    }
    if (o.error) text << "\n      failed: " << *o.error;
    text << '\n';
  }
  for (const core::ProjectObject* c : p.ofKind(core::ObjectKind::Customer)) {
    const core::Workflow w = core::captureWorkflow(p, c->id);
    text << "capture workflow of " << c->name << ":";
    for (const core::WorkflowStep& s : w.steps) text << "  " << s.name << " " << core::toString(s.state) << ";";
    text << '\n';
  }
  for (const core::ProjectObject* m : p.ofKind(core::ObjectKind::MeasurementSet)) {
    text << "design workflow from " << m->name << ":";
    for (const core::WorkflowStep& s : core::designWorkflow(p, m->id).steps) text << "  " << s.name << " " << core::toString(s.state) << ";";
    text << '\n';
  }
  return text.str();
}

void addNew(CLI::App& project, Action& action) {
  auto* command = project.add_subcommand("new", "Create an empty project file");
  auto file = std::make_shared<std::string>();
  auto force = std::make_shared<bool>(false);
  command->add_option("PROJECT", *file, "The project file to create (.sartor)")->required();
  command->add_flag("--force", *force, "Replace a file that is there (it is kept as the backup)");
  command->callback([&action, file, force] {
    action = [file, force] {
      if (fs::exists(*file) && !*force) throw FileError(*file + ": the file exists; nothing was written (--force replaces it)");
      core::saveProject(core::Project{}, *file);
      std::cerr << "created " << *file << '\n';
      return 0;
    };
  });
}

void addAdd(CLI::App& project, Action& action) {
  auto* command = project.add_subcommand("add", "Add a body (a scan or the mannequin), a calibration, a capture or a pattern to a project");
  struct Args {
    std::string file, scan, mannequin, calibration, capture, pattern, customer, consent, name, fromMeasurements, method = "tsdf";
    std::vector<std::string> groups;
    bool reconstruct = false;
    double edge = 0.0;
  };
  auto args = std::make_shared<Args>();
  command->add_option("PROJECT", args->file, "The project file")->required();
  auto* scan = command->add_option("--scan", args->scan, "A body mesh to import; its landmarks are found and it is measured");
  auto* mannequin = command->add_option("--mannequin", args->mannequin, "The standard mannequin of this sex (female, male)")
                        ->check(CLI::IsMember({"female", "male"}));
  auto* calibration = command->add_option("--calibration", args->calibration, "A camera's calibration file (as `calibrate` writes it) or a turntable's (`calibrate turntable`)");
  auto* capture = command->add_option("--capture", args->capture, "A capture session folder (as `scan record` writes it); needs --customer");
  auto* pattern = command->add_option("--pattern", args->pattern,
                                      "A block drafted from a body's measurements (bodice, sleeve, skirt, trousers; with --from-measurements), "
                                      "or a pattern file (.json, .dxf)");
  scan->excludes(mannequin, calibration, capture, pattern);
  mannequin->excludes(calibration, capture, pattern);
  calibration->excludes(capture, pattern);
  capture->excludes(pattern);
  command->add_option("--customer", args->customer, "The customer the body or capture is of (made when new)");
  command->add_option("--consent", args->consent, "Record the customer's consent, with its scope (dated today)");
  command->add_option("--name", args->name, "The new object's name");
  command->add_option("--from-measurements", args->fromMeasurements,
                      "--mannequin: fit it to this body's measurements; --pattern: draft the block from them (a body's name or id)");
  command->add_option("--edge", args->edge, "--mannequin: longest edge of its mesh (mm)")->check(CLI::NonNegativeNumber);
  command->add_flag("--reconstruct", args->reconstruct, "--capture: reconstruct it too (body, landmarks, measurements)");
  command->add_option("--method", args->method, "--reconstruct: tsdf or poisson")->check(CLI::IsMember({"tsdf", "poisson"}));
  command->add_option("--group", args->groups, "--scan: OBJ group to read (repeat for several)");
  auto frame = addInputFrameOptions(*command);
  command->callback([&action, args, frame] {
    if (args->scan.empty() && args->mannequin.empty() && args->calibration.empty() && args->capture.empty() && args->pattern.empty()) {
      throw CLI::ValidationError("project add", "give what to add: --scan, --mannequin, --calibration, --capture or --pattern");
    }
    if (!args->capture.empty() && args->customer.empty()) throw CLI::ValidationError("--capture", "a capture is a customer's: give --customer");
    geom::MeshReadOptions read;
    read.frame = frame->resolve();
    read.groups = args->groups;
    action = [args, read] {
      OpenProject open(args->file);
      core::Project& p = open.project;
      std::optional<std::string> customer;
      if (!args->customer.empty()) {
        if (!p.findByName(core::ObjectKind::Customer, args->customer) && !p.find(args->customer)) {
          open.apply(core::addCustomer(p, args->customer));
          std::cerr << "new customer " << args->customer << '\n';
        }
        customer = customerNamed(p, args->customer).id;
        if (!args->consent.empty()) open.apply(core::setConsent(p, *customer, core::Consent{core::nowIso8601().substr(0, 10), args->consent}));
      }
      if (!args->scan.empty()) {
        std::vector<std::string> warnings;
        open.apply(core::importBody(p, args->scan, {args->name, customer, read}, &warnings, Output::progress()));
        for (const auto& w : warnings) Output::warning(args->scan + ": " + w);
      } else if (!args->mannequin.empty()) {
        core::MannequinOptions options;
        options.sex = args->mannequin == "male" ? geom::Sex::Male : geom::Sex::Female;
        options.edgeMm = args->edge;
        options.name = args->name;
        if (!args->fromMeasurements.empty()) {
          const core::ProjectObject& body = bodyNamed(p, args->fromMeasurements);
          const core::ProjectObject* set = core::resultsOf(p, body.id).measurements;
          if (!set) throw InvalidInput("the body '" + body.name + "' has no measurements");
          options.measurements = set->id;
        }
        open.apply(core::addMannequin(p, options, Output::progress()));
      } else if (!args->pattern.empty()) {
        if (const auto block = geom::pattern::parseBlock(args->pattern)) {
          // A block drafted from a body's measurements, linked to them.
          if (args->fromMeasurements.empty()) throw InvalidInput("--pattern " + args->pattern + ": give the body to draft it from (--from-measurements)");
          const core::ProjectObject& body = bodyNamed(p, args->fromMeasurements);
          const core::ProjectObject* set = core::resultsOf(p, body.id).measurements;
          if (!set) throw InvalidInput("the body '" + body.name + "' has no measurements");
          open.apply(core::draftPattern(p, set->id, *block, {}, args->name));
        } else {
          open.apply(core::importPattern(p, args->pattern, args->name));
        }
      } else if (!args->calibration.empty()) {
        open.apply(core::isTurntableCalibrationFile(args->calibration) ? core::addTurntableCalibration(p, args->calibration, args->name)
                                                                        : core::addCalibration(p, args->calibration, args->name));
      } else {
        const auto calibrations = p.ofKind(core::ObjectKind::Calibration);
        const std::optional<std::string> calibration = calibrations.empty() ? std::nullopt : std::optional(calibrations.back()->id);
        open.apply(core::addCapture(p, args->capture, *customer, calibration, args->name));
        if (args->reconstruct) {
          open.apply(core::reconstructCapture(p, p.objects().back().id, {{"method", args->method}}, Output::progress()));
        }
      }
      open.save();
      const core::ProjectObject& last = p.objects().back();
      if (const core::Measurements* m = last.as<core::Measurements>()) {
        std::cerr << last.name << ": " << m->computed.values.size() << " measurements, " << m->computed.notMeasured.size() << " not taken\n";
      }
      return 0;
    };
  });
}

void addInfo(CLI::App& project, const Output& output, Action& action) {
  auto* command = project.add_subcommand("info", "List a project's objects, their state and provenance, and each customer's workflow");
  auto file = std::make_shared<std::string>();
  command->add_option("PROJECT", *file, "The project file")->required();
  command->callback([&output, &action, file] {
    action = [&output, file] {
      const core::Project p = core::loadProject(*file);
      nlohmann::json objects = nlohmann::json::array();
      for (const core::ProjectObject& o : p.objects()) objects.push_back(objectJson(p, o));
      nlohmann::json workflows = nlohmann::json::object();
      for (const core::ProjectObject* c : p.ofKind(core::ObjectKind::Customer)) {
        nlohmann::json steps = nlohmann::json::array();
        for (const core::WorkflowStep& s : core::captureWorkflow(p, c->id).steps) {
          steps.push_back({{"step", s.name}, {"state", std::string(core::toString(s.state))}, {"objects", s.objects}, {"detail", s.detail}});
        }
        workflows[c->id] = {{"capture", steps}};
      }
      for (const core::ProjectObject* m : p.ofKind(core::ObjectKind::MeasurementSet)) {
        nlohmann::json steps = nlohmann::json::array();
        for (const core::WorkflowStep& s : core::designWorkflow(p, m->id).steps) {
          steps.push_back({{"step", s.name}, {"state", std::string(core::toString(s.state))}, {"objects", s.objects}, {"detail", s.detail}});
        }
        workflows[m->id] = {{"design", steps}};
      }
      output.result(infoText(p, *file), {{"file", *file}, {"objects", objects}, {"workflows", workflows}, {"stale", core::recomputeOrder(p)}});
      return 0;
    };
  });
}

void addExport(CLI::App& project, Action& action) {
  auto* command = project.add_subcommand("export", "Write a body's measurements (manual overrides included) as JSON, CSV or a Seamly2D .vit");
  struct Args {
    std::string file, body, output;
  };
  auto args = std::make_shared<Args>();
  command->add_option("PROJECT", args->file, "The project file")->required();
  command->add_option("--body", args->body, "The body (its name or id); default: the newest");
  command->add_option("-o,--output", args->output, "OUT.json, OUT.csv or OUT.vit")->required();
  command->callback([&action, args] {
    const std::string ext = fs::path(args->output).extension().string();
    if (ext != ".json" && ext != ".csv" && ext != ".vit") throw CLI::ValidationError("-o", "write .json, .csv or .vit, not '" + ext + "'");
    action = [args, ext] {
      const core::Project p = core::loadProject(args->file);
      const core::ProjectObject& body = bodyNamed(p, args->body);
      const core::ProjectObject* set = core::resultsOf(p, body.id).measurements;
      if (!set) throw InvalidInput("the body '" + body.name + "' has no measurements");
      if (set->stale) Output::warning(set->name + " is stale: a source changed since it was measured (project recompute)");
      core::writeMeasurementReport(p, set->id, args->output, body.name + ", from the Sartor project " + fs::path(args->file).filename().string());
      std::cerr << "wrote " << args->output << " (" << body.name << ")\n";
      return 0;
    };
  });
}

void addRecompute(CLI::App& project, Action& action) {
  auto* command = project.add_subcommand("recompute", "Derive every stale object again from its sources, in order, and save");
  auto file = std::make_shared<std::string>();
  command->add_option("PROJECT", *file, "The project file")->required();
  command->callback([&action, file] {
    action = [file] {
      OpenProject open(*file);
      core::RecomputeReport report;
      open.apply(core::recompute(open.project, &report, Output::progress()));
      for (const auto& id : report.recomputed) std::cerr << "recomputed " << id << '\n';
      for (const auto& [id, why] : report.failed) Output::warning(id + " failed: " + why);
      for (const auto& id : report.skipped) Output::warning(id + " left stale: a source of it failed");
      open.save();
      return report.failed.empty() ? 0 : 1;
    };
  });
}

void addCustomerCommands(CLI::App& project, Action& action) {
  auto* exportData = project.add_subcommand("customer-data", "Write everything the project holds of a customer into one new folder");
  struct Args {
    std::string file, customer, output;
  };
  auto a = std::make_shared<Args>();
  exportData->add_option("PROJECT", a->file, "The project file")->required();
  exportData->add_option("--customer", a->customer, "The customer (name or id)")->required();
  exportData->add_option("-o,--output", a->output, "The folder to create")->required();
  exportData->callback([&action, a] {
    action = [a] {
      const core::Project p = core::loadProject(a->file);
      const auto written = core::exportCustomerData(p, customerNamed(p, a->customer).id, a->output);
      std::cerr << "wrote " << written.size() << " files into " << a->output << '\n';
      return 0;
    };
  });
  auto* remove = project.add_subcommand("delete-customer", "Delete a customer and all their data from the project and its backup");
  auto d = std::make_shared<Args>();
  remove->add_option("PROJECT", d->file, "The project file")->required();
  remove->add_option("--customer", d->customer, "The customer (name or id)")->required();
  remove->callback([&action, d] {
    action = [d] {
      OpenProject open(d->file);
      const std::string id = customerNamed(open.project, d->customer).id;
      const size_t n = core::objectsOfCustomer(open.project, id).size();
      open.apply(core::deleteCustomer(open.project, id));
      open.save();
      std::cerr << "deleted " << d->customer << " and " << n - 1 << " objects of theirs\n";
      return 0;
    };
  });
}

}  // namespace

void addProjectCommand(CLI::App& app, const Output& output, Action& action) {
  auto* project = app.add_subcommand("project", "Build and inspect a project file (.sartor) headless");
  project->require_subcommand(1);
  addNew(*project, action);
  addAdd(*project, action);
  addInfo(*project, output, action);
  addExport(*project, action);
  addRecompute(*project, action);
  addCustomerCommands(*project, action);
}

}  // namespace sartor::cli
