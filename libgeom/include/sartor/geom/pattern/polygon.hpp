#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <span>

namespace sartor::geom::pattern {

/// The signed area of a closed polygon (mm²; the last point joins the first): positive when
/// it runs counter-clockwise (x to the right, y up). Shoelace formula, O(n).
[[nodiscard]] double polygonArea(std::span<const Eigen::Vector2d> polygon);

/// Where a closed polygon crosses or touches itself: its sides `first` < `second` (side i
/// runs from point i to point i + 1, the last back to point 0) meet at `point`.
struct SelfCrossing {
  size_t first = 0;
  size_t second = 0;
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
};

/// The first place found where two sides of a closed polygon cross or touch, two
/// non-neighbouring sides or two neighbours that fold back over each other; none for a
/// simple polygon. Points repeated one after the other are one point. Sweep over the sides
/// sorted by x, O(n log n + k) for k pairs whose x ranges overlap; exact orientation signs.
[[nodiscard]] std::optional<SelfCrossing> findSelfCrossing(std::span<const Eigen::Vector2d> polygon);

}  // namespace sartor::geom::pattern
