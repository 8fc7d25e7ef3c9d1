// Closed polygons: signed area and the search for a side crossing another.
#include "sartor/geom/pattern/polygon.hpp"

#include <algorithm>
#include <numeric>
#include <vector>

namespace sartor::geom::pattern {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

int orientation(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const double o = cross(b - a, c - a);
  return (o > 0.0) - (o < 0.0);
}

// c lies within the bounding box of a–b (for c collinear with them: on the side).
bool withinBox(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return std::min(a.x(), b.x()) <= c.x() && c.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= c.y() &&
         c.y() <= std::max(a.y(), b.y());
}

// Where the closed sides a–b and c–d meet, if they do.
std::optional<Eigen::Vector2d> meet(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                                    const Eigen::Vector2d& d) {
  const int o1 = orientation(a, b, c);
  const int o2 = orientation(a, b, d);
  const int o3 = orientation(c, d, a);
  const int o4 = orientation(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) {
    const double t = cross(c - a, d - c) / cross(b - a, d - c);
    return a + t * (b - a);
  }
  if (o1 == 0 && withinBox(a, b, c)) return c;
  if (o2 == 0 && withinBox(a, b, d)) return d;
  if (o3 == 0 && withinBox(c, d, a)) return a;
  if (o4 == 0 && withinBox(c, d, b)) return b;
  return std::nullopt;
}

}  // namespace

double polygonArea(std::span<const Eigen::Vector2d> polygon) {
  double twice = 0.0;
  for (size_t i = 0; i < polygon.size(); ++i) twice += cross(polygon[i], polygon[(i + 1) % polygon.size()]);
  return 0.5 * twice;
}

std::optional<SelfCrossing> findSelfCrossing(std::span<const Eigen::Vector2d> polygon) {
  // The points kept: none equal to the one before it (nor the last to the first).
  std::vector<size_t> kept;
  for (size_t i = 0; i < polygon.size(); ++i) {
    if (kept.empty() || polygon[i] != polygon[kept.back()]) kept.push_back(i);
  }
  while (kept.size() > 1 && polygon[kept.back()] == polygon[kept.front()]) kept.pop_back();
  const size_t n = kept.size();
  if (n < 3) return std::nullopt;
  auto from = [&](size_t side) -> const Eigen::Vector2d& { return polygon[kept[side]]; };
  auto to = [&](size_t side) -> const Eigen::Vector2d& { return polygon[kept[(side + 1) % n]]; };
  auto found = [&](size_t s, size_t t, const Eigen::Vector2d& p) {
    return SelfCrossing{std::min(kept[s], kept[t]), std::max(kept[s], kept[t]), p};
  };

  // Neighbours share a point; they meet elsewhere only by folding back over each other.
  for (size_t s = 0; s < n; ++s) {
    const size_t t = (s + 1) % n;
    const Eigen::Vector2d u = to(s) - from(s);
    const Eigen::Vector2d v = to(t) - from(t);
    if (cross(u, v) == 0.0 && u.dot(v) < 0.0) return found(s, t, to(s));
  }

  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), size_t{0});
  auto minX = [&](size_t s) { return std::min(from(s).x(), to(s).x()); };
  auto maxX = [&](size_t s) { return std::max(from(s).x(), to(s).x()); };
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return minX(a) < minX(b); });
  for (size_t i = 0; i < n; ++i) {
    const size_t s = order[i];
    const double right = maxX(s);
    const double bottom = std::min(from(s).y(), to(s).y());
    const double top = std::max(from(s).y(), to(s).y());
    for (size_t j = i + 1; j < n && minX(order[j]) <= right; ++j) {
      const size_t t = order[j];
      if ((s + 1) % n == t || (t + 1) % n == s) continue;
      if (std::max(from(t).y(), to(t).y()) < bottom || std::min(from(t).y(), to(t).y()) > top) continue;
      if (const auto p = meet(from(s), to(s), from(t), to(t))) return found(s, t, *p);
    }
  }
  return std::nullopt;
}

}  // namespace sartor::geom::pattern
