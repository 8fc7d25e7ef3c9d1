#pragma once

#include <QMainWindow>
#include <QStringList>
#include <memory>
#include <thread>

class QAction;
class QDockWidget;
class QLabel;
class QMenu;
class QTableWidget;
class QUndoStack;

namespace sartor::geom {
enum class Sex;
struct MannequinFit;
struct TriangleMesh;
}  // namespace sartor::geom

namespace sartor::gui {

class BodyViewport;

/// The workstation's main window: the 3D viewport in the centre, menus, status bar.
/// Window geometry and recent files are kept in QSettings.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  [[nodiscard]] BodyViewport* viewport() const { return viewport_; }
  [[nodiscard]] QUndoStack* undoStack() const { return undoStack_; }
  [[nodiscard]] QStringList recentFiles() const { return recentFiles_; }
  /// The Measurements dock's table: key, requested, achieved, difference (mm), fitted.
  [[nodiscard]] QTableWidget* measurementTable() const { return measurementTable_; }
  /// Whether the standard mannequin is still being built.
  [[nodiscard]] bool sampleBodyPending() const { return buildingSample_; }

 public slots:
  /// Shows the body in `path` (any format geom::readMesh knows); on failure says why and keeps
  /// what is shown.
  bool openBody(const QString& path);
  /// Shows the built-in standard mannequin (female, ANSUR II medians). The first time it is
  /// built on a worker thread (about half a second) and shown when ready, unless another body
  /// was shown meanwhile; then it is kept for the next time.
  void showSampleBody();
  /// Fits the standard mannequin to the measurements in `path` (measure's JSON or a .vit)
  /// on a worker thread, with a progress dialog that can cancel it; shows the body and the
  /// requested and achieved values when done (mannequinFitted), says why when it cannot.
  void fitMannequinTo(const QString& path, sartor::geom::Sex sex);

 signals:
  /// A fit has ended: `ok` false when it failed or was cancelled.
  void mannequinFitted(bool ok);
  /// The standard mannequin's build has ended (shown, or kept while another body is shown).
  void sampleBodyReady();

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void createMenus();
  void openBodyDialog();
  void fitMannequinDialog();
  void showFit(const sartor::geom::MannequinFit& fit, const QString& path);
  void showBody(const sartor::geom::TriangleMesh& body, const QString& title);
  void exportViewportImage();
  void rememberRecent(const QString& path);
  void rebuildRecentMenu();
  void restoreSettings();
  void saveSettings() const;

  BodyViewport* viewport_ = nullptr;
  QUndoStack* undoStack_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QLabel* bodyStatus_ = nullptr;
  QDockWidget* measurementDock_ = nullptr;
  QTableWidget* measurementTable_ = nullptr;
  bool fitting_ = false;
  bool buildingSample_ = false;
  int shownBodies_ = 0;  // counts the bodies shown: a late mannequin does not replace a newer one
  std::shared_ptr<const sartor::geom::TriangleMesh> standardMannequin_;
  std::thread sampleBuild_;  // joined on closing: it ends within a second
  QStringList recentFiles_;
};

}  // namespace sartor::gui
