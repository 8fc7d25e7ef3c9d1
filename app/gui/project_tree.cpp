#include "project_tree.hpp"

#include <QHeaderView>
#include <map>

namespace sartor::gui {
namespace {

constexpr int kIdRole = Qt::UserRole;

QString provenanceText(const core::Project& project, const core::ProjectObject& o) {
  QString text = QObject::tr("%1 %2, made %3").arg(QString::fromUtf8(core::labelOf(o.kind()).data()), QString::fromStdString(o.id),
                                                   QString::fromStdString(o.created));
  if (!o.provenance.operation.empty()) {
    QStringList sources;
    for (const std::string& s : o.provenance.sources) {
      const core::ProjectObject* source = project.find(s);
      sources << (source ? QString::fromStdString(source->name) : QString::fromStdString(s));
    }
    text += QObject::tr("\nby %1").arg(QString::fromStdString(o.provenance.operation));
    if (!sources.isEmpty()) text += QObject::tr(" of %1").arg(sources.join(QStringLiteral(", ")));
    if (!o.provenance.parameters.empty()) text += QObject::tr("\nparameters: %1").arg(QString::fromStdString(o.provenance.parameters.dump()));
  }
  if (o.error) text += QObject::tr("\nlast recompute failed: %1").arg(QString::fromStdString(*o.error));
  return text;
}

}  // namespace

QString stateText(const core::ProjectObject& o) {
  return o.error ? QObject::tr("failed") : o.stale ? QObject::tr("stale") : QObject::tr("up to date");
}

ProjectTree::ProjectTree(QWidget* parent) : QTreeWidget(parent) {
  setColumnCount(3);
  setHeaderLabels({tr("Object"), tr("Kind"), tr("State")});
  header()->setSectionResizeMode(0, QHeaderView::Stretch);
  setSelectionMode(QAbstractItemView::SingleSelection);
  connect(this, &QTreeWidget::itemSelectionChanged, this, [this] { emit objectSelected(selectedId()); });
}

void ProjectTree::showProject(const core::Project& project) {
  const QString selected = selectedId();
  const QSignalBlocker block(this);
  clear();
  std::map<std::string, QTreeWidgetItem*> items;
  for (const core::ProjectObject& o : project.objects()) {
    // Under the first source the project has: a body under its capture, landmarks under their body.
    QTreeWidgetItem* parent = nullptr;
    for (const std::string& s : o.provenance.sources) {
      if (const auto it = items.find(s); it != items.end()) {
        parent = it->second;
        break;
      }
    }
    auto* item = parent ? new QTreeWidgetItem(parent) : new QTreeWidgetItem(this);
    item->setText(0, QString::fromStdString(o.name));
    item->setText(1, QString::fromUtf8(core::labelOf(o.kind()).data()));
    item->setText(2, stateText(o));
    item->setData(0, kIdRole, QString::fromStdString(o.id));
    const QString tip = provenanceText(project, o);
    for (int c = 0; c < 3; ++c) item->setToolTip(c, tip);
    if (o.stale || o.error) item->setForeground(2, o.error ? QBrush(Qt::red) : QBrush(QColor(200, 120, 0)));
    items[o.id] = item;
  }
  expandAll();
  if (!selected.isEmpty()) select(selected);
}

QString ProjectTree::selectedId() const {
  const auto items = selectedItems();
  return items.isEmpty() ? QString() : items.front()->data(0, kIdRole).toString();
}

QTreeWidgetItem* ProjectTree::itemOf(const QString& id) const {
  for (QTreeWidgetItemIterator it(const_cast<ProjectTree*>(this)); *it; ++it) {
    if ((*it)->data(0, kIdRole).toString() == id) return *it;
  }
  return nullptr;
}

void ProjectTree::select(const QString& id) {
  if (QTreeWidgetItem* item = itemOf(id)) setCurrentItem(item);
}

}  // namespace sartor::gui
