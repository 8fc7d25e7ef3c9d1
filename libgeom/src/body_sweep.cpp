#include "body_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace sartor::geom {
namespace {

// Loops smaller than this are debris, fingers or hair, not a body part (mm²).
constexpr double kMinPartArea = 300.0;

// The share of the sweep's levels, the upper ones, cut on the second thread: the first also
// builds the slicer's grid, which takes about as long as cutting a third to a half of the
// levels. Timed on the 981k-triangle mannequin, the two threads then end within about 10 ms
// of each other.
constexpr double kUpperShare = 0.7;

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

// The sweep is cut on two threads: the upper levels on a thread of their own, while this
// one builds the slicer's grid and then cuts the lower levels.
BodySweep::BodySweep(const TriangleMesh& mesh, double stature, std::vector<double> ys)
    : BodySweep(mesh, stature, ys, std::async(std::launch::async, [&mesh, upper = std::vector<double>(ys.begin() + static_cast<std::ptrdiff_t>(lowerLevels(ys.size())), ys.end())] {
                  return levelsAt(mesh, upper);
                })) {}

BodySweep::BodySweep(const TriangleMesh& mesh, double stature, std::vector<double> ys, std::future<std::vector<Level>> upper)
    : mesh_(mesh), slicer_(mesh), stature_(stature) {
  ys.resize(lowerLevels(ys.size()));
  levels_ = levelsAt(mesh, ys);
  std::vector<Level> above = upper.get();
  levels_.insert(levels_.end(), std::make_move_iterator(above.begin()), std::make_move_iterator(above.end()));
}

size_t BodySweep::lowerLevels(size_t nLevels) { return nLevels - static_cast<size_t>(kUpperShare * static_cast<double>(nLevels)); }

std::vector<Level> BodySweep::levelsAt(const TriangleMesh& mesh, const std::vector<double>& ys) {
  std::vector<Section> cut = sectionsAtLevels(mesh, Eigen::Vector3d::UnitY(), ys);
  std::vector<Level> levels;
  levels.reserve(ys.size());
  for (size_t k = 0; k < ys.size(); ++k) levels.push_back(makeLevel(ys[k], std::move(cut[k])));
  return levels;
}

Level BodySweep::levelAt(double y) const { return makeLevel(y, slicer_.section(Plane::horizontal(y))); }

Level BodySweep::makeLevel(double y, Section section) {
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
