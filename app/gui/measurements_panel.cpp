#include "measurements_panel.hpp"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMenu>
#include <QPushButton>
#include <QVBoxLayout>

#include "sartor/core/measurement_report.hpp"
#include "sartor/geom/error.hpp"

namespace sartor::gui {
namespace {

const core::Measurements* setOf(const core::Project* p, const QString& id) {
  const core::ProjectObject* o = p ? p->find(id.toStdString()) : nullptr;
  return o ? o->as<core::Measurements>() : nullptr;
}

}  // namespace

double millimetresPer(DisplayUnit unit) { return unit == DisplayUnit::Millimetre ? 1.0 : unit == DisplayUnit::Centimetre ? 10.0 : 25.4; }

MeasurementsPanel::MeasurementsPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  title_ = new QLabel(tr("Select a body to see its measurements"), this);
  title_->setWordWrap(true);
  layout->addWidget(title_);
  table_ = new QTableWidget(0, kColumns, this);
  table_->setHorizontalHeaderLabels({tr("Measurement"), tr("ISO 8559-1"), tr("Value"), tr("Method"), tr("Source")});
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->verticalHeader()->hide();
  table_->setContextMenuPolicy(Qt::CustomContextMenu);
  layout->addWidget(table_);
  auto* row = new QHBoxLayout;
  unitBox_ = new QComboBox(this);
  unitBox_->addItems({tr("mm"), tr("cm"), tr("in")});
  unitBox_->setCurrentIndex(1);
  unitBox_->setToolTip(tr("The unit values are shown and typed in"));
  auto* exportButton = new QPushButton(tr("Export…"), this);
  exportButton->setToolTip(tr("Write these measurements as CSV, JSON or a Seamly2D .vit"));
  row->addWidget(new QLabel(tr("Unit:"), this));
  row->addWidget(unitBox_);
  row->addStretch();
  row->addWidget(exportButton);
  layout->addLayout(row);

  connect(unitBox_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int i) {
    setUnit(static_cast<DisplayUnit>(i));
    emit unitChanged(unit_);
  });
  connect(exportButton, &QPushButton::clicked, this, &MeasurementsPanel::exportRequested);
  connect(table_, &QTableWidget::cellChanged, this, &MeasurementsPanel::cellEdited);
  connect(table_, &QTableWidget::currentCellChanged, this, [this](int row, int, int, int) {
    if (filling_ || row < 0) return;
    emit measurementSelected(set_, table_->item(row, kKey)->data(Qt::UserRole).toString());
  });
  connect(table_, &QWidget::customContextMenuRequested, this, [this](const QPoint& at) {
    const int r = table_->rowAt(at.y());
    const core::Measurements* m = setOf(project_, set_);
    if (r < 0 || !m) return;
    const QString key = table_->item(r, kKey)->data(Qt::UserRole).toString();
    QMenu menu(this);
    QAction* computed = menu.addAction(tr("Use the Computed Value"));
    computed->setEnabled(m->overrides.count(key.toStdString()) > 0);
    if (menu.exec(table_->viewport()->mapToGlobal(at)) == computed) emit overrideRequested(set_, key, std::nullopt);
  });
}

void MeasurementsPanel::setUnit(DisplayUnit unit) {
  unit_ = unit;
  const QSignalBlocker block(unitBox_);
  unitBox_->setCurrentIndex(static_cast<int>(unit));
  fill();
}

void MeasurementsPanel::showSet(const core::Project& project, const QString& measurements) {
  project_ = &project;
  set_ = measurements;
  fill();
}

int MeasurementsPanel::rowOf(const QString& key) const {
  for (int r = 0; r < table_->rowCount(); ++r) {
    if (table_->item(r, kKey)->data(Qt::UserRole).toString() == key) return r;
  }
  return -1;
}

void MeasurementsPanel::fill() {
  filling_ = true;
  table_->setRowCount(0);
  const core::Measurements* m = setOf(project_, set_);
  if (!m) {
    title_->setText(tr("Select a body to see its measurements"));
    filling_ = false;
    return;
  }
  const core::ProjectObject& o = project_->at(set_.toStdString());
  title_->setText(o.stale ? tr("%1 (stale: recompute to update)").arg(QString::fromStdString(o.name)) : QString::fromStdString(o.name));
  const double per = millimetresPer(unit_);
  const int decimals = unit_ == DisplayUnit::Millimetre ? 1 : 2;
  for (const geom::MeasurementDefinition& d : geom::bodyMeasurementKeys()) {
    const std::string key(d.key);
    const auto value = m->valueMm(key);
    const auto computed = m->computed.values.find(key);
    const int r = table_->rowCount();
    table_->insertRow(r);
    auto* name = new QTableWidgetItem(QString::fromStdString(key));
    name->setData(Qt::UserRole, QString::fromStdString(key));
    name->setToolTip(QString::fromUtf8(d.definition.data(), static_cast<int>(d.definition.size())));
    name->setFlags(name->flags() & ~Qt::ItemIsEditable);
    const auto view = [](std::string_view v) { return QString::fromUtf8(v.data(), static_cast<int>(v.size())); };
    auto* iso = new QTableWidgetItem(d.clause.empty() ? view(d.name) : tr("%1 (%2)").arg(view(d.name), view(d.clause)));
    iso->setToolTip(d.clause.empty() ? tr("ISO 8559-1 defines it in words; its clause is not given here") : tr("ISO 8559-1, clause %1").arg(view(d.clause)));
    iso->setFlags(iso->flags() & ~Qt::ItemIsEditable);
    auto* cell = new QTableWidgetItem(value ? QString::number(*value / per, 'f', decimals) : QString());
    const auto why = m->computed.notMeasured.find(key);
    if (!value && why != m->computed.notMeasured.end()) cell->setToolTip(tr("not measured: %1").arg(QString::fromStdString(why->second)));
    auto* method = new QTableWidgetItem(QString::fromUtf8(geom::toString(computed != m->computed.values.end() ? computed->second.method : d.method).data()));
    method->setFlags(method->flags() & ~Qt::ItemIsEditable);
    if (computed != m->computed.values.end()) {
      QStringList landmarks;
      for (const auto& l : computed->second.landmarks) landmarks << QString::fromStdString(l);
      method->setToolTip(tr("from %1").arg(landmarks.isEmpty() ? tr("the body's sections") : landmarks.join(QStringLiteral(", "))));
    }
    const bool manual = m->overrides.count(key) > 0;
    QString source = !value ? tr("—") : manual ? tr("manual") : tr("computed");
    if (manual && computed != m->computed.values.end()) source += tr(" (computed %1)").arg(computed->second.valueMm / per, 0, 'f', decimals);
    auto* sourceItem = new QTableWidgetItem(source);
    sourceItem->setFlags(sourceItem->flags() & ~Qt::ItemIsEditable);
    table_->setItem(r, kKey, name);
    table_->setItem(r, kName, iso);
    table_->setItem(r, kValue, cell);
    table_->setItem(r, kMethod, method);
    table_->setItem(r, kSource, sourceItem);
  }
  filling_ = false;
}

void MeasurementsPanel::cellEdited(int row, int column) {
  if (filling_ || column != kValue) return;
  const QString key = table_->item(row, kKey)->data(Qt::UserRole).toString();
  const QString text = table_->item(row, kValue)->text().trimmed();
  bool ok = false;
  const double value = QLocale().toDouble(text, &ok);
  const double v = ok ? value : text.toDouble(&ok);
  if (text.isEmpty()) {
    emit overrideRequested(set_, key, std::nullopt);
  } else if (ok) {
    emit overrideRequested(set_, key, v * millimetresPer(unit_));
  } else {
    fill();  // not a number: the value shown comes back
  }
}

void MeasurementsPanel::exportTo(const QString& path) const {
  if (!setOf(project_, set_)) throw InvalidInput("no measurements are shown to export");
  core::writeMeasurementReport(*project_, set_.toStdString(), path.toStdString(), project_->at(set_.toStdString()).name);
}

}  // namespace sartor::gui
