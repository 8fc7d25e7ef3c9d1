#include "sartor/scan/organised_cloud.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <string>

#include "sartor/geom/error.hpp"

namespace sartor::scan {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

bool sameIntrinsics(const CameraIntrinsics& a, const CameraIntrinsics& b) {
  return a.width == b.width && a.height == b.height && a.fx == b.fx && a.fy == b.fy && a.cx == b.cx && a.cy == b.cy &&
         a.distortion == b.distortion;
}

void checkIntrinsics(const CameraIntrinsics& c, std::string_view what) {
  if (!(c.fx > 0.0) || !(c.fy > 0.0) || !std::isfinite(c.fx) || !std::isfinite(c.fy) || !std::isfinite(c.cx) || !std::isfinite(c.cy)) {
    throw InvalidInput(std::string(what) + ": the intrinsics need positive, finite focal lengths (fx " + std::to_string(c.fx) +
                       ", fy " + std::to_string(c.fy) + ")");
  }
}

}  // namespace

std::size_t OrganisedCloud::nValid() const {
  return static_cast<std::size_t>(std::count_if(points.begin(), points.end(), [](const Eigen::Vector3f& p) { return p.z() == p.z(); }));
}

OrganisedCloudBuilder::OrganisedCloudBuilder(CloudOptions options) : options_(options) {
  if (options_.normal.radius < 1) {
    throw InvalidInput("cloud options: the normal radius is " + std::to_string(options_.normal.radius) + " px, expected at least 1");
  }
  if (!(options_.normal.maxDepthChange >= 0.0)) {
    throw InvalidInput("cloud options: maxDepthChange is " + std::to_string(options_.normal.maxDepthChange) + ", expected ≥ 0");
  }
  if (!(options_.minDepth >= 0.0) || !(options_.maxDepth >= options_.minDepth)) {
    throw InvalidInput("cloud options: the depth range [" + std::to_string(options_.minDepth) + ", " + std::to_string(options_.maxDepth) +
                       "] mm is empty or negative");
  }
}

void OrganisedCloudBuilder::prepareRays(const CameraIntrinsics& c) {
  if (haveRays_ && sameIntrinsics(c, rayIntrinsics_)) return;
  const std::size_t n = static_cast<std::size_t>(c.width) * static_cast<std::size_t>(c.height);
  raysX_.resize(n);
  raysY_.resize(n);
  const bool distorted = std::any_of(c.distortion.begin(), c.distortion.end(), [](double k) { return k != 0.0; });
  if (!distorted) {
    for (int v = 0; v < c.height; ++v) {
      const float y = static_cast<float>((v - c.cy) / c.fy);
      for (int u = 0; u < c.width; ++u) {
        const std::size_t i = static_cast<std::size_t>(v) * c.width + u;
        raysX_[i] = static_cast<float>((u - c.cx) / c.fx);
        raysY_[i] = y;
      }
    }
  } else {
    std::vector<Eigen::Vector2d> pixels;
    pixels.reserve(n);
    for (int v = 0; v < c.height; ++v) {
      for (int u = 0; u < c.width; ++u) pixels.emplace_back(u, v);
    }
    const std::vector<Eigen::Vector2d> rays = undistortToRays(c, pixels);
    for (std::size_t i = 0; i < n; ++i) {
      raysX_[i] = static_cast<float>(rays[i].x());
      raysY_[i] = static_cast<float>(rays[i].y());
    }
  }
  rayIntrinsics_ = c;
  haveRays_ = true;
}

void OrganisedCloudBuilder::build(const DepthFrame& frame, OrganisedCloud& cloud) {
  checkFrame(frame, "depth frame");
  if (frame.depth.empty()) throw InvalidInput("depth frame: the depth image is empty");
  checkIntrinsics(frame.intrinsics, "depth frame");
  prepareRays(frame.intrinsics);
  const std::size_t n = frame.depth.nPixels();
  z_.resize(n);
  const float lo = static_cast<float>(options_.minDepth);
  const float hi = options_.maxDepth >= 65535.0 ? 65536.0f : static_cast<float>(options_.maxDepth);
  const std::uint16_t* d = frame.depth.data.data();
  for (std::size_t i = 0; i < n; ++i) {
    const float z = d[i];
    z_[i] = (z > 0.0f && z >= lo && z <= hi) ? z : 0.0f;
  }
  cloud.width = frame.depth.width;
  cloud.height = frame.depth.height;
  if (options_.colour && frame.registered && frame.hasColour()) {
    cloud.colour = frame.colour;
  } else {
    cloud.colour = {};
  }
  finish(cloud);
}

void OrganisedCloudBuilder::build(const FloatDepthImage& depth, const CameraIntrinsics& intrinsics, OrganisedCloud& cloud) {
  if (depth.empty()) throw InvalidInput("float depth image: it is empty");
  if (depth.data.size() != depth.nPixels() || depth.width != intrinsics.width || depth.height != intrinsics.height) {
    throw InvalidInput("float depth image: " + std::to_string(depth.width) + "×" + std::to_string(depth.height) + " holding " +
                       std::to_string(depth.data.size()) + " values, its intrinsics are for " + std::to_string(intrinsics.width) +
                       "×" + std::to_string(intrinsics.height));
  }
  checkIntrinsics(intrinsics, "float depth image");
  prepareRays(intrinsics);
  const std::size_t n = depth.nPixels();
  z_.resize(n);
  const float lo = static_cast<float>(options_.minDepth);
  const float hi = static_cast<float>(std::min(options_.maxDepth, 1e30));
  for (std::size_t i = 0; i < n; ++i) {
    const float z = depth.data[i];
    z_[i] = (z > 0.0f && z >= lo && z <= hi) ? z : 0.0f;  // NaN fails every comparison
  }
  cloud.width = depth.width;
  cloud.height = depth.height;
  cloud.colour = {};
  finish(cloud);
}

void OrganisedCloudBuilder::finish(OrganisedCloud& cloud) {
  const std::size_t n = z_.size();
  cloud.points.resize(n);
  x_.resize(n);
  y_.resize(n);
  const float* z = z_.data();
  const float* rx = raysX_.data();
  const float* ry = raysY_.data();
  for (std::size_t i = 0; i < n; ++i) {
    x_[i] = z[i] * rx[i];
    y_[i] = z[i] * ry[i];
  }
  Eigen::Vector3f* p = cloud.points.data();
  for (std::size_t i = 0; i < n; ++i) {
    p[i] = z[i] > 0.0f ? Eigen::Vector3f(x_[i], y_[i], z[i]) : Eigen::Vector3f(kNaN, kNaN, kNaN);
  }
  if (options_.normals) {
    estimateNormals(cloud);
  } else {
    cloud.normals.clear();
  }
}

// A gap between two neighbouring pixels breaks the surface when either has no return or their
// depths differ by more than maxDepthChange times their mean. The horizontal pairs of a row (the
// r points right of a column against the r left of it) are made once per row and kept in a ring
// of 2r+1 rows whose column sums follow the rows (the row leaving subtracted, the row entering
// added); the vertical pairs of a row (the r points below against the r above, from per-column
// sums that slide down with the row) are summed over the columns u−r … u+r by a running sum.
// Sliding sums are in double, so nothing drifts over a frame.
void OrganisedCloudBuilder::estimateNormals(OrganisedCloud& cloud) {
  const int width = cloud.width, height = cloud.height, r = options_.normal.radius;
  const std::size_t n = z_.size();
  const std::size_t w = static_cast<std::size_t>(width);
  cloud.normals.resize(n);
  const float* x = x_.data();
  const float* y = y_.data();
  const float* z = z_.data();
  const float k = static_cast<float>(options_.normal.maxDepthChange / 2.0);
  // Broken gaps: gh_[i] between pixel i and its right neighbour, gv_[i] between i and the one below.
  gh_.resize(n);
  gv_.resize(n);
  const auto broken = [k](float a, float b) { return (a > 0.0f && b > 0.0f && std::abs(a - b) <= k * (a + b)) ? 0.0f : 1.0f; };
  for (int v = 0; v < height; ++v) {
    const std::size_t base = static_cast<std::size_t>(v) * w;
    for (std::size_t u = 0; u + 1 < w; ++u) gh_[base + u] = broken(z[base + u], z[base + u + 1]);
    gh_[base + w - 1] = 1.0f;
    if (v + 1 < height) {
      for (std::size_t u = 0; u < w; ++u) gv_[base + u] = broken(z[base + u], z[base + w + u]);
    } else {
      std::fill(gv_.begin() + static_cast<std::ptrdiff_t>(base), gv_.begin() + static_cast<std::ptrdiff_t>(base + w), 1.0f);
    }
  }
  const float* gh = gh_.data();
  const float* gv = gv_.data();
  const int ringRows = 2 * r + 1;
  const float minPairs = static_cast<float>(r + 1);
  ring_.assign(static_cast<std::size_t>(ringRows) * w, PairSums{});
  columns_.assign(w, PairSums{});
  rowPairs_.resize(w);
  above_.resize(4 * w);
  below_.resize(4 * w);

  // A pair from its two half-window sums a (first) and b and the number of broken gaps it spans.
  const auto pairOf = [](double ax, double ay, double az, double bx, double by, double bz, double breaks) {
    if (breaks != 0.0) return PairSums{};
    return PairSums{static_cast<float>(bx - ax), static_cast<float>(by - ay), static_cast<float>(bz - az), 1.0f};
  };
  const auto horizontalRow = [&](int row, PairSums* out) {
    std::fill(out, out + w, PairSums{});
    if (row < 0 || row >= height || width < 2 * r + 1) return;
    const std::size_t base = static_cast<std::size_t>(row) * w;
    double lx = 0, ly = 0, lz = 0, rx = 0, ry = 0, rz = 0, g = 0;
    for (int j = 0; j < r; ++j) {  // at u = r: left columns 0 … r−1, right r+1 … 2r, gaps 0 … 2r−1
      const std::size_t a = base + static_cast<std::size_t>(j), b = base + static_cast<std::size_t>(r + 1 + j);
      lx += x[a], ly += y[a], lz += z[a];
      rx += x[b], ry += y[b], rz += z[b];
      g += gh[a] + gh[a + static_cast<std::size_t>(r)];
    }
    for (int u = r;; ++u) {
      out[u] = pairOf(lx, ly, lz, rx, ry, rz, g);
      if (u + r + 1 >= width) break;
      const std::size_t c = base + static_cast<std::size_t>(u), ur = static_cast<std::size_t>(r);
      lx += x[c] - x[c - ur], ly += y[c] - y[c - ur], lz += z[c] - z[c - ur];
      rx += x[c + ur + 1] - x[c + 1], ry += y[c + ur + 1] - y[c + 1], rz += z[c + ur + 1] - z[c + 1];
      g += gh[c + ur] - gh[c - ur];
    }
  };
  const auto enter = [&](int row) {
    PairSums* slot = ring_.data() + static_cast<std::size_t>(((row % ringRows) + ringRows) % ringRows) * w;
    for (std::size_t u = 0; u < w; ++u) columns_[u].subtract(slot[u]);
    horizontalRow(row, slot);
    for (std::size_t u = 0; u < w; ++u) columns_[u].add(slot[u]);
  };
  for (int row = 0; row < r; ++row) enter(row);

  bool columnSumsReady = false;
  Eigen::Vector3f* normals = cloud.normals.data();
  const Eigen::Vector3f nan(kNaN, kNaN, kNaN);
  for (int v = 0; v < height; ++v) {
    enter(v + r);
    const PairSums* centreRow = ring_.data() + static_cast<std::size_t>(v % ringRows) * w;
    // The vertical pairs of this row; above_ and below_ hold per column the sums of x, y, z
    // over the r rows above and below, and (in above_) the broken gaps from row v−r to v+r.
    std::fill(rowPairs_.begin(), rowPairs_.end(), PairSums{});
    if (v - r >= 0 && v + r < height) {
      if (!columnSumsReady) {
        std::fill(above_.begin(), above_.end(), 0.0);
        std::fill(below_.begin(), below_.end(), 0.0);
        for (int j = 1; j <= r; ++j) {
          const std::size_t a = static_cast<std::size_t>(v - j) * w, b = static_cast<std::size_t>(v + j) * w;
          const std::size_t ga = a, gb = static_cast<std::size_t>(v + j - 1) * w;  // gaps v−j→v−j+1 and v+j−1→v+j
          for (std::size_t u = 0; u < w; ++u) {
            above_[4 * u] += x[a + u], above_[4 * u + 1] += y[a + u], above_[4 * u + 2] += z[a + u];
            above_[4 * u + 3] += gv[ga + u] + gv[gb + u];
            below_[4 * u] += x[b + u], below_[4 * u + 1] += y[b + u], below_[4 * u + 2] += z[b + u];
          }
        }
        columnSumsReady = true;
      } else {
        const std::size_t ur = static_cast<std::size_t>(r), row = static_cast<std::size_t>(v) * w;
        const std::size_t enterAbove = row - w, leaveAbove = row - (ur + 1) * w;
        const std::size_t leaveBelow = row, enterBelow = row + ur * w;
        const std::size_t gapEnter = row + (ur - 1) * w, gapLeave = row - (ur + 1) * w;  // v+r−1→v+r in, v−r−1→v−r out
        for (std::size_t u = 0; u < w; ++u) {
          above_[4 * u] += x[enterAbove + u] - x[leaveAbove + u], above_[4 * u + 1] += y[enterAbove + u] - y[leaveAbove + u];
          above_[4 * u + 2] += z[enterAbove + u] - z[leaveAbove + u], above_[4 * u + 3] += gv[gapEnter + u] - gv[gapLeave + u];
          below_[4 * u] += x[enterBelow + u] - x[leaveBelow + u], below_[4 * u + 1] += y[enterBelow + u] - y[leaveBelow + u];
          below_[4 * u + 2] += z[enterBelow + u] - z[leaveBelow + u];
        }
      }
      for (std::size_t u = 0; u < w; ++u) {
        const double* a = above_.data() + 4 * u;
        const double* b = below_.data() + 4 * u;
        rowPairs_[u] = pairOf(a[0], a[1], a[2], b[0], b[1], b[2], a[3]);
      }
    }
    PairSums vertical;
    for (int u = 0; u < std::min(r, width); ++u) vertical.add(rowPairs_[static_cast<std::size_t>(u)]);
    const std::size_t base = static_cast<std::size_t>(v) * w;
    for (int u = 0; u < width; ++u) {
      if (u + r < width) vertical.add(rowPairs_[static_cast<std::size_t>(u + r)]);
      if (u - r - 1 >= 0) vertical.subtract(rowPairs_[static_cast<std::size_t>(u - r - 1)]);
      const std::size_t i = base + static_cast<std::size_t>(u);
      const PairSums& h = columns_[static_cast<std::size_t>(u)];
      normals[i] = nan;
      // The cross through the pixel unbroken, enough pairs each way.
      if (centreRow[u].n == 0.0f || rowPairs_[static_cast<std::size_t>(u)].n == 0.0f || h.n < minPairs || vertical.n < minPairs) continue;
      // tv × th: towards −Z for a frontal surface, i.e. towards the sensor.
      const float cx = vertical.dy * h.dz - vertical.dz * h.dy;
      const float cy = vertical.dz * h.dx - vertical.dx * h.dz;
      const float cz = vertical.dx * h.dy - vertical.dy * h.dx;
      const float length2 = cx * cx + cy * cy + cz * cz;
      if (!(length2 > 0.0f)) continue;
      float scale = 1.0f / std::sqrt(length2);
      if (cx * x[i] + cy * y[i] + cz * z[i] > 0.0f) scale = -scale;
      normals[i] = Eigen::Vector3f(cx * scale, cy * scale, cz * scale);
    }
  }
}

OrganisedCloud organisedCloud(const DepthFrame& frame, const CloudOptions& options) {
  OrganisedCloudBuilder builder(options);
  OrganisedCloud cloud;
  builder.build(frame, cloud);
  return cloud;
}

}  // namespace sartor::scan
