#pragma once

#include <QTableWidget>

#include "sartor/core/project.hpp"

namespace sartor::gui {

/// The properties dock: what the selected object is — name (editable), kind, id, when it was
/// made, its provenance and state, and its kind's figures (a body's size, a capture's frames,
/// a customer's consent).
class PropertiesPanel : public QTableWidget {
  Q_OBJECT

 public:
  explicit PropertiesPanel(QWidget* parent = nullptr);
  void showObject(const core::Project& project, const QString& id);
  /// The value shown for a property (for tests), empty when there is no such row.
  [[nodiscard]] QString valueOf(const QString& property) const;

 signals:
  void renameRequested(const QString& id, const QString& name);

 private:
  void add(const QString& property, const QString& value, bool editable = false);
  QString id_;
  bool filling_ = false;
};

}  // namespace sartor::gui
