#include "sartor/core/edits.hpp"

#include "sartor/geom/error.hpp"
#include "sartor/geom/body_measurement.hpp"

namespace sartor::core {
namespace {

const ProjectObject& expect(const Project& project, const std::string& id, ObjectKind kind) {
  const ProjectObject& o = project.at(id);
  if (o.kind() != kind) {
    throw InvalidInput("'" + id + "' is a " + std::string(toString(o.kind())) + ", not a " + std::string(toString(kind)));
  }
  return o;
}

}  // namespace

std::unique_ptr<Command> addObjects(const Project& project, std::vector<ProjectObject> objects, std::string text) {
  return ObjectsEdit::make(std::move(text), project, [&](Project& p) {
    for (ProjectObject& o : objects) {
      for (const std::string& s : o.provenance.sources) {
        if (!p.find(s)) throw InvalidInput("'" + o.id + "' is derived from '" + s + "', which the project does not have");
      }
      p.insert(std::move(o));
    }
  });
}

std::unique_ptr<Command> addCustomer(const Project& project, const std::string& name, std::optional<Consent> consent) {
  if (name.empty()) throw InvalidInput("a customer needs a name");
  return ObjectsEdit::make("Add customer " + name, project, [&](Project& p) {
    ProjectObject o;
    o.id = p.newId(ObjectKind::Customer);
    o.name = name;
    o.created = nowIso8601();
    o.data = Customer{std::move(consent), {}};
    p.insert(std::move(o));
  });
}

std::unique_ptr<Command> renameObject(const Project& project, const std::string& id, const std::string& name) {
  const ProjectObject& was = project.at(id);
  if (name.empty()) throw InvalidInput("'" + id + "' needs a name");
  return ObjectsEdit::make("Rename " + std::string(labelOf(was.kind())) + " " + was.name, project, [&](Project& p) {
    ProjectObject o = p.at(id);
    o.name = name;
    p.replace(std::move(o));
  });
}

std::unique_ptr<Command> setConsent(const Project& project, const std::string& customer, std::optional<Consent> consent) {
  const ProjectObject& c = expect(project, customer, ObjectKind::Customer);
  return ObjectsEdit::make((consent ? "Record consent of " : "Withdraw consent of ") + c.name, project, [&](Project& p) {
    ProjectObject o = p.at(customer);
    o.as<Customer>()->consent = consent;
    p.replace(std::move(o));
  });
}

std::unique_ptr<Command> overrideMeasurement(const Project& project, const std::string& measurements, const std::string& key,
                                             std::optional<double> valueMm) {
  expect(project, measurements, ObjectKind::MeasurementSet);
  if (!geom::findMeasurement(key)) throw InvalidInput("'" + key + "' is not a body measurement key");
  if (valueMm && !(*valueMm > 0.0 && *valueMm < 3000.0)) {
    throw InvalidInput(key + ": " + std::to_string(*valueMm) + " mm is not a body measurement (0 to 3,000 mm)");
  }
  return ObjectsEdit::make(valueMm ? "Override " + key : "Use the computed " + key, project, [&](Project& p) {
    ProjectObject o = p.at(measurements);
    auto& overrides = o.as<Measurements>()->overrides;
    if (valueMm) overrides[key] = *valueMm;
    else overrides.erase(key);
    p.replace(std::move(o));
    p.markDependentsStale(measurements);
  });
}

std::unique_ptr<Command> moveLandmark(const Project& project, const std::string& landmarks, const std::string& name,
                                      const Eigen::Vector3d& position, const geom::MeasuredBody* measured) {
  expect(project, landmarks, ObjectKind::LandmarkSet);
  if (!position.allFinite()) throw InvalidInput("landmark " + name + ": the position is not finite");
  return ObjectsEdit::make("Move landmark " + name, project, [&](Project& p) {
    ProjectObject o = p.at(landmarks);
    Landmarks& l = *o.as<Landmarks>();
    geom::Landmark& moved = l.set.found[name];
    moved.position = position;
    moved.confidence = 1.0;  // placed by a person
    moved.note = "moved by hand";
    l.set.missing.erase(name);
    l.moved.insert(name);
    // Every measurement of the body taken again with the landmarks where they now are (what a
    // drag shows), by the engine's own rules on the body's kept sections.
    const std::string bodyId = o.provenance.sources.empty() ? std::string() : o.provenance.sources[0];
    const ProjectObject* body = p.find(bodyId);
    const Body* b = body ? body->as<Body>() : nullptr;
    std::optional<geom::BodyMeasurement> again;
    if (b && b->mesh) {
      std::optional<geom::MeasuredBody> own;
      const geom::MeasuredBody& kept = measured && measured->isOf(*b->mesh) ? *measured : own.emplace(*b->mesh);
      again = kept.remeasured(l.set);
      // Those that measuring places (the underbust level below the bust points) follow.
      for (const auto& [n, placed] : again->landmarks.found) {
        if (!l.moved.count(n)) l.set.found[n] = placed, l.set.missing.erase(n);
      }
    }
    p.replace(std::move(o));
    // The measurement sets taken from this body and these landmarks have the new values; any
    // other goes stale, as does what was derived from them.
    for (const std::string& id : p.dependentsOf(landmarks)) {
      ProjectObject d = p.at(id);
      Measurements* m = d.as<Measurements>();
      const auto& s = d.provenance.sources;
      const bool ofThem = m && again && s.size() > 1 && s[0] == bodyId && s[1] == landmarks;
      if (ofThem) {
        m->computed = again->measurements;
        p.replace(std::move(d));
      } else if (!d.stale) {
        d.stale = true;
        p.replace(std::move(d));
      }
    }
  });
}

std::unique_ptr<Command> removeObjects(const Project& project, const std::vector<std::string>& ids) {
  std::string text = ids.size() == 1 ? "Delete " + std::string(labelOf(project.at(ids[0]).kind())) + " " + project.at(ids[0]).name
                                     : "Delete " + std::to_string(ids.size()) + " objects";
  return ObjectsEdit::make(std::move(text), project, [&](Project& p) {
    for (const std::string& id : ids) {
      if (!p.find(id)) continue;  // derived from one deleted before
      for (const std::string& d : p.dependentsOf(id)) p.erase(d);
      p.erase(id);
    }
  });
}

std::vector<std::string> objectsOfCustomer(const Project& project, const std::string& customer) {
  expect(project, customer, ObjectKind::Customer);
  std::vector<std::string> ids{customer};
  for (const std::string& d : project.dependentsOf(customer)) ids.push_back(d);
  return ids;
}

std::unique_ptr<Command> deleteCustomer(const Project& project, const std::string& customer) {
  const std::vector<std::string> ids = objectsOfCustomer(project, customer);
  return ObjectsEdit::make("Delete customer " + project.at(customer).name + " and their data", project, [&](Project& p) {
    for (auto it = ids.rbegin(); it != ids.rend(); ++it) p.erase(*it);
    p.purgeHistoryOnSave = true;
  });
}

}  // namespace sartor::core
