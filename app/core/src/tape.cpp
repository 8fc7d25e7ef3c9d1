#include "sartor/core/tape.hpp"

#include <limits>

#include "sartor/geom/girth.hpp"
#include "sartor/geom/section.hpp"
#include "sartor/geom/surface_distance.hpp"

namespace sartor::core {

PointTape tapeBetween(const geom::TriangleMesh& body, const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  return {(to - from).norm(), geom::geodesic(body, from, to)};
}

std::optional<GirthTape> girthAround(const geom::TriangleMesh& body, const Eigen::Vector3d& point, const Eigen::Vector3d& normal) {
  const geom::Section section = geom::sectionMesh(body, geom::Plane(point, normal));
  std::optional<size_t> nearest;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < section.contours.size(); ++i) {
    const geom::SectionContour& c = section.contours[i];
    if (!c.isLoop() || c.points.size() < 8) continue;
    for (const Eigen::Vector3d& p : c.points) {
      const double d = (p - point).squaredNorm();
      if (d < best) best = d, nearest = i;
    }
  }
  if (!nearest) return std::nullopt;
  const geom::SectionContour& loop = section.contours[*nearest];
  const geom::Girth g = geom::measureGirth(loop, section.plane);
  GirthTape t{g.convexLength, geom::contourLength(loop), {}, loop.points};
  for (const Eigen::Vector2d& c : g.envelope) t.tape.push_back(section.plane.fromPlane(c));
  if (!t.tape.empty()) t.tape.push_back(t.tape.front());
  t.section.push_back(t.section.front());
  return t;
}

SectionLoops sectionThrough(const geom::TriangleMesh& body, const Eigen::Vector3d& point, const Eigen::Vector3d& normal) {
  SectionLoops out;
  for (const geom::SectionContour& c : geom::sectionMesh(body, geom::Plane(point, normal)).contours) {
    if (c.points.size() < 2) continue;
    std::vector<Eigen::Vector3d> loop = c.points;
    if (c.isLoop()) loop.push_back(loop.front());
    out.loops.push_back(std::move(loop));
    out.lengthsMm.push_back(geom::contourLength(c));
  }
  return out;
}

std::vector<double> distancesBetween(const geom::TriangleMesh& body, const geom::TriangleMesh& other) {
  return geom::distancesToSurface(body.vertices, other);
}

}  // namespace sartor::core
