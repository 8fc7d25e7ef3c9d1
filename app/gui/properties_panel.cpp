#include "properties_panel.hpp"

#include <QHeaderView>

#include <map>

#include "sartor/core/pattern_operations.hpp"
#include "sartor/geom/mesh.hpp"

namespace sartor::gui {

PropertiesPanel::PropertiesPanel(QWidget* parent) : QTableWidget(0, 2, parent) {
  setHorizontalHeaderLabels({tr("Property"), tr("Value")});
  horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  horizontalHeader()->setStretchLastSection(true);
  verticalHeader()->hide();
  connect(this, &QTableWidget::cellChanged, this, [this](int row, int column) {
    if (filling_ || column != 1) return;
    const QString text = item(row, column)->text().trimmed();
    if (row == 0) {
      if (!text.isEmpty()) emit renameRequested(id_, text);
      return;
    }
    const QString parameter = item(row, column)->data(Qt::UserRole).toString();
    if (parameter.isEmpty()) return;
    bool ok = false;
    const double v = QLocale().toDouble(text, &ok);
    const double value = ok ? v : text.toDouble(&ok);
    if (text.isEmpty()) emit draftingParameterRequested(id_, parameter, std::nullopt);
    else if (ok) emit draftingParameterRequested(id_, parameter, value);
  });
}

void PropertiesPanel::add(const QString& property, const QString& value, bool editable, const QString& parameter) {
  const int r = rowCount();
  insertRow(r);
  auto* p = new QTableWidgetItem(property);
  p->setFlags(p->flags() & ~Qt::ItemIsEditable);
  auto* v = new QTableWidgetItem(value);
  v->setToolTip(value);
  if (!editable) v->setFlags(v->flags() & ~Qt::ItemIsEditable);
  if (!parameter.isEmpty()) v->setData(Qt::UserRole, parameter);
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
  } else if (const auto* pattern = o->as<core::Pattern>(); pattern && pattern->pattern) {
    add(tr("Pieces"), QString::number(pattern->pattern->pieces.size()));
    add(tr("Seams"), QString::number(pattern->pattern->seams.size()));
    if (o->provenance.operation == core::operation::kDraft) showDraftingParameters(*o);
  }
  filling_ = false;
}

// A drafted pattern's parameters, each editable: the ease of each girth the block uses, the
// sleeve cap's ease and the allowances (mm).
void PropertiesPanel::showDraftingParameters(const core::ProjectObject& o) {
  const nlohmann::json& p = o.provenance.parameters;
  geom::pattern::Block block{};
  geom::pattern::DraftingOptions options;
  try {
    block = core::blockOf(p);
    options = core::draftingOptionsOf(p);
  } catch (const std::exception&) {
    return;  // the state row says why it fails
  }
  const auto mm = [](double v) { return QString::number(v, 'f', 1); };
  add(tr("Block"), QString::fromUtf8(geom::pattern::toString(block).data()));
  std::map<std::string, double> ease = geom::pattern::defaultEaseMm(block);
  for (const auto& [key, value] : options.easeMm) ease[key] = value;
  for (const auto& [key, value] : ease) {
    add(tr("Ease of %1 (mm)").arg(QString::fromStdString(key)), mm(value), true, QStringLiteral("ease_mm.") + QString::fromStdString(key));
    if (!options.easeMm.count(key)) item(rowCount() - 1, 1)->setToolTip(tr("the block's default; cleared, it comes back"));
  }
  add(tr("Sleeve cap ease (mm)"), mm(options.sleeveCapEaseMm), true, QStringLiteral("sleeve_cap_ease_mm"));
  add(tr("Seam allowance (mm)"), mm(options.seamAllowanceMm), true, QStringLiteral("seam_allowance_mm"));
  add(tr("Hem allowance (mm)"), mm(options.hemAllowanceMm), true, QStringLiteral("hem_allowance_mm"));
}

}  // namespace sartor::gui
