// The technician's workstation on a project under Xvfb: a body imported is measured, the
// measurements table shows what `sartor-cli measure` gives for the same file, a value entered
// by hand is undone and redone, landmarks and a girth are drawn on the body, the project is
// saved and reopened as it was, unsaved work is asked about and recovered after a crash.
#include <QAbstractButton>
#include <QApplication>
#include <QDir>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMessageBox>
#include <QLabel>
#include <QMimeData>
#include <QMouseEvent>
#include <QProcess>
#include <QRegularExpression>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTimer>
#include <QUndoStack>
#include <QVTKOpenGLNativeWidget.h>
#include <QtTest>
#include <sys/wait.h>
#include <unistd.h>

#include "body_viewport.hpp"
#include "capture_wizard.hpp"
#include "main_window.hpp"
#include "measurements_panel.hpp"
#include "pattern_view.hpp"
#include "project_document.hpp"
#include "project_tree.hpp"
#include "properties_panel.hpp"
#include "sartor/core/derivation.hpp"
#include "sartor/core/pattern_operations.hpp"
#include "sartor/core/recovery.hpp"
#include "sartor/core/turntable_calibration.hpp"
#include "sartor/core/workflow.hpp"
#include "sartor/geom/body_measurement.hpp"
#include "sartor/geom/mannequin.hpp"
#include "sartor/geom/mesh_io.hpp"
#include "sartor/scan/board_image.hpp"
#include "sartor/scan/calibration_file.hpp"
#include "turntable_board_views.hpp"

using sartor::gui::DisplayUnit;
using sartor::gui::MainWindow;
using sartor::gui::MeasurementsPanel;

namespace {

QString outputPath(const QString& name) {
  const QString dir = QStringLiteral(SARTOR_TEST_OUTPUT_DIR);
  QDir().mkpath(dir);
  return dir + QLatin1Char('/') + name;
}

// Answers the next message box with `button` and records its text.
void answerNextMessageBox(QMessageBox::StandardButton button, QString* text) {
  QTimer::singleShot(300, [button, text] {
    for (QWidget* w : QApplication::topLevelWidgets()) {
      if (auto* box = qobject_cast<QMessageBox*>(w); box && box->isVisible()) {
        if (text) *text = box->text();
        box->button(button)->click();
        return;
      }
    }
  });
}

// The values (mm) of a column of the measurements table, by key.
std::map<QString, double> tableValues(const sartor::gui::MeasurementsPanel& panel) {
  std::map<QString, double> values;
  const double per = sartor::gui::millimetresPer(panel.unit());
  for (int r = 0; r < panel.table()->rowCount(); ++r) {
    bool ok = false;
    const double v = panel.table()->item(r, MeasurementsPanel::kValue)->text().toDouble(&ok);
    if (ok) values[panel.table()->item(r, MeasurementsPanel::kKey)->data(Qt::UserRole).toString()] = v * per;
  }
  return values;
}

bool importInto(MainWindow& window, const QString& path) {
  QSignalSpy done(&window, &MainWindow::jobFinished);
  window.importBody(path);
  if (!done.wait(60000)) return false;
  return done.front().front().toBool();
}

}  // namespace

class WorkstationTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, dir_.path());
    body_ = dir_.filePath(QStringLiteral("customer.ply"));
    sartor::geom::writeMesh(body_.toStdString(), sartor::geom::buildMannequin(sartor::geom::defaultMannequin(sartor::geom::Sex::Female)));
  }

  void anImportedBodyShowsTheMeasurementsThatMeasureGives() {
    MainWindow window;
    window.resize(1400, 900);
    window.show();
    QVERIFY(importInto(window, body_));
    const sartor::core::Project& project = window.document()->project();
    QCOMPARE(project.objects().size(), size_t(3));  // body, landmarks, measurements
    QVERIFY(window.document()->isModified());
    QVERIFY(window.windowTitle().contains(QStringLiteral("Untitled")));
    auto* panel = window.measurementsPanel();
    panel->setUnit(DisplayUnit::Millimetre);
    // `sartor-cli measure` on the same file: the truth the table must show.
    QProcess cli;
    cli.start(QStringLiteral(SARTOR_CLI), {QStringLiteral("measure"), body_, QStringLiteral("--format"), QStringLiteral("json")});
    QVERIFY(cli.waitForFinished(60000));
    QCOMPARE(cli.exitCode(), 0);
    const QJsonObject truth = QJsonDocument::fromJson(cli.readAllStandardOutput()).object()[QStringLiteral("measurements")].toObject();
    QVERIFY(truth.size() > 25);
    const auto shown = tableValues(*panel);
    double worst = 0.0;
    for (const QString& key : truth.keys()) {
      const double v = truth[key].toObject()[QStringLiteral("value_mm")].toDouble();
      QVERIFY2(shown.count(key), qPrintable(key + QStringLiteral(" is not in the table")));
      worst = std::max(worst, std::abs(shown.at(key) - v));
    }
    qInfo("%d measurements in the table, largest difference from `measure`: %.3f mm (the table shows 0.1 mm)", static_cast<int>(truth.size()), worst);
    QVERIFY(worst <= 0.05 + 1e-9);
    // In centimetres, the same values.
    panel->setUnit(DisplayUnit::Centimetre);
    const auto inCm = tableValues(*panel);
    QVERIFY(std::abs(inCm.at(QStringLiteral("waist_girth")) - shown.at(QStringLiteral("waist_girth"))) <= 0.05);
    // The tree holds the body with its results under it; the properties show the body's size.
    QCOMPARE(window.projectTree()->topLevelItemCount(), 1);
    QCOMPARE(window.projectTree()->topLevelItem(0)->childCount(), 2);  // its landmarks, its measurements
    window.selectObject(QString::fromStdString(project.ofKind(sartor::core::ObjectKind::Body).front()->id));
    QVERIFY(window.propertiesPanel()->valueOf(QStringLiteral("Triangles")).size() > 0);
  }

  void aValueEnteredByHandIsUndoneAndRedone() {
    MainWindow window;
    window.show();
    QVERIFY(importInto(window, body_));
    auto* panel = window.measurementsPanel();
    panel->setUnit(DisplayUnit::Centimetre);
    const int row = panel->rowOf(QStringLiteral("waist_girth"));
    QVERIFY(row >= 0);
    // Each measurement by its ISO 8559-1 name and clause beside the key.
    QCOMPARE(panel->table()->horizontalHeaderItem(MeasurementsPanel::kName)->text(), QStringLiteral("ISO 8559-1"));
    QCOMPARE(panel->table()->item(panel->rowOf(QStringLiteral("bust_girth")), MeasurementsPanel::kName)->text(), QStringLiteral("Bust girth (5.3.4)"));
    QCOMPARE(panel->table()->item(panel->rowOf(QStringLiteral("knee_height")), MeasurementsPanel::kName)->text(), QStringLiteral("Knee height"));
    const QString computed = panel->table()->item(row, MeasurementsPanel::kValue)->text();
    panel->table()->item(row, MeasurementsPanel::kValue)->setText(QStringLiteral("75.5"));  // as typed, in cm
    QCOMPARE(panel->table()->item(panel->rowOf(QStringLiteral("waist_girth")), MeasurementsPanel::kValue)->text(), QStringLiteral("75.50"));
    QVERIFY(panel->table()->item(panel->rowOf(QStringLiteral("waist_girth")), MeasurementsPanel::kSource)->text().startsWith(QStringLiteral("manual")));
    const auto* set = window.document()->project().ofKind(sartor::core::ObjectKind::MeasurementSet).front()->as<sartor::core::Measurements>();
    QCOMPARE(set->overrides.at("waist_girth"), 755.0);
    window.undoStack()->undo();
    QCOMPARE(panel->table()->item(panel->rowOf(QStringLiteral("waist_girth")), MeasurementsPanel::kValue)->text(), computed);
    QCOMPARE(panel->table()->item(panel->rowOf(QStringLiteral("waist_girth")), MeasurementsPanel::kSource)->text(), QStringLiteral("computed"));
    window.undoStack()->redo();
    QCOMPARE(panel->table()->item(panel->rowOf(QStringLiteral("waist_girth")), MeasurementsPanel::kValue)->text(), QStringLiteral("75.50"));
    // Not a number: nothing changes.
    const int commands = window.undoStack()->count();
    panel->table()->item(panel->rowOf(QStringLiteral("hip_girth")), MeasurementsPanel::kValue)->setText(QStringLiteral("wide"));
    QCOMPARE(window.undoStack()->count(), commands);
  }

  void landmarksAndAGirthAreDrawnOnTheBody() {
    MainWindow window;
    window.resize(1400, 900);
    window.show();
    QVERIFY(importInto(window, body_));
    const sartor::core::Project& project = window.document()->project();
    const auto* landmarks = project.ofKind(sartor::core::ObjectKind::LandmarkSet).front()->as<sartor::core::Landmarks>();
    QCOMPARE(window.viewport()->nLandmarks(), landmarks->set.found.size());
    const QImage before = window.viewport()->grabViewport();
    QVERIFY(window.drawMeasurement(QStringLiteral("waist_girth")));
    QTest::qWait(200);
    const QImage image = window.viewport()->grabViewport();
    QVERIFY(image.save(outputPath(QStringLiteral("workstation_landmarks_waist_girth.png"))));
    QVERIFY(window.grab().save(outputPath(QStringLiteral("workstation_whole.png"))));
    // Not blank: the body's warm skin, the landmarks' green, and the tape's blue where it was not before.
    int skin = 0, green = 0, tape = 0, tapeBefore = 0;
    for (int y = 0; y < image.height(); ++y) {
      for (int x = 0; x < image.width(); ++x) {
        const QColor c = image.pixelColor(x, y), b = before.pixelColor(x, y);
        if (c.red() - c.blue() > 25 && c.green() < c.red()) ++skin;
        if (c.green() > 150 && c.green() > c.red() + 40 && c.green() > c.blue() + 60) ++green;
        if (c.blue() > 180 && c.blue() > c.red() + 100) ++tape;
        if (b.blue() > 180 && b.blue() > b.red() + 100) ++tapeBefore;
      }
    }
    qInfo("viewport %dx%d: skin %d px, landmark marks %d px, tape %d px (%d before it was drawn)", image.width(), image.height(), skin, green, tape, tapeBefore);
    QVERIFY(skin > 5000);
    QVERIFY(green > 50);
    QVERIFY(tape > tapeBefore + 50);
    // The drawing is the engine's: the tape's length is the girth.
    const auto& waist = project.ofKind(sartor::core::ObjectKind::MeasurementSet).front()->as<sartor::core::Measurements>()->computed.values.at("waist_girth");
    double length = 0.0;
    for (size_t i = 1; i < waist.path.size(); ++i) length += (waist.path[i] - waist.path[i - 1]).norm();
    qInfo("waist girth %.2f mm, its drawn tape %.2f mm", waist.valueMm, length);
    QVERIFY(std::abs(length - waist.valueMm) < 0.5);
  }

  // A landmark dragged on the body with the mouse moves, and the measurements from it follow:
  // the waist height by the landmark's fall, as the closed form says; undo puts both back.
  void draggingALandmarkMovesItAndItsMeasurementsFollow() {
    MainWindow window;
    window.resize(1400, 900);
    window.show();
    QVERIFY(importInto(window, body_));
    QTest::qWait(200);
    const sartor::core::Project& project = window.document()->project();
    const std::string landmarks = project.ofKind(sartor::core::ObjectKind::LandmarkSet).front()->id;
    const std::string set = project.ofKind(sartor::core::ObjectKind::MeasurementSet).front()->id;
    const auto landmark = [&] { return project.at(landmarks).as<sartor::core::Landmarks>()->set.found.at("waist_side_left").position; };
    const auto height = [&] { return project.at(set).as<sartor::core::Measurements>()->computed.values.at("waist_height").valueMm; };
    const Eigen::Vector3d before = landmark();
    const double heightBefore = height();
    auto* viewport = window.viewport();
    const auto at = viewport->screenPositionOf("waist_side_left");
    QVERIFY(at.has_value());
    // Press on the marker, drag 25 px down the body's side, let go.
    const QPointF to = *at + QPointF(-2.0, 25.0);
    QMouseEvent press(QEvent::MouseButtonPress, *at, Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(viewport, &press);
    for (int i = 1; i <= 5; ++i) {
      QMouseEvent move(QEvent::MouseMove, *at + (to - *at) * (i / 5.0), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
      QApplication::sendEvent(viewport, &move);
    }
    QMouseEvent release(QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(viewport, &release);
    QCOMPARE(window.undoStack()->undoText(), QStringLiteral("Move landmark waist_side_left"));
    const Eigen::Vector3d after = landmark();
    qInfo("waist_side_left dragged from (%.1f, %.1f, %.1f) to (%.1f, %.1f, %.1f); waist height %.2f -> %.2f mm", before.x(), before.y(), before.z(),
          after.x(), after.y(), after.z(), heightBefore, height());
    QVERIFY(after.y() < before.y() - 10.0);  // down the body
    // The waist height follows the left side waist point's fall (it is taken at that point's
    // level, the right one at the same level on a body standing straight).
    QVERIFY(std::abs((height() - heightBefore) - (after.y() - before.y())) < 1e-9);
    QVERIFY(viewport->grabViewport().save(outputPath(QStringLiteral("workstation_landmark_dragged.png"))));
    window.undoStack()->undo();
    QCOMPARE(landmark(), before);
    QCOMPARE(height(), heightBefore);
    // A press away from every marker turns the camera, moving nothing.
    const int commands = window.undoStack()->count();
    QMouseEvent elsewhere(QEvent::MouseButtonPress, QPointF(5, 5), Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(viewport, &elsewhere);
    QMouseEvent up(QEvent::MouseButtonRelease, QPointF(5, 5), Qt::LeftButton, Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(viewport, &up);
    QCOMPARE(window.undoStack()->count(), commands);
    answerNextMessageBox(QMessageBox::Discard, nullptr);
    window.close();
  }

  // The tape tool: two points clicked on the body give the straight and the surface distance;
  // a point, the girth round the body at its height — the waist's at the waist's side point.
  // Another body's distance colours the body.
  void theTapeToolAndTheDistanceMap() {
    MainWindow window;
    window.resize(1400, 900);
    window.show();
    QVERIFY(importInto(window, body_));
    QTest::qWait(200);
    auto* viewport = window.viewport();
    const sartor::core::Project& project = window.document()->project();
    const auto& found = project.ofKind(sartor::core::ObjectKind::LandmarkSet).front()->as<sartor::core::Landmarks>()->set.found;
    const auto& values = project.ofKind(sartor::core::ObjectKind::MeasurementSet).front()->as<sartor::core::Measurements>()->computed.values;
    const auto click = [&](const QPointF& at) {
      QMouseEvent press(QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
      QApplication::sendEvent(viewport, &press);
      QMouseEvent release(QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton, Qt::NoModifier);
      QApplication::sendEvent(viewport, &release);
    };
    QSignalSpy measured(&window, &MainWindow::tapeMeasured);
    window.tapeTwoPoints();
    QVERIFY(viewport->picking());
    click(*viewport->screenPositionOf("bust_point_left"));
    click(*viewport->screenPositionOf("bust_point_right"));
    QVERIFY(measured.wait(60000));
    const QString text = measured.front().front().toString();
    const QRegularExpression numbers(QStringLiteral("([0-9.]+) mm straight, ([0-9.]+) mm over the surface"));
    const auto match = numbers.match(text);
    QVERIFY2(match.hasMatch(), qPrintable(text));
    const double straight = match.captured(1).toDouble(), surface = match.captured(2).toDouble();
    const double between = (found.at("bust_point_left").position - found.at("bust_point_right").position).norm();
    qInfo("tape between the bust points: %.1f mm straight, %.1f mm over the surface (the landmarks %.1f mm apart)", straight, surface, between);
    QVERIFY(std::abs(straight - between) < 10.0);  // clicked within a few pixels of the markers
    QVERIFY(surface >= straight - 0.1);
    measured.clear();
    window.tapeGirth();
    click(*viewport->screenPositionOf("waist_side_left"));
    QVERIFY(!measured.isEmpty() || measured.wait(10000));
    const auto girth = QRegularExpression(QStringLiteral("([0-9.]+) mm by the tape")).match(measured.front().front().toString());
    QVERIFY2(girth.hasMatch(), qPrintable(measured.front().front().toString()));
    qInfo("tape girth at the waist's side point: %.1f mm; the waist girth %.1f mm", girth.captured(1).toDouble(), values.at("waist_girth").valueMm);
    QVERIFY(std::abs(girth.captured(1).toDouble() - values.at("waist_girth").valueMm) < 10.0);
    QVERIFY(viewport->grabViewport().save(outputPath(QStringLiteral("workstation_tape_girth.png"))));
    // A tilted girth through the cervicale and the front neck point: the engine's neck base
    // girth (taken in that plane, level across the body).
    // (Through the landmarks themselves: from any one side a shoulder hides one of them.)
    measured.clear();
    window.tapeObliqueGirthThrough(found.at("front_neck_point").position, found.at("cervicale").position);
    QVERIFY(!measured.isEmpty());
    const auto oblique = QRegularExpression(QStringLiteral("([0-9.]+) mm by the tape")).match(measured.front().front().toString());
    QVERIFY2(oblique.hasMatch(), qPrintable(measured.front().front().toString()));
    qInfo("tilted tape girth through the front neck point and the cervicale: %.1f mm; the neck base girth %.1f mm", oblique.captured(1).toDouble(),
          values.at("neck_base_girth").valueMm);
    QVERIFY(std::abs(oblique.captured(1).toDouble() - values.at("neck_base_girth").valueMm) < 3.0);
    QVERIFY(viewport->grabViewport().save(outputPath(QStringLiteral("workstation_tilted_girth.png"))));
    // A section plane at the knee's height cuts both legs (and the hands, where they hang that low).
    measured.clear();
    window.sectionAtPoint();
    click(*viewport->screenPositionOf("knee_right"));
    QVERIFY(!measured.isEmpty());
    const auto loops = QRegularExpression(QStringLiteral("([0-9]+) loops")).match(measured.front().front().toString());
    QVERIFY2(loops.hasMatch() && loops.captured(1).toInt() >= 2, qPrintable(measured.front().front().toString()));
    QVERIFY(viewport->grabViewport().save(outputPath(QStringLiteral("workstation_section.png"))));

    // A second scan 4 mm in front of the first: the map says 4 mm almost everywhere.
    sartor::geom::TriangleMesh moved = *sartor::core::bodyOf(*project.ofKind(sartor::core::ObjectKind::Body).front()).mesh;
    moved.vertices.col(2).array() += 4.0;
    const QString second = dir_.filePath(QStringLiteral("second.ply"));
    sartor::geom::writeMesh(second.toStdString(), moved);
    QVERIFY(importInto(window, second));
    window.selectObject(QString::fromStdString(project.ofKind(sartor::core::ObjectKind::Body).front()->id));
    QVERIFY(window.showDistanceTo(QString::fromStdString(project.ofKind(sartor::core::ObjectKind::Body).back()->id)));
    const QImage map = viewport->grabViewport();
    QVERIFY(map.save(outputPath(QStringLiteral("workstation_distance_map.png"))));
    int coloured = 0;
    for (int y = 0; y < map.height(); ++y) {
      for (int x = 0; x < map.width(); ++x) {
        const QColor c = map.pixelColor(x, y);
        if (c.saturation() > 120 && std::abs(c.red() - 222) > 30) ++coloured;  // the map's hues, not the skin
      }
    }
    qInfo("distance map: %d coloured pixels", coloured);
    QVERIFY(coloured > 5000);
    answerNextMessageBox(QMessageBox::Discard, nullptr);
    window.close();
  }

  // A mesh dropped on the window is imported; a project dropped is opened.
  void droppedFilesAreImportedOrOpened() {
    MainWindow window;
    window.show();
    QMimeData mesh;
    mesh.setUrls({QUrl::fromLocalFile(body_)});
    QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, &mesh, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&window, &enter);
    QVERIFY(enter.isAccepted());
    QSignalSpy done(&window, &MainWindow::jobFinished);
    QDropEvent drop(QPointF(10, 10), Qt::CopyAction, &mesh, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&window, &drop);
    QVERIFY(done.wait(60000));
    QCOMPARE(window.document()->project().objects().size(), size_t(3));
    const QString file = dir_.filePath(QStringLiteral("dropped.sartor"));
    QVERIFY(window.saveProjectAs(file));
    MainWindow other;
    other.show();
    QMimeData project;
    project.setUrls({QUrl::fromLocalFile(file)});
    QDragEnterEvent enterProject(QPoint(10, 10), Qt::CopyAction, &project, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&other, &enterProject);  // a drop always comes after its enter
    QDropEvent dropProject(QPointF(10, 10), Qt::CopyAction, &project, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&other, &dropProject);
    QCOMPARE(other.document()->filePath(), QFileInfo(file).absoluteFilePath());
    QCOMPARE(other.document()->project().objects().size(), size_t(3));
    QMimeData text;
    text.setUrls({QUrl::fromLocalFile(dir_.filePath(QStringLiteral("notes.txt")))});
    QDragEnterEvent refuse(QPoint(10, 10), Qt::CopyAction, &text, Qt::LeftButton, Qt::NoModifier);
    refuse.setAccepted(false);
    QApplication::sendEvent(&other, &refuse);
    QVERIFY(!refuse.isAccepted());
  }

  void aSavedProjectReopensAsItWas() {
    const QString file = dir_.filePath(QStringLiteral("Ann.sartor"));
    std::map<QString, double> values;
    {
      MainWindow window;
      window.show();
      QVERIFY(importInto(window, body_));
      window.measurementsPanel()->setUnit(DisplayUnit::Millimetre);
      values = tableValues(*window.measurementsPanel());
      QVERIFY(window.saveProjectAs(file));
      QVERIFY(!window.document()->isModified());
      QVERIFY(!window.isWindowModified());
      QVERIFY(window.windowTitle().contains(QStringLiteral("Ann.sartor")));
      QCOMPARE(window.recentFiles().front(), QFileInfo(file).absoluteFilePath());
    }
    MainWindow reopened;
    reopened.show();
    QVERIFY(reopened.openFile(file, false));
    QCOMPARE(reopened.document()->project().objects().size(), size_t(3));
    reopened.measurementsPanel()->setUnit(DisplayUnit::Millimetre);
    const auto again = tableValues(*reopened.measurementsPanel());
    QCOMPARE(again.size(), values.size());
    for (const auto& [key, v] : values) QCOMPARE(again.at(key), v);
    // A file that is not a project: said, and the open project kept.
    QString said;
    answerNextMessageBox(QMessageBox::Ok, &said);
    QVERIFY(!reopened.openFile(body_ + QStringLiteral(".sartor"), false));
    QVERIFY2(said.contains(QStringLiteral(".sartor")), qPrintable(said));
    QCOMPARE(reopened.document()->project().objects().size(), size_t(3));
  }

  void closingWithUnsavedChangesAsksFirst() {
    MainWindow window;
    window.show();
    QVERIFY(importInto(window, body_));
    QString asked;
    answerNextMessageBox(QMessageBox::Cancel, &asked);
    QVERIFY(!window.close());
    QVERIFY(window.isVisible());
    QVERIFY2(asked.contains(QStringLiteral("not saved")), qPrintable(asked));
    answerNextMessageBox(QMessageBox::Discard, nullptr);
    QVERIFY(window.close());
  }

  // The technician's flow end to end on the synthetic sensor: customer and consent, device,
  // live depth, capture, reconstruction, review; saved, reopened, and measured as
  // `sartor-cli measure` measures the reconstructed body's file.
  // A block drafted from the imported body's measurements shows in the pattern view beside
  // the 3D viewport; a notch slides along its edge and a corner moves where it is let go, each
  // a command; a drafting parameter typed in the properties drafts it again; a sleeve's cap
  // ease shows as a seam whose sides differ.
  void aPatternIsDraftedShownAndEditedInThePatternView() {
    MainWindow window;
    window.resize(1500, 900);
    window.show();
    QVERIFY(importInto(window, body_));
    const sartor::core::Project& project = window.document()->project();
    const QString set = QString::fromStdString(project.ofKind(sartor::core::ObjectKind::MeasurementSet).front()->id);
    QVERIFY(window.draftPattern(set, QStringLiteral("skirt")));
    const QString id = QString::fromStdString(project.objects().back().id);
    auto* view = window.patternView();
    QVERIFY(view->isVisible());
    QTest::qWait(200);
    const auto pattern = [&] { return &sartor::core::patternOf(project.at(id.toStdString())); };
    QCOMPARE(view->pattern(), pattern());
    QVERIFY(view->grab().save(outputPath(QStringLiteral("pattern_view_skirt.png"))));

    // The front's first notch dragged along its edge.
    const auto* front = pattern()->findPiece("front");
    QVERIFY(front && !front->notches.empty());
    const double before = front->notches[0].positionMm;
    const auto notch = view->widgetPositionOfNotch(QStringLiteral("front"), 0);
    QVERIFY(notch.has_value());
    const Eigen::Vector2d along = front->pointOnEdge(front->notches[0].edge, before + 20.0);
    const QPoint to = view->mapFromScene(view->mapToScene(*notch) + QPointF(along.x() - front->pointOnEdge(front->notches[0].edge, before).x(),
                                                                            -(along.y() - front->pointOnEdge(front->notches[0].edge, before).y())));
    QTest::mousePress(view->viewport(), Qt::LeftButton, Qt::NoModifier, *notch);
    QMouseEvent move(QEvent::MouseMove, to, Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(view->viewport(), &move);
    QTest::mouseRelease(view->viewport(), Qt::LeftButton, Qt::NoModifier, to);
    QCOMPARE(window.undoStack()->undoText(), QStringLiteral("Move notch 0 of front"));
    const double after = pattern()->findPiece("front")->notches[0].positionMm;
    qInfo("notch dragged 20 mm along its edge: %.2f -> %.2f mm", before, after);
    QVERIFY(std::abs(after - before - 20.0) < 2.0);  // within a pixel or two of the drag
    window.undoStack()->undo();
    QCOMPARE(pattern()->findPiece("front")->notches[0].positionMm, before);

    // A corner of the front dragged 10 px to the right.
    const Eigen::Vector2d corner = pattern()->findPiece("front")->edge(1).start();
    const auto at = view->widgetPositionOfCorner(QStringLiteral("front"), 1);
    QVERIFY(at.has_value());
    const QPoint there = *at + QPoint(10, 0);
    const double mmPerPixel = view->mapToScene(there).x() - view->mapToScene(*at).x();
    QTest::mousePress(view->viewport(), Qt::LeftButton, Qt::NoModifier, *at);
    QMouseEvent drag(QEvent::MouseMove, there, Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(view->viewport(), &drag);
    QTest::mouseRelease(view->viewport(), Qt::LeftButton, Qt::NoModifier, there);
    QCOMPARE(window.undoStack()->undoText(), QStringLiteral("Move corner 1 of front"));
    const Eigen::Vector2d moved = pattern()->findPiece("front")->edge(1).start();
    qInfo("corner dragged 10 px (%.2f mm): moved by (%.2f, %.2f) mm", mmPerPixel, moved.x() - corner.x(), moved.y() - corner.y());
    QVERIFY(std::abs(moved.x() - corner.x() - mmPerPixel) < 0.5 * std::abs(mmPerPixel / 10.0) + 0.01);
    QVERIFY(std::abs(moved.y() - corner.y()) < std::abs(mmPerPixel / 10.0) + 0.01);
    QVERIFY(view->grab().save(outputPath(QStringLiteral("pattern_view_edited.png"))));

    // A curve's inner control point dragged 8 px down: the curve reshaped, a command.
    int curveEdge = -1;
    for (int e = 0; e < pattern()->findPiece("front")->nEdges() && curveEdge < 0; ++e) {
      const auto& s = pattern()->findPiece("front")->edge(e).segments.front();
      if (!s.isLine() && s.nurbs()->controlPoints().rows() >= 3) curveEdge = e;
    }
    QVERIFY(curveEdge >= 0);
    const auto handle = view->widgetPositionOfControlPoint(QStringLiteral("front"), curveEdge, 0, 1);
    QVERIFY(handle.has_value());
    const Eigen::Vector2d controlBefore = pattern()->findPiece("front")->edge(curveEdge).segments.front().nurbs()->controlPoints().row(1).head<2>().transpose();
    QTest::mousePress(view->viewport(), Qt::LeftButton, Qt::NoModifier, *handle);
    QMouseEvent reshape(QEvent::MouseMove, *handle + QPoint(0, 8), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(view->viewport(), &reshape);
    QTest::mouseRelease(view->viewport(), Qt::LeftButton, Qt::NoModifier, *handle + QPoint(0, 8));
    QCOMPARE(window.undoStack()->undoText(), QStringLiteral("Reshape edge %1 of front").arg(curveEdge));
    const Eigen::Vector2d controlAfter = pattern()->findPiece("front")->edge(curveEdge).segments.front().nurbs()->controlPoints().row(1).head<2>().transpose();
    qInfo("control point dragged 8 px down: moved by (%.2f, %.2f) mm", controlAfter.x() - controlBefore.x(), controlAfter.y() - controlBefore.y());
    QVERIFY(controlAfter.y() < controlBefore.y());  // down the screen is down the pattern
    window.undoStack()->undo();

    // The hip's ease typed in the properties: drafted again with it.
    window.selectObject(id);
    auto* properties = window.propertiesPanel();
    int row = -1;
    for (int r = 0; r < properties->rowCount(); ++r) {
      if (properties->item(r, 0)->text() == QStringLiteral("Ease of hip_girth (mm)")) row = r;
    }
    QVERIFY(row >= 0);
    properties->item(row, 1)->setText(QStringLiteral("60"));
    QVERIFY(window.undoStack()->undoText().startsWith(QStringLiteral("Change the drafting of")));
    QCOMPARE(QString::fromStdString(pattern()->metadata.at("ease.hip_girth")), QStringLiteral("60"));
    // The corner moved by hand is moved again in the new draft, by as much from where it drafts.
    sartor::geom::pattern::DraftingOptions wider;
    wider.easeMm["hip_girth"] = 60.0;
    const auto fresh = sartor::geom::pattern::draftBlock(sartor::geom::pattern::Block::Skirt,
                                                         project.at(set.toStdString()).as<sartor::core::Measurements>()->withOverrides(), wider);
    QVERIFY((pattern()->findPiece("front")->edge(1).start() - (fresh.findPiece("front")->edge(1).start() + (moved - corner))).norm() < 1e-9);

    // Pattern ▸ Grade: the skirt over 5 sizes of a multisize table, drawn nested; exported as
    // DXF-ASTM, every size with its grade rules.
    const QString vst = dir_.filePath(QStringLiteral("skirt.vst"));
    {
      QFile f(vst);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<vst>\n <version>0.4.4</version>\n <read-only>false</read-only>\n <unit>cm</unit>\n"
              " <pm_system>998</pm_system>\n <size base=\"40\"/>\n <height base=\"168\"/>\n <body-measurements>\n"
              "  <m name=\"waist_circ\" base=\"76\" height_increase=\"0\" size_increase=\"4\"/>\n"
              "  <m name=\"hip_circ\" base=\"100\" height_increase=\"0\" size_increase=\"4\"/>\n"
              "  <m name=\"height_waist_side\" base=\"102\" height_increase=\"0\" size_increase=\"1\"/>\n"
              "  <m name=\"height_hip\" base=\"83\" height_increase=\"0\" size_increase=\"1\"/>\n"
              "  <m name=\"height_knee\" base=\"45\" height_increase=\"0\" size_increase=\"0.5\"/>\n"
              " </body-measurements>\n</vst>\n");
    }
    QVERIFY(window.gradeShownPattern(vst, QStringLiteral("36:44:2")));
    QVERIFY(view->graded() && view->graded()->sizes.size() == 5);
    QCOMPARE(QString::fromStdString(view->graded()->baseSize), QStringLiteral("40"));
    QVERIFY(view->grab().save(outputPath(QStringLiteral("pattern_view_graded.png"))));
    const QString graded = dir_.filePath(QStringLiteral("skirt_graded.dxf"));
    QVERIFY(window.exportPatternTo(graded, 1));
    QFile rul(dir_.filePath(QStringLiteral("skirt_graded.rul")));
    QVERIFY(rul.open(QIODevice::ReadOnly));
    QVERIFY(rul.readAll().contains("NUMBER OF SIZES: 5"));
    window.selectObject(id);  // back to the one size
    QVERIFY(!view->graded());

    // Pattern ▸ Export as DXF-AAMA and a tiled A4 PDF; the DXF imported back is the same pieces.
    const QString dxf = dir_.filePath(QStringLiteral("skirt.dxf")), pdf = dir_.filePath(QStringLiteral("skirt.pdf"));
    QVERIFY(window.exportPatternTo(dxf, 0));
    QVERIFY(window.exportPatternTo(pdf, 2));
    QVERIFY(QFileInfo(pdf).size() > 1000);
    const size_t pieces = pattern()->pieces.size();
    const double area = pattern()->findPiece("front")->area();
    QVERIFY(window.importPattern(dxf));
    const auto& imported = sartor::core::patternOf(project.objects().back());
    QCOMPARE(imported.pieces.size(), pieces);
    const auto* importedFront = imported.findPiece("front");
    QVERIFY(importedFront);
    qInfo("the skirt's front through DXF-AAMA: area %.1f mm², drafted %.1f mm²", importedFront->area(), area);
    QVERIFY(std::abs(importedFront->area() - area) < 1e-3 * area);  // its curves come back as polylines within 0.005 mm

    // A sleeve: its cap is longer than the armhole by its ease, shown as seams whose sides differ.
    QVERIFY(window.draftPattern(set, QStringLiteral("sleeve")));
    QTest::qWait(100);
    qInfo("sleeve: %s", qPrintable(view->seamDifferences().join(QStringLiteral("; "))));
    QVERIFY(!view->seamDifferences().isEmpty());
    QVERIFY(view->seamDifferences().join(QString()).contains(QStringLiteral("sleeve cap")));
    QVERIFY(window.grab().save(outputPath(QStringLiteral("workstation_pattern.png"))));
    answerNextMessageBox(QMessageBox::Discard, nullptr);
    window.close();
  }

  // The turntable calibrated in the wizard from images of a board fixed on it (rendered at
  // known angles about a known axis), kept in the project and checked against the device.
  void theCaptureWizardCalibratesTheTurntable() {
    const sartor::testing::TurntableBoardViews views = sartor::testing::renderTurntableBoard({-40.0, -20.0, 0.0, 20.0, 40.0});
    sartor::core::TurntableCalibrationInput input;
    for (const sartor::scan::BoardImage& image : views.images) {
      input.images.emplace_back(dir_.filePath(QString::fromStdString(image.name)).toStdString());
      sartor::scan::writeBoardImage(input.images.back(), image);
    }
    sartor::scan::CameraCalibration camera;
    camera.intrinsics = views.camera, camera.board = views.board;
    input.camera = dir_.filePath(QStringLiteral("camera.yml")).toStdString();
    sartor::scan::saveCalibration(input.camera, camera);
    input.board = views.board;
    input.sensorUri = "synthetic://turntable";

    MainWindow window;
    window.show();
    sartor::gui::CaptureWizard wizard(*window.document(), &window);
    wizard.show();
    wizard.setCustomer(QStringLiteral("Bea Example"), QStringLiteral("capture"));
    wizard.next();
    QCOMPARE(wizard.currentId(), int(sartor::gui::CaptureWizard::kDevice));
    wizard.setDevice(QStringLiteral("synthetic://turntable"), QStringLiteral("Test camera"));
    QVERIFY(wizard.calibrationId().isEmpty());
    QVERIFY2(wizard.calibrationCheck().contains(QStringLiteral("cannot be put together")), qPrintable(wizard.calibrationCheck()));
    QSignalSpy calibrated(&wizard, &sartor::gui::CaptureWizard::calibrationFinished);
    wizard.calibrateTurntable(input);
    QVERIFY(calibrated.wait(60000));
    QVERIFY(calibrated.front().front().toBool());
    // Kept in the project, chosen for the capture, its axis the turntable's.
    const sartor::core::Project& p = window.document()->project();
    QVERIFY(!wizard.calibrationId().isEmpty());
    const auto c = sartor::core::turntableCalibrationOf(p.at(wizard.calibrationId().toStdString()));
    QVERIFY(c.has_value());
    const double angle = sartor::testing::angleBetweenDeg(c->axis.direction, views.direction);
    const double off = sartor::testing::distanceFromLine(c->axis.point, views.point, views.direction);
    qInfo("turntable calibrated in the wizard from %zu views: axis %.4f° and %.3f mm from the truth; %s", c->viewNames.size(), angle, off,
          qPrintable(wizard.calibrationCheck()));
    QVERIFY(angle < 0.1 && off < 2.0);
    QVERIFY(wizard.calibrationCheck().startsWith(QStringLiteral("Axis from 5 views")));
    QVERIFY(!wizard.calibrationCheck().contains(QStringLiteral("another sensor")));
    QVERIFY(wizard.grab().save(outputPath(QStringLiteral("capture_wizard_calibrated.png"))));
    // Another camera: the calibration is said not to be its.
    wizard.setDevice(QStringLiteral("other://camera"), QStringLiteral("Another camera"));
    QVERIFY2(wizard.calibrationCheck().contains(QStringLiteral("another sensor")), qPrintable(wizard.calibrationCheck()));
    // Undo takes it back out of the project.
    const size_t calibrations = p.ofKind(sartor::core::ObjectKind::Calibration).size();
    window.undoStack()->undo();
    QCOMPARE(p.ofKind(sartor::core::ObjectKind::Calibration).size(), calibrations - 1);
    wizard.reject();
    answerNextMessageBox(QMessageBox::Discard, nullptr);
    window.close();
  }

  void theCaptureWizardRunsEndToEndOnTheSyntheticSensor() {
    const QString file = dir_.filePath(QStringLiteral("captured.sartor"));
    std::map<QString, double> shown;
    QString bodyFile = dir_.filePath(QStringLiteral("reconstructed.ply"));
    {
      MainWindow window;
      window.show();
      sartor::gui::CaptureWizard wizard(*window.document(), &window);
      wizard.show();
      wizard.setCustomer(QStringLiteral("Ann Example"), QString());
      QString refused;
      answerNextMessageBox(QMessageBox::Ok, &refused);
      wizard.next();
      QVERIFY2(refused.contains(QStringLiteral("consent")), qPrintable(refused));
      QCOMPARE(wizard.currentId(), int(sartor::gui::CaptureWizard::kCustomer));  // no consent, no capture
      wizard.setCustomer(QStringLiteral("Ann Example"), QStringLiteral("capture and keep body measurements"));
      wizard.next();
      QCOMPARE(wizard.currentId(), int(sartor::gui::CaptureWizard::kDevice));
      QVERIFY(!wizard.customerId().isEmpty());
      wizard.setSyntheticTurntable(24, 2);  // the default: at 12 views the gap between the thighs closes (crotch height 638 mm, the body 786)
      wizard.next();
      QCOMPARE(wizard.currentId(), int(sartor::gui::CaptureWizard::kPreview));
      const QLabel* preview = wizard.currentPage()->findChild<QLabel*>();
      QVERIFY(preview && !preview->pixmap(Qt::ReturnByValue).isNull());
      QVERIFY(wizard.grab().save(outputPath(QStringLiteral("capture_wizard_preview.png"))));
      wizard.next();
      QCOMPARE(wizard.currentId(), int(sartor::gui::CaptureWizard::kCapture));
      QVERIFY(!wizard.button(QWizard::NextButton)->isEnabled());  // nothing captured yet
      QSignalSpy captured(&wizard, &sartor::gui::CaptureWizard::captureFinished);
      wizard.currentPage()->findChild<QPushButton*>()->click();
      QVERIFY(captured.wait(60000));
      QVERIFY(captured.front().front().toBool());
      QVERIFY(wizard.button(QWizard::NextButton)->isEnabled());
      QSignalSpy reconstructed(&wizard, &sartor::gui::CaptureWizard::reconstructionFinished);
      wizard.next();
      QVERIFY(reconstructed.wait(120000));
      QVERIFY(reconstructed.front().front().toBool());
      wizard.next();
      QCOMPARE(wizard.currentId(), int(sartor::gui::CaptureWizard::kReview));
      QVERIFY(wizard.measurementTable()->rowCount() > 25);
      QVERIFY(wizard.grab().save(outputPath(QStringLiteral("capture_wizard_review.png"))));
      wizard.accept();
      window.selectObject(wizard.bodyId());
      QVERIFY(window.saveProjectAs(file));
      sartor::geom::writeMesh(bodyFile.toStdString(), *sartor::core::bodyOf(window.document()->project().at(wizard.bodyId().toStdString())).mesh);
    }
    MainWindow reopened;
    reopened.show();
    QVERIFY(reopened.openFile(file, false));
    const sartor::core::Project& p = reopened.document()->project();
    QCOMPARE(p.ofKind(sartor::core::ObjectKind::Customer).size(), size_t(1));
    QCOMPARE(p.ofKind(sartor::core::ObjectKind::CaptureSession).front()->as<sartor::core::CaptureSession>()->frames, 48);
    const auto steps = sartor::core::captureWorkflow(p, p.ofKind(sartor::core::ObjectKind::Customer).front()->id).steps;
    for (size_t i = 0; i < steps.size(); ++i) QVERIFY2(steps[i].state == sartor::core::StepState::Done, steps[i].name.c_str());
    reopened.measurementsPanel()->setUnit(DisplayUnit::Millimetre);
    shown = tableValues(*reopened.measurementsPanel());
    QProcess cli;
    cli.start(QStringLiteral(SARTOR_CLI), {QStringLiteral("measure"), bodyFile, QStringLiteral("--format"), QStringLiteral("json")});
    QVERIFY(cli.waitForFinished(60000));
    const QJsonObject truth = QJsonDocument::fromJson(cli.readAllStandardOutput()).object()[QStringLiteral("measurements")].toObject();
    QVERIFY(truth.size() > 25);
    double worst = 0.0;
    for (const QString& key : truth.keys()) {
      QVERIFY2(shown.count(key), qPrintable(key));
      worst = std::max(worst, std::abs(shown.at(key) - truth[key].toObject()[QStringLiteral("value_mm")].toDouble()));
    }
    qInfo("the reconstruction's %d measurements in the reopened project: within %.3f mm of `measure` on its file", static_cast<int>(truth.size()), worst);
    QVERIFY(worst <= 0.05 + 1e-9);
    // And the technician's result against the truth: the standard mannequin that stood on the
    // synthetic turntable, measured by the same engine.
    const auto truthBody = sartor::geom::measureBody(sartor::geom::buildMannequin(sartor::geom::defaultMannequin(sartor::geom::Sex::Female))).measurements;
    for (const char* key : {"stature", "bust_girth", "waist_girth", "hip_girth", "crotch_height"}) {
      const double error = shown.at(QString::fromLatin1(key)) - *truthBody.valueMm(key);
      qInfo("%s: captured %.1f mm, the mannequin's %.1f mm (%+.1f)", key, shown.at(QString::fromLatin1(key)), *truthBody.valueMm(key), error);
      // The crotch: the mannequin's thighs touch for 110 mm below it (their gap under 3 mm, under
      // the fusion's 4 mm voxels), so the scan's legs part lower; reported, not asserted.
      if (std::string_view(key) != "crotch_height") QVERIFY2(std::abs(error) < 4.0, key);
    }
    QVERIFY(reopened.drawMeasurement(QStringLiteral("hip_girth")));
    QVERIFY(reopened.viewport()->grabViewport().save(outputPath(QStringLiteral("capture_reconstruction_hip_girth.png"))));
  }

  void unsavedWorkOfAProgramThatCrashedIsRecovered() {
    const QString folder = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/recovery");
    QDir(folder).removeRecursively();
    sartor::core::Project project;
    {
      MainWindow window;
      QVERIFY(importInto(window, body_));
      project = window.document()->project();
    }
    // Another program autosaves that work and dies.
    const pid_t child = fork();
    QVERIFY(child >= 0);
    if (child == 0) {
      sartor::core::RecoveryStore(folder.toStdString()).write(project, (dir_.path() + QStringLiteral("/lost.sartor")).toStdString());
      _exit(0);
    }
    int status = 0;
    waitpid(child, &status, 0);
    MainWindow window;
    window.show();
    const auto copies = window.recoverableWork();
    QCOMPARE(copies.size(), size_t(1));
    QVERIFY(window.recover(copies.front()));
    QVERIFY(window.document()->project() == project);
    QVERIFY(window.document()->isModified());  // recovered work is unsaved until saved
    QCOMPARE(window.document()->filePath(), dir_.path() + QStringLiteral("/lost.sartor"));
    QVERIFY(window.recoverableWork().empty());
    answerNextMessageBox(QMessageBox::Discard, nullptr);
    window.close();
  }

 private:
  QTemporaryDir dir_;
  QString body_;
};

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("SartorTest"));
  QApplication::setApplicationName(QStringLiteral("SartorWorkstationTest"));
  QStandardPaths::setTestModeEnabled(true);  // the recovery folder under ~/.qttest
  WorkstationTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_workstation.moc"
