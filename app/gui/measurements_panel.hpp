#pragma once

#include <QString>
#include <QTableWidget>
#include <QWidget>
#include <optional>

#include "sartor/core/project.hpp"

class QComboBox;
class QLabel;

namespace sartor::gui {

/// The units measurements are shown in (a preference; kept in the settings).
enum class DisplayUnit { Millimetre, Centimetre, Inch };
[[nodiscard]] double millimetresPer(DisplayUnit unit);

/// The measurements dock: a body's measurement set — ISO 8559-1 key, value in the chosen
/// unit, method, source (computed, or entered by hand with the computed value kept). A value
/// typed into the table is an override; the context menu goes back to the computed one.
/// Export writes CSV, JSON or a Seamly2D .vit of what is shown.
class MeasurementsPanel : public QWidget {
  Q_OBJECT

 public:
  /// The table's columns.
  enum Column { kKey, kName, kValue, kMethod, kSource, kColumns };

  explicit MeasurementsPanel(QWidget* parent = nullptr);

  /// Shows the measurement set `measurements` of `project` (with its landmark set), or nothing.
  void showSet(const core::Project& project, const QString& measurements);
  [[nodiscard]] const QString& shownSet() const { return set_; }
  void setUnit(DisplayUnit unit);
  [[nodiscard]] DisplayUnit unit() const { return unit_; }
  [[nodiscard]] QTableWidget* table() const { return table_; }
  /// The row of `key`, or -1.
  [[nodiscard]] int rowOf(const QString& key) const;
  /// Writes what is shown to `path` by its extension (.csv, .json, .vit). Throws sartor::Error.
  void exportTo(const QString& path) const;

 signals:
  /// The user typed a value (mm) for `key`, or asked for the computed one back (none).
  void overrideRequested(const QString& measurements, const QString& key, std::optional<double> valueMm);
  void unitChanged(sartor::gui::DisplayUnit unit);
  /// The user selected the row of `key` (the window draws it on the body).
  void measurementSelected(const QString& measurements, const QString& key);
  /// The user asked to export (the window chooses the file).
  void exportRequested();

 private:
  void fill();
  void cellEdited(int row, int column);

  QTableWidget* table_ = nullptr;
  QComboBox* unitBox_ = nullptr;
  QLabel* title_ = nullptr;
  DisplayUnit unit_ = DisplayUnit::Centimetre;
  const core::Project* project_ = nullptr;
  QString set_;
  bool filling_ = false;
};

}  // namespace sartor::gui
