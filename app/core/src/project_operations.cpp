#include "sartor/core/project_operations.hpp"

#include <fstream>
#include <sstream>

#include "file_bytes.hpp"
#include "sartor/core/derivation.hpp"
#include "sartor/geom/body_measurement.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/mannequin_fit.hpp"
#include "sartor/scan/calibration_file.hpp"
#include "sartor/scan/capture_session.hpp"

namespace sartor::core {
namespace {

namespace fs = std::filesystem;

const ProjectObject& expect(const Project& project, const std::string& id, ObjectKind kind) {
  const ProjectObject& o = project.at(id);
  if (o.kind() != kind) throw InvalidInput("'" + id + "' is a " + std::string(toString(o.kind())) + ", not a " + std::string(toString(kind)));
  return o;
}

// The body with its landmarks and measurements, added to `p`.
void addMeasuredBody(Project& p, ProjectObject body, const geom::BodyMeasurement& measured) {
  body.id = p.newId(ObjectKind::Body);
  body.created = nowIso8601();
  ProjectObject landmarks = landmarksObject(p, body, measured);
  ProjectObject measurements = measurementsObject(p, body, landmarks, measured);
  p.insert(std::move(body));
  p.insert(std::move(landmarks));
  p.insert(std::move(measurements));
}

std::string sexName(geom::Sex sex) { return sex == geom::Sex::Male ? "male" : "female"; }

}  // namespace

std::unique_ptr<Command> importBody(const Project& project, const fs::path& file, const BodyImportOptions& options,
                                    std::vector<std::string>* warnings, const geom::Progress& progress) {
  if (options.customer) expect(project, *options.customer, ObjectKind::Customer);
  progress.report(0.0, "reading the body");
  geom::MeshFile read = geom::readMesh(file, options.read);
  if (warnings) warnings->insert(warnings->end(), read.warnings.begin(), read.warnings.end());
  const geom::BodyMeasurement measured = geom::measureBody(read.mesh, {}, progress.subRange(0.3, 1.0));
  ProjectObject body;
  body.name = options.name.empty() ? file.stem().string() : options.name;
  const geom::InputFrame& f = options.read.frame;
  body.provenance = {operation::kImport,
                     options.customer ? std::vector<std::string>{*options.customer} : std::vector<std::string>{},
                     {{"file", fs::absolute(file).string()}, {"units_mm", geom::millimetresPer(f.units)}, {"up", std::string(geom::toString(f.up))}}};
  body.data = Body{BodyKind::Scan, std::make_shared<const geom::TriangleMesh>(std::move(read.mesh))};
  return ObjectsEdit::make("Import body " + body.name, project, [&](Project& p) { addMeasuredBody(p, body, measured); });
}

std::unique_ptr<Command> addMannequin(const Project& project, const MannequinOptions& options, const geom::Progress& progress) {
  ProjectObject body;
  body.provenance = {operation::kMannequin, {}, {{"sex", sexName(options.sex)}, {"edge_mm", options.edgeMm}}};
  std::string of;
  if (options.measurements) {
    const ProjectObject& set = expect(project, *options.measurements, ObjectKind::MeasurementSet);
    body.provenance.sources.push_back(set.id);
    if (const ProjectObject* c = project.customerOf(set.id)) of = " of " + c->name;
  }
  body.name = options.name.empty() ? "Mannequin" + of : options.name;
  DerivationCache cache;
  body.data = derive(project, body, cache, progress);
  const geom::BodyMeasurement& measured = cache.measurementOf(body, {});  // the fit's own
  return ObjectsEdit::make("Add " + body.name, project, [&](Project& p) { addMeasuredBody(p, body, measured); });
}

std::unique_ptr<Command> addCalibration(const Project& project, const fs::path& file, const std::string& name) {
  const scan::CameraCalibration calibration = scan::loadCalibration(file);  // checks it is one
  ProjectObject o;
  o.name = name.empty() ? file.stem().string() : name;
  o.created = nowIso8601();
  o.provenance = {"calibrate", {}, {{"file", fs::absolute(file).string()}}};
  o.data = Calibration{!calibration.sensorName.empty() ? calibration.sensorName : !calibration.sensorUri.empty() ? calibration.sensorUri : "depth camera", calibration.rms,
                       {{"calibration.json", fileBytes(file)}}};
  return ObjectsEdit::make("Add calibration " + o.name, project, [&](Project& p) {
    o.id = p.newId(ObjectKind::Calibration);
    p.insert(o);
  });
}

std::unique_ptr<Command> addCapture(const Project& project, const fs::path& folder, const std::string& customer,
                                    const std::optional<std::string>& calibration, const std::string& name) {
  const ProjectObject& c = expect(project, customer, ObjectKind::Customer);
  if (!c.as<Customer>()->consent) throw InvalidInput(c.name + ": no consent is recorded; record it before capturing");
  if (calibration) expect(project, *calibration, ObjectKind::Calibration);
  const scan::CaptureSession session = scan::readSession(folder);  // checks it is one, and that its frames are there
  ProjectObject o;
  o.name = name.empty() ? "Capture of " + c.name : name;
  o.created = nowIso8601();
  o.provenance = {"capture", {customer}, {{"folder", fs::absolute(folder).string()}, {"sensor_uri", session.sensor.uri}}};
  if (calibration) o.provenance.sources.push_back(*calibration);
  CaptureSession data{session.sensor.name, static_cast<int>(session.views.size()), static_cast<int>(session.nFrames()), {}};
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    if (entry.is_regular_file()) data.files[fs::relative(entry.path(), folder).generic_string()] = fileBytes(entry.path());
  }
  o.data = std::move(data);
  return ObjectsEdit::make("Add " + o.name, project, [&](Project& p) {
    o.id = p.newId(ObjectKind::CaptureSession);
    p.insert(o);
  });
}

std::unique_ptr<Command> reconstructCapture(const Project& project, const std::string& capture, const nlohmann::json& parameters,
                                            const geom::Progress& progress) {
  const ProjectObject& c = expect(project, capture, ObjectKind::CaptureSession);
  ProjectObject body;
  body.name = "Body of " + c.name;
  body.provenance = {operation::kReconstruct, {c.id}, parameters};
  DerivationCache cache;
  body.data = derive(project, body, cache, progress.subRange(0.0, 0.85));
  const geom::BodyMeasurement measured = geom::measureBody(*bodyOf(body).mesh, {}, progress.subRange(0.85, 1.0));
  return ObjectsEdit::make("Reconstruct " + c.name, project, [&](Project& p) { addMeasuredBody(p, body, measured); });
}

}  // namespace sartor::core
