#include "back_midline.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace sartor::geom {
namespace {

constexpr double kUnknown = 1e300;
constexpr double kHalfWidth = 30.0;  // mm either side of the midline
constexpr double kDepth = 20.0;      // mm in front of the cut's back
constexpr double kWindow = 15.0;     // mm either side in height
constexpr double kMaxWindow = 40.0;
constexpr int kEnoughVertices = 40;
constexpr int kEachSide = 5;
constexpr int kMostVertices = 160;
constexpr double kMaxOff = 3.0;  // mm

// The most rearward crossing of the section at each whole millimetre from `lo`, in one pass
// over its segments.
std::vector<double> cutBack(const Section& sagittal, double lo, int n) {
  std::vector<double> back(static_cast<size_t>(n), kUnknown);
  for (const SectionContour& c : sagittal.contours) {
    const size_t m = c.points.size();
    for (size_t i = 0; i + (c.isLoop() ? 0 : 1) < m; ++i) {
      const Eigen::Vector3d& a = c.points[i];
      const Eigen::Vector3d& b = c.points[(i + 1) % m];
      if (a.y() == b.y()) continue;
      const int k0 = std::max(0, static_cast<int>(std::ceil(std::min(a.y(), b.y()) - lo)));
      const int k1 = std::min(n - 1, static_cast<int>(std::floor(std::max(a.y(), b.y()) - lo)));
      for (int k = k0; k <= k1; ++k) {
        const double y = lo + k;
        auto& z = back[static_cast<size_t>(k)];
        z = std::min(z, a.z() + (y - a.y()) / (b.y() - a.y()) * (b.z() - a.z()));
      }
    }
  }
  return back;
}

}  // namespace

double BackMidline::at(double y) const {
  const double s = y - from;
  if (!(s >= 0.0) || z.empty()) return kUnknown;
  const auto i = static_cast<size_t>(s);
  if (i + 1 >= z.size()) return i + 1 == z.size() && s == static_cast<double>(i) ? z[i] : kUnknown;
  if (z[i] >= kUnknown || z[i + 1] >= kUnknown) return kUnknown;
  const double f = s - static_cast<double>(i);
  return (1.0 - f) * z[i] + f * z[i + 1];
}

BackMidline backMidline(const TriangleMesh& mesh, const Section& sagittal, double from, double to) {
  BackMidline out{from, {}};
  if (!(to > from)) return out;
  const double lo = from - kMaxWindow;
  const int n = static_cast<int>(std::ceil(to + kMaxWindow - lo)) + 1;
  const std::vector<double> back = cutBack(sagittal, lo, n);

  // The back's vertices near the midline, (y, x, z), by height.
  std::vector<Eigen::Vector3d> near;
  for (Eigen::Index v = 0; v < mesh.nVertices(); ++v) {
    const double x = mesh.vertices(v, 0), y = mesh.vertices(v, 1), z = mesh.vertices(v, 2);
    if (std::abs(x) >= kHalfWidth || !(y >= lo) || !(y <= lo + n - 1)) continue;
    const double b = back[static_cast<size_t>(std::lround(y - lo))];
    if (b < kUnknown && z < b + kDepth) near.emplace_back(y, x, z);
  }
  std::sort(near.begin(), near.end(), [](const auto& p, const auto& q) { return p.x() < q.x(); });
  const auto byHeight = [](const Eigen::Vector3d& p, double y) { return p.x() < y; };

  for (double y = from; y <= to + 1e-9; y += 1.0) {
    const double cut = back[static_cast<size_t>(std::lround(y - lo))];
    double h = kWindow;
    auto first = std::lower_bound(near.begin(), near.end(), y - h, byHeight);
    auto last = std::lower_bound(near.begin(), near.end(), y + h, byHeight);
    while (last - first < kEnoughVertices && h < kMaxWindow) {
      h = std::min(kMaxWindow, h + 5.0);
      first = std::lower_bound(near.begin(), near.end(), y - h, byHeight);
      last = std::lower_bound(near.begin(), near.end(), y + h, byHeight);
    }
    // Vertices on both sides of the height, or the cut's own back (a fit that leans on one
    // side only extrapolates).
    const auto middle = std::lower_bound(first, last, y, byHeight);
    if (middle - first < kEachSide || last - middle < kEachSide) {
      out.z.push_back(cut);
      continue;
    }
    // On a dense mesh every k-th vertex by height, at most about kMostVertices of them: the
    // fit needs no more, and the cost stays that of a coarse mesh's.
    const auto stride = std::max<std::ptrdiff_t>(1, (last - first) / kMostVertices);
    Eigen::Matrix4d normal = Eigen::Matrix4d::Zero();
    Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
    for (auto p = first; p < last; p += std::min(stride, last - p)) {
      const double t = p->x() - y, u = 1.0 - (t / h) * (t / h), w = u * u;
      const Eigen::Vector4d row(1.0, t, t * t, p->y() * p->y());
      normal += w * row * row.transpose(), rhs += w * p->z() * row;
    }
    const Eigen::Vector4d c = normal.ldlt().solve(rhs);
    // A fit far off the cut stands on too few vertices (rows of a coarse mesh round the
    // head): noise moves the cut by 1-3 mm, not more.
    out.z.push_back(std::isfinite(c(0)) && std::abs(c(0) - cut) <= kMaxOff ? c(0) : cut);
  }
  return out;
}

}  // namespace sartor::geom
