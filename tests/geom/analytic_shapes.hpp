#pragma once
// Closed forms and analytic meshes that the geometry tests measure against.
#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <numbers>
#include <vector>

#include "sartor/geom/loft.hpp"

namespace sartor::testing {

/// The perimeter of an ellipse of semi-axes a and b by Ramanujan's second approximation
/// (relative error below 1e-9 for the aspects the tests use).
inline double ellipsePerimeter(double a, double b) {
  const double h = std::pow((a - b) / (a + b), 2);
  return std::numbers::pi * (a + b) * (1 + 3 * h / (10 + std::sqrt(4 - 3 * h)));
}

/// A closed circular tube of radius r along Y from 0 to 300 mm: n sides, rings every `step`.
inline geom::TriangleMesh cylinder(double r, int n, double step) {
  std::vector<geom::EllipseRing> rings;
  for (double y = 0; y <= 300 + 1e-9; y += step) rings.push_back({{0, y, 0}, Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), r, r});
  return geom::triangulate(geom::loftClosedTube(rings, n));
}

/// The axis-aligned box from `lo` to `hi`: 8 vertices, 12 triangles facing outwards.
inline geom::TriangleMesh box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  geom::TriangleMesh box;
  box.vertices.resize(8, 3);
  for (int i = 0; i < 8; ++i) box.vertices.row(i) << ((i & 1) ? hi : lo).x(), ((i & 2) ? hi : lo).y(), ((i & 4) ? hi : lo).z();
  box.faces.resize(12, 3);
  box.faces << 0, 3, 1, 0, 2, 3, 4, 7, 6, 4, 5, 7, 0, 5, 4, 0, 1, 5, 2, 7, 3, 2, 6, 7, 0, 6, 2, 0, 4, 6, 1, 7, 5, 1, 3, 7;
  return box;
}

/// A UV sphere of radius r about the origin: poles on ±Y, `rings` bands of latitude and
/// `segments` of longitude (quads split in two), so that the meridians and parallels through
/// its vertices are exact section points (unlike an icosphere's).
inline geom::TriangleMesh uvSphere(double r, int rings, int segments) {
  std::vector<Eigen::Vector3d> v{{0, r, 0}};
  for (int i = 1; i < rings; ++i) {
    const double phi = std::numbers::pi * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double theta = 2 * std::numbers::pi * j / segments;
      v.emplace_back(r * std::sin(phi) * std::cos(theta), r * std::cos(phi), r * std::sin(phi) * std::sin(theta));
    }
  }
  v.emplace_back(0, -r, 0);
  const int last = static_cast<int>(v.size()) - 1;
  const auto at = [&](int ring, int j) { return 1 + (ring - 1) * segments + (j % segments); };
  std::vector<Eigen::Vector3i> f;
  for (int j = 0; j < segments; ++j) f.emplace_back(0, at(1, j + 1), at(1, j));
  for (int i = 1; i + 1 < rings; ++i) {
    for (int j = 0; j < segments; ++j) f.emplace_back(at(i, j), at(i, j + 1), at(i + 1, j + 1)), f.emplace_back(at(i, j), at(i + 1, j + 1), at(i + 1, j));
  }
  for (int j = 0; j < segments; ++j) f.emplace_back(last, at(rings - 1, j), at(rings - 1, j + 1));
  geom::TriangleMesh m;
  m.vertices.resize(static_cast<Eigen::Index>(v.size()), 3);
  for (size_t i = 0; i < v.size(); ++i) m.vertices.row(static_cast<Eigen::Index>(i)) = v[i].transpose();
  m.faces.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (size_t i = 0; i < f.size(); ++i) m.faces.row(static_cast<Eigen::Index>(i)) = f[i].transpose();
  return m;
}

/// An icosphere: the icosahedron subdivided `levels` times, vertices on the sphere, outward.
inline geom::TriangleMesh icosphere(const Eigen::Vector3d& centre, double radius, int levels) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v{{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                 {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (auto& p : v) p.normalize();
  std::vector<Eigen::Vector3i> f{{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                                 {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<int, int>, int> middle;
    const auto mid = [&](int i, int j) {
      const auto key = std::minmax(i, j);
      if (const auto it = middle.find(key); it != middle.end()) return it->second;
      v.push_back((v[i] + v[j]).normalized());
      return middle[key] = static_cast<int>(v.size()) - 1;
    };
    std::vector<Eigen::Vector3i> next;
    for (const auto& tri : f) {
      const int a = mid(tri[0], tri[1]), b = mid(tri[1], tri[2]), c = mid(tri[2], tri[0]);
      next.insert(next.end(), {{tri[0], a, c}, {tri[1], b, a}, {tri[2], c, b}, {a, b, c}});
    }
    f = std::move(next);
  }
  geom::TriangleMesh mesh;
  mesh.vertices.resize(static_cast<Eigen::Index>(v.size()), 3);
  for (size_t i = 0; i < v.size(); ++i) mesh.vertices.row(static_cast<Eigen::Index>(i)) = (centre + radius * v[i]).transpose();
  mesh.faces.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (size_t i = 0; i < f.size(); ++i) mesh.faces.row(static_cast<Eigen::Index>(i)) = f[i].transpose();
  return mesh;
}

}  // namespace sartor::testing
