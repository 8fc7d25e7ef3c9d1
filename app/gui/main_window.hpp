#pragma once

#include <Eigen/Core>
#include <QMainWindow>
#include <QStringList>
#include <memory>
#include <optional>
#include <vector>
#include <future>
#include <thread>

class QAction;
class QDockWidget;
class QLabel;
class QMenu;
class QTableWidget;
class QUndoStack;
class QDragEnterEvent;
class QDropEvent;

namespace sartor::geom {
class MeasuredBody;
enum class Sex;
struct MannequinFit;
struct TriangleMesh;
}  // namespace sartor::geom

namespace sartor::core {
struct RecoveryCopy;
}

namespace sartor::gui {

class BodyViewport;
class MeasurementsPanel;
class PatternView;
class ProjectDocument;
class ProjectTree;
class PropertiesPanel;

/// The workstation's main window: the 3D viewport in the centre, the 2D pattern view beside it
/// when a pattern is shown; docks for the project tree,
/// the selected object's properties and its body's measurements; menus, status bar. The
/// document is a project (ProjectDocument): New/Open/Save/Save As, undo and redo of every
/// change, autosave and recovery after a crash, a question before unsaved work is closed.
/// Window geometry and state, recent files, the last folder and the unit are kept in QSettings.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  [[nodiscard]] BodyViewport* viewport() const { return viewport_; }
  [[nodiscard]] PatternView* patternView() const { return patternView_; }
  [[nodiscard]] QUndoStack* undoStack() const;
  [[nodiscard]] ProjectDocument* document() const { return document_; }
  [[nodiscard]] ProjectTree* projectTree() const { return tree_; }
  [[nodiscard]] PropertiesPanel* propertiesPanel() const { return properties_; }
  [[nodiscard]] MeasurementsPanel* measurementsPanel() const { return measurements_; }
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

  /// Opens a project file (.sartor) in place of the open one; a body mesh is imported into
  /// the open project instead. On failure says why and keeps the open project. Asks first
  /// about unsaved work (unless `askFirst` is false); returns whether it opened.
  bool openFile(const QString& path, bool askFirst = true);
  /// Imports a body mesh into the project (landmarks found, measured) on a worker thread with
  /// progress and Cancel; jobFinished tells when it has ended.
  void importBody(const QString& path);
  /// Recomputes every stale object, in order, on a worker thread (Edit ▸ Recompute, F5).
  void recomputeStale();
  /// Saves to the project's file, or asks for one; false when not saved.
  bool saveProject();
  bool saveProjectAs(const QString& path);
  /// Shows the object (its body in the viewport, its measurements, its properties; a
  /// pattern in the pattern view).
  void selectObject(const QString& id);
  /// Drafts a block (bodice, sleeve, skirt, trousers) from a measurement set of the project
  /// (Pattern ▸ Draft): the pattern is added, linked to the set, and shown.
  bool draftPattern(const QString& measurements, const QString& block);
  /// Writes the shown pattern to `path` in the format of Pattern ▸ Export's filter number
  /// `choice` (0 DXF-AAMA, 1 DXF-ASTM, 2 PDF A4, 3 PDF Letter, 4 PDF roll, 5 SVG, 6 HP-GL).
  bool exportPatternTo(const QString& path, int choice);
  /// Adds a pattern file (.json or .dxf) to the project and shows it.
  bool importPattern(const QString& path);
  /// Drafts the shown pattern's block in every size of a multisize table (a Seamly2D .vst over
  /// `range` "FROM:TO[:STEP]" of its size labels, or the project's own size table .json) and
  /// shows the size run nested (Pattern ▸ Grade); Export then writes every size.
  bool gradeShownPattern(const QString& table, const QString& range = {});
  /// The tape tool (Tools ▸ Tape): two points clicked on the shown body give the straight and
  /// the surface distance; one point, the girth round the body at its height. The result is
  /// drawn and said in the status bar, and tapeMeasured tells it.
  void tapeTwoPoints();
  void tapeGirth();
  /// The tape round the body in a tilted plane: through two clicked points, level across the
  /// body (an oblique girth: the neck's base from the cervicale to the front neck point).
  void tapeObliqueGirth();
  /// The same through two given points (mm), as two clicks give them.
  void tapeObliqueGirthThrough(const Eigen::Vector3d& a, const Eigen::Vector3d& b);
  /// A section plane through the body at a clicked point's height: every loop drawn, with its length.
  void sectionAtPoint();
  /// Colours the shown body by each vertex's distance to another body of the project.
  bool showDistanceTo(const QString& otherBody);
  /// The capture wizard (File ▸ Capture Customer): modal; the body it made is shown and the
  /// project saved when it finishes.
  void captureCustomer();
  /// Draws a measurement of the shown body's set on the body (its tape and raw section);
  /// returns whether there was something to draw.
  bool drawMeasurement(const QString& key);
  /// The copies of unsaved work that a program which crashed left; recover() opens one as
  /// unsaved work of its file and removes it. offerRecovery() asks the user about each.
  [[nodiscard]] std::vector<sartor::core::RecoveryCopy> recoverableWork() const;
  bool recover(const sartor::core::RecoveryCopy& copy);
  void offerRecovery();

 signals:
  /// The tape tool measured: its text as the status bar shows it.
  void tapeMeasured(const QString& result);
  /// A background job (import, recompute) has ended: `ok` false when it failed or was cancelled.
  void jobFinished(bool ok);
  /// A fit has ended: `ok` false when it failed or was cancelled.
  void mannequinFitted(bool ok);
  /// The standard mannequin's build has ended (shown, or kept while another body is shown).
  void sampleBodyReady();

 protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void createMenus();
  void createPatternMenu();
  void createDocks();
  void draftPatternDialog();
  void exportPatternDialog();
  void importPatternDialog();
  void gradeDialog();
  void connectPatternView();
  void showPatternObject(const QString& id, bool keepView);
  void documentChanged();
  void updateTitle();
  /// Asks whether to save unsaved work: false when the user cancels.
  bool maybeSave();
  void newProject();
  void openDialog();
  bool saveAsDialog();
  void importDialog();
  void deleteSelected();
  void newCustomerDialog();
  void distanceDialog();
  void tapePicked(const std::vector<Eigen::Vector3d>& points);
  void recordConsentDialog();
  void exportCustomerDialog();
  /// The selected object's customer (itself, or the one it was derived from), or none.
  [[nodiscard]] QString selectedCustomer() const;
  void overrideMeasurement(const QString& set, const QString& key, std::optional<double> valueMm);
  void exportMeasurementsDialog();
  QString lastFolder() const;
  void rememberFolder(const QString& path);
  void openBodyDialog();
  void fitMannequinDialog();
  void showFit(const sartor::geom::MannequinFit& fit, const QString& path);
  /// Shows `body` (shared, not copied: a project's body is shown as the project holds it).
  void showBody(std::shared_ptr<const sartor::geom::TriangleMesh> body, const QString& title);
  void exportViewportImage();
  void rememberRecent(const QString& path);
  void rebuildRecentMenu();
  void restoreSettings();
  void saveSettings() const;

  BodyViewport* viewport_ = nullptr;
  ProjectDocument* document_ = nullptr;
  ProjectTree* tree_ = nullptr;
  PropertiesPanel* properties_ = nullptr;
  MeasurementsPanel* measurements_ = nullptr;
  QString shownBody_;  // the project body in the viewport
  QString bodyTitle_;  // what the viewport shows, for the title
  QString shownLandmarks_;  // the landmark set marked on it
  PatternView* patternView_ = nullptr;
  QString shownPattern_;  // the project pattern in the pattern view
  std::shared_ptr<const sartor::geom::TriangleMesh> shownMesh_;  // what the viewport shows
  bool pickingSection_ = false;  // the next picked point is a section plane's
  bool pickingOblique_ = false;  // the next two picked points are a tilted girth's
  // The shown project body kept measured, for landmark drags (each then takes the
  // measurements again on its kept sections): made in the background once the body is shown
  // with its landmarks, dropped when another body is shown.
  struct KeptMeasurement {
    std::shared_ptr<const sartor::geom::TriangleMesh> mesh;  // the one it is of
    std::shared_ptr<const sartor::geom::MeasuredBody> measured;
  };
  std::shared_future<KeptMeasurement> measured_;
  void keepShownBodyMeasured();
  bool busy_ = false;  // a background job runs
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
