// Analytic scenes for the synthetic sensor's tests: planes and spheres whose exact depth along
// each pixel's ray is known in closed form.
#pragma once

#include <Eigen/Geometry>

#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <utility>

#include "../geom/analytic_shapes.hpp"
#include "sartor/geom/mesh.hpp"
#include "sartor/scan/camera_intrinsics.hpp"

namespace sartor::scan::test {

/// A rectangle centred at `centre`, half-extents along unit axes `a` and `b`, facing a × b.
inline geom::TriangleMesh rectangle(const Eigen::Vector3d& centre, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double halfA,
                                    double halfB) {
  geom::TriangleMesh mesh;
  mesh.vertices.resize(4, 3);
  mesh.vertices.row(0) = centre - halfA * a - halfB * b;
  mesh.vertices.row(1) = centre + halfA * a - halfB * b;
  mesh.vertices.row(2) = centre + halfA * a + halfB * b;
  mesh.vertices.row(3) = centre - halfA * a + halfB * b;
  mesh.faces.resize(2, 3);
  mesh.faces << 0, 1, 2, 0, 2, 3;
  return mesh;
}

using sartor::testing::icosphere;  // the analytic ball of the geometry tests

/// The mesh moved by `pose` (e.g. from a camera's frame into the world).
inline geom::TriangleMesh transformed(geom::TriangleMesh mesh, const Eigen::Isometry3d& pose) {
  for (Eigen::Index i = 0; i < mesh.nVertices(); ++i) mesh.vertices.row(i) = pose * Eigen::Vector3d(mesh.vertices.row(i));
  return mesh;
}

/// The ray of pixel (u, v) in the camera frame, with Z = 1.
inline Eigen::Vector3d pixelRay(const CameraIntrinsics& c, int u, int v) { return {(u - c.cx) / c.fx, (v - c.cy) / c.fy, 1.0}; }

/// Where a ray (Z = 1) meets the plane through p with normal n: the depth Z, if in front.
inline std::optional<double> planeDepth(const Eigen::Vector3d& ray, const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
  const double d = n.dot(ray);
  if (std::abs(d) < 1e-12) return std::nullopt;
  const double z = n.dot(p) / d;
  return z > 0 ? std::optional(z) : std::nullopt;
}

/// Where a ray (Z = 1) first meets the sphere: the depth Z, if it does.
inline std::optional<double> sphereDepth(const Eigen::Vector3d& ray, const Eigen::Vector3d& centre, double radius) {
  const double a = ray.squaredNorm(), b = ray.dot(centre), c = centre.squaredNorm() - radius * radius;
  const double disc = b * b - a * c;
  if (disc < 0) return std::nullopt;
  return (b - std::sqrt(disc)) / a;
}

/// The angle (degrees) between a ray and a surface normal there, 0 facing the sensor.
inline double incidenceDeg(const Eigen::Vector3d& ray, const Eigen::Vector3d& normal) {
  return std::acos(std::min(1.0, std::abs(ray.normalized().dot(normal.normalized())))) * 180.0 / std::numbers::pi;
}

}  // namespace sartor::scan::test
