#include "overlap_cells.hpp"

#include <cmath>
#include <cstdint>
#include <unordered_set>

namespace sartor::geom {
namespace {

// The cells a face's bounding box covers, as (ix, iy, iz) ranges.
struct CellRange {
  std::array<std::int64_t, 3> lo, hi;
};

CellRange cellsOf(const TriangleMesh& m, Eigen::Index f, const Eigen::Vector3d& origin, double cell) {
  Eigen::Vector3d lo = m.vertices.row(m.faces(f, 0)), hi = lo;
  for (int k = 1; k < 3; ++k) {
    lo = lo.cwiseMin(m.vertices.row(m.faces(f, k)).transpose());
    hi = hi.cwiseMax(m.vertices.row(m.faces(f, k)).transpose());
  }
  CellRange r;
  for (int d = 0; d < 3; ++d) {
    r.lo[d] = static_cast<std::int64_t>(std::floor((lo[d] - origin[d]) / cell));
    r.hi[d] = static_cast<std::int64_t>(std::floor((hi[d] - origin[d]) / cell));
  }
  return r;
}

// 21 bits a coordinate: a grid of two million cells along each axis.
std::uint64_t key(std::int64_t x, std::int64_t y, std::int64_t z) {
  constexpr std::int64_t mask = (1 << 21) - 1;
  return static_cast<std::uint64_t>(x & mask) | static_cast<std::uint64_t>(y & mask) << 21 | static_cast<std::uint64_t>(z & mask) << 42;
}

template <class Visit>
bool anyCell(const CellRange& r, const Visit& visit) {
  for (std::int64_t x = r.lo[0]; x <= r.hi[0]; ++x) {
    for (std::int64_t y = r.lo[1]; y <= r.hi[1]; ++y) {
      for (std::int64_t z = r.lo[2]; z <= r.hi[2]; ++z) {
        if (visit(key(x, y, z))) return true;
      }
    }
  }
  return false;
}

std::unordered_set<std::uint64_t> occupied(const TriangleMesh& m, const Eigen::Vector3d& origin, double cell) {
  std::unordered_set<std::uint64_t> cells;
  cells.reserve(static_cast<size_t>(m.nFaces()) * 2);
  for (Eigen::Index f = 0; f < m.nFaces(); ++f) {
    anyCell(cellsOf(m, f, origin, cell), [&](std::uint64_t k) {
      cells.insert(k);
      return false;
    });
  }
  return cells;
}

std::vector<char> near(const TriangleMesh& m, const std::unordered_set<std::uint64_t>& other, const Eigen::Vector3d& origin, double cell) {
  std::vector<char> out(static_cast<size_t>(m.nFaces()), 0);
  for (Eigen::Index f = 0; f < m.nFaces(); ++f) {
    out[static_cast<size_t>(f)] = anyCell(cellsOf(m, f, origin, cell), [&](std::uint64_t k) { return other.count(k) > 0; });
  }
  return out;
}

}  // namespace

FacesNearEachOther facesNearEachOther(const TriangleMesh& a, const TriangleMesh& b, double cell) {
  if (a.nVertices() == 0 || b.nVertices() == 0) {
    return {std::vector<char>(static_cast<size_t>(a.nFaces()), 0), std::vector<char>(static_cast<size_t>(b.nFaces()), 0)};
  }
  // A grid that starts below both meshes: its indices are never negative.
  const Eigen::Vector3d origin = a.vertices.colwise().minCoeff().cwiseMin(b.vertices.colwise().minCoeff()).transpose();
  const std::unordered_set<std::uint64_t> cellsA = occupied(a, origin, cell), cellsB = occupied(b, origin, cell);
  return {near(a, cellsB, origin, cell), near(b, cellsA, origin, cell)};
}

}  // namespace sartor::geom
