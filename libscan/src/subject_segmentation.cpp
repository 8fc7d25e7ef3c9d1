#include "sartor/scan/subject_segmentation.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <string>

#include "sartor/geom/error.hpp"

namespace sartor::scan {

SubjectSegmentation segmentSubject(const OrganisedCloud& cloud, std::span<const std::uint8_t> keep, const SubjectOptions& options) {
  const std::size_t n = cloud.points.size();
  if (!keep.empty() && keep.size() != n) {
    throw InvalidInput("subject segmentation: the mask has " + std::to_string(keep.size()) + " entries, the cloud " + std::to_string(n) + " points");
  }
  if (!(options.maxDepthChange >= 0.0)) throw InvalidInput("subject segmentation: maxDepthChange must be ≥ 0");
  if (!(options.joinWithin >= 0.0)) throw InvalidInput("subject segmentation: joinWithin must be ≥ 0");
  const auto usable = [&](std::size_t i) { return cloud.valid(i) && (keep.empty() || keep[i] != 0); };
  const float k = static_cast<float>(options.maxDepthChange / 2.0);
  const auto connected = [&](std::size_t a, std::size_t b) {
    const float za = cloud.points[a].z(), zb = cloud.points[b].z();
    return std::abs(za - zb) <= k * (za + zb);
  };
  // Components by a flood fill from each unlabelled usable point.
  constexpr std::int32_t kNone = -1;
  std::vector<std::int32_t> label(n, kNone);
  std::vector<std::size_t> stack;
  struct Component {
    std::size_t size = 0;
    double centreDistance = std::numeric_limits<double>::infinity();
    Eigen::AlignedBox3f box;
  };
  std::vector<Component> components;
  const int w = cloud.width, h = cloud.height;
  const double cu = (w - 1) / 2.0, cv = (h - 1) / 2.0;
  for (std::size_t seed = 0; seed < n; ++seed) {
    if (label[seed] != kNone || !usable(seed)) continue;
    const auto id = static_cast<std::int32_t>(components.size());
    Component c;
    label[seed] = id;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      ++c.size;
      c.box.extend(cloud.points[i]);
      const int u = static_cast<int>(i % static_cast<std::size_t>(w)), v = static_cast<int>(i / static_cast<std::size_t>(w));
      c.centreDistance = std::min(c.centreDistance, std::hypot(u - cu, v - cv));
      const auto visit = [&](std::size_t j) {
        if (label[j] == kNone && usable(j) && connected(i, j)) {
          label[j] = id;
          stack.push_back(j);
        }
      };
      if (u > 0) visit(i - 1);
      if (u + 1 < w) visit(i + 1);
      if (v > 0) visit(i - static_cast<std::size_t>(w));
      if (v + 1 < h) visit(i + static_cast<std::size_t>(w));
    }
    components.push_back(c);
  }
  SubjectSegmentation result;
  result.mask.assign(n, 0);
  std::int32_t chosen = kNone;
  for (std::size_t id = 0; id < components.size(); ++id) {
    const Component& c = components[id];
    if (c.size < options.minPoints) continue;
    ++result.nComponents;
    if (chosen == kNone) {
      chosen = static_cast<std::int32_t>(id);
      continue;
    }
    const Component& best = components[static_cast<std::size_t>(chosen)];
    const bool better = options.choice == SubjectOptions::Choice::Largest
                            ? c.size > best.size
                            : (c.centreDistance < best.centreDistance || (c.centreDistance == best.centreDistance && c.size > best.size));
    if (better) chosen = static_cast<std::int32_t>(id);
  }
  if (chosen == kNone) return result;
  // The chosen component and those whose boxes come within joinWithin of its box.
  std::vector<std::uint8_t> member(components.size(), 0);
  const Eigen::AlignedBox3f& core = components[static_cast<std::size_t>(chosen)].box;
  for (std::size_t id = 0; id < components.size(); ++id) {
    const Eigen::AlignedBox3f& b = components[id].box;
    const Eigen::Vector3f gap = (b.min() - core.max()).cwiseMax(core.min() - b.max()).cwiseMax(0.0f);
    member[id] = static_cast<std::int32_t>(id) == chosen ||
                 (options.joinWithin > 0.0 && components[id].size >= options.minPoints && gap.norm() <= options.joinWithin);
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (label[i] != kNone && member[static_cast<std::size_t>(label[i])]) {
      result.mask[i] = 1;
      ++result.nPoints;
    }
  }
  return result;
}

}  // namespace sartor::scan
