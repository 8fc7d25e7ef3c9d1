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
// whose centre 1 mm of noise moved by at most 3.2 mm over ten seeds (the mannequin's by 1.9).
constexpr double kWindow = 110.0;         // mm up and down: the bump and its flanks
constexpr double kAcross = 40.0;          // mm across the front, either side of the centroid
constexpr double kSpread = 40.0;          // mm (σ) of the bump fitted
constexpr double kLeastProminence = 0.5;  // mm: below it, no bump
constexpr double kClearProminence = 3.0;  // mm: from it, the bump is clear

struct FrontSample {
  double y;
  Eigen::Vector2d front;  // (the centroid's x, the fitted front's z)
};

// The leg's front at u = 0 of the parabola fitted to its loop's front edges (each edge's
// midpoint, weighted by its length and a biweight across, so that the cut's density of
// points does not count); none where fewer than three edges are in front of the centroid.
std::optional<double> frontOf(const LoopInfo& loop) {
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  int n = 0;
  for (size_t i = 0; i < loop.points.size(); ++i) {
    const Eigen::Vector2d& p = loop.points[i];
    const Eigen::Vector2d& q = loop.points[(i + 1) % loop.points.size()];
    const Eigen::Vector2d m = 0.5 * (p + q);
    const double u = m.x() - loop.centroid.x(), r = u / kAcross;
    if (std::abs(r) >= 1.0 || m.y() <= loop.centroid.y()) continue;
    const double w = (q - p).norm() * (1.0 - r * r) * (1.0 - r * r);
    const Eigen::Vector3d row(1.0, u, u * u);
    normal += w * row * row.transpose(), rhs += w * m.y() * row, ++n;
  }
  if (n < 3) return std::nullopt;
  const Eigen::Vector3d k = normal.ldlt().solve(rhs);
  return k.allFinite() ? std::optional(k(0)) : std::nullopt;
}

std::vector<FrontSample> frontProfile(const BodySweep& sweep, int side, double lo, double hi) {
  std::vector<FrontSample> profile;
  for (const Level& level : sweep.levels()) {
    if (level.y < lo || level.y > hi) continue;
    const auto leg = sweep.leg(level, side);
    if (!leg) continue;
    const LoopInfo& loop = level.loops[*leg];
    if (const auto z = frontOf(loop)) profile.push_back({level.y, {loop.centroid.x(), *z}});
  }
  return profile;
}

struct BumpFit {
  double prominence;
  double front;  // z of the fitted profile at c
};

// The bump and its line fitted round c, or none where the profile does not reach far enough
// on both sides of c to tell a bump from the trend.
std::optional<BumpFit> bumpAt(const std::vector<FrontSample>& profile, double c) {
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  double lo = c, hi = c;
  for (const FrontSample& s : profile) {
    const double t = s.y - c, r = t / kWindow;
    if (std::abs(r) >= 1.0) continue;
    const Eigen::Vector3d row(1.0, t, std::exp(-0.5 * (t / kSpread) * (t / kSpread)));
    normal += (1.0 - r * r) * (1.0 - r * r) * row * row.transpose(), rhs += (1.0 - r * r) * (1.0 - r * r) * s.front.y() * row;
    lo = std::min(lo, s.y), hi = std::max(hi, s.y);
  }
  if (c - lo < 0.7 * kWindow || hi - c < 0.7 * kWindow) return std::nullopt;
  const Eigen::Vector3d k = normal.ldlt().solve(rhs);
  if (!k.allFinite()) return std::nullopt;
  return BumpFit{k(2), k(0) + k(2)};
}

}  // namespace

Kneecap findKneecap(const BodySweep& sweep, int side, double lo, double hi) {
  Kneecap k;
  const std::vector<FrontSample> profile = frontProfile(sweep, side, lo - kWindow, hi + kWindow);
  std::vector<std::pair<double, BumpFit>> grid;  // every 1 mm
  for (double c = lo; c <= hi; c += 1.0) {
    if (const auto b = bumpAt(profile, c)) grid.emplace_back(c, *b);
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
  // Across, the leg's centroid at the nearest level; in front, the fitted profile.
  const auto nearest = std::min_element(profile.begin(), profile.end(), [&](const FrontSample& a, const FrontSample& b) {
    return std::abs(a.y - k.level) < std::abs(b.y - k.level);
  });
  k.front = {nearest->front.x(), best->second.front};
  k.confidence = 0.5 + 0.4 * std::clamp((k.prominence - kLeastProminence) / (kClearProminence - kLeastProminence), 0.0, 1.0);
  return k;
}

}  // namespace sartor::geom
