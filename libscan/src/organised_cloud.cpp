#include "sartor/scan/organised_cloud.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <bit>
#include <cmath>
#include <string>
#include <utility>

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

// The row loops below are small functions of __restrict rows, with selects between constants
// and `&` rather than `&&`, so that GCC vectorises them (it if-converts neither a select of a
// load nor a short-circuit, and assumes rows of one buffer may overlap). With GCC on x86-64
// each is also compiled for AVX2 and the processor's best is chosen when the library loads
// (function multiversioning): AVX2 without FMA rounds every operation as SSE2 does, so the
// cloud is the same on every x86-64 processor.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define SARTOR_ROW_LOOP __attribute__((target_clones("avx2", "default")))
#else
#define SARTOR_ROW_LOOP
#endif

/// The first column of a row of depths with a return, or n. A depth without one is +0 (all bits
/// clear): 16 at a time are tested by the OR of their bits, which vectorises where a search
/// pixel by pixel cannot (most of a frame's rows are mostly empty).
int firstReturn(const float* z, int n) {
  int a = 0;
  for (; a + 16 <= n; a += 16) {
    std::uint32_t any = 0;
    for (int k = 0; k < 16; ++k) any |= std::bit_cast<std::uint32_t>(z[a + k]);
    if (any != 0) break;
  }
  while (a < n && z[a] == 0.0f) ++a;
  return a;
}

/// The last column of a row of depths with a return at or after `from`, or from − 1.
int lastReturn(const float* z, int n, int from) {
  int b = n;  // columns [b, n) have none
  for (; b - 16 >= from; b -= 16) {
    std::uint32_t any = 0;
    for (int k = 1; k <= 16; ++k) any |= std::bit_cast<std::uint32_t>(z[b - k]);
    if (any != 0) break;
  }
  --b;
  while (b >= from && z[b] == 0.0f) --b;
  return b;
}

/// out[j] = Σ in[j … j+r−1] for j in [j0, j1).
SARTOR_ROW_LOOP void runSums(const float* __restrict in, float* __restrict out, std::size_t j0, std::size_t j1, std::size_t ur) {
  for (std::size_t j = j0; j < j1; ++j) out[j] = in[j];
  for (std::size_t t = 1; t < ur; ++t) {
    for (std::size_t j = j0; j < j1; ++j) out[j] += in[j + t];
  }
}

/// sum[u] += entering[u] − leaving[u] for u in [u0, u1): a sum of rows sliding down by one.
SARTOR_ROW_LOOP void slide(float* __restrict sum, const float* __restrict entering, const float* __restrict leaving, std::size_t u0,
                           std::size_t u1) {
  for (std::size_t u = u0; u < u1; ++u) sum[u] += entering[u] - leaving[u];
}

/// sum[u] += entering[u] − leaving[u] for bytes: the broken gaps of the column sums.
SARTOR_ROW_LOOP void slideGaps(float* __restrict sum, const std::uint8_t* __restrict entering, const std::uint8_t* __restrict leaving, std::size_t u0,
                               std::size_t u1) {
  for (std::size_t u = u0; u < u1; ++u) sum[u] += static_cast<float>(entering[u] - leaving[u]);
}

/// A ring slot leaving the column sums (subtracted, then cleared) for u in [u0, u1).
SARTOR_ROW_LOOP void leaveColumns(float* __restrict columns, float* __restrict slot, std::size_t u0, std::size_t u1) {
  for (std::size_t u = u0; u < u1; ++u) {
    columns[u] -= slot[u];
    slot[u] = 0.0f;
  }
}

/// A ring slot entering the column sums for u in [u0, u1).
SARTOR_ROW_LOOP void enterColumns(float* __restrict columns, const float* __restrict slot, std::size_t u0, std::size_t u1) {
  for (std::size_t u = u0; u < u1; ++u) columns[u] += slot[u];
}

/// The vertical pairs of a row for u in [u0, u1): the sums below minus the sums above (x, y, z
/// rows of w), counted where no gap among them is broken (`above` + 3w: their broken gaps).
SARTOR_ROW_LOOP void verticalPairs(const float* __restrict above, const float* __restrict below, float* __restrict pairs, std::size_t w,
                                   std::size_t u0, std::size_t u1) {
  for (std::size_t u = u0; u < u1; ++u) {
    const float ok = above[3 * w + u] == 0.0f ? 1.0f : 0.0f;
    pairs[u] = ok * (below[u] - above[u]);
    pairs[w + u] = ok * (below[w + u] - above[w + u]);
    pairs[2 * w + u] = ok * (below[2 * w + u] - above[2 * w + u]);
    pairs[3 * w + u] = ok;
  }
}

/// A row's x = z·(x/z) and y = z·(y/z) (0 where z is 0): `rayY` per column with step 1, or one
/// value for the row with step 0.
SARTOR_ROW_LOOP void pointsXY(const float* __restrict z, const float* __restrict rayX, const float* __restrict rayY, std::size_t rayYStep,
                              float* __restrict x, float* __restrict y, std::size_t w) {
  if (rayYStep == 0) {
    const float ry = rayY[0];
    for (std::size_t u = 0; u < w; ++u) x[u] = z[u] * rayX[u], y[u] = z[u] * ry;
  } else {
    for (std::size_t u = 0; u < w; ++u) x[u] = z[u] * rayX[u], y[u] = z[u] * rayY[u];
  }
}

/// out[u] = 1 where the gap between depths a[u] and b[u] breaks the surface (either has no
/// return, or |a − b| > k (a + b)), else 0; for u in [u0, u1).
SARTOR_ROW_LOOP void brokenGaps(const float* __restrict a, const float* __restrict b, std::uint8_t* __restrict out, float k, std::size_t u0,
                                std::size_t u1) {
  for (std::size_t u = u0; u < u1; ++u) {
    const float p = a[u], q = b[u];
    out[u] = ((p > 0.0f) & (q > 0.0f) & (std::abs(p - q) <= k * (p + q))) ? 0 : 1;
  }
}

/// out[j] = 1 where any of the gaps j … j+r−1 of a row is broken (bytes: 16 a vector), for j in
/// [j0, j1).
SARTOR_ROW_LOOP void brokenRuns(const std::uint8_t* __restrict gaps, std::uint8_t* __restrict out, std::size_t j0, std::size_t j1,
                                std::size_t ur) {
  for (std::size_t j = j0; j < j1; ++j) out[j] = gaps[j];
  for (std::size_t t = 1; t < ur; ++t) {
    for (std::size_t j = j0; j < j1; ++j) out[j] |= gaps[j + t];
  }
}

/// The horizontal pairs of a row at u in [u0, u1) from its r-sums (`sums`: x, y, z, rows of w;
/// sums[j] over j … j+r−1) and broken runs (brokenRuns) into `out` (dx, dy, dz, counted).
SARTOR_ROW_LOOP void horizontalPairs(const float* __restrict sums, const std::uint8_t* __restrict broken, float* __restrict out, std::size_t w,
                                     std::size_t u0, std::size_t u1, std::size_t ur) {
  for (std::size_t u = u0; u < u1; ++u) {
    const float ok = (broken[u - ur] | broken[u]) == 0 ? 1.0f : 0.0f;  // gaps u−r … u+r−1
    out[u] = ok * (sums[u + 1] - sums[u - ur]);
    out[w + u] = ok * (sums[w + u + 1] - sums[w + u - ur]);
    out[2 * w + u] = ok * (sums[2 * w + u + 1] - sums[2 * w + u - ur]);
    out[3 * w + u] = ok;
  }
}

/// out[c][u] = Σ in[c][u−r … u+r] for the 4 channels c (rows of w) and u in [u0, u1), with
/// r ≤ u0 and u1 + r ≤ w; `scratch` (4 rows) holds the r-sums the windows are made of.
SARTOR_ROW_LOOP void windowSums(const float* __restrict in, float* __restrict scratch, float* __restrict out, std::size_t w, std::size_t u0,
                                std::size_t u1, std::size_t ur) {
  for (std::size_t c = 0; c < 4; ++c) {
    const float* i = in + c * w;
    float* sum = scratch + c * w;
    float* o = out + c * w;
    const std::size_t j0 = u0 - ur, j1 = u1 + 1;
    for (std::size_t j = j0; j < j1; ++j) sum[j] = i[j];
    for (std::size_t t = 1; t < ur; ++t) {
      for (std::size_t j = j0; j < j1; ++j) sum[j] += i[j + t];
    }
    for (std::size_t u = u0; u < u1; ++u) o[u] = sum[u - ur] + i[u] + sum[u + 1];
  }
}

/// The inputs of a row's normals, rows of w indexed by column.
struct NormalRow {
  const float* vertical;    // the vertical tangents: x, y, z and the pairs counted (4 rows)
  const float* horizontal;  // the horizontal tangents, the same
  const float* centreRow;   // 1 where the pixel's own row pair counts
  const float* centreColumn;  // 1 where its own column pair counts
  const float* x;
  const float* y;
  const float* z;
};

/// Unit normals tv × th towards the sensor, NaN where undefined, at u in [u0, u1) into `out`
/// (x, y, z rows of w).
SARTOR_ROW_LOOP void rowNormals(const NormalRow& in, float* __restrict out, std::size_t w, float minPairs, std::size_t u0, std::size_t u1) {
  const float* __restrict tv = in.vertical;
  const float* __restrict th = in.horizontal;
  const float* __restrict centreRow = in.centreRow;
  const float* __restrict centreColumn = in.centreColumn;
  const float* __restrict x = in.x;
  const float* __restrict y = in.y;
  const float* __restrict z = in.z;
  for (std::size_t u = u0; u < u1; ++u) {
    // tv × th: towards −Z for a frontal surface, i.e. towards the sensor.
    const float vx = tv[u], vy = tv[w + u], vz = tv[2 * w + u], vn = tv[3 * w + u];
    const float hx = th[u], hy = th[w + u], hz = th[2 * w + u], hn = th[3 * w + u];
    const float cx = vy * hz - vz * hy;
    const float cy = vz * hx - vx * hz;
    const float cz = vx * hy - vy * hx;
    const float length2 = cx * cx + cy * cy + cz * cz;
    // The cross through the pixel unbroken, enough pairs each way.
    const bool ok = (centreRow[u] != 0.0f) & (centreColumn[u] != 0.0f) & (hn >= minPairs) & (vn >= minPairs) & (length2 > 0.0f);
    const float toSensor = cx * x[u] + cy * y[u] + cz * z[u] > 0.0f ? -1.0f : 1.0f;
    const float scale = toSensor / std::sqrt(length2) + (ok ? 0.0f : kNaN);  // NaN + anything is NaN
    out[u] = cx * scale;
    out[w + u] = cy * scale;
    out[2 * w + u] = cz * scale;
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
  separable_ = !distorted;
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
    z_[i] = ((z > 0.0f) & (z >= lo) & (z <= hi)) ? z : 0.0f;  // `&`: the loop vectorises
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
    z_[i] = ((z > 0.0f) & (z >= lo) & (z <= hi)) ? z : 0.0f;  // NaN fails every comparison
  }
  cloud.width = depth.width;
  cloud.height = depth.height;
  cloud.colour = {};
  finish(cloud);
}

void OrganisedCloudBuilder::finish(OrganisedCloud& cloud) {
  const std::size_t n = z_.size();
  const std::size_t w = static_cast<std::size_t>(cloud.width);
  const int width = cloud.width;
  cloud.points.resize(n);
  first_.assign(static_cast<std::size_t>(cloud.height), width);
  last_.assign(static_cast<std::size_t>(cloud.height), -1);
  static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float));
  for (std::size_t v = 0; v < static_cast<std::size_t>(cloud.height); ++v) {
    const float* z = z_.data() + v * w;
    float* p = cloud.points.data()->data() + 3 * v * w;  // Eigen::Vector3f is three packed floats
    // Without distortion a ray's x/z depends on the column only and y/z on the row only.
    const float* rx = separable_ ? raysX_.data() : raysX_.data() + v * w;
    const float* ry = raysY_.data() + v * w;
    const std::size_t ryStep = separable_ ? 0 : 1;
    const int a = firstReturn(z, width), b = lastReturn(z, width, a);
    if (a <= b) first_[v] = a, last_[v] = b;
    // NaN beyond the row's returns by a plain fill (which vectorises; the interleaved stores
    // of the points do not), the points between them.
    const std::size_t a0 = static_cast<std::size_t>(std::min(a, width)), b1 = static_cast<std::size_t>(std::max(b + 1, a));
    std::fill(p, p + 3 * a0, kNaN);
    std::fill(p + 3 * b1, p + 3 * w, kNaN);
    for (std::size_t u = a0; u < b1; ++u) {
      const float none = z[u] > 0.0f ? 0.0f : kNaN;  // NaN + anything is NaN
      p[3 * u] = z[u] * rx[u] + none;
      p[3 * u + 1] = z[u] * ry[u * ryStep] + none;
      p[3 * u + 2] = z[u] + none;
    }
  }
  if (options_.normals) {
    estimateNormals(cloud);
  } else {
    cloud.normals.clear();
  }
}

// A gap between two neighbouring pixels breaks the surface when either has no return or their
// depths differ by more than maxDepthChange times their mean. The horizontal pairs of a row (the
// r points right of a column against the r left of it, from sums of r consecutive points) are
// made once per row and kept in a ring of 2r+1 rows whose column sums follow the rows (the row
// leaving subtracted, the row entering added); the vertical pairs of a row come from per-column
// sums of the r rows above and below, which slide down with the row, and are summed over the
// columns u−r … u+r by a running sum. Every buffer is a row of floats per channel (x, y, z and a
// count), so that the loops over a row vectorise; the sliding sums' rounding stays far below
// the sensor's resolution (under 0.01 mm on tangents of tens of millimetres).
void OrganisedCloudBuilder::estimateNormals(OrganisedCloud& cloud) {
  const int width = cloud.width, height = cloud.height, r = options_.normal.radius;
  const std::size_t n = z_.size();
  const std::size_t w = static_cast<std::size_t>(width), ur = static_cast<std::size_t>(r);
  cloud.normals.resize(n);
  const float* z = z_.data();
  // x and y (mm, 0 where no return) of the rows v−r−1 … v+r the pass at row v reads, in a ring
  // of 2r+2 rows made as they enter (z·ray, as the points): a whole image of them would be
  // written out and read back from memory.
  const std::size_t ringXY = 2 * ur + 2;
  xy_.resize(2 * ringXY * w);
  const auto rowOf = [&](std::size_t c, int row) -> const float* {  // channel c (x, y, z) of a row
    if (c == 2) return z + static_cast<std::size_t>(row) * w;
    return xy_.data() + (c * ringXY + static_cast<std::size_t>(row) % ringXY) * w;
  };
  const auto makeRow = [&](int row) {
    const std::size_t base = static_cast<std::size_t>(row) * w, slot = static_cast<std::size_t>(row) % ringXY;
    pointsXY(z + base, separable_ ? raysX_.data() : raysX_.data() + base, raysY_.data() + base, separable_ ? 0 : 1, xy_.data() + slot * w,
             xy_.data() + (ringXY + slot) * w, w);
  };
  const float k = static_cast<float>(options_.normal.maxDepthChange / 2.0);
  // Broken gaps: gh_[i] between pixel i and its right neighbour, gv_[i] between i and the one
  // below; computed only between returns (each row's first to last), broken elsewhere.
  gh_.assign(n, 1);
  gv_.assign(n, 1);
  std::uint8_t* gh = gh_.data();
  std::uint8_t* gv = gv_.data();
  for (int v = 0; v < height; ++v) {
    const std::size_t vv = static_cast<std::size_t>(v), base = vv * w;
    if (first_[vv] > last_[vv]) continue;
    brokenGaps(z + base, z + base + 1, gh + base, k, static_cast<std::size_t>(first_[vv]), static_cast<std::size_t>(last_[vv]));
    if (v + 1 < height && first_[vv + 1] <= last_[vv + 1]) {
      const int b0 = std::max(first_[vv], first_[vv + 1]), b1 = std::min(last_[vv], last_[vv + 1]);
      if (b0 <= b1) brokenGaps(z + base, z + base + w, gv + base, k, static_cast<std::size_t>(b0), static_cast<std::size_t>(b1) + 1);
    }
  }
  // The columns with a return in rows a … b (clamped to the image): [lo, hi], empty if lo > hi.
  const auto band = [&](int a, int b, int& lo, int& hi) {
    lo = width, hi = -1;
    for (int row = std::max(a, 0); row <= std::min(b, height - 1); ++row) {
      lo = std::min(lo, first_[static_cast<std::size_t>(row)]);
      hi = std::max(hi, last_[static_cast<std::size_t>(row)]);
    }
  };

  // Scratch: the ring (2r+1 rows × 4 channels), the column sums of the ring (4), a row of
  // vertical pairs (4), the sums above (x, y, z, gaps) and below (x, y, z), a row of r-sums (4),
  // the vertical tangents (4) and a row of normals (3).
  const std::size_t ringRows = 2 * ur + 1;
  work_.assign((ringRows * 4 + 4 + 4 + 4 + 3 + 4 + 4 + 3) * w, 0.0f);
  float* ring = work_.data();
  float* columns = ring + ringRows * 4 * w;
  float* pairs = columns + 4 * w;
  float* above = pairs + 4 * w;
  float* below = above + 4 * w;
  float* box = below + 3 * w;
  float* vertical = box + 4 * w;
  float* planar = vertical + 4 * w;
  brokenRun_.assign(w, 0);
  std::uint8_t* broken = brokenRun_.data();
  const float minPairs = static_cast<float>(r + 1);

  // The horizontal pairs of a row into out (4 channels of w, zero on entry): dx, dy, dz,
  // counted; returns the columns [lo, hi) they may be non-zero in.
  const auto horizontalRow = [&](int row, float* out) -> std::pair<int, int> {
    if (row < 0 || row >= height) return {0, 0};
    // Pairs only where all of u−r … u+r have a return: u in [first + r, last − r].
    const int uFirst = first_[static_cast<std::size_t>(row)] + r, uLast = last_[static_cast<std::size_t>(row)] - r;
    if (uFirst > uLast) return {0, 0};
    const std::size_t base = static_cast<std::size_t>(row) * w;
    // Sums of r values starting at j, for j = uFirst − r … uLast + 1.
    const std::size_t j0 = static_cast<std::size_t>(uFirst) - ur, j1 = static_cast<std::size_t>(uLast) + 2;
    const float* channels[3] = {rowOf(0, row), rowOf(1, row), z + base};
    for (std::size_t c = 0; c < 3; ++c) runSums(channels[c], box + c * w, j0, j1, ur);
    brokenRuns(gh + base, broken, j0, j1, ur);
    horizontalPairs(box, broken, out, w, static_cast<std::size_t>(uFirst), static_cast<std::size_t>(uLast) + 1, ur);
    return {uFirst, uLast + 1};
  };
  slotRange_.assign(ringRows, {0, 0});  // where each slot may be non-zero
  std::vector<std::pair<int, int>>& slotRange = slotRange_;
  const auto enter = [&](int row) {
    const std::size_t s = static_cast<std::size_t>(((row % static_cast<int>(ringRows)) + static_cast<int>(ringRows)) % static_cast<int>(ringRows));
    float* slot = ring + s * 4 * w;
    for (std::size_t c = 0; c < 4; ++c) {
      leaveColumns(columns + c * w, slot + c * w, static_cast<std::size_t>(slotRange[s].first), static_cast<std::size_t>(slotRange[s].second));
    }
    slotRange[s] = horizontalRow(row, slot);
    for (std::size_t c = 0; c < 4; ++c) {
      enterColumns(columns + c * w, slot + c * w, static_cast<std::size_t>(slotRange[s].first), static_cast<std::size_t>(slotRange[s].second));
    }
  };
  for (int row = 0; row < std::min(r, height); ++row) makeRow(row);
  for (int row = 0; row < r; ++row) enter(row);

  bool columnSumsReady = false;
  std::pair<std::size_t, std::size_t> pairsRange{0, w};  // where `pairs` may be non-zero
  float* normals = cloud.normals.data()->data();
  std::fill(box, box + 4 * w, 0.0f);
  for (int v = 0; v < height; ++v) {
    if (v + r < height) makeRow(v + r);
    enter(v + r);
    const float* centreRowCount = ring + static_cast<std::size_t>(v % static_cast<int>(ringRows)) * 4 * w + 3 * w;
    // The vertical pairs of this row: zero but where the last row made them.
    for (std::size_t c = 0; c < 4; ++c) std::fill(pairs + c * w + pairsRange.first, pairs + c * w + pairsRange.second, 0.0f);
    pairsRange = {0, 0};
    // Columns where the rows v−r−1 … v+r have returns: elsewhere the column sums neither change
    // (zero in, zero out; broken gaps in and out) nor make pairs.
    int lo = 0, hi = -1;
    band(v - r - 1, v + r, lo, hi);
    const std::size_t ulo = static_cast<std::size_t>(std::max(lo, 0)), uhi = static_cast<std::size_t>(std::max(hi + 1, lo));
    if (v - r >= 0 && v + r < height) {
      const std::size_t row = static_cast<std::size_t>(v) * w;
      if (!columnSumsReady) {
        std::fill(above, above + 4 * w, 0.0f);
        std::fill(below, below + 3 * w, 0.0f);
        for (std::size_t t = 1; t <= ur; ++t) {
          for (std::size_t c = 0; c < 3; ++c) {
            const float* up = rowOf(c, v - static_cast<int>(t));
            const float* down = rowOf(c, v + static_cast<int>(t));
            float* a = above + c * w;
            float* b = below + c * w;
            for (std::size_t u = 0; u < w; ++u) a[u] += up[u], b[u] += down[u];
          }
          float* g = above + 3 * w;
          for (std::size_t u = 0; u < w; ++u) g[u] += static_cast<float>(gv[row - t * w + u] + gv[row + (t - 1) * w + u]);  // gaps v−t→, v+t−1→
        }
        columnSumsReady = true;
      } else {
        for (std::size_t c = 0; c < 3; ++c) {
          slide(above + c * w, rowOf(c, v - 1), rowOf(c, v - r - 1), ulo, uhi);
          slide(below + c * w, rowOf(c, v + r), rowOf(c, v), ulo, uhi);
        }
        slideGaps(above + 3 * w, gv + row + (ur - 1) * w, gv + row - (ur + 1) * w, ulo, uhi);
      }
      pairsRange = {ulo, uhi};
      verticalPairs(above, below, pairs, w, ulo, uhi);
    }
    // The row's normals where its returns are, r pixels or more from the border (nearer, no
    // row pair counts): the vertical tangents, windows of 2r+1 vertical pairs (zero outside
    // [ulo, uhi)), then the normals, made in rows per channel and interleaved.
    const float nan = kNaN;
    float* outRow = normals + 3 * static_cast<std::size_t>(v) * w;
    std::fill(outRow, outRow + 3 * w, nan);
    const std::size_t u0 = static_cast<std::size_t>(std::max(first_[static_cast<std::size_t>(v)], r));
    const std::size_t u1 = std::min(static_cast<std::size_t>(last_[static_cast<std::size_t>(v)] + 1), w - ur);
    if (first_[static_cast<std::size_t>(v)] > last_[static_cast<std::size_t>(v)] || u0 >= u1) continue;
    windowSums(pairs, box, vertical, w, u0, u1, ur);
    const std::size_t base = static_cast<std::size_t>(v) * w;
    rowNormals({vertical, columns, centreRowCount, pairs + 3 * w, rowOf(0, v), rowOf(1, v), z + base}, planar, w, minPairs, u0, u1);
    for (std::size_t u = u0; u < u1; ++u) {
      outRow[3 * u] = planar[u];
      outRow[3 * u + 1] = planar[w + u];
      outRow[3 * u + 2] = planar[2 * w + u];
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
