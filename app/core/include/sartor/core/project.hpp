#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "sartor/core/project_object.hpp"

namespace sartor::core {

/// The document: every object of a customer's or a design's work, in the order they were
/// made, each with its provenance. A value: copying it copies no mesh or image (they are
/// shared and immutable), so a command can keep what it replaced.
///
/// Changes go through commands (command.hpp), which use the mutators below; the GUI and
/// the CLI never call them directly.
class Project {
 public:
  [[nodiscard]] const std::vector<ProjectObject>& objects() const { return objects_; }
  /// The object with `id`, or none.
  [[nodiscard]] const ProjectObject* find(std::string_view id) const;
  /// The object with `id`; throws sartor::InvalidInput naming the id when there is none.
  [[nodiscard]] const ProjectObject& at(std::string_view id) const;
  /// The objects of `kind`, in order.
  [[nodiscard]] std::vector<const ProjectObject*> ofKind(ObjectKind kind) const;
  /// The first object of `kind` named `name`, or none.
  [[nodiscard]] const ProjectObject* findByName(ObjectKind kind, std::string_view name) const;

  /// Every object derived from `id`, directly or through others, in the project's order. O(#objects²) at worst.
  [[nodiscard]] std::vector<std::string> dependentsOf(std::string_view id) const;
  /// The customer an object belongs to (itself, or one its provenance leads back to), if any.
  [[nodiscard]] const ProjectObject* customerOf(std::string_view id) const;

  /// The newest object of `kind` derived directly from `source`, or none.
  [[nodiscard]] const ProjectObject* newestDerivedFrom(ObjectKind kind, std::string_view source) const;

  /// A new id for an object of `kind` ("body-4"), never given before in this project.
  [[nodiscard]] std::string newId(ObjectKind kind);
  [[nodiscard]] int nextSerial() const { return nextSerial_; }
  void setNextSerial(int serial) { nextSerial_ = serial; }

  // Mutators, for commands and loaders.
  /// Inserts at `position` (the end by default). Throws sartor::InvalidInput for an id in use.
  void insert(ProjectObject object, std::optional<size_t> position = std::nullopt);
  /// Replaces the object of the same id. Throws sartor::InvalidInput when there is none.
  void replace(ProjectObject object);
  /// Removes the object; returns its position. Throws sartor::InvalidInput when there is none.
  size_t erase(std::string_view id);
  /// Puts the objects in the order of `ids` (every object's id once).
  void reorder(const std::vector<std::string>& ids);
  /// Marks every object derived from `id` stale.
  void markDependentsStale(std::string_view id);

  /// Fields a newer minor version of the file format wrote at the top level, and the
  /// version itself: kept through a save.
  nlohmann::json unknown = nlohmann::json::object();
  int schemaMinorSeen = 0;
  /// Files of the project file that no object of this version names (a newer version's):
  /// kept through a save.
  ObjectFiles extraFiles;

  /// Set when a customer's data was deleted: the next save removes the backup and the
  /// recovery copies, which still hold it.
  bool purgeHistoryOnSave = false;

  bool operator==(const Project& o) const;

 private:
  std::vector<ProjectObject> objects_;
  int nextSerial_ = 1;
};

}  // namespace sartor::core
