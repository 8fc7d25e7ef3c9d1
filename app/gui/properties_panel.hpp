#pragma once

#include <QTableWidget>
#include <optional>

#include "sartor/core/project.hpp"

namespace sartor::gui {

/// The properties dock: what the selected object is — name (editable), kind, id, when it was
/// made, its provenance and state, and its kind's figures (a body's size, a capture's frames,
/// a customer's consent, a pattern's pieces and seams); a drafted pattern's parameters (ease
/// per girth, sleeve cap ease, seam and hem allowances) can be edited, which drafts it again.
class PropertiesPanel : public QTableWidget {
  Q_OBJECT

 public:
  explicit PropertiesPanel(QWidget* parent = nullptr);
  void showObject(const core::Project& project, const QString& id);
  /// The value shown for a property (for tests), empty when there is no such row.
  [[nodiscard]] QString valueOf(const QString& property) const;

 signals:
  void renameRequested(const QString& id, const QString& name);
  /// A drafting parameter of a drafted pattern typed in: `parameter` is "ease_mm.<girth key>",
  /// "sleeve_cap_ease_mm", "seam_allowance_mm" or "hem_allowance_mm"; none when it was cleared
  /// (the block's default).
  void draftingParameterRequested(const QString& id, const QString& parameter, std::optional<double> valueMm);

 private:
  void add(const QString& property, const QString& value, bool editable = false, const QString& parameter = {});
  void showDraftingParameters(const core::ProjectObject& o);
  QString id_;
  bool filling_ = false;
};

}  // namespace sartor::gui
