#include "sartor/core/measurement_drawing.hpp"

#include <Eigen/Eigenvalues>

#include "sartor/geom/section.hpp"

namespace sartor::core {

MeasurementDrawing drawingOf(const geom::TriangleMesh& body, const geom::Measurement& m) {
  MeasurementDrawing d{m.path, {}};
  const bool girth = m.method == geom::MeasurementMethod::Girth || m.method == geom::MeasurementMethod::ObliqueGirth;
  if (!girth || m.path.size() < 4) return d;
  // The tape's plane: through its centroid, normal to its best-fit plane (horizontal for a girth).
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& p : m.path) centre += p;
  centre /= static_cast<double>(m.path.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& p : m.path) scatter += (p - centre) * (p - centre).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
  const geom::Plane plane(centre, solver.eigenvectors().col(0));
  const geom::Section section = geom::sectionMesh(body, plane);
  const auto loop = geom::loopNear(section, centre);
  if (!loop) return d;
  d.section = section.contours[*loop].points;
  if (!d.section.empty()) d.section.push_back(d.section.front());
  return d;
}

}  // namespace sartor::core
