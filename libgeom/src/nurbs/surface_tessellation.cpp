#include "sartor/geom/nurbs/surface_tessellation.hpp"

#include <algorithm>
#include <memory>
#include <optional>
#include <span>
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

// The knot span and basis functions at each value of a grid (index 2i) and at each of its
// intervals' midpoints 0.5·(grid[i] + grid[i+1]) (index 2i + 1), computed once per pass: a
// point of the refinement is then only the sum over the control net, bit for bit what
// Surface::point(u, v) gives (the grids' values repeat along every line of the other direction).
class GridBasis {
 public:
  GridBasis(const Surface& s, const std::vector<double>& grid, bool alongU)
      : width_(static_cast<size_t>(alongU ? s.degreeU() : s.degreeV()) + 1), spans_(2 * grid.size() - 1),
        basis_(spans_.size() * width_) {
    for (size_t k = 0; k < spans_.size(); ++k) {
      const double t = k % 2 == 0 ? grid[k / 2] : 0.5 * (grid[k / 2] + grid[k / 2 + 1]);
      spans_[k] = alongU ? s.basisU(t, basis(k)) : s.basisV(t, basis(k));
    }
  }
  [[nodiscard]] size_t size() const { return spans_.size(); }
  [[nodiscard]] int span(size_t k) const { return spans_[k]; }
  [[nodiscard]] std::span<const double> basis(size_t k) const { return {basis_.data() + k * width_, width_}; }

 private:
  std::span<double> basis(size_t k) { return {basis_.data() + k * width_, width_}; }
  size_t width_;
  std::vector<int> spans_;
  std::vector<double> basis_;
};

// The sums across the net's rows (Surface::rowSum) at each value and midpoint of a v grid,
// each row's computed when a point first needs it: a point is then only the combination of
// p + 1 of them, the same sums in the same order as Surface::point(u, v)'s.
class RowSums {
 public:
  RowSums(const Surface& s, const GridBasis& v)
      : s_(s), v_(v), rows_(static_cast<size_t>(s.nPointsU())), sums_(new double[4 * rows_ * v.size()]),
        known_(rows_ * v.size(), 0) {}
  // S at index ku of `u`'s values and midpoints and kv of the v grid's.
  [[nodiscard]] Eigen::Vector3d point(const GridBasis& u, size_t ku, size_t kv) {
    const int span = u.span(ku);
    const size_t line = kv * rows_;
    for (size_t i = line + static_cast<size_t>(span - s_.degreeU()); i <= line + static_cast<size_t>(span); ++i) {
      if (!known_[i]) s_.rowSum(static_cast<int>(i - line), v_.span(kv), v_.basis(kv), &sums_[4 * i]), known_[i] = 1;
    }
    return s_.point(span, u.basis(ku), &sums_[4 * line]);
  }

 private:
  const Surface& s_;
  const GridBasis& v_;
  size_t rows_;
  std::unique_ptr<double[]> sums_;
  std::vector<char> known_;
};

// The points of one grid line at every value and midpoint of the other direction's grid,
// each evaluated when first asked for: the line is the end of one interval and the start of
// the next, and an interval's check may stop early.
class LazyLine {
 public:
  explicit LazyLine(size_t size) : points_(size), known_(size, 0) {}
  template <typename Evaluate>
  const Eigen::Vector3d& at(size_t k, const Evaluate& evaluate) {
    if (!known_[k]) points_[k] = evaluate(k), known_[k] = 1;
    return points_[k];
  }
  void forget() { std::fill(known_.begin(), known_.end(), 0); }
  void swap(LazyLine& other) { points_.swap(other.points_), known_.swap(other.known_); }

 private:
  std::vector<Eigen::Vector3d> points_;
  std::vector<char> known_;
};

// Splits intervals of `grid` (in the direction `alongU`) until the midpoint sag along every
// line of `other` is within tolerance.
bool refine(const Surface& s, std::vector<double>& grid, const std::vector<double>& other, bool alongU,
            double tolerance, double maxEdge, int maxSegments) {
  const GridBasis along(s, grid, alongU);
  const GridBasis across(s, other, !alongU);
  RowSums rows(s, alongU ? across : along);
  // k along, m across (both: 2 × the grid index, + 1 for a midpoint).
  const auto point = [&](size_t k, size_t m) { return alongU ? rows.point(along, k, m) : rows.point(across, m, k); };
  LazyLine start(across.size()), end(across.size());
  std::vector<double> next{grid.front()};
  bool split = false;
  for (size_t i = 0; i + 1 < grid.size(); ++i) {
    const double a = grid[i];
    const double b = grid[i + 1];
    const double mid = 0.5 * (a + b);
    if (i > 0) start.swap(end), end.forget();
    const auto at = [&](LazyLine& line, size_t k, size_t m) -> const Eigen::Vector3d& {
      return line.at(m, [&](size_t mm) { return point(k, mm); });
    };
    double sag = 0.0;
    bool tooLong = false;
    // Also between the other direction's lines, where a triangle's diagonal runs.
    for (size_t j = 0; j < other.size() && sag <= tolerance && !tooLong; ++j) {
      const Eigen::Vector3d& pa = at(start, 2 * i, 2 * j);
      const Eigen::Vector3d& pb = at(end, 2 * i + 2, 2 * j);
      sag = std::max(sag, (point(2 * i + 1, 2 * j) - 0.5 * (pa + pb)).norm());
      tooLong = maxEdge > 0.0 && (pb - pa).norm() > maxEdge;
      if (j + 1 < other.size()) {
        const Eigen::Vector3d& ma = at(start, 2 * i, 2 * j + 1);
        const Eigen::Vector3d& mb = at(end, 2 * i + 2, 2 * j + 1);
        sag = std::max(sag, (point(2 * i + 1, 2 * j + 1) - 0.5 * (ma + mb)).norm());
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

// S at every node of the grid us × vs, row i·|vs| + j: the tessellation's vertices.
Vertices gridPoints(const Surface& s, const GridBasis& u, const GridBasis& v) {
  const size_t nu = (u.size() + 1) / 2;
  const size_t nv = (v.size() + 1) / 2;
  Vertices points(static_cast<Eigen::Index>(nu * nv), 3);
  RowSums rows(s, v);
  for (size_t i = 0; i < nu; ++i) {
    for (size_t j = 0; j < nv; ++j) points.row(static_cast<Eigen::Index>(i * nv + j)) = rows.point(u, 2 * i, 2 * j);
  }
  return points;
}

// Splits both intervals of every cell whose diagonal (the triangles' shared edge) strays from
// the surface by more than the tolerance. `nodes`: gridPoints() of us × vs, as they were.
bool refineDiagonals(const Surface& s, std::vector<double>& us, std::vector<double>& vs, const GridBasis& ub,
                     const GridBasis& vb, const Vertices& nodes, double tolerance, int maxSegments) {
  std::vector<char> splitU(us.size(), 0);
  std::vector<char> splitV(vs.size(), 0);
  bool any = false;
  const auto node = [&](size_t i, size_t j) -> Eigen::Vector3d { return nodes.row(static_cast<Eigen::Index>(i * vs.size() + j)); };
  RowSums rows(s, vb);
  for (size_t i = 0; i + 1 < us.size(); ++i) {
    for (size_t j = 0; j + 1 < vs.size(); ++j) {
      const Eigen::Vector3d mid = rows.point(ub, 2 * i + 1, 2 * j + 1);
      const Eigen::Vector3d chord = 0.5 * (node(i, j) + node(i + 1, j + 1));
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
  // The grid's points once nothing splits any more: the tessellation's vertices.
  std::optional<Vertices> vertices;
  for (int pass = 0; pass < 32; ++pass) {
    const bool splitU = refine(surface, us, vs, true, options.chordalTolerance, options.maxEdgeLength, options.maxSegmentsPerDirection);
    const bool splitV = refine(surface, vs, us, false, options.chordalTolerance, options.maxEdgeLength, options.maxSegmentsPerDirection);
    if (splitU || splitV) continue;
    const GridBasis ub(surface, us, true);
    const GridBasis vb(surface, vs, false);
    Vertices nodes = gridPoints(surface, ub, vb);
    if (!refineDiagonals(surface, us, vs, ub, vb, nodes, options.chordalTolerance, options.maxSegmentsPerDirection)) {
      vertices = std::move(nodes);
      break;
    }
  }
  if (!vertices) vertices = gridPoints(surface, GridBasis(surface, us, true), GridBasis(surface, vs, false));

  SurfaceTessellation out;
  out.segmentsU = static_cast<int>(us.size()) - 1;
  out.segmentsV = static_cast<int>(vs.size()) - 1;
  const auto nu = static_cast<Eigen::Index>(us.size());
  const auto nv = static_cast<Eigen::Index>(vs.size());
  out.mesh.vertices = std::move(*vertices);
  out.normals.resize(options.normals ? nu * nv : 0, 3);
  if (options.normals) {
    for (Eigen::Index i = 0; i < nu; ++i) {
      for (Eigen::Index j = 0; j < nv; ++j) {
        out.normals.row(i * nv + j) = surface.normal(us[static_cast<size_t>(i)], vs[static_cast<size_t>(j)]);
      }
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
