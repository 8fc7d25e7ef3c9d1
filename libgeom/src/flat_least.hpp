#pragma once
// Private to libgeom's body measurement: the least of a flat profile, such as the trunk's
// girth round the natural waist.

#include <cstddef>
#include <functional>
#include <vector>

namespace sartor::geom {

/// The height of the least value of a profile sampled at `ys` (ascending), whose value at
/// sample i is `value(i)` (called once per sample, and only for samples near the least one):
/// the fixed point, started at y0, of the vertex of a parabola fitted with tricube weights
/// (1 − |u/h|³)³, u = y − centre, over ±`bandwidth` (h) round its own centre. Near a flat
/// minimum a few millimetres of noise that vary slowly along the profile (a scan's rows of
/// noisy vertices) move the least sample far; the weighted parabola spreads over enough rows
/// to average them, and its smooth weights keep it from jumping as samples enter the window.
/// y0 where the profile does not reach bandwidth / 2 on both sides or has no upward curve.
[[nodiscard]] double leastOfFlatProfile(const std::vector<double>& ys, const std::function<double(size_t)>& value, double y0, double bandwidth);

}  // namespace sartor::geom
