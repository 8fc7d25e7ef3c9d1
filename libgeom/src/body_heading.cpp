#include "sartor/geom/body_heading.hpp"

#include <cmath>

namespace sartor::geom {

std::optional<BodyHeading> headingFromFeet(const TriangleMesh& body) {
  if (body.nVertices() == 0) return std::nullopt;
  const Eigen::AlignedBox3d box = boundingBox(body);
  const double floor = box.min().y(), height = box.sizes().y();
  // Area-weighted by face so that a finely meshed patch does not outweigh the rest.
  Eigen::Vector2d feet = Eigen::Vector2d::Zero(), legs = Eigen::Vector2d::Zero();
  double feetArea = 0.0, legsArea = 0.0;
  for (Eigen::Index f = 0; f < body.nFaces(); ++f) {
    const Eigen::Vector3d a = body.vertices.row(body.faces(f, 0)), b = body.vertices.row(body.faces(f, 1)), c = body.vertices.row(body.faces(f, 2));
    const Eigen::Vector3d middle = (a + b + c) / 3.0;
    const double area = 0.5 * (b - a).cross(c - a).norm(), level = (middle.y() - floor) / height;
    const Eigen::Vector2d xz(middle.x(), middle.z());
    if (level < 0.03) feet += area * xz, feetArea += area;
    else if (level > 0.08 && level < 0.12) legs += area * xz, legsArea += area;
  }
  // A few square centimetres at least of each: less is no foot or no leg.
  if (feetArea < 2000.0 || legsArea < 2000.0) return std::nullopt;
  const Eigen::Vector2d forward = feet / feetArea - legs / legsArea;  // (x, z)
  return BodyHeading{std::atan2(forward.x(), forward.y()), forward.norm()};
}

}  // namespace sartor::geom
