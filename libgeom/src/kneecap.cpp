#include "kneecap.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <optional>

namespace sartor::geom {
namespace {

// At the kneecap's own scale (σ 15 mm, ±50 mm) the GarmentCode and MakeHuman bodies show two
// bumps of 2-3 mm about 40 mm apart (the kneecap's upper and lower poles), and 1 mm of vertex
// noise switched between them (the level jumped 20-40 mm); at σ 40 mm they are one bump,
// whose centre 1 mm of noise moved by at most 3 mm over ten seeds (the mannequin's by 2.4).
constexpr double kWindow = 110.0;  // mm up and down: the bump and its flanks
constexpr double kAcross = 30.0;   // mm across the front, either side of the leg's centroid
constexpr double kSpread = 40.0;   // mm (σ) of the bump fitted
constexpr double kLeastProminence = 0.5;  // mm: below it, no bump
constexpr double kClearProminence = 3.0;  // mm: from it, the bump is clear

// A vertex on the leg's front: its height, its offset across from the leg's centroid, its z.
struct FrontVertex {
  double y, u, z;
};

// The leg loop's centroid (x, z) at each sweep level in [lo, hi] that has one.
std::vector<std::pair<double, Eigen::Vector2d>> legCentroids(const BodySweep& sweep, int side, double lo, double hi) {
  std::vector<std::pair<double, Eigen::Vector2d>> centroids;
  for (const Level& level : sweep.levels()) {
    if (level.y < lo || level.y > hi) continue;
    if (const auto leg = sweep.leg(level, side)) centroids.emplace_back(level.y, level.loops[*leg].centroid);
  }
  return centroids;
}

// The vertices in front of the leg's centroid and within kAcross of it, by height; the
// centroid linear between the levels (none outside them or across a level without a leg).
std::vector<FrontVertex> frontVertices(const TriangleMesh& mesh, const std::vector<std::pair<double, Eigen::Vector2d>>& centroids, double spacing) {
  std::vector<FrontVertex> out;
  for (Eigen::Index v = 0; v < mesh.nVertices(); ++v) {
    const double y = mesh.vertices(v, 1);
    if (y < centroids.front().first || y >= centroids.back().first) continue;
    const auto above = std::upper_bound(centroids.begin(), centroids.end(), y, [](double a, const auto& c) { return a < c.first; });
    const auto below = above - 1;
    if (above->first - below->first > 1.5 * spacing) continue;
    const Eigen::Vector2d c = below->second + (y - below->first) / (above->first - below->first) * (above->second - below->second);
    const double u = mesh.vertices(v, 0) - c.x(), z = mesh.vertices(v, 2);
    if (std::abs(u) < kAcross && z > c.y()) out.push_back({y, u, z});
  }
  std::sort(out.begin(), out.end(), [](const FrontVertex& a, const FrontVertex& b) { return a.y < b.y; });
  return out;
}

struct BumpFit {
  double prominence;
  double front;  // z of the fitted front at c, on the centroid's line
};

// The bump and its trend fitted round c, or none where the vertices do not reach far enough
// on both sides of c to tell a bump from the trend.
std::optional<BumpFit> bumpAt(const std::vector<FrontVertex>& front, double c) {
  using Vector5d = Eigen::Matrix<double, 5, 1>;
  Eigen::Matrix<double, 5, 5> normal = Eigen::Matrix<double, 5, 5>::Zero();
  Vector5d rhs = Vector5d::Zero();
  double lo = c, hi = c;
  int n = 0;
  const auto first = std::lower_bound(front.begin(), front.end(), c - kWindow, [](const FrontVertex& f, double y) { return f.y < y; });
  for (auto f = first; f != front.end() && f->y < c + kWindow; ++f) {
    const double t = f->y - c, s = t / kWindow, r = f->u / kAcross;
    const double w = std::pow(1.0 - s * s, 2) * std::pow(1.0 - r * r, 2);
    Vector5d row;
    row << 1.0, t, std::exp(-0.5 * (t / kSpread) * (t / kSpread)), f->u, f->u * f->u;
    normal += w * row * row.transpose(), rhs += w * f->z * row;
    lo = std::min(lo, f->y), hi = std::max(hi, f->y), ++n;
  }
  if (n < 12 || c - lo < 0.7 * kWindow || hi - c < 0.7 * kWindow) return std::nullopt;
  const Eigen::LDLT<Eigen::Matrix<double, 5, 5>> solved(normal);
  if (solved.info() != Eigen::Success) return std::nullopt;
  const Vector5d k = solved.solve(rhs);
  if (!k.allFinite()) return std::nullopt;
  return BumpFit{k(2), k(0) + k(2)};
}

}  // namespace

Kneecap findKneecap(const TriangleMesh& mesh, const BodySweep& sweep, int side, double lo, double hi) {
  Kneecap k;
  const auto centroids = legCentroids(sweep, side, lo - kWindow, hi + kWindow);
  const double spacing = sweep.levels().size() > 1 ? sweep.levels()[1].y - sweep.levels()[0].y : 5.0;
  if (static_cast<double>(centroids.size()) * spacing < 0.5 * (hi - lo + 2.0 * kWindow)) return k;
  const std::vector<FrontVertex> front = frontVertices(mesh, centroids, spacing);
  std::vector<std::pair<double, BumpFit>> grid;  // every 1 mm
  for (double c = lo; c <= hi; c += 1.0) {
    if (const auto b = bumpAt(front, c)) grid.emplace_back(c, *b);
  }
  if (grid.empty()) return k;
  const auto best = std::max_element(grid.begin(), grid.end(), [](const auto& a, const auto& b) { return a.second.prominence < b.second.prominence; });
  if (!(best->second.prominence >= kLeastProminence)) return k;
  k.found = true, k.level = best->first, k.prominence = best->second.prominence;
  if (best != grid.begin() && best + 1 != grid.end()) {
    // The vertex of the parabola through the greatest and its neighbours (1 mm apart).
    const double a = (best - 1)->second.prominence, b = best->second.prominence, c = (best + 1)->second.prominence;
    if (const double bend = a - 2.0 * b + c; bend < 0.0) k.level += std::clamp(0.5 * (a - c) / bend, -0.5, 0.5);
  }
  // Across, the leg's centroid at that level; in front, the fitted front.
  const auto above = std::upper_bound(centroids.begin(), centroids.end(), k.level, [](double a, const auto& c) { return a < c.first; });
  const auto below = above == centroids.begin() ? above : above - 1;
  k.front = {below->second.x(), best->second.front};
  k.confidence = 0.5 + 0.4 * std::clamp((k.prominence - kLeastProminence) / (kClearProminence - kLeastProminence), 0.0, 1.0);
  return k;
}

}  // namespace sartor::geom
