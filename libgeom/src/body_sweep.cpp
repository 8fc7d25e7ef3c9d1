#include "body_sweep.hpp"

#include <algorithm>
#include <cmath>

namespace sartor::geom {
namespace {

// Loops smaller than this are debris, fingers or hair, not a body part (mm²).
constexpr double kMinPartArea = 300.0;

std::vector<double> levelsEvery(double spacing, double stature) {
  std::vector<double> ys;
  for (double y = spacing; y < stature; y += spacing) ys.push_back(y);
  return ys;
}

}  // namespace

StraightLine fitStraightLine(const std::vector<std::pair<double, double>>& samples) {
  double sy = 0, sv = 0, syy = 0, syv = 0;
  for (const auto& [y, v] : samples) sy += y, sv += v, syy += y * y, syv += y * v;
  const double n = static_cast<double>(samples.size());
  StraightLine line;
  line.slope = (n * syv - sy * sv) / (n * syy - sy * sy);
  line.intercept = (sv - line.slope * sy) / n;
  double residual = 0.0, total = 0.0;
  for (const auto& [y, v] : samples) residual += std::pow(v - line.at(y), 2), total += std::pow(v - sv / n, 2);
  line.unexplained = total > 0.0 ? residual / total : 1.0;
  return line;
}

double leastOfParabola(const std::vector<std::pair<double, double>>& samples, double y0, double window) {
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  double lo = y0, hi = y0;
  for (const auto& [y, v] : samples) {
    if (std::abs(y - y0) > window) continue;
    const Eigen::Vector3d row(1.0, y - y0, (y - y0) * (y - y0));
    normal += row * row.transpose(), rhs += row * v;
    lo = std::min(lo, y), hi = std::max(hi, y);
  }
  if (hi - lo < 2.0 * window * 0.75) return y0;  // at the end of the range: no window to fit
  const Eigen::Vector3d c = normal.ldlt().solve(rhs);
  if (!(c(2) > 0.0)) return y0;
  return std::clamp(y0 - c(1) / (2.0 * c(2)), lo, hi);
}

BodySweep::BodySweep(const TriangleMesh& mesh, double stature, double spacing) : BodySweep(mesh, stature, levelsEvery(spacing, stature)) {}

// The sweep's sections are cut on a thread of their own while the slicer's grid is built on
// this one.
BodySweep::BodySweep(const TriangleMesh& mesh, double stature, std::vector<double> ys)
    : BodySweep(mesh, stature, ys, std::async(std::launch::async, [&mesh, ys] { return sectionsAtLevels(mesh, Eigen::Vector3d::UnitY(), ys); })) {}

BodySweep::BodySweep(const TriangleMesh& mesh, double stature, std::vector<double> ys, std::future<std::vector<Section>> sections)
    : mesh_(mesh), slicer_(mesh), stature_(stature) {
  std::vector<Section> cut = sections.get();
  levels_.reserve(ys.size());
  for (size_t k = 0; k < ys.size(); ++k) levels_.push_back(makeLevel(ys[k], std::move(cut[k])));
}

Level BodySweep::levelAt(double y) const { return makeLevel(y, slicer_.section(Plane::horizontal(y))); }

Level BodySweep::makeLevel(double y, Section section) const {
  Level level{y, std::move(section), {}};
  for (size_t i = 0; i < level.section.contours.size(); ++i) {
    const SectionContour& c = level.section.contours[i];
    if (!c.isLoop()) continue;
    LoopInfo info;
    info.contour = i;
    info.bridged = c.kind == ContourKind::Bridged;
    info.points = contourInPlane(c, level.section.plane);
    info.area = contourArea(c, level.section.plane);
    if (info.area < kMinPartArea) continue;
    const Eigen::Vector3d centroid = contourCentroid(c, level.section.plane);
    info.centroid = {centroid.x(), centroid.z()};
    info.min = info.max = info.points.front();
    for (const auto& p : info.points) info.min = info.min.cwiseMin(p), info.max = info.max.cwiseMax(p);
    level.loops.push_back(std::move(info));
  }
  return level;
}

std::optional<size_t> BodySweep::trunk(const Level& level) const {
  std::optional<size_t> best;
  for (size_t i = 0; i < level.loops.size(); ++i) {
    if (level.loops[i].spansMidline() && (!best || level.loops[i].area > level.loops[*best].area)) best = i;
  }
  return best;
}

std::optional<size_t> BodySweep::leg(const Level& level, int side) const {
  // The largest loop on that side that does not span the midline and lies within the hips'
  // reach (hands hang further out).
  std::optional<size_t> best;
  for (size_t i = 0; i < level.loops.size(); ++i) {
    const LoopInfo& l = level.loops[i];
    if (l.spansMidline() || l.centroid.x() * side <= 0.0 || std::abs(l.centroid.x()) > 0.13 * stature_) continue;
    if (!best || l.area > level.loops[*best].area) best = i;
  }
  return best;
}

std::optional<size_t> BodySweep::arm(const Level& level, int side) const {
  const auto t = trunk(level);
  std::optional<size_t> best;
  for (size_t i = 0; i < level.loops.size(); ++i) {
    const LoopInfo& l = level.loops[i];
    if (t && i == *t) continue;
    if (l.spansMidline() || l.centroid.x() * side <= 0.0) continue;
    if (t && (side > 0 ? l.min.x() < level.loops[*t].max.x() : l.max.x() > level.loops[*t].min.x())) continue;
    if (!best || l.area > level.loops[*best].area) best = i;
  }
  return best;
}

}  // namespace sartor::geom
