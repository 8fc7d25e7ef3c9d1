// The bust level of a flat chest from the trunk's front profile beside the midline.
#include "chest_peak.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sartor::geom {

std::optional<Eigen::Vector3d> pectoralPeak(const BodySweep& sweep, double top, double bottom, int side) {
  const double H = sweep.stature();
  // From the top down: the band's most forward point on this side, and its z averaged with
  // the other side's (one bust level for both: on its own, one side's profile took a bump
  // 17 mm higher for its peak under a scan's noise).
  std::vector<Eigen::Vector3d> front;
  std::vector<double> both;
  const auto& levels = sweep.levels();
  for (auto it = levels.rbegin(); it != levels.rend(); ++it) {
    if (it->y > top || it->y < bottom) continue;
    const auto t = sweep.trunk(*it);
    if (!t) continue;
    std::optional<Eigen::Vector3d> best, other;
    for (const auto& p : it->loops[*t].points) {
      const double out = p.x() * side;
      if (out >= 0.02 * H && out <= 0.06 * H && (!best || p.y() > best->z())) best = Eigen::Vector3d(p.x(), it->y, p.y());
      if (-out >= 0.02 * H && -out <= 0.06 * H && (!other || p.y() > other->z())) other = Eigen::Vector3d(p.x(), it->y, p.y());
    }
    if (best) front.push_back(*best), both.push_back(other ? 0.5 * (best->z() + other->z()) : best->z());
  }
  const int n = static_cast<int>(front.size());
  if (n < 9) return std::nullopt;
  // Smoothed over five levels: a scan's noise and a coarse mesh's facets make single-level
  // bumps.
  std::vector<double> z(n);
  for (int k = 0; k < n; ++k) {
    double sum = 0.0;
    int m = 0;
    for (int j = std::max(0, k - 2); j <= std::min(n - 1, k + 2); ++j) sum += both[j], ++m;
    z[k] = sum / m;
  }
  constexpr int kReach = 3;           // a local maximum over ±3 levels
  constexpr double kProminence = 1.5;  // mm above the hollow below it
  for (int k = kReach; k + kReach < n; ++k) {
    bool peak = true;
    for (int j = k - kReach; j <= k + kReach && peak; ++j) peak = z[j] <= z[k];
    if (!peak) continue;
    double hollow = z[k];
    for (int j = k + 1; j < n && z[j] <= z[k]; ++j) hollow = std::min(hollow, z[j]);
    if (z[k] - hollow < kProminence) continue;
    // The middle of the run of levels within 0.5 mm of the peak.
    int lo = k, hi = k;
    while (lo > 0 && z[lo - 1] >= z[k] - 0.5) --lo;
    while (hi + 1 < n && z[hi + 1] >= z[k] - 0.5) ++hi;
    const Eigen::Vector3d& mid = front[(lo + hi) / 2];
    return Eigen::Vector3d(mid.x(), 0.5 * (front[lo].y() + front[hi].y()), mid.z());
  }
  return std::nullopt;
}

}  // namespace sartor::geom
