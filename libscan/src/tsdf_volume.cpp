#include "sartor/scan/tsdf_volume.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <thread>

#include "sartor/geom/error.hpp"

namespace sartor::scan {
namespace {

constexpr double kMostVoxels = 400e6;

// The pixel (distorted, as the sensor's image has it) of a point in the camera frame: OpenCV's
// Brown–Conrady model, written out here because it is evaluated once per voxel and frame.
Eigen::Vector2d pixelOf(const CameraIntrinsics& c, const Eigen::Vector3d& p) {
  const double x = p.x() / p.z(), y = p.y() / p.z();
  const auto& [k1, k2, p1, p2, k3] = c.distortion;
  const double r2 = x * x + y * y, radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
  const double xd = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x);
  const double yd = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y;
  return {c.fx * xd + c.cx, c.fy * yd + c.cy};
}

// The cell's eight corners: bit 0 along x, bit 1 along y, bit 2 along z.
constexpr std::array<std::array<int, 4>, 6> kTetrahedra = [] {
  // Freudenthal's split: one tetrahedron per order in which the axes are walked from corner
  // 0 to corner 7; every cell splits its faces along the same diagonals as its neighbours.
  std::array<std::array<int, 4>, 6> t{};
  constexpr std::array<std::array<int, 3>, 6> orders{{{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  for (size_t n = 0; n < orders.size(); ++n) {
    const auto& [a, b, c] = orders[n];
    t[n] = {0, 1 << a, (1 << a) | (1 << b), (1 << a) | (1 << b) | (1 << c)};
  }
  return t;
}();

}  // namespace

TsdfVolume::TsdfVolume(const Eigen::AlignedBox3d& bounds, TsdfOptions options) : options_(options) {
  if (bounds.isEmpty() || !bounds.min().allFinite() || !bounds.max().allFinite()) throw InvalidInput("TSDF volume: the box to cover is empty");
  if (!(options.voxelSize > 0.0 && options.voxelSize <= 100.0)) {
    throw InvalidInput("TSDF volume: a voxel size of " + std::to_string(options.voxelSize) + " mm is out of range (0–100 mm)");
  }
  if (!(options.truncation >= 2.0 * options.voxelSize)) {
    throw InvalidInput("TSDF volume: the truncation, " + std::to_string(options.truncation) + " mm, must be at least two voxels (" +
                       std::to_string(2.0 * options.voxelSize) + " mm)");
  }
  if (!(options.maxWeight >= 1.0)) throw InvalidInput("TSDF volume: the largest weight must be at least 1");
  const Eigen::Vector3d extent = bounds.sizes() / options.voxelSize;
  const Eigen::Vector3d cells = extent.array().ceil() + 1.0;
  if (!(cells.prod() <= kMostVoxels)) {
    throw InvalidInput("TSDF volume: " + std::to_string(cells.prod() / 1e6) + " million voxels of " + std::to_string(options.voxelSize) +
                       " mm, more than the 400 million a volume may have: a larger voxel or a smaller box");
  }
  dims_ = cells.cast<int>();
  origin_ = bounds.min();
  const auto n = static_cast<std::size_t>(dims_.prod());
  tsdf_.assign(n, 1.0f);
  weight_.assign(n, 0.0f);
}

void TsdfVolume::integrate(const DepthFrame& frame, const Eigen::Isometry3d& cameraToSubject) {
  checkFrame(frame, "the frame to fuse");
  const CameraIntrinsics& camera = frame.intrinsics;
  const Eigen::Isometry3d toCamera = cameraToSubject.inverse();
  const Eigen::Matrix3d R = toCamera.linear();
  const Eigen::Vector3d stepX = options_.voxelSize * R.col(0);
  const double truncation = options_.truncation, maxWeight = options_.maxWeight, maxDepth = options_.maxDepth;
  const int width = frame.depth.width, height = frame.depth.height;
  // Slabs of the grid along z, one thread each: a voxel is written by its own slab alone.
  const bool pinhole = std::all_of(camera.distortion.begin(), camera.distortion.end(), [](double k) { return k == 0.0; });
  const auto slab = [&](int kBegin, int kEnd) {
    for (int k = kBegin; k < kEnd; ++k) {
      for (int j = 0; j < dims_.y(); ++j) {
        Eigen::Vector3d p = toCamera * voxelCentre(0, j, k);
        std::size_t at = index(0, j, k);
        for (int i = 0; i < dims_.x(); ++i, p += stepX, ++at) {
          if (!(p.z() > 1.0)) continue;
          // The nearest pixel (its centre at integer coordinates).
          const double iz = 1.0 / p.z();
          const Eigen::Vector2d uv = pinhole ? Eigen::Vector2d(camera.fx * p.x() * iz + camera.cx, camera.fy * p.y() * iz + camera.cy) : pixelOf(camera, p);
          const double uf = uv.x() + 0.5, vf = uv.y() + 0.5;
          if (!(uf >= 0.0 && vf >= 0.0 && uf < width && vf < height)) continue;
          const int u = static_cast<int>(uf), v = static_cast<int>(vf);
          const double d = frame.depth.at(u, v);
          if (d <= 0.0 || d > maxDepth) continue;
          // Along the ray: the depth image holds z, the ray is longer by |(x/z, y/z, 1)|.
          const double ray = std::sqrt(1.0 + (p.x() * p.x() + p.y() * p.y()) * iz * iz);
          const double sdf = (d - p.z()) * ray;
          if (sdf < -truncation) continue;  // behind the surface, unseen
          const float f = static_cast<float>(std::min(1.0, sdf / truncation));
          float& w = weight_[at];
          tsdf_[at] = (tsdf_[at] * w + f) / (w + 1.0f);
          w = static_cast<float>(std::min<double>(w + 1.0f, maxWeight));
        }
      }
    }
  };
  const int threads = std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, std::max(1, dims_.z() / 4));
  std::vector<std::thread> workers;
  for (int t = 1; t < threads; ++t) workers.emplace_back(slab, dims_.z() * t / threads, dims_.z() * (t + 1) / threads);
  slab(0, dims_.z() / threads);
  for (std::thread& w : workers) w.join();
}

geom::TriangleMesh TsdfVolume::extractSurface(const geom::Progress& progress) const {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> faces;
  // The surface's vertex on each grid edge it crosses, made once and shared by every face
  // round the edge. Every edge of the split runs from a corner to one with more of the bits
  // set (the lower corner's bits a subset of the upper's): it is kept at its lower grid point,
  // as one of its seven edges (the offset to the upper, 1–7), in that point's layer of z. Two
  // layers are live at a time: the cells' lower and upper.
  const auto perLayer = static_cast<std::size_t>(dims_.x()) * static_cast<std::size_t>(dims_.y()) * 7;
  std::array<std::vector<int>, 2> layers{std::vector<int>(perLayer, -1), std::vector<int>(perLayer, -1)};
  int i = 0, j = 0;  // the cell being extracted (k is the loop's)
  std::array<std::size_t, 8> at{};
  std::array<Eigen::Vector3d, 8> corner;
  std::array<float, 8> value{};
  const auto vertexOn = [&](int a, int b) {
    const int lower = (a & b) == a ? a : b, upper = lower == a ? b : a;
    const std::size_t slot =
        (static_cast<std::size_t>(j + ((lower >> 1) & 1)) * static_cast<std::size_t>(dims_.x()) + static_cast<std::size_t>(i + (lower & 1))) * 7 +
        static_cast<std::size_t>((upper ^ lower) - 1);
    int& v = layers[static_cast<std::size_t>((lower >> 2) & 1)][slot];
    if (v < 0) {
      const double fa = value[static_cast<std::size_t>(lower)], fb = value[static_cast<std::size_t>(upper)];
      v = static_cast<int>(vertices.size());
      vertices.push_back(corner[static_cast<std::size_t>(lower)] + fa / (fa - fb) * (corner[static_cast<std::size_t>(upper)] - corner[static_cast<std::size_t>(lower)]));
    }
    return v;
  };
  for (int k = 0; k + 1 < dims_.z(); ++k) {
    if (k % 16 == 0) progress.report(static_cast<double>(k) / dims_.z(), "extracting the surface");
    if (k > 0) std::swap(layers[0], layers[1]), std::fill(layers[1].begin(), layers[1].end(), -1);
    for (j = 0; j + 1 < dims_.y(); ++j) {
      for (i = 0; i + 1 < dims_.x(); ++i) {
        bool seen = true, below = false, above = false;
        for (int c = 0; c < 8 && seen; ++c) {
          const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
          at[c] = index(i + di, j + dj, k + dk);
          value[c] = tsdf_[at[c]];
          seen = weight_[at[c]] > 0.0f;
          (value[c] < 0.0f ? below : above) = true;
        }
        if (!seen || !below || !above) continue;
        for (int c = 0; c < 8; ++c) corner[c] = voxelCentre(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
        for (const auto& tet : kTetrahedra) {
          std::array<int, 4> in{}, out{};
          int nIn = 0, nOut = 0;
          for (int c : tet) (value[c] < 0.0f ? in[nIn++] : out[nOut++]) = c;
          if (nIn == 0 || nOut == 0) continue;
          // From the inside towards the free side: the faces are turned to face it.
          Eigen::Vector3d towardsFree = Eigen::Vector3d::Zero();
          for (int n = 0; n < nOut; ++n) towardsFree += corner[out[n]] / nOut;
          for (int n = 0; n < nIn; ++n) towardsFree -= corner[in[n]] / nIn;
          const auto edge = [&](int a, int b) { return vertexOn(a, b); };
          const auto addFace = [&](int a, int b, int c) {
            if (a == b || b == c || a == c) return;
            const Eigen::Vector3d n = (vertices[b] - vertices[a]).cross(vertices[c] - vertices[a]);
            faces.push_back(n.dot(towardsFree) >= 0.0 ? Eigen::Vector3i(a, b, c) : Eigen::Vector3i(a, c, b));
          };
          if (nIn == 1 || nOut == 1) {
            // One corner apart from the other three: a triangle round it.
            const int lone = nIn == 1 ? in[0] : out[0];
            const auto& others = nIn == 1 ? out : in;
            addFace(edge(lone, others[0]), edge(lone, others[1]), edge(lone, others[2]));
          } else {
            // Two and two: a quadrilateral, its corners in order round the tetrahedron.
            const int a = edge(in[0], out[0]), b = edge(in[0], out[1]), c = edge(in[1], out[1]), d = edge(in[1], out[0]);
            addFace(a, b, c), addFace(a, c, d);
          }
        }
      }
    }
  }
  geom::TriangleMesh mesh;
  mesh.vertices.resize(static_cast<Eigen::Index>(vertices.size()), 3);
  for (size_t v = 0; v < vertices.size(); ++v) mesh.vertices.row(static_cast<Eigen::Index>(v)) = vertices[v].transpose();
  mesh.faces.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (size_t f = 0; f < faces.size(); ++f) mesh.faces.row(static_cast<Eigen::Index>(f)) = faces[f].transpose();
  progress.report(1.0, "extracting the surface");
  return mesh;
}

}  // namespace sartor::scan
