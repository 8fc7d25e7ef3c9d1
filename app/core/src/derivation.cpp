#include "sartor/core/derivation.hpp"


#include "file_bytes.hpp"
#include "sartor/core/pattern_operations.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/mannequin_fit.hpp"
#include "sartor/scan/reconstruction.hpp"

namespace sartor::core {
namespace {

namespace fs = std::filesystem;

const ProjectObject& source(const Project& project, const ProjectObject& object, size_t i, ObjectKind kind) {
  const auto& sources = object.provenance.sources;
  if (i >= sources.size()) {
    throw InvalidInput(object.id + ": its operation '" + object.provenance.operation + "' needs " + std::to_string(i + 1) + " sources, it has " +
                       std::to_string(sources.size()));
  }
  const ProjectObject* s = project.find(sources[i]);
  if (!s) throw InvalidInput(object.id + ": its source '" + sources[i] + "' is no longer in the project");
  if (s->kind() != kind) throw InvalidInput(object.id + ": its source '" + s->id + "' is a " + std::string(toString(s->kind())) + ", not a " + std::string(toString(kind)));
  return *s;
}

// A capture's files written out as the session folder reconstruction reads, removed after.
class SessionFolder {
 public:
  explicit SessionFolder(const CaptureSession& capture) : folder_("session") {
    for (const auto& [path, bytes] : capture.files) writeFileBytes(folder_.path() / path, *bytes);
  }
  [[nodiscard]] const fs::path& folder() const { return folder_.path(); }

 private:
  TemporaryPath folder_;
};

Body reconstructed(const Project& project, const ProjectObject& object, const geom::Progress& progress) {
  const ProjectObject& capture = source(project, object, 0, ObjectKind::CaptureSession);
  const SessionFolder folder(*capture.as<CaptureSession>());
  const nlohmann::json& p = object.provenance.parameters;
  scan::ReconstructionOptions options;
  options.voxel = p.value("voxel_mm", options.voxel);
  options.edge = p.value("edge_mm", options.edge);
  if (p.value("method", "tsdf") == "poisson") options.method = scan::SurfaceMethod::Poisson;
  scan::Reconstruction r = scan::reconstruct(scan::readSession(folder.folder()), options, progress);
  return Body{BodyKind::Reconstruction, std::make_shared<const geom::TriangleMesh>(std::move(r.mesh))};
}

Body mannequin(const Project& project, const ProjectObject& object, DerivationCache& cache, const geom::Progress& progress) {
  const nlohmann::json& p = object.provenance.parameters;
  const geom::Sex sex = p.value("sex", "female") == "male" ? geom::Sex::Male : geom::Sex::Female;
  std::map<std::string, double> request;
  if (!object.provenance.sources.empty()) {
    const Measurements& m = *source(project, object, 0, ObjectKind::MeasurementSet).as<Measurements>();
    for (const std::string& key : geom::steeredMeasurementKeys()) {
      if (const auto v = m.valueMm(key)) request[key] = *v;
    }
  }
  geom::MannequinFitOptions options;
  options.maxEdgeLength = p.value("edge_mm", 0.0);
  geom::MannequinFit fit = geom::fitMannequin(sex, request, options, progress);
  auto mesh = std::make_shared<const geom::TriangleMesh>(std::move(fit.mesh));
  cache.put(mesh, std::move(fit.measurement));  // the fit measured the body it built: its landmarks and measurements need no second run
  return Body{BodyKind::Mannequin, std::move(mesh)};
}

}  // namespace

BodyResults resultsOf(const Project& project, std::string_view id) {
  const ProjectObject* o = project.find(id);
  if (!o) return {};
  if (o->kind() == ObjectKind::MeasurementSet) {
    const auto& s = o->provenance.sources;
    return {s.size() > 1 ? project.find(s[1]) : nullptr, o};
  }
  if (o->kind() == ObjectKind::LandmarkSet) return {o, project.newestDerivedFrom(ObjectKind::MeasurementSet, o->id)};
  if (o->kind() != ObjectKind::Body) return {};
  const ProjectObject* landmarks = project.newestDerivedFrom(ObjectKind::LandmarkSet, o->id);
  return {landmarks, landmarks ? project.newestDerivedFrom(ObjectKind::MeasurementSet, landmarks->id) : nullptr};
}

const Body& bodyOf(const ProjectObject& object) {
  const Body* b = object.as<Body>();
  if (!b) throw InvalidInput("'" + object.id + "' is a " + std::string(toString(object.kind())) + ", not a body");
  if (!b->mesh) throw InvalidInput("the body '" + object.id + "' has no mesh");
  return *b;
}

const geom::BodyMeasurement& DerivationCache::measurementOf(const ProjectObject& body, const geom::Progress& progress) {
  const Body& b = bodyOf(body);
  if (const auto it = measured_.find(b.mesh.get()); it != measured_.end()) return it->second.measurement;
  put(b.mesh, geom::measureBody(*b.mesh, {}, progress));
  return measured_.at(b.mesh.get()).measurement;
}

const geom::MeasuredBody& DerivationCache::measuredBodyOf(const ProjectObject& body, const geom::Progress& progress) {
  const Body& b = bodyOf(body);
  Kept& k = kept_[b.mesh.get()];
  if (!k.body) {
    k.body = std::make_unique<geom::MeasuredBody>(*b.mesh, geom::BodyMeasurementOptions{}, progress);
    k.mesh = b.mesh;
    if (!measured_.count(b.mesh.get())) put(b.mesh, k.body->found());
  }
  return *k.body;
}

void DerivationCache::put(std::shared_ptr<const geom::TriangleMesh> mesh, geom::BodyMeasurement measurement) {
  const geom::TriangleMesh* key = mesh.get();
  measured_[key] = Measured{std::move(mesh), std::move(measurement)};
}

ObjectData derive(const Project& project, const ProjectObject& object, DerivationCache& cache, const geom::Progress& progress) {
  const std::string& op = object.provenance.operation;
  if (op == operation::kFindLandmarks) {
    const ProjectObject& body = source(project, object, 0, ObjectKind::Body);
    const geom::BodyMeasurement& m = cache.measurementOf(body, progress);
    Landmarks now{m.landmarks, {}};
    if (const Landmarks* was = object.as<Landmarks>(); was && !was->moved.empty()) {
      for (const std::string& name : was->moved) {
        if (const geom::Landmark* l = was->set.find(name)) now.set.found[name] = *l, now.set.missing.erase(name), now.moved.insert(name);
      }
      // Those that measuring places (the underbust level below the bust points) follow the moved ones.
      now.set = cache.measuredBodyOf(body, progress).remeasured(now.set).landmarks;
    }
    return now;
  }
  if (op == operation::kMeasure) {
    const Landmarks& landmarks = *source(project, object, 1, ObjectKind::LandmarkSet).as<Landmarks>();
    const ProjectObject& body = source(project, object, 0, ObjectKind::Body);
    // Landmarks moved by hand: every measurement taken again with them where they were put.
    Measurements now{landmarks.moved.empty() ? cache.measurementOf(body, progress).measurements
                                             : cache.measuredBodyOf(body, progress).remeasured(landmarks.set).measurements,
                     {}};
    if (const Measurements* was = object.as<Measurements>()) now.overrides = was->overrides;
    return now;
  }
  if (op == operation::kDraft) {
    const Measurements& m = *source(project, object, 0, ObjectKind::MeasurementSet).as<Measurements>();
    const nlohmann::json& p = object.provenance.parameters;
    // Drafted again, and what was moved by hand moved again.
    geom::pattern::Pattern drafted = geom::pattern::draftBlock(blockOf(p), m.withOverrides(), draftingOptionsOf(p));
    return Pattern{std::make_shared<const geom::pattern::Pattern>(withEdits(std::move(drafted), p.value("edits", nlohmann::json::array())))};
  }
  if (op == operation::kReconstruct) return reconstructed(project, object, progress);
  if (op == operation::kMannequin) return mannequin(project, object, cache, progress);
  throw InvalidInput(object.id + ": '" + (op.empty() ? std::string("made by hand") : op) + "' is not an operation that can be run again");
}

ProjectObject landmarksObject(Project& project, const ProjectObject& body, const geom::BodyMeasurement& measured) {
  ProjectObject o;
  o.id = project.newId(ObjectKind::LandmarkSet);
  o.name = "Landmarks of " + body.name;
  o.created = nowIso8601();
  o.provenance = {operation::kFindLandmarks, {body.id}, nlohmann::json::object()};
  o.data = Landmarks{measured.landmarks, {}};
  return o;
}

ProjectObject measurementsObject(Project& project, const ProjectObject& body, const ProjectObject& landmarks,
                                 const geom::BodyMeasurement& measured) {
  ProjectObject o;
  o.id = project.newId(ObjectKind::MeasurementSet);
  o.name = "Measurements of " + body.name;
  o.created = nowIso8601();
  o.provenance = {operation::kMeasure, {body.id, landmarks.id}, nlohmann::json::object()};
  o.data = Measurements{measured.measurements, {}};
  return o;
}

}  // namespace sartor::core
