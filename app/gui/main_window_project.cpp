// The main window's project: the document's file (new, open, save, recovery), the docks that
// show it, and the commands the user gives through them.
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLineEdit>
#include <QMessageBox>
#include <QMimeData>
#include <QSettings>
#include <QStatusBar>
#include <QUndoStack>

#include "background_job.hpp"
#include "capture_wizard.hpp"
#include "body_viewport.hpp"
#include "main_window.hpp"
#include "measurements_panel.hpp"
#include "project_document.hpp"
#include "project_tree.hpp"
#include "properties_panel.hpp"
#include "sartor/core/customer_data.hpp"
#include "sartor/core/derivation.hpp"
#include "sartor/core/edits.hpp"
#include "sartor/core/measurement_drawing.hpp"
#include "sartor/core/project_file.hpp"
#include "sartor/core/project_operations.hpp"
#include "sartor/core/recompute.hpp"
#include "sartor/core/tape.hpp"
#include "sartor/geom/body_measurement.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/mesh_io.hpp"
#include "sartor/geom/section.hpp"

namespace sartor::gui {
namespace {

bool isProjectFile(const QString& path) { return path.endsWith(QLatin1String(".sartor"), Qt::CaseInsensitive); }

bool isMeshFile(const QString& path) {
  for (const std::string& ext : geom::meshExtensions()) {
    if (path.endsWith(QString::fromStdString(ext), Qt::CaseInsensitive)) return true;
  }
  return false;
}

QDockWidget* dock(QMainWindow* window, const QString& title, const QString& name, QWidget* content, Qt::DockWidgetArea area) {
  auto* d = new QDockWidget(title, window);
  d->setObjectName(name);  // for saveState
  d->setWidget(content);
  window->addDockWidget(area, d);
  return d;
}

}  // namespace

void MainWindow::createDocks() {
  tree_ = new ProjectTree(this);
  properties_ = new PropertiesPanel(this);
  measurements_ = new MeasurementsPanel(this);
  dock(this, tr("Project"), QStringLiteral("project"), tree_, Qt::LeftDockWidgetArea);
  dock(this, tr("Properties"), QStringLiteral("properties"), properties_, Qt::LeftDockWidgetArea);
  dock(this, tr("Body Measurements"), QStringLiteral("body_measurements"), measurements_, Qt::RightDockWidgetArea);
  connect(tree_, &ProjectTree::objectSelected, this, &MainWindow::selectObject);
  connect(properties_, &PropertiesPanel::renameRequested, this, [this](const QString& id, const QString& name) {
    try {
      document_->push(core::renameObject(document_->project(), id.toStdString(), name.toStdString()));
    } catch (const std::exception& e) {
      QMessageBox::warning(this, tr("Cannot rename"), QString::fromStdString(e.what()));
    }
  });
  connect(measurements_, &MeasurementsPanel::overrideRequested, this, &MainWindow::overrideMeasurement);
  connect(measurements_, &MeasurementsPanel::unitChanged, this, [this] { saveSettings(); });
  connect(measurements_, &MeasurementsPanel::exportRequested, this, &MainWindow::exportMeasurementsDialog);
  connect(measurements_, &MeasurementsPanel::measurementSelected, this, [this](const QString&, const QString& key) { drawMeasurement(key); });
  connect(viewport_, &BodyViewport::pointsPicked, this, &MainWindow::tapePicked);
  connect(viewport_, &BodyViewport::landmarkDragged, this, [this](const QString& name, const Eigen::Vector3d& position) {
    if (shownLandmarks_.isEmpty()) return;
    try {
      // The shown body kept measured (made in the background when it was shown; waited for here
      // if it is not done yet).
      std::shared_ptr<const geom::MeasuredBody> kept;
      if (measured_.valid()) {
        QApplication::setOverrideCursor(Qt::WaitCursor);
        try {
          kept = measured_.get().measured;
        } catch (const std::exception&) {
          // measured again by the move itself, which says what is wrong
        }
        QApplication::restoreOverrideCursor();
      }
      document_->push(core::moveLandmark(document_->project(), shownLandmarks_.toStdString(), name.toStdString(), position, kept.get()));
      statusBar()->showMessage(tr("Moved %1: the measurements taken from it follow").arg(name), 5000);
    } catch (const std::exception& e) {
      QMessageBox::warning(this, tr("Cannot move the landmark"), QString::fromStdString(e.what()));
    }
  });
}

bool MainWindow::drawMeasurement(const QString& key) {
  const core::Project& p = document_->project();
  const core::ProjectObject* set = p.find(measurements_->shownSet().toStdString());
  const core::ProjectObject* body = set && !set->provenance.sources.empty() ? p.find(set->provenance.sources[0]) : nullptr;
  if (!set || !body || !body->as<core::Body>() || !body->as<core::Body>()->mesh) return false;
  const auto& values = set->as<core::Measurements>()->computed.values;
  const auto it = values.find(key.toStdString());
  if (it == values.end()) {
    viewport_->setMeasurementPath({});
    return false;
  }
  const core::MeasurementDrawing drawing = core::drawingOf(*body->as<core::Body>()->mesh, it->second);
  viewport_->setMeasurementPath(drawing.tape, drawing.section);
  return !drawing.tape.empty();
}

void MainWindow::documentChanged() {
  const core::Project& p = document_->project();
  tree_->showProject(p);
  const QString selected = tree_->selectedId();
  if (!selected.isEmpty() && p.find(selected.toStdString())) {
    selectObject(selected);
  } else {
    properties_->showObject(p, {});
    measurements_->showSet(p, {});
  }
  // A body the viewport shows that is gone (undone, deleted): the standard mannequin instead.
  if (!shownBody_.isEmpty() && !p.find(shownBody_.toStdString())) showSampleBody();
  // The pattern shown, as it now is (an edit, an undo), or none.
  if (!shownPattern_.isEmpty()) showPatternObject(shownPattern_, true);
  updateTitle();
}

void MainWindow::updateTitle() {
  const QString project = document_->displayName() + QStringLiteral("[*]");
  setWindowTitle(bodyTitle_.isEmpty() ? tr("%1 — Sartor").arg(project) : tr("%1 — %2 — Sartor").arg(bodyTitle_, project));
  setWindowModified(document_->isModified());
}

void MainWindow::selectObject(const QString& id) {
  const core::Project& p = document_->project();
  const core::ProjectObject* o = p.find(id.toStdString());
  if (!o) return;
  if (tree_->selectedId() != id) tree_->select(id);
  properties_->showObject(p, id);
  if (o->as<core::Pattern>()) {
    // A pattern in the pattern view, and the measurements it was drafted from.
    showPatternObject(id, shownPattern_ == id);
    const auto& s = o->provenance.sources;
    measurements_->showSet(p, !s.empty() && p.find(s[0]) && p.find(s[0])->as<core::Measurements>() ? QString::fromStdString(s[0]) : QString());
    return;
  }
  const core::BodyResults results = core::resultsOf(p, o->id);
  measurements_->showSet(p, results.measurements ? QString::fromStdString(results.measurements->id) : QString());
  // The body the selection is of, with its landmarks.
  const core::ProjectObject* body = o->kind() == core::ObjectKind::Body ? o : nullptr;
  if (!body && results.landmarks && !results.landmarks->provenance.sources.empty()) body = p.find(results.landmarks->provenance.sources[0]);
  if (!body || !body->as<core::Body>() || !body->as<core::Body>()->mesh) return;
  const QString bodyId = QString::fromStdString(body->id);
  if (shownBody_ != bodyId) {
    showBody(body->as<core::Body>()->mesh, QString::fromStdString(body->name));
    viewport_->setMeasurementPath({});
    shownBody_ = bodyId;
  }
  std::vector<LandmarkMarker> markers;
  shownLandmarks_ = results.landmarks ? QString::fromStdString(results.landmarks->id) : QString();
  if (results.landmarks) {
    for (const auto& [name, l] : results.landmarks->as<core::Landmarks>()->set.found) markers.push_back({name, l.position, l.confidence});
    if (!measured_.valid()) keepShownBodyMeasured();
  }
  viewport_->setLandmarks(markers);
}

void MainWindow::keepShownBodyMeasured() {
  std::promise<KeptMeasurement> promise;
  measured_ = promise.get_future().share();
  // (A thread of its own, not waited for: a body shown after it makes it moot.)
  std::thread([mesh = shownMesh_, promise = std::move(promise)]() mutable {
    try {
      promise.set_value({mesh, std::make_shared<const geom::MeasuredBody>(*mesh)});
    } catch (...) {
      promise.set_exception(std::current_exception());
    }
  }).detach();
}

void MainWindow::tapeTwoPoints() {
  if (!shownMesh_) return;
  pickingSection_ = pickingOblique_ = false;
  statusBar()->showMessage(tr("Tape: click two points on the body (Esc gives up)"));
  viewport_->pickPoints(2);
}

void MainWindow::tapeGirth() {
  if (!shownMesh_) return;
  pickingSection_ = pickingOblique_ = false;
  statusBar()->showMessage(tr("Tape: click a point on the body; the girth is taken round it at its height (Esc gives up)"));
  viewport_->pickPoints(1);
}

void MainWindow::tapeObliqueGirth() {
  if (!shownMesh_) return;
  pickingSection_ = false, pickingOblique_ = true;
  statusBar()->showMessage(tr("Tilted girth: click two points on the body; the tape goes round it in the plane through both, level across the body (Esc gives up)"));
  viewport_->pickPoints(2);
}

void MainWindow::tapeObliqueGirthThrough(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  if (!shownMesh_) return;
  // The plane through both points and the horizontal across the line between them.
  const Eigen::Vector3d along = b - a;
  Eigen::Vector3d across = Eigen::Vector3d::UnitY().cross(along);
  if (across.norm() < 1e-6) across = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d normal = along.cross(across.normalized());
  const auto g = normal.norm() > 1e-9 ? core::girthAround(*shownMesh_, a, normal.normalized()) : std::nullopt;
  if (!g) {
    statusBar()->showMessage(tr("No closed section through those points"), 5000);
    emit tapeMeasured({});
    return;
  }
  viewport_->setMeasurementPath(g->tape, g->section);
  const QString text = tr("Tilted girth: %1 mm by the tape (the raw section %2 mm)").arg(g->girthMm, 0, 'f', 1).arg(g->rawMm, 0, 'f', 1);
  statusBar()->showMessage(text);
  emit tapeMeasured(text);
}

void MainWindow::sectionAtPoint() {
  if (!shownMesh_) return;
  statusBar()->showMessage(tr("Section: click a point on the body; the horizontal plane through it cuts the body (Esc gives up)"));
  pickingSection_ = true, pickingOblique_ = false;
  viewport_->pickPoints(1);
}

void MainWindow::tapePicked(const std::vector<Eigen::Vector3d>& points) {
  if (!shownMesh_ || points.empty()) return;
  if (pickingSection_ && points.size() == 1) {
    pickingSection_ = false;
    const core::SectionLoops s = core::sectionThrough(*shownMesh_, points[0]);
    viewport_->setSection(s.loops, points[0], Eigen::Vector3d::UnitY());
    QStringList lengths;
    for (const double l : s.lengthsMm) lengths << QString::number(l, 'f', 1);
    const QString text = tr("Section at %1 mm: %2 loops (%3 mm)").arg(points[0].y(), 0, 'f', 0).arg(s.loops.size()).arg(lengths.join(QStringLiteral(", ")));
    statusBar()->showMessage(text);
    emit tapeMeasured(text);
    return;
  }
  if (pickingOblique_ && points.size() == 2) {
    pickingOblique_ = false;
    tapeObliqueGirthThrough(points[0], points[1]);
    return;
  }
  if (points.size() == 1) {
    const auto g = core::girthAround(*shownMesh_, points[0]);
    if (!g) {
      statusBar()->showMessage(tr("No closed section round that point"), 5000);
      emit tapeMeasured({});
      return;
    }
    viewport_->setMeasurementPath(g->tape, g->section);
    const QString text = tr("Girth at %1 mm: %2 mm by the tape (the raw section %3 mm)").arg(points[0].y(), 0, 'f', 0).arg(g->girthMm, 0, 'f', 1).arg(g->rawMm, 0, 'f', 1);
    statusBar()->showMessage(text);
    emit tapeMeasured(text);
    return;
  }
  // The straight distance at once; the surface one (an exact geodesic) on a worker thread.
  const Eigen::Vector3d a = points[0], b = points[1];
  viewport_->setMeasurementPath({a, b});
  const auto mesh = shownMesh_;
  runInBackground<core::PointTape>(
      this, tr("Measuring over the surface…"), [mesh, a, b](const geom::Progress&) { return core::tapeBetween(*mesh, a, b); },
      [this, a, b](core::PointTape t) {
        viewport_->setMeasurementPath(t.surface.points.size() >= 2 ? t.surface.points : std::vector<Eigen::Vector3d>{a, b});
        const QString text = tr("Tape: %1 mm straight, %2 mm over the surface").arg(t.straightMm, 0, 'f', 1).arg(t.surface.length, 0, 'f', 1);
        statusBar()->showMessage(text);
        emit tapeMeasured(text);
      },
      [this, a, b](const QString& why) {
        const QString text = tr("Tape: %1 mm straight (over the surface: %2)").arg((b - a).norm(), 0, 'f', 1).arg(why.isEmpty() ? tr("cancelled") : why);
        statusBar()->showMessage(text);
        emit tapeMeasured(text);
      });
}

void MainWindow::distanceDialog() {
  QStringList names;
  QStringList ids;
  for (const core::ProjectObject* b : document_->project().ofKind(core::ObjectKind::Body)) {
    if (QString::fromStdString(b->id) == shownBody_) continue;
    names << QString::fromStdString(b->name), ids << QString::fromStdString(b->id);
  }
  if (names.isEmpty()) {
    statusBar()->showMessage(tr("The project has no other body to compare with"), 5000);
    return;
  }
  bool ok = false;
  const QString chosen = QInputDialog::getItem(this, tr("Distance to Another Body"), tr("Colour the shown body by its distance to:"), names, 0, false, &ok);
  if (ok) showDistanceTo(ids[names.indexOf(chosen)]);
}

bool MainWindow::showDistanceTo(const QString& otherId) {
  const core::ProjectObject* other = document_->project().find(otherId.toStdString());
  if (!shownMesh_ || !other || !other->as<core::Body>() || !other->as<core::Body>()->mesh) return false;
  const std::vector<double> d = core::distancesBetween(*shownMesh_, *other->as<core::Body>()->mesh);
  double hi = 0.0;
  for (const double x : d) hi = std::max(hi, x);
  const double top = std::max(1.0, std::min(hi, 20.0));  // the scale: 0 to 20 mm at most
  const QString caption = tr("Distance to %1: blue 0 mm, red %2 mm and more (largest %3 mm)").arg(QString::fromStdString(other->name)).arg(top, 0, 'f', 1).arg(hi, 0, 'f', 1);
  viewport_->setColourMap(d, 0.0, top, caption);
  statusBar()->showMessage(caption);
  return true;
}

void MainWindow::captureCustomer() {
  CaptureWizard wizard(*document_, this);
  const int result = wizard.exec();
  if (!wizard.bodyId().isEmpty()) selectObject(wizard.bodyId());
  if (result == QDialog::Accepted) saveProject();  // into the customer's project
}

bool MainWindow::maybeSave() {
  if (!document_->isModified()) return true;
  const auto answer = QMessageBox::warning(this, tr("Unsaved changes"), tr("%1 has changes that are not saved. Save them?").arg(document_->displayName()),
                                           QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Cancel) return false;
  return answer == QMessageBox::Discard || saveProject();
}

void MainWindow::newProject() {
  if (!maybeSave()) return;
  document_->newProject();
  showSampleBody();
}

bool MainWindow::openFile(const QString& path, bool askFirst) {
  if (isMeshFile(path) && !isProjectFile(path)) {
    importBody(path);
    return true;
  }
  if (askFirst && !maybeSave()) return false;
  try {
    document_->open(path);
  } catch (const std::exception& e) {
    QMessageBox::critical(this, tr("Cannot open the project"), QString::fromStdString(e.what()));
    return false;
  }
  rememberRecent(QFileInfo(path).absoluteFilePath());
  rememberFolder(path);
  statusBar()->showMessage(tr("Opened %1 (%2 objects)").arg(path).arg(document_->project().objects().size()), 8000);
  // The newest body shown.
  const auto bodies = document_->project().ofKind(core::ObjectKind::Body);
  if (!bodies.empty()) selectObject(QString::fromStdString(bodies.back()->id));
  return true;
}

void MainWindow::openDialog() {
  QStringList patterns;
  for (const std::string& ext : geom::meshExtensions()) patterns << QStringLiteral("*") + QString::fromStdString(ext);
  const QString path = QFileDialog::getOpenFileName(this, tr("Open"), lastFolder(),
                                                    tr("Sartor projects (*.sartor);;Body meshes, imported (%1);;All files (*)").arg(patterns.join(QLatin1Char(' '))));
  if (!path.isEmpty()) openFile(path);
}

bool MainWindow::saveProject() {
  if (document_->filePath().isEmpty()) return saveAsDialog();
  return saveProjectAs(document_->filePath());
}

bool MainWindow::saveProjectAs(const QString& path) {
  try {
    document_->saveAs(path);
  } catch (const std::exception& e) {
    QMessageBox::critical(this, tr("Cannot save the project"), tr("%1\n\nThe project is still open and nothing was lost.").arg(QString::fromStdString(e.what())));
    return false;
  }
  rememberRecent(document_->filePath());
  rememberFolder(path);
  statusBar()->showMessage(tr("Saved %1").arg(document_->filePath()), 5000);
  return true;
}

bool MainWindow::saveAsDialog() {
  QString path = QFileDialog::getSaveFileName(this, tr("Save Project As"), lastFolder() + QStringLiteral("/") + document_->displayName(),
                                              tr("Sartor projects (*.sartor)"));
  if (path.isEmpty()) return false;
  if (!isProjectFile(path)) path += QStringLiteral(".sartor");
  return saveProjectAs(path);
}

void MainWindow::importDialog() {
  QStringList patterns;
  for (const std::string& ext : geom::meshExtensions()) patterns << QStringLiteral("*") + QString::fromStdString(ext);
  const QString path = QFileDialog::getOpenFileName(this, tr("Import Body"), lastFolder(), tr("Body meshes (%1)").arg(patterns.join(QLatin1Char(' '))));
  if (!path.isEmpty()) importBody(path);
}

void MainWindow::importBody(const QString& path) {
  if (busy_) {
    statusBar()->showMessage(tr("Busy: wait for the work in progress"), 5000);
    emit jobFinished(false);
    return;
  }
  busy_ = true;
  rememberFolder(path);
  const auto project = std::make_shared<const core::Project>(document_->project());  // the job's own copy
  using Result = std::shared_ptr<core::Command>;
  runInBackground<Result>(
      this, tr("Importing %1: finding its landmarks and measuring it…").arg(QFileInfo(path).fileName()),
      [project, file = path.toStdString()](const geom::Progress& progress) -> Result { return core::importBody(*project, file, {}, nullptr, progress); },
      [this, path](Result command) {
        busy_ = false;
        const size_t before = document_->project().objects().size();
        document_->push(std::unique_ptr<core::Command>(new SharedCommand(std::move(command))));
        rememberRecent(QFileInfo(path).absoluteFilePath());
        if (document_->project().objects().size() > before) selectObject(QString::fromStdString(document_->project().objects()[before].id));
        statusBar()->showMessage(tr("Imported %1").arg(path), 8000);
        emit jobFinished(true);
      },
      [this, path](const QString& why) {
        busy_ = false;
        if (why.isEmpty()) statusBar()->showMessage(tr("Import cancelled; the project is unchanged"), 8000);
        else QMessageBox::critical(this, tr("Cannot import the body"), tr("%1\n\nThe project is unchanged.").arg(why));
        emit jobFinished(false);
      });
}

void MainWindow::recomputeStale() {
  if (busy_) return;
  if (core::recomputeOrder(document_->project()).empty()) {
    statusBar()->showMessage(tr("Nothing is stale"), 5000);
    emit jobFinished(true);
    return;
  }
  busy_ = true;
  const auto project = std::make_shared<const core::Project>(document_->project());
  struct Done {
    std::shared_ptr<core::Command> command;
    core::RecomputeReport report;
  };
  runInBackground<Done>(
      this, tr("Recomputing what is stale…"),
      [project](const geom::Progress& progress) {
        Done d;
        d.command = core::recompute(*project, &d.report, progress);
        return d;
      },
      [this](Done d) {
        busy_ = false;
        document_->push(std::unique_ptr<core::Command>(new SharedCommand(std::move(d.command))));
        QString message = tr("Recomputed %1 objects").arg(d.report.recomputed.size());
        if (!d.report.failed.empty()) message += tr("; %1 failed (see Properties)").arg(d.report.failed.size());
        statusBar()->showMessage(message, 10000);
        emit jobFinished(d.report.failed.empty());
      },
      [this](const QString& why) {
        busy_ = false;
        if (why.isEmpty()) statusBar()->showMessage(tr("Recompute cancelled; nothing changed"), 8000);
        else QMessageBox::critical(this, tr("Cannot recompute"), why);
        emit jobFinished(false);
      });
}

void MainWindow::deleteSelected() {
  const QString id = tree_->selectedId();
  const core::ProjectObject* o = document_->project().find(id.toStdString());
  if (!o) return;
  const std::vector<std::string> dependents = document_->project().dependentsOf(o->id);
  try {
    if (o->kind() == core::ObjectKind::Customer) {
      const auto answer = QMessageBox::warning(
          this, tr("Delete customer"),
          tr("Delete %1 and all their data (%2 objects: captures with their frames, bodies, measurements)? The next save also removes the "
             "backup that holds them.")
              .arg(QString::fromStdString(o->name))
              .arg(dependents.size() + 1),
          QMessageBox::Yes | QMessageBox::Cancel, QMessageBox::Cancel);
      if (answer == QMessageBox::Yes) document_->push(core::deleteCustomer(document_->project(), o->id));
    } else {
      document_->push(core::removeObjects(document_->project(), {o->id}));
    }
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Cannot delete"), QString::fromStdString(e.what()));
  }
}

QString MainWindow::selectedCustomer() const {
  const core::ProjectObject* c = document_->project().customerOf(tree_->selectedId().toStdString());
  return c ? QString::fromStdString(c->id) : QString();
}

void MainWindow::newCustomerDialog() {
  bool ok = false;
  const QString name = QInputDialog::getText(this, tr("New Customer"), tr("Name:"), QLineEdit::Normal, QString(), &ok).trimmed();
  if (!ok || name.isEmpty()) return;
  document_->push(core::addCustomer(document_->project(), name.toStdString()));
  selectObject(QString::fromStdString(document_->project().objects().back().id));
}

void MainWindow::recordConsentDialog() {
  const QString id = selectedCustomer();
  if (id.isEmpty()) {
    statusBar()->showMessage(tr("Select a customer (or something of theirs) first"), 5000);
    return;
  }
  const core::ProjectObject& c = document_->project().at(id.toStdString());
  bool ok = false;
  const QString scope = QInputDialog::getText(this, tr("Consent of %1").arg(QString::fromStdString(c.name)),
                                              tr("What the customer consents to, today (empty withdraws the consent):"), QLineEdit::Normal,
                                              c.as<core::Customer>()->consent ? QString::fromStdString(c.as<core::Customer>()->consent->scope)
                                                                              : tr("capture and keep body measurements"),
                                              &ok)
                            .trimmed();
  if (!ok) return;
  std::optional<core::Consent> consent;
  if (!scope.isEmpty()) consent = core::Consent{core::nowIso8601().substr(0, 10), scope.toStdString()};
  document_->push(core::setConsent(document_->project(), id.toStdString(), consent));
}

void MainWindow::exportCustomerDialog() {
  const QString id = selectedCustomer();
  if (id.isEmpty()) {
    statusBar()->showMessage(tr("Select a customer (or something of theirs) first"), 5000);
    return;
  }
  const QString parent = QFileDialog::getExistingDirectory(this, tr("Export the Customer's Data into"), lastFolder());
  if (parent.isEmpty()) return;
  const QString folder = parent + QStringLiteral("/") + QString::fromStdString(document_->project().at(id.toStdString()).name);
  try {
    const auto written = core::exportCustomerData(document_->project(), id.toStdString(), folder.toStdString());
    statusBar()->showMessage(tr("Wrote %1 files into %2").arg(written.size()).arg(folder), 8000);
  } catch (const std::exception& e) {
    QMessageBox::critical(this, tr("Cannot export the customer's data"), QString::fromStdString(e.what()));
  }
}

void MainWindow::overrideMeasurement(const QString& set, const QString& key, std::optional<double> valueMm) {
  try {
    document_->push(core::overrideMeasurement(document_->project(), set.toStdString(), key.toStdString(), valueMm));
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Cannot enter the measurement"), QString::fromStdString(e.what()));
    documentChanged();  // the table shows the value there is again
  }
}

void MainWindow::exportMeasurementsDialog() {
  if (measurements_->shownSet().isEmpty()) {
    statusBar()->showMessage(tr("Select a body with measurements first"), 5000);
    return;
  }
  const QString path = QFileDialog::getSaveFileName(this, tr("Export Measurements"), lastFolder() + QStringLiteral("/measurements.csv"),
                                                    tr("CSV (*.csv);;JSON (*.json);;Seamly2D individual measurements (*.vit)"));
  if (path.isEmpty()) return;
  try {
    measurements_->exportTo(path);
    rememberFolder(path);
    statusBar()->showMessage(tr("Wrote %1").arg(path), 5000);
  } catch (const std::exception& e) {
    QMessageBox::critical(this, tr("Cannot export the measurements"), QString::fromStdString(e.what()));
  }
}

std::vector<core::RecoveryCopy> MainWindow::recoverableWork() const { return document_->recovery().orphans(); }

bool MainWindow::recover(const core::RecoveryCopy& copy) {
  try {
    core::Project project = core::loadProject(copy.file);
    document_->adopt(std::move(project), QString::fromStdString(copy.original.string()));
  } catch (const std::exception& e) {
    QMessageBox::critical(this, tr("Cannot recover the work"), QString::fromStdString(e.what()));
    return false;
  }
  core::RecoveryStore::discard(copy);
  statusBar()->showMessage(tr("Recovered unsaved work of %1: save it to keep it").arg(document_->displayName()), 10000);
  return true;
}

void MainWindow::offerRecovery() {
  for (const core::RecoveryCopy& copy : recoverableWork()) {
    const QString of = copy.original.empty() ? tr("an unsaved project") : QString::fromStdString(copy.original.string());
    const auto answer = QMessageBox::question(this, tr("Recover unsaved work"),
                                              tr("Sartor ended without saving %1 (autosaved %2). Recover that work?").arg(of, QString::fromStdString(copy.savedAt)),
                                              QMessageBox::Yes | QMessageBox::Discard | QMessageBox::Ignore, QMessageBox::Yes);
    if (answer == QMessageBox::Yes) {
      if (recover(copy)) return;  // one at a time: the others are offered at the next start
    } else if (answer == QMessageBox::Discard) {
      core::RecoveryStore::discard(copy);
    }
  }
}

QString MainWindow::lastFolder() const { return QSettings().value(QStringLiteral("files/lastFolder")).toString(); }

void MainWindow::rememberFolder(const QString& path) { QSettings().setValue(QStringLiteral("files/lastFolder"), QFileInfo(path).absolutePath()); }

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  for (const QUrl& url : event->mimeData()->urls()) {
    const QString path = url.toLocalFile();
    if (isProjectFile(path) || isMeshFile(path)) {
      event->acceptProposedAction();
      return;
    }
  }
}

void MainWindow::dropEvent(QDropEvent* event) {
  for (const QUrl& url : event->mimeData()->urls()) {
    const QString path = url.toLocalFile();
    if (isProjectFile(path) || isMeshFile(path)) {
      openFile(path);
      break;  // one at a time: a project replaces the last
    }
  }
  event->acceptProposedAction();
}

}  // namespace sartor::gui
