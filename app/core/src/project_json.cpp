// project.json: the objects and their provenance, each kind's data under the kind's name,
// the meshes and images as files beside it in the archive (objects/<id>/...).
#include "sartor/core/project_json.hpp"

#include <set>

#include "sartor/core/build_info.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/mesh_io.hpp"
#include "sartor/geom/pattern/pattern_json.hpp"

namespace sartor::core {
namespace {

using nlohmann::json;

std::string folderOf(const ProjectObject& o) { return "objects/" + o.id + "/"; }

// A field of project.json, read with its place named in any error.
class Fields {
 public:
  Fields(const json& object, std::string where) : object_(object), where_(std::move(where)) {
    if (!object.is_object()) fail("is not an object");
  }
  [[noreturn]] void fail(const std::string& what) const { throw InvalidInput(where_ + " " + what); }
  const json& at(const std::string& key) const {
    const auto it = object_.find(key);
    if (it == object_.end()) fail("has no '" + key + "'");
    return *it;
  }
  bool has(const std::string& key) const { return object_.contains(key) && !object_.at(key).is_null(); }
  std::string string(const std::string& key) const {
    const json& v = at(key);
    if (!v.is_string()) fail("'" + key + "' is not a string");
    return v.get<std::string>();
  }
  double number(const std::string& key) const {
    const json& v = at(key);
    if (!v.is_number()) fail("'" + key + "' is not a number");
    return v.get<double>();
  }
  long long integer(const std::string& key) const {
    const json& v = at(key);
    if (!v.is_number_integer()) fail("'" + key + "' is not a whole number");
    return v.get<long long>();
  }
  bool boolean(const std::string& key) const {
    const json& v = at(key);
    if (!v.is_boolean()) fail("'" + key + "' is not true or false");
    return v.get<bool>();
  }
  const json& array(const std::string& key) const {
    const json& v = at(key);
    if (!v.is_array()) fail("'" + key + "' is not a list");
    return v;
  }
  const json& object(const std::string& key) const {
    const json& v = at(key);
    if (!v.is_object()) fail("'" + key + "' is not an object");
    return v;
  }
  std::vector<std::string> strings(const std::string& key) const {
    std::vector<std::string> out;
    for (const json& s : array(key)) {
      if (!s.is_string()) fail("'" + key + "' holds something that is not a string");
      out.push_back(s.get<std::string>());
    }
    return out;
  }
  // What the reader did not know, for writing back.
  json rest(std::initializer_list<const char*> known) const {
    json r = json::object();
    const std::set<std::string> k(known.begin(), known.end());
    for (const auto& [key, value] : object_.items()) {
      if (!k.count(key)) r[key] = value;
    }
    return r;
  }
  const std::string& where() const { return where_; }

 private:
  const json& object_;
  std::string where_;
};

json filesJson(const ObjectFiles& files) {
  json list = json::array();
  for (const auto& [path, bytes] : files) list.push_back(path);
  return list;
}

ObjectFiles readFiles(const Fields& f, const std::string& folder, const ArchiveReader& read) {
  ObjectFiles files;
  for (const std::string& path : f.strings("files")) {
    files[path] = std::make_shared<const std::string>(read(folder + path));
  }
  return files;
}

json landmarkJson(const geom::Landmark& l) {
  json j = {{"position", {l.position.x(), l.position.y(), l.position.z()}}, {"confidence", l.confidence}};
  if (!l.note.empty()) j["note"] = l.note;
  return j;
}

geom::Landmark readLandmark(const Fields& f) {
  geom::Landmark l;
  const json& p = f.array("position");
  if (p.size() != 3 || !p[0].is_number() || !p[1].is_number() || !p[2].is_number()) f.fail("'position' is not three numbers");
  l.position = {p[0].get<double>(), p[1].get<double>(), p[2].get<double>()};
  l.confidence = f.number("confidence");
  if (f.has("note")) l.note = f.string("note");
  return l;
}

// A tape's path as [x, y, z, x, y, z, ...] (mm): a girth's envelope has a few hundred corners.
json pathJson(const std::vector<Eigen::Vector3d>& path) {
  json flat = json::array();
  for (const Eigen::Vector3d& p : path) flat.push_back(p.x()), flat.push_back(p.y()), flat.push_back(p.z());
  return flat;
}

std::vector<Eigen::Vector3d> readPath(const Fields& f) {
  const json& flat = f.array("path");
  if (flat.size() % 3 != 0) f.fail("'path' does not hold whole points (x, y, z)");
  std::vector<Eigen::Vector3d> path;
  for (size_t i = 0; i < flat.size(); i += 3) {
    if (!flat[i].is_number() || !flat[i + 1].is_number() || !flat[i + 2].is_number()) f.fail("'path' holds something that is not a number");
    path.emplace_back(flat[i].get<double>(), flat[i + 1].get<double>(), flat[i + 2].get<double>());
  }
  return path;
}

json dataJson(const ProjectObject& o) {
  return std::visit(
      [&](const auto& d) -> json {
        using T = std::decay_t<decltype(d)>;
        if constexpr (std::is_same_v<T, Customer>) {
          return {{"consent", d.consent ? json{{"date", d.consent->date}, {"scope", d.consent->scope}} : json()}, {"notes", d.notes}};
        } else if constexpr (std::is_same_v<T, Calibration>) {
          return {{"device", d.device}, {"rms_error_px", d.rmsErrorPx}, {"files", filesJson(d.files)}};
        } else if constexpr (std::is_same_v<T, CaptureSession>) {
          return {{"sensor", d.sensor}, {"views", d.views}, {"frames", d.frames}, {"files", filesJson(d.files)}};
        } else if constexpr (std::is_same_v<T, Body>) {
          const auto nv = d.mesh ? d.mesh->nVertices() : 0, nf = d.mesh ? d.mesh->nFaces() : 0;
          return {{"kind", std::string(toString(d.kind))}, {"mesh", folderOf(o) + "mesh.ply"}, {"vertices", nv}, {"faces", nf}};
        } else if constexpr (std::is_same_v<T, Landmarks>) {
          json found = json::object();
          for (const auto& [name, l] : d.set.found) found[name] = landmarkJson(l);
          return {{"landmarks", found}, {"missing", d.set.missing}, {"moved", d.moved}};
        } else if constexpr (std::is_same_v<T, Pattern>) {
          const size_t pieces = d.pattern ? d.pattern->pieces.size() : 0, seams = d.pattern ? d.pattern->seams.size() : 0;
          return {{"file", folderOf(o) + "pattern.json"}, {"pieces", pieces}, {"seams", seams}};
        } else {
          json computed = json::object();
          for (const auto& [key, m] : d.computed.values) {
            computed[key] = {{"value_mm", m.valueMm}, {"method", std::string(geom::toString(m.method))}, {"landmarks", m.landmarks}};
            if (!m.path.empty()) computed[key]["path"] = pathJson(m.path);
          }
          return {{"computed", computed}, {"not_measured", d.computed.notMeasured}, {"overrides", d.overrides}};
        }
      },
      o.data);
}

std::map<std::string, std::string> stringMap(const Fields& f, const std::string& key) {
  std::map<std::string, std::string> out;
  for (const auto& [k, v] : f.object(key).items()) {
    if (!v.is_string()) f.fail("'" + key + "." + k + "' is not a string");
    out[k] = v.get<std::string>();
  }
  return out;
}

ObjectData readData(ObjectKind kind, const Fields& f, const std::string& folder, const ArchiveReader& read, json& unknown) {
  switch (kind) {
    case ObjectKind::Customer: {
      Customer c;
      if (f.has("consent")) {
        const Fields consent(f.at("consent"), f.where() + ".consent");
        c.consent = Consent{consent.string("date"), consent.string("scope")};
      }
      c.notes = f.string("notes");
      unknown = f.rest({"consent", "notes"});
      return c;
    }
    case ObjectKind::Calibration: {
      Calibration c{f.string("device"), f.number("rms_error_px"), readFiles(f, folder, read)};
      unknown = f.rest({"device", "rms_error_px", "files"});
      return c;
    }
    case ObjectKind::CaptureSession: {
      CaptureSession c{f.string("sensor"), static_cast<int>(f.integer("views")), static_cast<int>(f.integer("frames")), readFiles(f, folder, read)};
      unknown = f.rest({"sensor", "views", "frames", "files"});
      return c;
    }
    case ObjectKind::Body: {
      Body b;
      const auto kind = parseBodyKind(f.string("kind"));
      if (!kind) f.fail("'kind' is '" + f.string("kind") + "', not scan, reconstruction or mannequin");
      b.kind = *kind;
      const std::string path = f.string("mesh");
      auto mesh = std::make_shared<geom::TriangleMesh>(geom::meshFromPlyBytes(read(path), path));
      if (mesh->nVertices() != f.integer("vertices") || mesh->nFaces() != f.integer("faces")) {
        f.fail("lists " + std::to_string(f.integer("vertices")) + " vertices and " + std::to_string(f.integer("faces")) + " faces, but " +
               path + " has " + std::to_string(mesh->nVertices()) + " and " + std::to_string(mesh->nFaces()));
      }
      b.mesh = std::move(mesh);
      unknown = f.rest({"kind", "mesh", "vertices", "faces"});
      return b;
    }
    case ObjectKind::LandmarkSet: {
      Landmarks l;
      for (const auto& [name, value] : f.object("landmarks").items()) l.set.found[name] = readLandmark(Fields(value, f.where() + ".landmarks." + name));
      l.set.missing = stringMap(f, "missing");
      for (const std::string& m : f.strings("moved")) l.moved.insert(m);
      unknown = f.rest({"landmarks", "missing", "moved"});
      return l;
    }
    case ObjectKind::MeasurementSet: {
      Measurements m;
      for (const auto& [key, value] : f.object("computed").items()) {
        const Fields v(value, f.where() + ".computed." + key);
        const auto method = geom::parseMeasurementMethod(v.string("method"));
        if (!method) v.fail("'method' is '" + v.string("method") + "', not a measurement method");
        m.computed.values[key] = geom::Measurement{v.number("value_mm"), *method, v.strings("landmarks"), v.has("path") ? readPath(v) : std::vector<Eigen::Vector3d>{}};
      }
      m.computed.notMeasured = stringMap(f, "not_measured");
      for (const auto& [key, value] : f.object("overrides").items()) {
        if (!value.is_number()) f.fail("'overrides." + key + "' is not a number");
        m.overrides[key] = value.get<double>();
      }
      unknown = f.rest({"computed", "not_measured", "overrides"});
      return m;
    }
    case ObjectKind::Pattern: {
      const std::string path = f.string("file");
      const std::string bytes = read(path);
      json pattern = json::parse(bytes, nullptr, false);
      if (pattern.is_discarded()) f.fail(path + " is not JSON");
      auto parsed = std::make_shared<const geom::pattern::Pattern>(geom::pattern::patternFromJson(pattern));
      if (static_cast<long long>(parsed->pieces.size()) != f.integer("pieces") || static_cast<long long>(parsed->seams.size()) != f.integer("seams")) {
        f.fail("lists " + std::to_string(f.integer("pieces")) + " pieces and " + std::to_string(f.integer("seams")) + " seams, but " + path + " has " +
               std::to_string(parsed->pieces.size()) + " and " + std::to_string(parsed->seams.size()));
      }
      unknown = f.rest({"file", "pieces", "seams"});
      return Pattern{std::move(parsed)};
    }
  }
  f.fail("has an unknown kind");
}

json merged(json known, const json& unknown) {
  for (const auto& [key, value] : unknown.items()) known[key] = value;
  return known;
}

}  // namespace

json projectJson(const Project& project) {
  json objects = json::array();
  for (const ProjectObject& o : project.objects()) {
    json j = {{"id", o.id},
              {"kind", std::string(toString(o.kind()))},
              {"name", o.name},
              {"created", o.created},
              {"provenance", {{"operation", o.provenance.operation}, {"sources", o.provenance.sources}, {"parameters", o.provenance.parameters}}},
              {"stale", o.stale},
              {std::string(toString(o.kind())), merged(dataJson(o), o.unknownData)}};
    if (o.error) j["error"] = *o.error;
    objects.push_back(merged(std::move(j), o.unknown));
  }
  const int minor = std::max(kSchemaMinor, project.schemaMinorSeen);
  return merged({{"format", "sartor-project"},
                 {"schema_version", std::to_string(kSchemaMajor) + "." + std::to_string(minor)},
                 {"generator", "Sartor " + std::string(build::version)},
                 {"next_serial", project.nextSerial()},
                 {"objects", objects}},
                project.unknown);
}

std::vector<ArchiveFile> projectFiles(const Project& project) {
  std::vector<ArchiveFile> files;
  for (const ProjectObject& o : project.objects()) {
    const std::string folder = folderOf(o);
    if (const Body* b = o.as<Body>(); b && b->mesh) {
      files.push_back({folder + "mesh.ply", std::make_shared<const std::string>(geom::plyBytes(*b->mesh)), true});
    }
    if (const Pattern* p = o.as<Pattern>(); p && p->pattern) {
      files.push_back({folder + "pattern.json", std::make_shared<const std::string>(geom::pattern::patternJson(*p->pattern).dump(1) + "\n"), true});
    }
    const ObjectFiles* own = o.as<Calibration>() ? &o.as<Calibration>()->files : o.as<CaptureSession>() ? &o.as<CaptureSession>()->files : nullptr;
    if (!own) continue;
    for (const auto& [path, bytes] : *own) {
      const bool png = path.size() > 4 && path.compare(path.size() - 4, 4, ".png") == 0;
      files.push_back({folder + path, bytes, !png});
    }
  }
  return files;
}

Project projectFromJson(json j, const ArchiveReader& read, std::string_view name) {
  const int minorSeen = migrateProjectJson(j, name);
  const Fields top(j, std::string(name) + ": project.json");
  Project project;
  project.schemaMinorSeen = minorSeen > kSchemaMinor ? minorSeen : 0;
  project.unknown = top.rest({"format", "schema_version", "generator", "next_serial", "objects"});
  std::set<std::string> ids;
  for (const json& value : top.array("objects")) {
    const Fields f(value, std::string(name) + ": object " + (value.is_object() && value.contains("id") ? value["id"].dump() : "?"));
    ProjectObject o;
    o.id = f.string("id");
    if (!ids.insert(o.id).second) f.fail("is listed twice");
    if (o.id.find('/') != std::string::npos || o.id.find("..") != std::string::npos || o.id.empty()) f.fail("has an id that is not a plain name");
    const auto kind = parseObjectKind(f.string("kind"));
    if (!kind) f.fail("is of an unknown kind '" + f.string("kind") + "'");
    o.name = f.string("name");
    o.created = f.string("created");
    const Fields p(f.object("provenance"), f.where() + ".provenance");
    o.provenance = Provenance{p.string("operation"), p.strings("sources"), p.object("parameters")};
    o.stale = f.boolean("stale");
    if (f.has("error")) o.error = f.string("error");
    const std::string part(toString(*kind));
    o.data = readData(*kind, Fields(f.object(part), f.where() + "." + part), folderOf(o), read, o.unknownData);
    o.unknown = f.rest({"id", "kind", "name", "created", "provenance", "stale", "error", part.c_str()});
    project.insert(std::move(o));
  }
  for (const ProjectObject& o : project.objects()) {
    for (const std::string& s : o.provenance.sources) {
      if (!project.find(s)) throw InvalidInput(std::string(name) + ": object \"" + o.id + "\" is derived from \"" + s + "\", which the file does not have");
    }
  }
  project.setNextSerial(static_cast<int>(top.integer("next_serial")));
  return project;
}

}  // namespace sartor::core
