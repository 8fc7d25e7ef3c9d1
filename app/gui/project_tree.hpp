#pragma once

#include <QTreeWidget>

#include "sartor/core/project.hpp"

namespace sartor::gui {

/// The project tree: every object under the one it was derived from (a customer's capture,
/// the body reconstructed from it, its landmarks and measurements), with its kind and its
/// state (up to date, stale, failed); the provenance on hover.
class ProjectTree : public QTreeWidget {
  Q_OBJECT

 public:
  explicit ProjectTree(QWidget* parent = nullptr);

  /// Shows `project`, keeping the selection where the object is still there.
  void showProject(const core::Project& project);
  /// The selected object's id; empty when none is.
  [[nodiscard]] QString selectedId() const;
  void select(const QString& id);
  /// The item of an object (for tests), or none.
  [[nodiscard]] QTreeWidgetItem* itemOf(const QString& id) const;

 signals:
  void objectSelected(const QString& id);
};

/// "up to date", "stale" or "failed", for people.
[[nodiscard]] QString stateText(const core::ProjectObject& object);

}  // namespace sartor::gui
