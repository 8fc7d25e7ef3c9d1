#include "properties_panel.hpp"

#include <QHeaderView>

#include "sartor/geom/mesh.hpp"

namespace sartor::gui {

PropertiesPanel::PropertiesPanel(QWidget* parent) : QTableWidget(0, 2, parent) {
  setHorizontalHeaderLabels({tr("Property"), tr("Value")});
  horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  horizontalHeader()->setStretchLastSection(true);
  verticalHeader()->hide();
  connect(this, &QTableWidget::cellChanged, this, [this](int row, int column) {
    if (filling_ || row != 0 || column != 1) return;
    const QString name = item(row, column)->text().trimmed();
    if (!name.isEmpty()) emit renameRequested(id_, name);
  });
}

void PropertiesPanel::add(const QString& property, const QString& value, bool editable) {
  const int r = rowCount();
  insertRow(r);
  auto* p = new QTableWidgetItem(property);
  p->setFlags(p->flags() & ~Qt::ItemIsEditable);
  auto* v = new QTableWidgetItem(value);
  v->setToolTip(value);
  if (!editable) v->setFlags(v->flags() & ~Qt::ItemIsEditable);
  setItem(r, 0, p);
  setItem(r, 1, v);
}

QString PropertiesPanel::valueOf(const QString& property) const {
  for (int r = 0; r < rowCount(); ++r) {
    if (item(r, 0)->text() == property) return item(r, 1)->text();
  }
  return {};
}

void PropertiesPanel::showObject(const core::Project& project, const QString& id) {
  filling_ = true;
  setRowCount(0);
  id_ = id;
  const core::ProjectObject* o = project.find(id.toStdString());
  if (!o) {
    filling_ = false;
    return;
  }
  const auto text = [](const std::string& s) { return QString::fromStdString(s); };
  add(tr("Name"), text(o->name), true);
  add(tr("Kind"), QString::fromUtf8(core::labelOf(o->kind()).data()));
  add(tr("Id"), text(o->id));
  add(tr("Created"), text(o->created));
  add(tr("State"), o->error ? tr("failed: %1").arg(text(*o->error)) : o->stale ? tr("stale") : tr("up to date"));
  if (!o->provenance.operation.empty()) {
    QStringList sources;
    for (const auto& s : o->provenance.sources) {
      const core::ProjectObject* source = project.find(s);
      sources << (source ? tr("%1 (%2)").arg(text(source->name), text(s)) : text(s));
    }
    add(tr("Made by"), text(o->provenance.operation));
    add(tr("From"), sources.join(QStringLiteral(", ")));
    if (!o->provenance.parameters.empty()) add(tr("Parameters"), text(o->provenance.parameters.dump()));
  }
  if (const auto* c = o->as<core::Customer>()) {
    add(tr("Consent"), c->consent ? tr("%1: %2").arg(text(c->consent->date), text(c->consent->scope)) : tr("not recorded"));
  } else if (const auto* b = o->as<core::Body>(); b && b->mesh) {
    const Eigen::Vector3d size = geom::boundingBox(*b->mesh).sizes();
    add(tr("Body"), QString::fromUtf8(core::toString(b->kind).data()));
    add(tr("Triangles"), QLocale().toString(static_cast<qlonglong>(b->mesh->nFaces())));
    add(tr("Size (mm)"), tr("%1 × %2 × %3").arg(size.x(), 0, 'f', 0).arg(size.y(), 0, 'f', 0).arg(size.z(), 0, 'f', 0));
  } else if (const auto* s = o->as<core::CaptureSession>()) {
    add(tr("Sensor"), text(s->sensor));
    add(tr("Views"), QString::number(s->views));
    add(tr("Frames"), QString::number(s->frames));
  } else if (const auto* k = o->as<core::Calibration>()) {
    add(tr("Camera"), text(k->device));
    add(tr("RMS error (px)"), QString::number(k->rmsErrorPx, 'f', 3));
  } else if (const auto* l = o->as<core::Landmarks>()) {
    add(tr("Found"), QString::number(l->set.found.size()));
    add(tr("Not found"), QString::number(l->set.missing.size()));
    add(tr("Moved by hand"), QString::number(l->moved.size()));
  } else if (const auto* m = o->as<core::Measurements>()) {
    add(tr("Measured"), QString::number(m->computed.values.size()));
    add(tr("Entered by hand"), QString::number(m->overrides.size()));
  }
  filling_ = false;
}

}  // namespace sartor::gui
