// The workstation's main window under Xvfb: it renders the placeholder body, the view presets
// change what is seen, settings and recent files are kept, errors keep the user's body.
#include <QApplication>
#include <QDir>
#include <QMessageBox>
#include <QSettings>
#include <QSurfaceFormat>
#include <QProgressDialog>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>
#include <QtTest>
#include <cmath>

#include "about_dialog.hpp"
#include "body_viewport.hpp"
#include "main_window.hpp"
#include "sartor/core/build_info.hpp"
#include "sartor/core/demo.hpp"
#include "sartor/geom/mannequin.hpp"

using sartor::gui::MainWindow;
using sartor::gui::ViewPreset;

namespace {

// Pixels of the body: its skin colour is warm (red well above blue); the background is a
// cool grey-blue gradient.
struct Silhouette {
  int pixels = 0;
  QRect box;
  double centroidX = 0.0;
  double variance = 0.0;
};

Silhouette silhouetteOf(const QImage& image) {
  Silhouette s;
  int minX = image.width(), minY = image.height(), maxX = -1, maxY = -1;
  double sumX = 0.0, sum = 0.0, sumSq = 0.0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      const double grey = 0.299 * c.red() + 0.587 * c.green() + 0.114 * c.blue();
      sum += grey;
      sumSq += grey * grey;
      if (c.red() - c.blue() > 25) {
        ++s.pixels;
        sumX += x;
        minX = std::min(minX, x), maxX = std::max(maxX, x);
        minY = std::min(minY, y), maxY = std::max(maxY, y);
      }
    }
  }
  const double n = static_cast<double>(image.width()) * image.height();
  s.variance = sumSq / n - (sum / n) * (sum / n);
  if (s.pixels > 0) {
    s.box = QRect(QPoint(minX, minY), QPoint(maxX, maxY));
    s.centroidX = sumX / s.pixels;
  }
  return s;
}

QString outputPath(const QString& name) {
  const QString dir = QStringLiteral(SARTOR_TEST_OUTPUT_DIR);
  QDir().mkpath(dir);
  return dir + QLatin1Char('/') + name;
}

// A customer's measurements in `dir` as `measure --format json` writes them ({key: {"value_mm": v}}).
QString writeRequest(const QTemporaryDir& dir, const char* measurements) {
  const QString path = dir.filePath(QStringLiteral("customer.json"));
  QFile file(path);
  if (file.open(QIODevice::WriteOnly)) file.write(QByteArray(R"({"measurements": )") + measurements + "}");
  return path;
}

// Closes the next modal message box (an error the window shows) and records its text.
void closeNextMessageBox(QString* text) {
  QTimer::singleShot(200, [text] {
    for (QWidget* w : QApplication::topLevelWidgets()) {
      if (auto* box = qobject_cast<QMessageBox*>(w); box && box->isVisible()) {
        *text = box->text();
        box->accept();
        return;
      }
    }
  });
}

}  // namespace

// The standard mannequin, built on a worker thread at start, shown (or kept) by now.
void waitForTheMannequin(const MainWindow& window) {
  QTRY_VERIFY_WITH_TIMEOUT(!window.sampleBodyPending(), 30000);
  QTest::qWait(100);  // the layouts it changed, redone
}

class MainWindowTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(settingsDir_.isValid());
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settingsDir_.path());
  }

  void rendersTheMannequinFromTheFront() {
    MainWindow window;
    window.resize(1000, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    waitForTheMannequin(window);
    const QImage image = window.viewport()->grabViewport();
    QVERIFY(image.save(outputPath(QStringLiteral("main_window_front.png"))));
    QVERIFY(window.grab().save(outputPath(QStringLiteral("main_window_whole.png"))));

    const Silhouette s = silhouetteOf(image);
    qInfo("front view: %dx%d image, body %dx%d px at x=%.0f, %d px, grey variance %.0f", image.width(), image.height(),
          s.box.width(), s.box.height(), s.centroidX, s.pixels, s.variance);
    QVERIFY2(s.variance > 100.0, "the viewport is blank");
    QVERIFY2(s.pixels > image.width() * image.height() / 50, "no body is visible");
    // A standing body with arms in A-pose: taller than wide, centred, all of it in view.
    const double aspect = static_cast<double>(s.box.height()) / s.box.width();
    QVERIFY2(aspect > 1.2 && aspect < 2.5, qPrintable(QStringLiteral("front aspect %1").arg(aspect)));
    QVERIFY(std::abs(s.centroidX - image.width() / 2.0) < image.width() * 0.05);
    QVERIFY(s.box.top() > 0 && s.box.bottom() < image.height() - 1);
  }

  void sideViewShowsANarrowerBody() {
    MainWindow window;
    window.resize(1000, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    waitForTheMannequin(window);
    const Silhouette front = silhouetteOf(window.viewport()->grabViewport());
    window.viewport()->setView(ViewPreset::Right);
    const QImage sideImage = window.viewport()->grabViewport();
    sideImage.save(outputPath(QStringLiteral("main_window_side.png")));
    const Silhouette side = silhouetteOf(sideImage);
    const double frontAspect = static_cast<double>(front.box.height()) / front.box.width();
    const double sideAspect = static_cast<double>(side.box.height()) / side.box.width();
    qInfo("aspect (height/width): front %.2f, side %.2f", frontAspect, sideAspect);
    QVERIFY2(sideAspect > 1.8 * frontAspect, "the side view is not narrower than the front view");
  }

  void aboutListsTheLibraryVersions() {
    const QString text = sartor::gui::AboutDialog::text();
    for (const auto& lib : sartor::core::build::libraries) {
      QVERIFY(text.contains(QString::fromUtf8(lib.name.data(), static_cast<int>(lib.name.size()))));
      QVERIFY(text.contains(QString::fromUtf8(lib.version.data(), static_cast<int>(lib.version.size()))));
    }
    QVERIFY(!text.contains(QStringLiteral("not built")));
  }

  void windowGeometryIsKept() {
    {
      MainWindow window;
      window.show();
      QVERIFY(QTest::qWaitForWindowExposed(&window));
      window.resize(913, 677);
      QTest::qWait(50);
      window.close();
    }
    MainWindow again;
    again.show();
    QVERIFY(QTest::qWaitForWindowExposed(&again));
    QCOMPARE(again.size(), QSize(913, 677));
  }

  // The standard mannequin is built on a worker thread at start: a body opened before it is
  // ready stays shown.
  void aBodyOpenedWhileTheMannequinIsBuiltStaysShown() {
    QTemporaryDir dir;
    (void)sartor::core::runDemo(dir.path().toStdString(), {.scan = false});
    MainWindow window;
    window.show();
    QVERIFY(window.sampleBodyPending());
    QVERIFY(window.openBody(dir.filePath(QStringLiteral("body.off"))));
    waitForTheMannequin(window);
    QVERIFY2(window.windowTitle().startsWith(QStringLiteral("body.off")), qPrintable(window.windowTitle()));
    // Asked for again, it is shown at once.
    window.showSampleBody();
    QVERIFY(!window.sampleBodyPending());
    QVERIFY2(window.windowTitle().startsWith(QStringLiteral("Standard mannequin")), qPrintable(window.windowTitle()));
  }

  void openingABodyAddsItToRecentFiles() {
    QTemporaryDir dir;
    const auto report = sartor::core::runDemo(dir.path().toStdString(), {.scan = false});
    const QString off = dir.filePath(QStringLiteral("body.off"));
    MainWindow window;
    window.show();
    QVERIFY(window.openBody(off));
    QCOMPARE(window.recentFiles().front(), QFileInfo(off).absoluteFilePath());
    MainWindow later;
    QCOMPARE(later.recentFiles().front(), QFileInfo(off).absoluteFilePath());
  }

  void aBadFileIsReportedAndTheBodyKept() {
    MainWindow window;
    window.resize(800, 700);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    waitForTheMannequin(window);
    const int before = silhouetteOf(window.viewport()->grabViewport()).pixels;
    QString shown;
    closeNextMessageBox(&shown);
    QVERIFY(!window.openBody(QStringLiteral("/nonexistent/customer.off")));
    QVERIFY2(shown.contains(QStringLiteral("customer.off")), qPrintable(shown));
    const int after = silhouetteOf(window.viewport()->grabViewport()).pixels;
    QCOMPARE(after, before);
  }

  // A customer's measurements in, her mannequin shown and the achieved values listed.
  void fitsTheMannequinToAMeasurementFile() {
    QTemporaryDir dir;
    // (An across back far narrower than her shoulders leave room for: listed, with why.)
    const QString request = writeRequest(dir, R"({"stature": {"value_mm": 1700}, "waist_girth": {"value_mm": 780}, "hip_girth": {"value_mm": 1060},
                                                  "neck_base_girth": {"value_mm": 380}, "across_back_width": {"value_mm": 210}})");
    MainWindow window;
    window.resize(1200, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    waitForTheMannequin(window);
    const int before = silhouetteOf(window.viewport()->grabViewport()).pixels;
    QSignalSpy fitted(&window, &MainWindow::mannequinFitted);
    window.fitMannequinTo(request, sartor::geom::Sex::Female);
    QVERIFY(fitted.wait(30000));
    QCOMPARE(fitted.front().front().toBool(), true);
    QTableWidget* table = window.measurementTable();
    QVERIFY(table != nullptr);
    QMap<QString, int> row;
    for (int r = 0; r < table->rowCount(); ++r) row[table->item(r, 0)->text()] = r;
    QVERIFY(row.contains(QStringLiteral("waist_girth")));
    QCOMPARE(table->item(row[QStringLiteral("waist_girth")], 1)->text(), QStringLiteral("780.0"));
    QVERIFY(std::abs(table->item(row[QStringLiteral("waist_girth")], 2)->text().toDouble() - 780.0) <= 2.0);
    QVERIFY(std::abs(table->item(row[QStringLiteral("stature")], 2)->text().toDouble() - 1700.0) <= 3.0);
    QVERIFY(row.contains(QStringLiteral("neck_base_girth")));
    QCOMPARE(table->item(row[QStringLiteral("neck_base_girth")], 4)->text(), QStringLiteral("yes"));
    QVERIFY(std::abs(table->item(row[QStringLiteral("neck_base_girth")], 2)->text().toDouble() - 380.0) <= 2.0);
    QVERIFY(row.contains(QStringLiteral("across_back_width")));
    const QString back = table->item(row[QStringLiteral("across_back_width")], 4)->text();
    QVERIFY2(back.startsWith(QStringLiteral("no: out of the mannequin's reach")), qPrintable(back));
    const QString why = table->item(row[QStringLiteral("across_back_width")], 4)->toolTip();
    QVERIFY2(why.contains(QStringLiteral("armpit folds")), qPrintable(why));
    QVERIFY2(window.statusBar()->currentMessage().contains(QStringLiteral("not fitted: across_back_width")), qPrintable(window.statusBar()->currentMessage()));
    QTest::qWait(100);
    const QImage image = window.viewport()->grabViewport();
    QVERIFY(image.save(outputPath(QStringLiteral("main_window_fitted.png"))));
    QVERIFY(window.grab().save(outputPath(QStringLiteral("main_window_fitted_whole.png"))));
    QVERIFY(silhouetteOf(image).pixels > 0 && silhouetteOf(image).pixels != before);  // another body
  }

  void cancellingAFitKeepsTheBodyShown() {
    QTemporaryDir dir;
    const QString request = writeRequest(dir, R"({"stature": {"value_mm": 1580}, "bust_girth": {"value_mm": 1010}, "hip_girth": {"value_mm": 1100}})");
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    waitForTheMannequin(window);
    const QString title = window.windowTitle();
    QSignalSpy fitted(&window, &MainWindow::mannequinFitted);
    window.fitMannequinTo(request, sartor::geom::Sex::Female);
    QProgressDialog* progress = window.findChild<QProgressDialog*>();
    QVERIFY(progress != nullptr);
    emit progress->canceled();  // as its Cancel button does
    QVERIFY(fitted.wait(30000));
    QCOMPARE(fitted.front().front().toBool(), false);
    QCOMPARE(window.windowTitle(), title);  // the standard mannequin still shown
    QVERIFY2(window.statusBar()->currentMessage().contains(QStringLiteral("cancelled")), qPrintable(window.statusBar()->currentMessage()));
  }

  void aMeasurementFileThatCannotBeReadIsReported() {
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    waitForTheMannequin(window);
    QSignalSpy fitted(&window, &MainWindow::mannequinFitted);
    QString shown;
    closeNextMessageBox(&shown);
    window.fitMannequinTo(QStringLiteral("/nonexistent/customer.vit"), sartor::geom::Sex::Male);
    QCOMPARE(fitted.count(), 1);
    QCOMPARE(fitted.front().front().toBool(), false);
    QVERIFY2(shown.contains(QStringLiteral("customer.vit")), qPrintable(shown));
  }

 private:
  QTemporaryDir settingsDir_;
};

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("SartorTest"));
  QApplication::setApplicationName(QStringLiteral("SartorGuiTest"));
  MainWindowTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_main_window.moc"
