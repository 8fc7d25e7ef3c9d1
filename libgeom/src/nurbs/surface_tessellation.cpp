#include "sartor/geom/nurbs/surface_tessellation.hpp"

#include <algorithm>
#include <string>

#include "sartor/geom/error.hpp"

namespace sartor::geom::nurbs {
namespace {

// The distinct knots inside [lo, hi], each knot span also cut into `perSpan` equal parts.
std::vector<double> initialGrid(const Knots& knots, double lo, double hi, int perSpan) {
  std::vector<double> distinct;
  for (double k : knots) {
    if (k >= lo && k <= hi && (distinct.empty() || k > distinct.back())) distinct.push_back(k);
  }
  std::vector<double> grid;
  for (size_t i = 0; i + 1 < distinct.size(); ++i) {
    for (int s = 0; s < perSpan; ++s) grid.push_back(distinct[i] + (distinct[i + 1] - distinct[i]) * s / perSpan);
  }
  grid.push_back(distinct.back());
  return grid;
}

// Splits intervals of `grid` (in the direction `alongU`) until the midpoint sag along every
// line of `other` is within tolerance.
bool refine(const Surface& s, std::vector<double>& grid, const std::vector<double>& other, bool alongU,
            double tolerance, double maxEdge, int maxSegments) {
  std::vector<double> next{grid.front()};
  bool split = false;
  for (size_t i = 0; i + 1 < grid.size(); ++i) {
    const double a = grid[i];
    const double b = grid[i + 1];
    const double mid = 0.5 * (a + b);
    double sag = 0.0;
    bool tooLong = false;
    // Also between the other direction's lines, where a triangle's diagonal runs.
    for (size_t j = 0; j < other.size() && sag <= tolerance && !tooLong; ++j) {
      const double t = other[j];
      const auto at = [&](double x) { return alongU ? s.point(x, t) : s.point(t, x); };
      sag = std::max(sag, (at(mid) - 0.5 * (at(a) + at(b))).norm());
      tooLong = maxEdge > 0.0 && (at(b) - at(a)).norm() > maxEdge;
      if (j + 1 < other.size()) {
        const double tm = 0.5 * (other[j] + other[j + 1]);
        const auto atm = [&](double x) { return alongU ? s.point(x, tm) : s.point(tm, x); };
        sag = std::max(sag, (atm(mid) - 0.5 * (atm(a) + atm(b))).norm());
      }
    }
    if ((sag > tolerance || tooLong) && static_cast<int>(grid.size()) + static_cast<int>(i) < maxSegments) {
      next.push_back(mid);
      split = true;
    }
    next.push_back(b);
  }
  grid = std::move(next);
  return split;
}

// Splits both intervals of every cell whose diagonal (the triangles' shared edge) strays from
// the surface by more than the tolerance.
bool refineDiagonals(const Surface& s, std::vector<double>& us, std::vector<double>& vs, double tolerance,
                     int maxSegments) {
  std::vector<char> splitU(us.size(), 0);
  std::vector<char> splitV(vs.size(), 0);
  bool any = false;
  for (size_t i = 0; i + 1 < us.size(); ++i) {
    for (size_t j = 0; j + 1 < vs.size(); ++j) {
      const Eigen::Vector3d mid = s.point(0.5 * (us[i] + us[i + 1]), 0.5 * (vs[j] + vs[j + 1]));
      const Eigen::Vector3d chord = 0.5 * (s.point(us[i], vs[j]) + s.point(us[i + 1], vs[j + 1]));
      if ((mid - chord).norm() > tolerance) splitU[i] = splitV[j] = 1, any = true;
    }
  }
  const auto apply = [maxSegments](std::vector<double>& grid, const std::vector<char>& split) {
    std::vector<double> next{grid.front()};
    for (size_t i = 0; i + 1 < grid.size(); ++i) {
      if (split[i] && static_cast<int>(grid.size() + next.size()) < 2 * maxSegments) next.push_back(0.5 * (grid[i] + grid[i + 1]));
      next.push_back(grid[i + 1]);
    }
    grid = std::move(next);
  };
  apply(us, splitU);
  apply(vs, splitV);
  return any;
}

}  // namespace

SurfaceTessellation tessellate(const Surface& surface, const TessellationOptions& options) {
  if (!(options.chordalTolerance > 0.0)) {
    throw InvalidInput("tessellation: chordal tolerance " + std::to_string(options.chordalTolerance) + " mm, expected > 0");
  }
  if (!(options.maxEdgeLength >= 0.0)) throw InvalidInput("tessellation: a longest edge must be ≥ 0 mm (0: no limit)");
  const auto [u0, u1] = surface.domainU();
  const auto [v0, v1] = surface.domainV();
  std::vector<double> us = initialGrid(surface.knotsU(), u0, u1, surface.degreeU() > 1 ? 2 : 1);
  std::vector<double> vs = initialGrid(surface.knotsV(), v0, v1, surface.degreeV() > 1 ? 2 : 1);
  for (int pass = 0; pass < 32; ++pass) {
    const bool splitU = refine(surface, us, vs, true, options.chordalTolerance, options.maxEdgeLength, options.maxSegmentsPerDirection);
    const bool splitV = refine(surface, vs, us, false, options.chordalTolerance, options.maxEdgeLength, options.maxSegmentsPerDirection);
    if (splitU || splitV) continue;
    if (!refineDiagonals(surface, us, vs, options.chordalTolerance, options.maxSegmentsPerDirection)) break;
  }

  SurfaceTessellation out;
  out.segmentsU = static_cast<int>(us.size()) - 1;
  out.segmentsV = static_cast<int>(vs.size()) - 1;
  const auto nu = static_cast<Eigen::Index>(us.size());
  const auto nv = static_cast<Eigen::Index>(vs.size());
  out.mesh.vertices.resize(nu * nv, 3);
  out.normals.resize(options.normals ? nu * nv : 0, 3);
  for (Eigen::Index i = 0; i < nu; ++i) {
    for (Eigen::Index j = 0; j < nv; ++j) {
      out.mesh.vertices.row(i * nv + j) = surface.point(us[static_cast<size_t>(i)], vs[static_cast<size_t>(j)]);
      if (options.normals) out.normals.row(i * nv + j) = surface.normal(us[static_cast<size_t>(i)], vs[static_cast<size_t>(j)]);
    }
  }
  out.mesh.faces.resize(2 * (nu - 1) * (nv - 1), 3);
  Eigen::Index f = 0;
  for (Eigen::Index i = 0; i + 1 < nu; ++i) {
    for (Eigen::Index j = 0; j + 1 < nv; ++j) {
      const int a = static_cast<int>(i * nv + j);
      const int b = static_cast<int>((i + 1) * nv + j);
      const int c = static_cast<int>((i + 1) * nv + j + 1);
      const int d = static_cast<int>(i * nv + j + 1);
      out.mesh.faces.row(f++) << a, b, c;  // u then v: counter-clockwise about Su × Sv
      out.mesh.faces.row(f++) << a, c, d;
    }
  }
  return out;
}

}  // namespace sartor::geom::nurbs
