#include "sartor/geom/landmark_remeasure.hpp"

#include <algorithm>
#include <limits>

#include "sartor/geom/section.hpp"
#include "sartor/geom/straight_length.hpp"
#include "sartor/geom/surface_curve_length.hpp"

namespace sartor::geom {
namespace {

Section cut(const TriangleMesh& mesh, const Plane& plane, const MeshSlicer* slicer) {
  return slicer ? slicer->section(plane) : sectionMesh(mesh, plane);
}

// The mean rise of the measurement's landmarks (those that did not move rise 0).
double meanRise(const Measurement& m, const LandmarkSet& corrected, const std::map<std::string, Eigen::Vector3d>& previous) {
  if (m.landmarks.empty()) return 0.0;
  double rise = 0.0;
  for (const std::string& name : m.landmarks) {
    const auto was = previous.find(name);
    const Landmark* now = corrected.find(name);
    if (was != previous.end() && now) rise += now->position.y() - was->second.y();
  }
  return rise / static_cast<double>(m.landmarks.size());
}

std::optional<Measurement> girthAgain(const TriangleMesh& mesh, const Measurement& m, double rise, const GirthOptions& options, const MeshSlicer* slicer) {
  if (m.method != MeasurementMethod::Girth || m.path.size() < 4) return std::nullopt;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& p : m.path) centre += p;
  centre /= static_cast<double>(m.path.size());
  centre.y() += rise;
  const Section section = cut(mesh, Plane::horizontal(centre.y()), slicer);
  std::optional<size_t> nearest;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < section.contours.size(); ++i) {
    if (!section.contours[i].isLoop() || section.contours[i].points.size() < 8) continue;
    const double d = (contourCentroid(section.contours[i], section.plane) - centre).norm();
    if (d < best) best = d, nearest = i;
  }
  if (!nearest) return std::nullopt;
  const Girth g = measureGirth(section.contours[*nearest], section.plane, options);
  Measurement again{g.convexLength, m.method, m.landmarks, {}};
  for (const Eigen::Vector2d& c : g.envelope) again.path.push_back(section.plane.fromPlane(c));
  if (!again.path.empty()) again.path.push_back(again.path.front());
  return again;
}

// The tape over the surface between two points: the shorter arc of the section by the
// vertical plane through both (as a shoulder length is taken), spanning concavities.
std::optional<double> tapeOver(const TriangleMesh& mesh, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const MeshSlicer* slicer) {
  Eigen::Vector3d normal = (b - a).cross(Eigen::Vector3d::UnitY());
  if (normal.norm() < 1e-6) normal = Eigen::Vector3d::UnitX();  // one above the other: the sagittal plane
  const Plane plane(a, normal.normalized());
  const Section section = cut(mesh, plane, slicer);
  const auto loop = loopNear(section, a);
  if (!loop || loopNear(section, b) != loop || !section.contours[*loop].isLoop()) return std::nullopt;
  const SectionContour& c = section.contours[*loop];
  return std::min(sectionArcLength(c, section.plane, a, b, true).length, sectionArcLength(c, section.plane, b, a, true).length);
}

// A surface curve between two landmarks: the engine's value changed by what the move changed
// the tape over the surface between them (the engine's own tape rules stay its own).
std::optional<Measurement> curveAgain(const TriangleMesh& mesh, const Measurement& m, const LandmarkSet& corrected,
                                      const std::map<std::string, Eigen::Vector3d>& previous, const MeshSlicer* slicer) {
  if (m.landmarks.size() != 2) return std::nullopt;
  const Landmark* a = corrected.find(m.landmarks[0]);
  const Landmark* b = corrected.find(m.landmarks[1]);
  if (!a || !b) return std::nullopt;
  const auto was = [&](const std::string& name, const Landmark* now) {
    const auto it = previous.find(name);
    return it != previous.end() ? it->second : now->position;
  };
  const auto before = tapeOver(mesh, was(m.landmarks[0], a), was(m.landmarks[1], b), slicer);
  const auto after = tapeOver(mesh, a->position, b->position, slicer);
  if (!before || !after) return std::nullopt;
  return Measurement{m.valueMm + (*after - *before), m.method, m.landmarks, {}};
}

}  // namespace

Remeasurement remeasureAfterMoves(const TriangleMesh& mesh, const MeasurementSet& measurements, const LandmarkSet& corrected,
                                  const std::map<std::string, Eigen::Vector3d>& previous, const GirthOptions& options,
                                  const MeshSlicer* slicer) {
  Remeasurement out;
  for (const auto& [key, m] : measurements.values) {
    const bool fromMoved = std::any_of(m.landmarks.begin(), m.landmarks.end(), [&](const std::string& l) { return previous.count(l) > 0; });
    if (!fromMoved) continue;
    const double rise = meanRise(m, corrected, previous);
    std::optional<Measurement> again;
    switch (m.method) {
      case MeasurementMethod::Height:
        again = Measurement{m.valueMm + rise, m.method, m.landmarks, {}};
        break;
      case MeasurementMethod::Breadth:
      case MeasurementMethod::Straight:
        if (m.landmarks.size() == 2 && corrected.find(m.landmarks[0]) && corrected.find(m.landmarks[1])) {
          const Eigen::Vector3d a = corrected.find(m.landmarks[0])->position, b = corrected.find(m.landmarks[1])->position;
          again = Measurement{straightLength(a, b, m.method == MeasurementMethod::Breadth ? StraightLength::Breadth : StraightLength::Oblique), m.method,
                              m.landmarks, {a, b}};
        }
        break;
      case MeasurementMethod::Girth:
        again = girthAgain(mesh, m, rise, options, slicer);
        break;
      case MeasurementMethod::SurfaceCurve:
        again = curveAgain(mesh, m, corrected, previous, slicer);
        break;
      default:
        break;
    }
    if (again) out.values[key] = std::move(*again);
    else out.notRemeasured.push_back(key);
  }
  return out;
}

}  // namespace sartor::geom
