#include "sartor/geom/section.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string>

#include "edge_nodes.hpp"
#include "sartor/geom/error.hpp"

namespace sartor::geom {
namespace {

// The crossing segments of one plane: pairs of node indices, and the nodes' points.
struct Crossings {
  explicit Crossings(size_t expected = 256) : nodeOfEdge(expected) {}

  std::vector<Eigen::Vector3d> nodes;
  std::vector<std::array<int, 2>> segments;
  EdgeNodes nodeOfEdge;

  int node(const TriangleMesh& mesh, int a, int b, double da, double db) {
    const auto [index, inserted] = nodeOfEdge.findOrInsert(edgeKey(a, b), static_cast<int>(nodes.size()));
    if (inserted) {
      const double t = da / (da - db);  // da and db have opposite signs (db < 0 ≤ da or reverse)
      nodes.push_back((1.0 - t) * mesh.vertices.row(a).transpose() + t * mesh.vertices.row(b).transpose());
    }
    return index;
  }
};

// Adds the segment where the plane crosses face f; a distance of exactly 0 counts as positive.
void crossFace(const TriangleMesh& mesh, Eigen::Index f, const double* distance, Crossings& out) {
  const int v[3] = {mesh.faces(f, 0), mesh.faces(f, 1), mesh.faces(f, 2)};
  const double d[3] = {distance[0], distance[1], distance[2]};
  const bool positive[3] = {d[0] >= 0.0, d[1] >= 0.0, d[2] >= 0.0};
  if (positive[0] == positive[1] && positive[1] == positive[2]) return;
  int ends[2];
  int n = 0;
  for (int k = 0; k < 3; ++k) {
    const int k1 = (k + 1) % 3;
    if (positive[k] != positive[k1]) ends[n++] = out.node(mesh, v[k], v[k1], d[k], d[k1]);
  }
  out.segments.push_back({ends[0], ends[1]});
}

double polylineLength(const std::vector<Eigen::Vector3d>& p, bool closed) {
  double length = 0.0;
  for (size_t i = 1; i < p.size(); ++i) length += (p[i] - p[i - 1]).norm();
  if (closed && p.size() > 1) length += (p.front() - p.back()).norm();
  return length;
}

// Chains segments into polylines through shared nodes (undirected: a scan's faces need not be
// consistently oriented). Closed chains come back as loops.
std::vector<SectionContour> chain(const Crossings& c) {
  const size_t nNodes = c.nodes.size();
  std::vector<std::array<int, 2>> adjacent(nNodes, {-1, -1});
  std::vector<int> degree(nNodes, 0);
  for (size_t s = 0; s < c.segments.size(); ++s) {
    for (int end : c.segments[s]) {
      if (degree[static_cast<size_t>(end)] < 2) adjacent[static_cast<size_t>(end)][static_cast<size_t>(degree[static_cast<size_t>(end)])] = static_cast<int>(s);
      ++degree[static_cast<size_t>(end)];  // > 2 only at non-manifold edges; those extra segments start new chains
    }
  }
  std::vector<char> used(c.segments.size(), 0);
  std::vector<SectionContour> contours;
  const auto walk = [&](int startNode, int firstSegment) {
    SectionContour contour;
    contour.kind = ContourKind::Open;
    int node = startNode;
    int segment = firstSegment;
    contour.points.push_back(c.nodes[static_cast<size_t>(node)]);
    while (segment >= 0 && !used[static_cast<size_t>(segment)]) {
      used[static_cast<size_t>(segment)] = 1;
      const auto& seg = c.segments[static_cast<size_t>(segment)];
      node = seg[0] == node ? seg[1] : seg[0];
      if (node == startNode) {
        contour.kind = ContourKind::Closed;
        break;
      }
      contour.points.push_back(c.nodes[static_cast<size_t>(node)]);
      const auto& adj = adjacent[static_cast<size_t>(node)];
      segment = adj[0] == segment ? adj[1] : adj[0];
    }
    contours.push_back(std::move(contour));
  };
  // Open chains first, from their ends; then the loops that remain.
  for (size_t n = 0; n < nNodes; ++n) {
    if (degree[n] == 1 && !used[static_cast<size_t>(adjacent[n][0])]) walk(static_cast<int>(n), adjacent[n][0]);
  }
  for (size_t s = 0; s < c.segments.size(); ++s) {
    if (!used[s]) walk(c.segments[s][0], static_cast<int>(s));
  }
  return contours;
}

// Removes points that repeat their predecessor (a vertex on the plane gives such pairs).
void dropRepeatedPoints(SectionContour& contour) {
  auto& p = contour.points;
  p.erase(std::unique(p.begin(), p.end(), [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return (a - b).squaredNorm() < 1e-24; }),
          p.end());
  while (contour.isLoop() && p.size() > 1 && (p.front() - p.back()).squaredNorm() < 1e-24) p.pop_back();
}

// Joins open chains end to end, nearest ends first, while a gap ≤ maxGap remains; a chain
// whose two ends meet becomes a bridged loop.
void bridgeGaps(std::vector<SectionContour>& contours, double maxGap) {
  for (;;) {
    double best = std::numeric_limits<double>::infinity();
    size_t bi = 0, bj = 0;
    bool biEnd = false, bjEnd = false;
    for (size_t i = 0; i < contours.size(); ++i) {
      if (contours[i].kind != ContourKind::Open) continue;
      const auto& a = contours[i].points;
      // The chain's own ends.
      if (a.size() >= 3) {
        const double d = (a.front() - a.back()).norm();
        if (d < best) best = d, bi = bj = i;
      }
      for (size_t j = i + 1; j < contours.size(); ++j) {
        if (contours[j].kind != ContourKind::Open) continue;
        const auto& b = contours[j].points;
        for (bool ea : {false, true}) {
          for (bool eb : {false, true}) {
            const double d = ((ea ? a.back() : a.front()) - (eb ? b.back() : b.front())).norm();
            if (d < best) best = d, bi = i, bj = j, biEnd = ea, bjEnd = eb;
          }
        }
      }
    }
    if (!(best <= maxGap)) return;
    if (bi == bj) {
      contours[bi].kind = ContourKind::Bridged;
      contours[bi].bridgedLength += best;
      continue;
    }
    // Append chain j to chain i so that i's chosen end meets j's chosen end.
    auto& a = contours[bi];
    auto b = std::move(contours[bj]);
    if (!biEnd) std::reverse(a.points.begin(), a.points.end());
    if (bjEnd) std::reverse(b.points.begin(), b.points.end());
    a.points.insert(a.points.end(), b.points.begin(), b.points.end());
    a.bridgedLength += best + b.bridgedLength;
    contours.erase(contours.begin() + static_cast<std::ptrdiff_t>(bj));
  }
}

double signedArea(const std::vector<Eigen::Vector2d>& q) {
  double twice = 0.0;
  for (size_t i = 0; i < q.size(); ++i) {
    const auto& a = q[i];
    const auto& b = q[(i + 1) % q.size()];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * twice;
}

// Bridging, filtering and a common orientation (counter-clockwise in the plane's frame).
std::vector<SectionContour> finish(std::vector<SectionContour> contours, const Plane& plane, const SectionOptions& options) {
  for (auto& c : contours) dropRepeatedPoints(c);
  bridgeGaps(contours, options.maxGap);
  std::vector<SectionContour> kept;
  for (auto& c : contours) {
    if (c.points.size() < 2 || polylineLength(c.points, c.isLoop()) < options.minContourLength) continue;
    if (c.isLoop() && c.points.size() < 3) continue;
    if (c.isLoop() && signedArea(contourInPlane(c, plane)) < 0.0) std::reverse(c.points.begin(), c.points.end());
    kept.push_back(std::move(c));
  }
  return kept;
}

void checkMesh(const TriangleMesh& mesh) {
  if (mesh.nFaces() == 0 || mesh.nVertices() == 0) throw InvalidInput("section: the mesh is empty");
  checkIndices(mesh, "section");  // the coordinates finite, the indices in range
}

// The section through the faces given (all when `faces` is null), the mesh already checked.
Section sectionOfFaces(const TriangleMesh& mesh, const Plane& plane, const SectionOptions& options, const std::vector<int>* faces) {
  Crossings crossings;
  if (faces) {
    for (int f : *faces) {
      double d[3];
      for (int k = 0; k < 3; ++k) d[k] = plane.signedDistance(mesh.vertices.row(mesh.faces(f, k)).transpose());
      crossFace(mesh, f, d, crossings);
    }
    return Section{plane, finish(chain(crossings), plane, options)};
  }
  const Eigen::VectorXd distance = (mesh.vertices.rowwise() - plane.origin().transpose()) * plane.normal();
  for (Eigen::Index f = 0; f < mesh.nFaces(); ++f) {
    const double d[3] = {distance[mesh.faces(f, 0)], distance[mesh.faces(f, 1)], distance[mesh.faces(f, 2)]};
    crossFace(mesh, f, d, crossings);
  }
  return Section{plane, finish(chain(crossings), plane, options)};
}

}  // namespace

MeshSlicer::MeshSlicer(const TriangleMesh& mesh, double cellSize) : mesh_(mesh), cell_(cellSize) {
  checkMesh(mesh);
  const Eigen::AlignedBox3d box = boundingBox(mesh);
  origin_ = box.min();
  cells_ = ((box.sizes() / cell_).array().floor().cast<int>() + 1).matrix();
  // Each face in every cell its bounding box overlaps: a face that a plane crosses then lies
  // in a cell that the plane passes through, however large the face (a cap's fan). The cell
  // of a point grows with each of its coordinates, so the cells of a face's box run from the
  // least to the greatest of its vertices' cells: each vertex's cell is found once, not each
  // face's two corners. (p − origin_ ≥ 0, the origin being the box's least corner, so the
  // truncating cast is the floor, without a call to floor per coordinate.)
  const auto cellOf = [&](const Eigen::Vector3d& p) {
    return ((p - origin_) / cell_).array().cast<int>().min(cells_.array() - 1).max(0).matrix().eval();
  };
  std::vector<Eigen::Vector3i> cellOfVertex(static_cast<size_t>(mesh.nVertices()));
  for (Eigen::Index v = 0; v < mesh.nVertices(); ++v) cellOfVertex[static_cast<size_t>(v)] = cellOf(mesh.vertices.row(v).transpose());
  const auto forEachCellOf = [&](Eigen::Index f, auto&& visit) {
    const Eigen::Vector3i& a = cellOfVertex[static_cast<size_t>(mesh.faces(f, 0))];
    const Eigen::Vector3i& b = cellOfVertex[static_cast<size_t>(mesh.faces(f, 1))];
    const Eigen::Vector3i& c = cellOfVertex[static_cast<size_t>(mesh.faces(f, 2))];
    const Eigen::Vector3i lo = a.cwiseMin(b).cwiseMin(c), hi = a.cwiseMax(b).cwiseMax(c);
    for (int z = lo.z(); z <= hi.z(); ++z) {
      for (int y = lo.y(); y <= hi.y(); ++y) {
        for (int x = lo.x(); x <= hi.x(); ++x) visit(static_cast<size_t>((z * cells_.y() + y) * cells_.x() + x));
      }
    }
  };
  // Counted, then filled in face order: one array for all the cells.
  cellStart_.assign(static_cast<size_t>(cells_.prod()) + 1, 0);
  for (Eigen::Index f = 0; f < mesh.nFaces(); ++f) forEachCellOf(f, [&](size_t cell) { ++cellStart_[cell + 1]; });
  std::partial_sum(cellStart_.begin(), cellStart_.end(), cellStart_.begin());
  cellFaces_.resize(cellStart_.back());
  std::vector<size_t> next(cellStart_.begin(), cellStart_.end() - 1);
  for (Eigen::Index f = 0; f < mesh.nFaces(); ++f) forEachCellOf(f, [&](size_t cell) { cellFaces_[next[cell]++] = static_cast<int>(f); });
}

std::vector<int> MeshSlicer::facesNear(const Plane& plane, const Eigen::Vector3i& lo, const Eigen::Vector3i& hi) const {
  // The cells of [lo, hi] that the plane passes through; their faces once each, in index
  // order, as a cut of the whole mesh takes them, so that the contours come out the same.
  // A face overlapping several cells is marked once in a bit per face, and the marks read
  // back in order: no sort of the (repeated) indices.
  const double reach = 0.5 * cell_ * plane.normal().cwiseAbs().sum();
  std::vector<std::uint64_t> marked(static_cast<size_t>(mesh_.nFaces() + 63) / 64, 0);
  size_t first = marked.size(), last = 0, count = 0;
  for (int z = lo.z(); z <= hi.z(); ++z) {
    for (int y = lo.y(); y <= hi.y(); ++y) {
      for (int x = lo.x(); x <= hi.x(); ++x) {
        const Eigen::Vector3d centre = origin_ + cell_ * (Eigen::Vector3d(x, y, z).array() + 0.5).matrix();
        if (std::abs(plane.signedDistance(centre)) > reach) continue;
        const size_t cell = static_cast<size_t>((z * cells_.y() + y) * cells_.x() + x);
        for (size_t i = cellStart_[cell]; i < cellStart_[cell + 1]; ++i) {
          const int f = cellFaces_[i];
          const size_t word = static_cast<size_t>(f) >> 6;
          const std::uint64_t bit = std::uint64_t{1} << (f & 63);
          count += (marked[word] & bit) == 0;
          marked[word] |= bit;
          first = std::min(first, word), last = std::max(last, word);
        }
      }
    }
  }
  std::vector<int> faces;
  faces.reserve(count);
  for (size_t word = first; word <= last && word < marked.size(); ++word) {
    for (std::uint64_t bits = marked[word]; bits != 0; bits &= bits - 1) faces.push_back(static_cast<int>(64 * word) + std::countr_zero(bits));
  }
  return faces;
}

Section MeshSlicer::section(const Plane& plane, const SectionOptions& options) const {
  const std::vector<int> faces = facesNear(plane, Eigen::Vector3i::Zero(), cells_ - Eigen::Vector3i::Ones());
  return sectionOfFaces(mesh_, plane, options, &faces);
}

Section MeshSlicer::sectionNear(const Plane& plane, const Eigen::Vector3d& centre, double radius, const SectionOptions& options) const {
  const Eigen::Vector3i lo = ((centre.array() - radius - origin_.array()) / cell_).floor().cast<int>().max(0).matrix();
  const Eigen::Vector3i hi = ((centre.array() + radius - origin_.array()) / cell_).floor().cast<int>().min(cells_.array() - 1).matrix();
  const std::vector<int> faces = facesNear(plane, lo, hi);
  return sectionOfFaces(mesh_, plane, options, &faces);
}

Section sectionMesh(const TriangleMesh& mesh, const Plane& plane, const SectionOptions& options) {
  checkMesh(mesh);
  return sectionOfFaces(mesh, plane, options, nullptr);
}

std::vector<Section> sectionsAtLevels(const TriangleMesh& mesh, const Eigen::Vector3d& direction,
                                      const std::vector<double>& levels, const SectionOptions& options) {
  checkMesh(mesh);
  if (!(direction.norm() > 0.0)) throw InvalidInput("sections: the direction is zero");
  const Eigen::Vector3d n = direction.normalized();
  const Eigen::VectorXd height = mesh.vertices * n;
  // Each face goes into the bucket of every level its height range reaches (a binary search
  // over the sorted levels): O(#F log #levels), no sort of the faces, and each level then
  // looks only at the few faces that can cross it.
  std::vector<size_t> order(levels.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return levels[a] < levels[b]; });
  std::vector<double> sorted(levels.size());
  for (size_t k = 0; k < order.size(); ++k) sorted[k] = levels[order[k]];
  std::vector<std::vector<int>> buckets(levels.size());
  for (Eigen::Index f = 0; f < mesh.nFaces(); ++f) {
    const double a = height[mesh.faces(f, 0)], b = height[mesh.faces(f, 1)], c = height[mesh.faces(f, 2)];
    const double lo = std::min({a, b, c}), hi = std::max({a, b, c});
    for (auto it = std::lower_bound(sorted.begin(), sorted.end(), lo); it != sorted.end() && *it <= hi; ++it) {
      buckets[static_cast<size_t>(it - sorted.begin())].push_back(static_cast<int>(f));
    }
  }
  std::vector<Section> sections(levels.size(), Section{Plane(Eigen::Vector3d::Zero(), n), {}});
  for (size_t k = 0; k < order.size(); ++k) {
    const double level = sorted[k];
    const Plane plane(level * n, n);
    Crossings crossings(buckets[k].size());
    crossings.nodes.reserve(buckets[k].size());
    crossings.segments.reserve(buckets[k].size());
    for (int f : buckets[k]) {
      const double d[3] = {height[mesh.faces(f, 0)] - level, height[mesh.faces(f, 1)] - level, height[mesh.faces(f, 2)] - level};
      crossFace(mesh, f, d, crossings);
    }
    sections[order[k]] = Section{plane, finish(chain(crossings), plane, options)};
  }
  return sections;
}

double contourLength(const SectionContour& contour) { return polylineLength(contour.points, contour.isLoop()); }

std::vector<Eigen::Vector2d> contourInPlane(const SectionContour& contour, const Plane& plane) {
  std::vector<Eigen::Vector2d> q;
  q.reserve(contour.points.size());
  for (const auto& p : contour.points) q.push_back(plane.toPlane(p));
  return q;
}

double contourArea(const SectionContour& contour, const Plane& plane) {
  return contour.isLoop() ? std::abs(signedArea(contourInPlane(contour, plane))) : 0.0;
}

Eigen::Vector3d contourCentroid(const SectionContour& contour, const Plane& plane) {
  const auto q = contourInPlane(contour, plane);
  const double area = signedArea(q);
  if (!contour.isLoop() || std::abs(area) < 1e-12) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : contour.points) mean += p;
    return contour.points.empty() ? mean : Eigen::Vector3d(mean / static_cast<double>(contour.points.size()));
  }
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < q.size(); ++i) {
    const auto& a = q[i];
    const auto& b = q[(i + 1) % q.size()];
    const double cross = a.x() * b.y() - b.x() * a.y();
    c += (a + b) * cross;
  }
  return plane.fromPlane(c / (6.0 * area));
}

std::optional<size_t> largestLoop(const Section& section) {
  std::optional<size_t> best;
  double bestArea = 0.0;
  for (size_t i = 0; i < section.contours.size(); ++i) {
    const double a = contourArea(section.contours[i], section.plane);
    if (section.contours[i].isLoop() && a > bestArea) best = i, bestArea = a;
  }
  return best;
}

std::optional<size_t> loopNear(const Section& section, const Eigen::Vector3d& point) {
  std::optional<size_t> best;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < section.contours.size(); ++i) {
    const auto& c = section.contours[i];
    if (!c.isLoop()) continue;
    for (size_t k = 0; k < c.points.size(); ++k) {
      const Eigen::Vector3d& a = c.points[k];
      const Eigen::Vector3d& b = c.points[(k + 1) % c.points.size()];
      const Eigen::Vector3d ab = b - a;
      const double t = ab.squaredNorm() > 0 ? std::clamp((point - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
      const double d = (a + t * ab - point).norm();
      if (d < bestDistance) best = i, bestDistance = d;
    }
  }
  return best;
}

}  // namespace sartor::geom
