#include "sartor/core/project.hpp"

#include <algorithm>
#include <set>

#include "sartor/geom/error.hpp"

namespace sartor::core {
namespace {

[[noreturn]] void noObject(std::string_view id) { throw InvalidInput("the project has no object '" + std::string(id) + "'"); }

}  // namespace

const ProjectObject* Project::find(std::string_view id) const {
  const auto it = std::find_if(objects_.begin(), objects_.end(), [&](const ProjectObject& o) { return o.id == id; });
  return it == objects_.end() ? nullptr : &*it;
}

const ProjectObject& Project::at(std::string_view id) const {
  if (const ProjectObject* o = find(id)) return *o;
  noObject(id);
}

std::vector<const ProjectObject*> Project::ofKind(ObjectKind kind) const {
  std::vector<const ProjectObject*> out;
  for (const ProjectObject& o : objects_) {
    if (o.kind() == kind) out.push_back(&o);
  }
  return out;
}

const ProjectObject* Project::findByName(ObjectKind kind, std::string_view name) const {
  for (const ProjectObject& o : objects_) {
    if (o.kind() == kind && o.name == name) return &o;
  }
  return nullptr;
}

std::vector<std::string> Project::dependentsOf(std::string_view id) const {
  // Sources come before what is derived from them, except after a load of a hand-edited
  // file: sweep until nothing new joins.
  std::set<std::string, std::less<>> reached{std::string(id)};
  for (bool grew = true; grew;) {
    grew = false;
    for (const ProjectObject& o : objects_) {
      if (reached.count(o.id)) continue;
      const auto& s = o.provenance.sources;
      if (std::any_of(s.begin(), s.end(), [&](const std::string& source) { return reached.count(source) > 0; })) {
        reached.insert(o.id), grew = true;
      }
    }
  }
  std::vector<std::string> out;
  for (const ProjectObject& o : objects_) {
    if (o.id != id && reached.count(o.id)) out.push_back(o.id);
  }
  return out;
}

const ProjectObject* Project::customerOf(std::string_view id) const {
  std::set<std::string, std::less<>> seen;
  std::vector<std::string> open{std::string(id)};
  while (!open.empty()) {
    const std::string next = std::move(open.back());
    open.pop_back();
    if (!seen.insert(next).second) continue;
    const ProjectObject* o = find(next);
    if (!o) continue;
    if (o->kind() == ObjectKind::Customer) return o;
    open.insert(open.end(), o->provenance.sources.begin(), o->provenance.sources.end());
  }
  return nullptr;
}

const ProjectObject* Project::newestDerivedFrom(ObjectKind kind, std::string_view source) const {
  const ProjectObject* found = nullptr;
  for (const ProjectObject& o : objects_) {
    const auto& s = o.provenance.sources;
    if (o.kind() == kind && std::find(s.begin(), s.end(), source) != s.end()) found = &o;
  }
  return found;
}

std::string Project::newId(ObjectKind kind) {
  std::string id;
  do {
    id = std::string(toString(kind)) + "-" + std::to_string(nextSerial_++);
  } while (find(id));
  return id;
}

void Project::insert(ProjectObject object, std::optional<size_t> position) {
  if (object.id.empty()) throw InvalidInput("an object needs an id");
  if (find(object.id)) throw InvalidInput("the project has an object '" + object.id + "' already");
  const size_t at = std::min(position.value_or(objects_.size()), objects_.size());
  objects_.insert(objects_.begin() + static_cast<std::ptrdiff_t>(at), std::move(object));
}

void Project::replace(ProjectObject object) {
  const auto it = std::find_if(objects_.begin(), objects_.end(), [&](const ProjectObject& o) { return o.id == object.id; });
  if (it == objects_.end()) noObject(object.id);
  *it = std::move(object);
}

size_t Project::erase(std::string_view id) {
  const auto it = std::find_if(objects_.begin(), objects_.end(), [&](const ProjectObject& o) { return o.id == id; });
  if (it == objects_.end()) noObject(id);
  const auto position = static_cast<size_t>(it - objects_.begin());
  objects_.erase(it);
  return position;
}

void Project::reorder(const std::vector<std::string>& ids) {
  if (ids.size() != objects_.size()) throw InvalidInput("reorder: " + std::to_string(ids.size()) + " ids for " + std::to_string(objects_.size()) + " objects");
  std::vector<ProjectObject> ordered;
  ordered.reserve(objects_.size());
  for (const std::string& id : ids) {
    const auto it = std::find_if(objects_.begin(), objects_.end(), [&](const ProjectObject& o) { return o.id == id; });
    if (it == objects_.end()) noObject(id);
    ordered.push_back(std::move(*it));
    it->id.clear();  // moved from: not found again
  }
  objects_ = std::move(ordered);
}

void Project::markDependentsStale(std::string_view id) {
  for (const std::string& d : dependentsOf(id)) {
    for (ProjectObject& o : objects_) {
      if (o.id == d) o.stale = true;
    }
  }
}

bool Project::operator==(const Project& o) const {
  return objects_ == o.objects_ && nextSerial_ == o.nextSerial_ && unknown == o.unknown && schemaMinorSeen == o.schemaMinorSeen && sameFiles(extraFiles, o.extraFiles);
}

}  // namespace sartor::core
