#include "body_viewport.hpp"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <QKeyEvent>
#include <QMouseEvent>
#include <vtkDoubleArray.h>
#include <vtkLookupTable.h>
#include <vtkPlaneSource.h>
#include <vtkCellArray.h>
#include <vtkCellPicker.h>
#include <vtkGlyph3D.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyLine.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>

#include "mesh_to_vtk.hpp"

namespace sartor::gui {

BodyViewport::BodyViewport(QWidget* parent)
    : QVTKOpenGLNativeWidget(parent),
      window_(vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New()),
      renderer_(vtkSmartPointer<vtkRenderer>::New()),
      mapper_(vtkSmartPointer<vtkPolyDataMapper>::New()),
      actor_(vtkSmartPointer<vtkActor>::New()) {
  setRenderWindow(window_);
  window_->AddRenderer(renderer_);
  renderer_->GradientBackgroundOn();
  renderer_->SetBackground(0.20, 0.22, 0.26);
  renderer_->SetBackground2(0.52, 0.56, 0.62);
  renderer_->SetTwoSidedLighting(true);

  actor_->SetMapper(mapper_);
  vtkProperty* skin = actor_->GetProperty();
  skin->SetColor(0.86, 0.74, 0.64);
  skin->SetDiffuse(0.85);
  skin->SetSpecular(0.15);
  skin->SetSpecularPower(20.0);
  renderer_->AddActor(actor_);

  auto style = vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();
  window_->GetInteractor()->SetInteractorStyle(style);
}

BodyViewport::~BodyViewport() = default;

void BodyViewport::setLandmarks(const std::vector<LandmarkMarker>& landmarks) {
  markers_ = landmarks;
  dragging_.reset();
  drawLandmarks();
}

void BodyViewport::drawLandmarks() {
  nLandmarks_ = markers_.size();
  if (landmarks_) renderer_->RemoveActor(landmarks_), landmarks_ = nullptr;
  if (markers_.empty()) {
    window_->Render();
    return;
  }
  // One sphere glyph a landmark, coloured by confidence (green sure, amber a fallback).
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colours->SetNumberOfComponents(3);
  colours->SetName("confidence");
  for (const LandmarkMarker& l : markers_) {
    points->InsertNextPoint(l.position.x(), l.position.y(), l.position.z());
    const double c = std::clamp(l.confidence, 0.0, 1.0);
    const unsigned char rgb[3] = {static_cast<unsigned char>(255 * (1.0 - c) + 40 * c), static_cast<unsigned char>(170 + 40 * c),
                                  static_cast<unsigned char>(40)};
    colours->InsertNextTypedTuple(rgb);
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  cloud->GetPointData()->SetScalars(colours);
  auto sphere = vtkSmartPointer<vtkSphereSource>::New();
  sphere->SetRadius(9.0);
  sphere->SetThetaResolution(16);
  sphere->SetPhiResolution(12);
  auto glyphs = vtkSmartPointer<vtkGlyph3D>::New();
  glyphs->SetInputData(cloud);
  glyphs->SetSourceConnection(sphere->GetOutputPort());
  glyphs->SetScaleModeToDataScalingOff();
  glyphs->SetColorModeToColorByScalar();
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(glyphs->GetOutputPort());
  landmarks_ = vtkSmartPointer<vtkActor>::New();
  landmarks_->SetMapper(mapper);
  landmarks_->PickableOff();  // a drag picks the body under them
  renderer_->AddActor(landmarks_);
  window_->Render();
  update();
}

Eigen::Vector2d BodyViewport::toDisplay(const Eigen::Vector3d& world) {
  renderer_->SetWorldPoint(world.x(), world.y(), world.z(), 1.0);
  renderer_->WorldToDisplay();
  double d[3];
  renderer_->GetDisplayPoint(d);
  return {d[0], d[1]};
}

std::optional<QPointF> BodyViewport::screenPositionOf(const std::string& name) {
  for (const LandmarkMarker& m : markers_) {
    if (m.name != name) continue;
    const Eigen::Vector2d d = toDisplay(m.position);
    const double ratio = devicePixelRatioF();
    return QPointF(d.x() / ratio, (window_->GetSize()[1] - 1 - d.y()) / ratio);
  }
  return std::nullopt;
}

std::optional<Eigen::Vector3d> BodyViewport::surfacePointAt(const QPointF& at) {
  const double ratio = devicePixelRatioF();
  auto picker = vtkSmartPointer<vtkCellPicker>::New();
  picker->SetTolerance(0.0005);
  picker->PickFromListOn();
  picker->AddPickList(actor_);
  if (!picker->Pick(at.x() * ratio, window_->GetSize()[1] - 1 - at.y() * ratio, 0.0, renderer_)) return std::nullopt;
  double p[3];
  picker->GetPickPosition(p);
  return Eigen::Vector3d(p[0], p[1], p[2]);
}

void BodyViewport::mousePressEvent(QMouseEvent* event) {
  if (pickCount_ > 0 && event->button() == Qt::LeftButton) {
    // The tape tool: a click on the body is a point.
    if (const auto p = surfacePointAt(event->localPos())) {
      picked_.push_back(*p);
      if (static_cast<int>(picked_.size()) == pickCount_) {
        const std::vector<Eigen::Vector3d> points = picked_;
        pickPoints(0);
        emit pointsPicked(points);
      }
    }
    event->accept();
    return;
  }
  if (event->button() == Qt::LeftButton && event->modifiers() == Qt::NoModifier && !markers_.empty()) {
    // The nearest marker within 12 px of the press, if any: a drag of it, not of the camera.
    constexpr double kReach = 12.0;
    double best = kReach;
    for (size_t i = 0; i < markers_.size(); ++i) {
      if (const auto at = screenPositionOf(markers_[i].name)) {
        const double d = std::hypot(at->x() - event->localPos().x(), at->y() - event->localPos().y());
        if (d < best) best = d, dragging_ = i;
      }
    }
    if (dragging_) {
      dragMoved_ = false;
      setCursor(Qt::ClosedHandCursor);
      event->accept();
      return;
    }
  }
  QVTKOpenGLNativeWidget::mousePressEvent(event);
}

void BodyViewport::mouseMoveEvent(QMouseEvent* event) {
  if (!dragging_) {
    QVTKOpenGLNativeWidget::mouseMoveEvent(event);
    return;
  }
  if (const auto p = surfacePointAt(event->localPos())) {
    markers_[*dragging_].position = *p;
    dragMoved_ = true;
    drawLandmarks();
  }
  event->accept();
}

void BodyViewport::mouseReleaseEvent(QMouseEvent* event) {
  if (!dragging_) {
    QVTKOpenGLNativeWidget::mouseReleaseEvent(event);
    return;
  }
  const LandmarkMarker marker = markers_[*dragging_];
  dragging_.reset();
  unsetCursor();
  event->accept();
  if (dragMoved_) emit landmarkDragged(QString::fromStdString(marker.name), marker.position);
}

namespace {

vtkSmartPointer<vtkActor> polylineActor(const std::vector<Eigen::Vector3d>& path, const double rgb[3], double width) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto line = vtkSmartPointer<vtkPolyLine>::New();
  line->GetPointIds()->SetNumberOfIds(static_cast<vtkIdType>(path.size()));
  for (size_t i = 0; i < path.size(); ++i) {
    points->InsertNextPoint(path[i].x(), path[i].y(), path[i].z());
    line->GetPointIds()->SetId(static_cast<vtkIdType>(i), static_cast<vtkIdType>(i));
  }
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->InsertNextCell(line);
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetLines(cells);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(data);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(rgb[0], rgb[1], rgb[2]);
  actor->GetProperty()->SetLineWidth(static_cast<float>(width));
  actor->GetProperty()->SetLighting(false);
  return actor;
}

}  // namespace

void BodyViewport::setMeasurementPath(const std::vector<Eigen::Vector3d>& tape, const std::vector<Eigen::Vector3d>& section) {
  for (auto* actor : {&tape_, &section_}) {
    if (*actor) renderer_->RemoveActor(*actor), *actor = nullptr;
  }
  constexpr double kTape[3] = {0.10, 0.35, 0.95}, kSection[3] = {0.95, 0.25, 0.20};
  if (tape.size() >= 2) renderer_->AddActor(tape_ = polylineActor(tape, kTape, 4.0));
  if (section.size() >= 2) renderer_->AddActor(section_ = polylineActor(section, kSection, 2.0));
  window_->Render();
  update();
}

void BodyViewport::setBody(const geom::TriangleMesh& mesh) {
  // Smooth shading needs vertex normals; they are a rendering concern, computed here.
  auto normals = vtkSmartPointer<vtkPolyDataNormals>::New();
  normals->SetInputData(toPolyData(mesh));
  normals->SplittingOff();
  normals->ConsistencyOff();
  normals->Update();
  surface_ = normals->GetOutput();
  mapper_->SetInputData(surface_);
  mapper_->ScalarVisibilityOff();
  drawFloorGrid();
  setView(ViewPreset::Front);
}

void BodyViewport::drawFloorGrid() {
  if (grid_) renderer_->RemoveActor(grid_), grid_ = nullptr;
  if (!gridVisible_) return;
  // 1.2 m square, 100 mm cells, centred under the body.
  auto plane = vtkSmartPointer<vtkPlaneSource>::New();
  plane->SetOrigin(-600, 0, -600);
  plane->SetPoint1(600, 0, -600);
  plane->SetPoint2(-600, 0, 600);
  plane->SetResolution(12, 12);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(plane->GetOutputPort());
  grid_ = vtkSmartPointer<vtkActor>::New();
  grid_->SetMapper(mapper);
  grid_->GetProperty()->SetRepresentationToWireframe();
  grid_->GetProperty()->SetColor(0.62, 0.66, 0.72);
  grid_->GetProperty()->SetLighting(false);
  grid_->GetProperty()->SetOpacity(0.5);
  grid_->PickableOff();
  renderer_->AddActor(grid_);
}

void BodyViewport::setFloorGridVisible(bool visible) {
  gridVisible_ = visible;
  drawFloorGrid();
  window_->Render();
  update();
}

void BodyViewport::setColourMap(const std::vector<double>& values, double lo, double hi, const QString& caption) {
  if (!surface_ || values.size() != static_cast<size_t>(surface_->GetNumberOfPoints())) {
    mapper_->ScalarVisibilityOff();
    window_->Render();
    return;
  }
  auto scalars = vtkSmartPointer<vtkDoubleArray>::New();
  scalars->SetName("map");
  for (const double v : values) scalars->InsertNextValue(v);
  surface_->GetPointData()->SetScalars(scalars);
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  table->SetHueRange(0.667, 0.0);  // blue to red
  table->SetTableRange(lo, hi);
  table->Build();
  mapper_->SetLookupTable(table);
  mapper_->SetScalarRange(lo, hi);
  mapper_->ScalarVisibilityOn();
  setToolTip(caption);
  window_->Render();
  update();
}

void BodyViewport::setSection(const std::vector<std::vector<Eigen::Vector3d>>& loops, const Eigen::Vector3d& at, const Eigen::Vector3d& normal) {
  for (auto& actor : sectionActors_) renderer_->RemoveActor(actor);
  sectionActors_.clear();
  if (!loops.empty()) {
    constexpr double kCut[3] = {0.95, 0.85, 0.10};
    for (const auto& loop : loops) {
      sectionActors_.push_back(polylineActor(loop, kCut, 3.0));
      renderer_->AddActor(sectionActors_.back());
    }
    // The plane: a square 1.2 m wide about the point.
    const Eigen::Vector3d n = normal.normalized();
    const Eigen::Vector3d u = (std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ()).cross(n).normalized(), v = n.cross(u);
    const Eigen::Vector3d o = at - 600.0 * (u + v), p1 = o + 1200.0 * u, p2 = o + 1200.0 * v;
    auto plane = vtkSmartPointer<vtkPlaneSource>::New();
    plane->SetOrigin(o.x(), o.y(), o.z());
    plane->SetPoint1(p1.x(), p1.y(), p1.z());
    plane->SetPoint2(p2.x(), p2.y(), p2.z());
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputConnection(plane->GetOutputPort());
    auto square = vtkSmartPointer<vtkActor>::New();
    square->SetMapper(mapper);
    square->GetProperty()->SetColor(0.95, 0.85, 0.10);
    square->GetProperty()->SetOpacity(0.18);
    square->PickableOff();
    sectionActors_.push_back(square);
    renderer_->AddActor(square);
  }
  window_->Render();
  update();
}

void BodyViewport::pickPoints(int count) {
  pickCount_ = std::max(0, count);
  picked_.clear();
  if (pickCount_ > 0) setCursor(Qt::CrossCursor);
  else unsetCursor();
}

void BodyViewport::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_Escape && pickCount_ > 0) {
    pickPoints(0);
    event->accept();
    return;
  }
  QVTKOpenGLNativeWidget::keyPressEvent(event);
}

void BodyViewport::setView(ViewPreset preset) {
  // Project frame: Y up, the body facing +Z, X to the body's left.
  struct Direction {
    double position[3];
    double up[3];
  };
  Direction d{};
  switch (preset) {
    case ViewPreset::Front: d = {{0, 0, 1}, {0, 1, 0}}; break;
    case ViewPreset::Back: d = {{0, 0, -1}, {0, 1, 0}}; break;
    case ViewPreset::Left: d = {{1, 0, 0}, {0, 1, 0}}; break;    // the body's left side
    case ViewPreset::Right: d = {{-1, 0, 0}, {0, 1, 0}}; break;  // the body's right side
    case ViewPreset::Top: d = {{0, 1, 0}, {0, 0, -1}}; break;    // front at the bottom
  }
  vtkCamera* camera = renderer_->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(d.position);
  camera->SetViewUp(d.up);
  fitAll();
}

void BodyViewport::fitAll() {
  // The body framed, not the floor's grid.
  double bounds[6];
  actor_->GetBounds(bounds);
  if (bounds[0] <= bounds[1]) renderer_->ResetCamera(bounds);
  else renderer_->ResetCamera();
  renderer_->ResetCameraClippingRange();
  window_->Render();
  update();
}

QImage BodyViewport::grabViewport() {
  window_->Render();
  return grabFramebuffer();
}

}  // namespace sartor::gui
