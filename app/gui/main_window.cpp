#include "main_window.hpp"

#include <QApplication>
#include <QDockWidget>
#include <QHeaderView>
#include <QInputDialog>
#include <QPointer>
#include <QProgressDialog>
#include <QTableWidget>
#include <QTimer>
#include <algorithm>
#include <atomic>
#include <memory>
#include <thread>
#include <QCloseEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QUndoStack>

#include <QStandardPaths>

#include "about_dialog.hpp"
#include "body_viewport.hpp"
#include "pattern_view.hpp"
#include "measurements_panel.hpp"
#include "project_document.hpp"
#include "sartor/geom/mesh_io.hpp"
#include "sartor/geom/section.hpp"
#include "sartor/core/measurement_request.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/mannequin.hpp"
#include "sartor/geom/mannequin_fit.hpp"
#include "sartor/geom/placeholder_body.hpp"

namespace sartor::gui {
namespace {

constexpr int kMaxRecentFiles = 8;
QString meshFilter() {
  QStringList patterns;
  for (const std::string& ext : geom::meshExtensions()) patterns << QStringLiteral("*") + QString::fromStdString(ext);
  return QObject::tr("Body meshes (%1);;All files (*)").arg(patterns.join(QLatin1Char(' ')));
}

QString describe(const geom::TriangleMesh& mesh) {
  const Eigen::Vector3d size = geom::boundingBox(mesh).sizes();
  return QObject::tr("%L1 vertices, %L2 triangles, height %L3 mm")
      .arg(mesh.nVertices())
      .arg(mesh.nFaces())
      .arg(size.y(), 0, 'f', 0);
}

}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      document_(new ProjectDocument(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/recovery"), this)) {
  viewport_ = new BodyViewport(this);
  patternView_ = new PatternView(this);
  patternView_->hide();  // until a pattern is shown
  auto* views = new QSplitter(Qt::Horizontal, this);
  views->addWidget(viewport_);
  views->addWidget(patternView_);
  setCentralWidget(views);
  bodyStatus_ = new QLabel(this);
  statusBar()->addPermanentWidget(bodyStatus_);
  setAcceptDrops(true);
  createDocks();
  createMenus();
  connect(document_, &ProjectDocument::changed, this, &MainWindow::documentChanged);
  connect(document_, &ProjectDocument::titleChanged, this, &MainWindow::updateTitle);
  restoreSettings();
  documentChanged();
  showSampleBody();
}

QUndoStack* MainWindow::undoStack() const { return document_->undoStack(); }

MainWindow::~MainWindow() {
  if (sampleBuild_.joinable()) sampleBuild_.join();
}

void MainWindow::createMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&New Project"), this, &MainWindow::newProject)->setShortcut(QKeySequence::New);
  file->addAction(tr("&Open…"), this, &MainWindow::openDialog)->setShortcut(QKeySequence::Open);
  recentMenu_ = file->addMenu(tr("Open &Recent"));
  file->addAction(tr("&Save"), this, &MainWindow::saveProject)->setShortcut(QKeySequence::Save);
  file->addAction(tr("Save &As…"), this, &MainWindow::saveAsDialog)->setShortcut(QKeySequence::SaveAs);
  file->addSeparator();
  file->addAction(tr("&Capture Customer…"), this, &MainWindow::captureCustomer)->setShortcut(QKeySequence(QStringLiteral("Ctrl+Shift+C")));
  file->addAction(tr("&Import Body…"), this, &MainWindow::importDialog)->setShortcut(QKeySequence(QStringLiteral("Ctrl+I")));
  file->addAction(tr("&View Body File…"), this, &MainWindow::openBodyDialog);
  file->addAction(tr("&Standard Mannequin"), this, &MainWindow::showSampleBody);
  QAction* fitMannequin = file->addAction(tr("Mannequin from &Measurements…"), this, &MainWindow::fitMannequinDialog);
  fitMannequin->setShortcut(QKeySequence(tr("Ctrl+M")));
  file->addSeparator();
  file->addAction(tr("Export Measure&ments…"), this, &MainWindow::exportMeasurementsDialog);
  QAction* exportImage = file->addAction(tr("&Export Viewport Image…"), this, &MainWindow::exportViewportImage);
  exportImage->setShortcut(QKeySequence(QStringLiteral("Ctrl+E")));
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = undoStack()->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addSeparator();
  edit->addAction(tr("Re&compute"), this, &MainWindow::recomputeStale)->setShortcut(QKeySequence(QStringLiteral("F5")));
  edit->addAction(tr("&Delete"), this, &MainWindow::deleteSelected)->setShortcut(QKeySequence::Delete);

  QMenu* customer = menuBar()->addMenu(tr("&Customer"));
  customer->addAction(tr("&New Customer…"), this, &MainWindow::newCustomerDialog);
  customer->addAction(tr("Record &Consent…"), this, &MainWindow::recordConsentDialog);
  customer->addAction(tr("&Export Customer's Data…"), this, &MainWindow::exportCustomerDialog);
  customer->addAction(tr("&Delete Customer and Their Data"), this, &MainWindow::deleteSelected);

  QMenu* tools = menuBar()->addMenu(tr("&Tools"));
  tools->addAction(tr("&Tape Between Two Points"), this, &MainWindow::tapeTwoPoints)->setShortcut(QKeySequence(QStringLiteral("T")));
  tools->addAction(tr("Tape &Girth at a Point's Height"), this, &MainWindow::tapeGirth)->setShortcut(QKeySequence(QStringLiteral("G")));
  tools->addAction(tr("Tape Girth Through &Two Points (Tilted)"), this, &MainWindow::tapeObliqueGirth)->setShortcut(QKeySequence(QStringLiteral("Shift+G")));
  tools->addAction(tr("&Section Plane at a Point's Height"), this, &MainWindow::sectionAtPoint)->setShortcut(QKeySequence(QStringLiteral("S")));
  tools->addAction(tr("Clear Se&ction"), this, [this] { viewport_->setSection({}, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY()); });
  tools->addSeparator();
  tools->addAction(tr("&Distance to Another Body…"), this, &MainWindow::distanceDialog);
  tools->addAction(tr("&Clear Colour Map"), this, [this] { viewport_->setColourMap({}, 0, 1, {}); });

  createPatternMenu();

  QMenu* view = menuBar()->addMenu(tr("&View"));
  struct Preset {
    const char* name;
    const char* key;
    ViewPreset preset;
  };
  // The numeric-keypad convention of CAD programs: 1 front, 3 side, 7 top; Ctrl for the opposite.
  for (const Preset& p : {Preset{"&Front", "1", ViewPreset::Front}, Preset{"&Back", "Ctrl+1", ViewPreset::Back},
                          Preset{"&Right Side", "3", ViewPreset::Right}, Preset{"&Left Side", "Ctrl+3", ViewPreset::Left},
                          Preset{"&Top", "7", ViewPreset::Top}}) {
    QAction* a = view->addAction(tr(p.name), this, [this, preset = p.preset] { viewport_->setView(preset); });
    a->setShortcut(QKeySequence(QString::fromLatin1(p.key)));
  }
  view->addSeparator();
  QAction* fit = view->addAction(tr("Fit &All"), this, [this] { viewport_->fitAll(); });
  fit->setShortcut(QKeySequence(QStringLiteral("F")));
  view->addSeparator();
  QAction* grid = view->addAction(tr("Floor &Grid"), this, [this](bool on) { viewport_->setFloorGridVisible(on); });
  grid->setCheckable(true);
  grid->setChecked(true);
  view->addSeparator();
  for (QDockWidget* dock : findChildren<QDockWidget*>()) view->addAction(dock->toggleViewAction());

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About Sartor"), this, [this] { AboutDialog(this).exec(); });
  help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
  rebuildRecentMenu();
}

bool MainWindow::openBody(const QString& path) {
  try {
    geom::MeshFile read = geom::readMesh(path.toStdString());
    showBody(std::make_shared<const geom::TriangleMesh>(std::move(read.mesh)), tr("%1 — Sartor").arg(QFileInfo(path).fileName()));
    rememberRecent(QFileInfo(path).absoluteFilePath());
    QString message = tr("Opened %1").arg(path);
    if (!read.warnings.empty()) message += tr(" (%1)").arg(QString::fromStdString(read.warnings.front()));
    statusBar()->showMessage(message, 8000);
    return true;
  } catch (const std::exception& e) {
    QMessageBox::critical(this, tr("Cannot open the body"), QString::fromStdString(e.what()));
    return false;
  }
}

void MainWindow::showBody(std::shared_ptr<const geom::TriangleMesh> mesh, const QString& title) {
  const geom::TriangleMesh& body = *mesh;
  ++shownBodies_;
  shownBody_.clear();
  shownMesh_ = std::move(mesh);
  measured_ = {};  // of the body shown before
  viewport_->setBody(body);
  viewport_->setLandmarks({});
  bodyStatus_->setText(describe(body));
  bodyTitle_ = title;
  bodyTitle_.remove(QStringLiteral(" — Sartor"));
  updateTitle();
}

void MainWindow::showSampleBody() {
  if (standardMannequin_) {
    showBody(standardMannequin_, tr("Standard mannequin — Sartor"));
    return;
  }
  const int shownBefore = shownBodies_;
  if (buildingSample_) return;
  buildingSample_ = true;
  statusBar()->showMessage(tr("Building the standard mannequin…"));
  const QPointer<MainWindow> window(this);
  if (sampleBuild_.joinable()) sampleBuild_.join();  // the last one, ended
  sampleBuild_ = std::thread([window, shownBefore] {
    std::shared_ptr<const geom::TriangleMesh> body;
    QString why;
    try {
      body = std::make_shared<const geom::TriangleMesh>(geom::buildMannequin(geom::defaultMannequin(geom::Sex::Female)));
    } catch (const std::exception& e) {
      why = QString::fromStdString(e.what());
    }
    // Back on the window's thread, which may have gone meanwhile.
    QMetaObject::invokeMethod(
        qApp,
        [window, shownBefore, body, why] {
          if (!window) return;
          MainWindow& w = *window;
          w.buildingSample_ = false;
          const bool replace = w.shownBodies_ == shownBefore;  // nothing else shown since it was asked for
          if (body) {
            w.standardMannequin_ = body;
            if (replace) {
              w.showBody(body, tr("Standard mannequin — Sartor"));
              w.statusBar()->clearMessage();
            }
          } else if (replace) {
            // Without its proportion tables the mannequin cannot be built: the figure made by code.
            w.showBody(std::make_shared<const geom::TriangleMesh>(geom::makePlaceholderBody()), tr("Sample body — Sartor"));
            w.statusBar()->showMessage(tr("The standard mannequin is unavailable (%1); showing a placeholder figure").arg(why));
          }
          emit w.sampleBodyReady();
        },
        Qt::QueuedConnection);
  });
}

void MainWindow::fitMannequinDialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Measurements to Fit"), QString(),
                                                    tr("Measurements (*.json *.vit *.smis);;All files (*)"));
  if (path.isEmpty()) return;
  bool ok = false;
  const QString sex = QInputDialog::getItem(this, tr("Mannequin"), tr("Body:"), {tr("Female"), tr("Male")}, 0, false, &ok);
  if (ok) fitMannequinTo(path, sex == tr("Male") ? geom::Sex::Male : geom::Sex::Female);
}

void MainWindow::fitMannequinTo(const QString& path, geom::Sex sex) {
  if (fitting_) {
    statusBar()->showMessage(tr("A mannequin is being fitted already"), 5000);
    return;
  }
  std::map<std::string, double> request;
  try {
    request = core::readMeasurementRequest(path.toStdString()).values;
  } catch (const std::exception& e) {
    QMessageBox::critical(this, tr("Cannot read the measurements"), QString::fromStdString(e.what()));
    emit mannequinFitted(false);
    return;
  }
  // The fit runs on a thread of its own; the dialog polls its progress and asks it to stop.
  struct Job {
    std::atomic<double> fraction{0.0};
    std::atomic<bool> cancel{false};
  };
  const auto job = std::make_shared<Job>();
  auto* dialog = new QProgressDialog(tr("Fitting the mannequin to %1…").arg(QFileInfo(path).fileName()), tr("Cancel"), 0, 100, this);
  dialog->setWindowModality(Qt::WindowModal);
  dialog->setMinimumDuration(300);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  connect(dialog, &QProgressDialog::canceled, this, [job] { job->cancel = true; });
  auto* timer = new QTimer(dialog);
  connect(timer, &QTimer::timeout, dialog, [dialog, job] { dialog->setValue(static_cast<int>(100.0 * job->fraction)); });
  timer->start(100);
  fitting_ = true;
  const QPointer<MainWindow> window(this);
  const QPointer<QProgressDialog> progress(dialog);
  std::thread([window, progress, job, request, sex, path] {
    // Back on the window's thread: the window or the dialog may have gone meanwhile.
    const auto finish = [window, progress](std::function<void(MainWindow&)> then) {
      QMetaObject::invokeMethod(
          qApp,
          [window, progress, then] {
            if (progress) progress->close();
            if (!window) return;
            window->fitting_ = false;
            then(*window);
          },
          Qt::QueuedConnection);
    };
    try {
      const geom::Progress report([job](double fraction, std::string_view) {
        job->fraction = fraction;
        return !job->cancel;
      });
      auto fit = std::make_shared<geom::MannequinFit>(geom::fitMannequin(sex, request, {}, report));
      finish([fit, path](MainWindow& w) { w.showFit(*fit, path); });
    } catch (const sartor::Cancelled&) {
      finish([](MainWindow& w) {
        w.statusBar()->showMessage(tr("Fitting cancelled; the body shown is unchanged"), 8000);
        emit w.mannequinFitted(false);
      });
    } catch (const std::exception& e) {
      const QString why = QString::fromStdString(e.what());
      finish([why](MainWindow& w) {
        QMessageBox::critical(&w, tr("Cannot fit the mannequin"), why);
        emit w.mannequinFitted(false);
      });
    }
  }).detach();
}

void MainWindow::showFit(const geom::MannequinFit& fit, const QString& path) {
  showBody(std::make_shared<const geom::TriangleMesh>(fit.mesh), tr("Mannequin for %1 — Sartor").arg(QFileInfo(path).fileName()));
  if (!measurementDock_) {
    measurementDock_ = new QDockWidget(tr("Measurements"), this);
    measurementDock_->setObjectName(QStringLiteral("measurements"));
    measurementTable_ = new QTableWidget(0, 5, measurementDock_);
    measurementTable_->setHorizontalHeaderLabels({tr("Measurement"), tr("Requested (mm)"), tr("Achieved (mm)"), tr("Difference"), tr("Fitted")});
    measurementTable_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    measurementTable_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    measurementTable_->verticalHeader()->hide();
    measurementDock_->setWidget(measurementTable_);
    addDockWidget(Qt::RightDockWidgetArea, measurementDock_);
  }
  measurementDock_->show();
  measurementTable_->setRowCount(0);
  const auto number = [](double v) { return QString::number(v, 'f', 1); };
  for (const geom::MeasurementDefinition& d : geom::bodyMeasurementKeys()) {
    const auto it = fit.measurements.find(std::string(d.key));
    if (it == fit.measurements.end()) continue;
    const geom::FittedMeasurement& m = it->second;
    const int row = measurementTable_->rowCount();
    measurementTable_->insertRow(row);
    measurementTable_->setItem(row, 0, new QTableWidgetItem(QString::fromUtf8(d.key.data(), static_cast<int>(d.key.size()))));
    measurementTable_->setItem(row, 1, new QTableWidgetItem(m.requestedMm ? number(*m.requestedMm) : QString()));
    measurementTable_->setItem(row, 2, new QTableWidgetItem(m.achievedMm ? number(*m.achievedMm) : QString()));
    measurementTable_->setItem(row, 3, new QTableWidgetItem(m.requestedMm && m.achievedMm ? QString::asprintf("%+.1f", *m.achievedMm - *m.requestedMm) : QString()));
    // The reason a request was not fitted in the cell's tooltip: the column stays narrow.
    const QString fitted = !m.notMeasured.empty()   ? tr("no: not measured on the mannequin")
                           : !m.unreachable.empty() ? tr("no: out of the mannequin's reach")
                           : m.steered              ? tr("yes")
                                                    : tr("no: follows from the others");
    auto* cell = new QTableWidgetItem(m.requestedMm ? fitted : QString());
    cell->setToolTip(QString::fromStdString(!m.notMeasured.empty() ? m.notMeasured : m.unreachable));
    measurementTable_->setItem(row, 4, cell);
  }
  // Wide enough for every column, the viewport keeping the rest.
  measurementTable_->resizeColumnsToContents();
  measurementDock_->setMinimumWidth(std::min(width() / 2, measurementTable_->horizontalHeader()->length() + 30));
  QStringList notFitted;  // asked for, but not measured on the mannequin or out of its reach
  for (const auto& [key, m] : fit.measurements) {
    if (!m.notMeasured.empty() || !m.unreachable.empty()) notFitted << QString::fromStdString(key);
  }
  QString message = !notFitted.isEmpty() ? tr("Mannequin fitted (%1 builds); not fitted: %2").arg(fit.builds).arg(notFitted.join(QStringLiteral(", ")))
                    : fit.converged     ? tr("Mannequin fitted (%1 bodies built and measured): every fitted measurement within tolerance").arg(fit.builds)
                                        : tr("Mannequin fitted, but not every fitted measurement is within tolerance: see Measurements");
  if (!fit.stopped.empty()) message += tr(" (stopped early, at %1)").arg(QString::fromStdString(fit.stopped));
  statusBar()->showMessage(message, 10000);
  emit mannequinFitted(true);
}

void MainWindow::openBodyDialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open Body"), QString(), meshFilter());
  if (!path.isEmpty()) openBody(path);
}

void MainWindow::exportViewportImage() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Export Viewport Image"), QStringLiteral("viewport.png"),
                                                    tr("PNG images (*.png)"));
  if (path.isEmpty()) return;
  if (!viewport_->grabViewport().save(path, "PNG")) {
    QMessageBox::critical(this, tr("Cannot export the image"), tr("%1 could not be written.").arg(path));
  }
}

void MainWindow::rememberRecent(const QString& path) {
  recentFiles_.removeAll(path);
  recentFiles_.prepend(path);
  while (recentFiles_.size() > kMaxRecentFiles) recentFiles_.removeLast();
  rebuildRecentMenu();
  saveSettings();
}

void MainWindow::rebuildRecentMenu() {
  recentMenu_->clear();
  for (const QString& path : recentFiles_) {
    recentMenu_->addAction(QFileInfo(path).fileName(), this, [this, path] {
      if (path.endsWith(QLatin1String(".sartor"))) openFile(path);
      else openBody(path);
    })->setToolTip(path);
  }
  recentMenu_->setEnabled(!recentFiles_.isEmpty());
}

void MainWindow::restoreSettings() {
  const QSettings settings;
  if (!restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray())) resize(1200, 800);
  restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
  recentFiles_ = settings.value(QStringLiteral("files/recent")).toStringList();
  measurements_->setUnit(static_cast<DisplayUnit>(std::clamp(settings.value(QStringLiteral("measurements/unit"), 1).toInt(), 0, 2)));
  rebuildRecentMenu();
}

void MainWindow::saveSettings() const {
  QSettings settings;
  settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
  settings.setValue(QStringLiteral("window/state"), saveState());
  settings.setValue(QStringLiteral("files/recent"), recentFiles_);
  settings.setValue(QStringLiteral("measurements/unit"), static_cast<int>(measurements_->unit()));
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (busy_ || !maybeSave()) {
    event->ignore();
    return;
  }
  saveSettings();
  event->accept();
}

}  // namespace sartor::gui
