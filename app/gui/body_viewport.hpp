#pragma once

#include <QImage>
#include <QVTKOpenGLNativeWidget.h>
#include <vtkActor.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <optional>
#include <string>
#include <vector>

#include "sartor/geom/mesh.hpp"

namespace sartor::gui {

/// A landmark as the viewport marks it: a small sphere, paler where the finder was less sure.
struct LandmarkMarker {
  std::string name;
  Eigen::Vector3d position;  ///< mm, project frame
  double confidence = 1.0;
};

/// The camera directions a pattern maker names a view of the body by.
enum class ViewPreset { Front, Back, Left, Right, Top };

/// The 3D viewport: one lit body, orbit (left drag), pan (middle drag or Shift+left),
/// zoom (wheel or right drag), and the view presets. A landmark marker dragged with the left
/// button slides over the body's surface and is reported where it was let go.
class BodyViewport : public QVTKOpenGLNativeWidget {
  Q_OBJECT

 public:
  explicit BodyViewport(QWidget* parent = nullptr);
  ~BodyViewport() override;

  /// Shows `mesh` (mm, project frame) in place of what was shown, and frames it.
  void setBody(const geom::TriangleMesh& mesh);
  /// Where a landmark's marker is on the screen (widget pixels), if it is marked.
  [[nodiscard]] std::optional<QPointF> screenPositionOf(const std::string& name);
  /// Marks the landmarks on the body (none: no marks).
  void setLandmarks(const std::vector<LandmarkMarker>& landmarks);
  [[nodiscard]] size_t nLandmarks() const { return nLandmarks_; }
  /// Draws a measurement's tape path on the body (a girth's convex envelope, a straight
  /// line), and the raw section beside it where there is one; empty paths: nothing drawn.
  void setMeasurementPath(const std::vector<Eigen::Vector3d>& tape, const std::vector<Eigen::Vector3d>& section = {});
  /// Draws section loops on the body (a section plane's cut), with the plane itself as a
  /// translucent square at `planePoint` (normal `normal`); no loops: nothing drawn.
  void setSection(const std::vector<std::vector<Eigen::Vector3d>>& loops, const Eigen::Vector3d& planePoint, const Eigen::Vector3d& normal);
  /// Waits for `count` clicks on the body (the tape tool), then reports them in pointsPicked;
  /// Escape or another call gives up. 0 stops waiting.
  void pickPoints(int count);
  [[nodiscard]] bool picking() const { return pickCount_ > 0; }
  /// Colours the body by a value per vertex (a distance map: blue below `lo`, red above `hi`),
  /// with a caption; empty values: the skin again.
  void setColourMap(const std::vector<double>& values, double lo, double hi, const QString& caption);
  /// The floor (Y = 0) as a grid of 100 mm squares.
  void setFloorGridVisible(bool visible);
  [[nodiscard]] bool floorGridVisible() const { return gridVisible_; }
  /// Looks at the body from a preset direction, framing all of it.
  void setView(ViewPreset preset);
  /// Frames the body without changing the direction.
  void fitAll();

  /// Renders now and returns the viewport's pixels.
  [[nodiscard]] QImage grabViewport();
  [[nodiscard]] vtkRenderer* renderer() const { return renderer_; }

 signals:
  /// A landmark's marker was dragged over the body and let go at `position` (mm).
  void landmarkDragged(const QString& name, const Eigen::Vector3d& position);
  /// The points the tape tool asked for were clicked on the body (mm).
  void pointsPicked(const std::vector<Eigen::Vector3d>& points);

 protected:
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  void drawLandmarks();
  void drawFloorGrid();
  [[nodiscard]] Eigen::Vector2d toDisplay(const Eigen::Vector3d& world);
  [[nodiscard]] std::optional<Eigen::Vector3d> surfacePointAt(const QPointF& widgetPosition);

  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<vtkPolyDataMapper> mapper_;
  vtkSmartPointer<vtkActor> actor_;
  vtkSmartPointer<vtkActor> landmarks_;
  vtkSmartPointer<vtkActor> tape_;
  vtkSmartPointer<vtkActor> section_;
  size_t nLandmarks_ = 0;
  std::vector<LandmarkMarker> markers_;
  std::optional<size_t> dragging_;  // the marker being dragged
  bool dragMoved_ = false;
  int pickCount_ = 0;
  std::vector<Eigen::Vector3d> picked_;
  vtkSmartPointer<vtkActor> grid_;
  std::vector<vtkSmartPointer<vtkActor>> sectionActors_;
  bool gridVisible_ = true;
  vtkSmartPointer<vtkPolyData> surface_;  // the body as shown, for a colour map
};

}  // namespace sartor::gui
