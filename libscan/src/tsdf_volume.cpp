#include "sartor/scan/tsdf_volume.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <limits>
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
  if (options.colour) colour_.assign(n, {0.0f, 0.0f, 0.0f}), colourWeight_.assign(n, 0.0f);
}

void TsdfVolume::integrate(const DepthFrame& frame, const Eigen::Isometry3d& cameraToSubject) {
  checkFrame(frame, "the frame to fuse");
  const CameraIntrinsics& camera = frame.intrinsics;
  const Eigen::Isometry3d toCamera = cameraToSubject.inverse();
  const Eigen::Matrix3d R = toCamera.linear();
  const Eigen::Vector3d stepX = options_.voxelSize * R.col(0);
  const double truncation = options_.truncation, maxWeight = options_.maxWeight, maxDepth = options_.maxDepth;
  const int width = frame.depth.width, height = frame.depth.height;
  const bool colour = options_.colour && frame.hasColour() && frame.registered;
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
          if (colour && std::abs(sdf) <= 0.5 * truncation) {
            float& cw = colourWeight_[at];
            for (int c = 0; c < 3; ++c) colour_[at][static_cast<std::size_t>(c)] = (colour_[at][static_cast<std::size_t>(c)] * cw + frame.colour.at(u, v, c)) / (cw + 1.0f);
            cw = static_cast<float>(std::min<double>(cw + 1.0f, maxWeight));
          }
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

std::optional<std::array<std::uint8_t, 3>> TsdfVolume::colourAt(const Eigen::Vector3d& p) const {
  if (colour_.empty()) return std::nullopt;
  const Eigen::Vector3d g = (p - origin_) / options_.voxelSize;  // grid coordinates
  const Eigen::Vector3i base = g.array().floor().cast<int>();
  const auto inside = [&](int i, int j, int k) { return i >= 0 && j >= 0 && k >= 0 && i < dims_.x() && j < dims_.y() && k < dims_.z(); };
  const auto rgb = [](const std::array<float, 3>& c) {
    return std::array<std::uint8_t, 3>{static_cast<std::uint8_t>(std::lround(std::clamp(c[0], 0.0f, 255.0f))),
                                       static_cast<std::uint8_t>(std::lround(std::clamp(c[1], 0.0f, 255.0f))),
                                       static_cast<std::uint8_t>(std::lround(std::clamp(c[2], 0.0f, 255.0f)))};
  };
  std::array<double, 3> sum{};
  double weights = 0.0;
  for (int c = 0; c < 8; ++c) {
    const int i = base.x() + (c & 1), j = base.y() + ((c >> 1) & 1), k = base.z() + ((c >> 2) & 1);
    if (!inside(i, j, k) || colourWeight_[index(i, j, k)] <= 0.0f) continue;
    const double w = std::abs((c & 1 ? g.x() - base.x() : 1.0 - (g.x() - base.x())) * ((c >> 1) & 1 ? g.y() - base.y() : 1.0 - (g.y() - base.y())) *
                              ((c >> 2) & 1 ? g.z() - base.z() : 1.0 - (g.z() - base.z()))) + 1e-9;
    for (int ch = 0; ch < 3; ++ch) sum[static_cast<std::size_t>(ch)] += w * colour_[index(i, j, k)][static_cast<std::size_t>(ch)];
    weights += w;
  }
  if (weights > 0.0) return rgb({static_cast<float>(sum[0] / weights), static_cast<float>(sum[1] / weights), static_cast<float>(sum[2] / weights)});
  // The nearest coloured voxel within three (a hole's patch, which no frame saw).
  const Eigen::Vector3i near = g.array().round().cast<int>();
  double best = std::numeric_limits<double>::infinity();
  std::optional<std::array<std::uint8_t, 3>> found;
  for (int dk = -3; dk <= 3; ++dk) {
    for (int dj = -3; dj <= 3; ++dj) {
      for (int di = -3; di <= 3; ++di) {
        const int i = near.x() + di, j = near.y() + dj, k = near.z() + dk;
        if (!inside(i, j, k) || colourWeight_[index(i, j, k)] <= 0.0f) continue;
        const double d = (Eigen::Vector3d(i, j, k) - g).squaredNorm();
        if (d < best) best = d, found = rgb(colour_[index(i, j, k)]);
      }
    }
  }
  return found;
}

geom::TriangleMesh TsdfVolume::extractSurface(const geom::Progress& progress) const {
  // Surface nets (Gibson 1998) made manifold: in each cell whose eight corners were seen and
  // differ in sign, a vertex for each sheet of the surface through it, at the mean of that
  // sheet's crossings of the cell's edges; then a quadrilateral across each grid edge the
  // surface crosses, joining the vertices of the sheet it belongs to in the four cells round
  // it. A cell's crossed edges are one sheet where the faces join them: two crossings on a
  // face are joined; four (an ambiguous face) are paired round the corners of the sign that
  // the face's centre (the mean of its corners) does not have, the same in both cells that
  // share the face. One vertex a cell for all would join the four quadrilaterals of such a face
  // along one edge.
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> faces;
  const int nx = dims_.x() - 1, ny = dims_.y() - 1;  // cells per row and column
  if (nx < 1 || ny < 1 || dims_.z() < 2) return {};
  const auto cellsPerLayer = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  // For each cell of two layers (the one below and the one being made), each edge's vertex
  // (the vertex of the sheet that crosses it; −1 where none does).
  using CellVertices = std::array<int, 12>;
  constexpr CellVertices kNone{-1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1};
  std::array<std::vector<CellVertices>, 2> layers{std::vector<CellVertices>(cellsPerLayer, kNone), std::vector<CellVertices>(cellsPerLayer, kNone)};
  const auto vertexOf = [&](int layer, int i, int j, int edge) -> int {
    if (i < 0 || j < 0 || i >= nx || j >= ny) return -1;
    return layers[static_cast<std::size_t>(layer)][static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i)]
                 [static_cast<std::size_t>(edge)];
  };
  // Corners: bit 0 along x, bit 1 along y, bit 2 along z. Edges 0–3 run along x (from corners
  // 0, 2, 4, 6), 4–7 along y (from 0, 1, 4, 5), 8–11 along z (from 0, 1, 2, 3).
  constexpr std::array<std::array<int, 2>, 12> kEdges{{{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3}, {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}}};
  // The six faces: corners in order round each, and the edge from each corner to the next.
  struct Face {
    std::array<int, 4> corners, edges;
  };
  constexpr std::array<Face, 6> kFaces{{{{0, 2, 6, 4}, {4, 10, 6, 8}},
                                        {{1, 3, 7, 5}, {5, 11, 7, 9}},
                                        {{0, 1, 5, 4}, {0, 9, 2, 8}},
                                        {{2, 3, 7, 6}, {1, 11, 3, 10}},
                                        {{0, 1, 3, 2}, {0, 5, 1, 4}},
                                        {{4, 5, 7, 6}, {2, 7, 3, 6}}}};
  // A quadrilateral round a crossed grid edge from its four cells' vertices, given
  // counter-clockwise about the edge's direction: turned to face the free side (the direction
  // the distance grows), split along its shorter diagonal.
  const auto quad = [&](std::array<int, 4> c, bool freeAhead) {
    for (int v : c) {
      if (v < 0) return;
    }
    if (!freeAhead) std::swap(c[1], c[3]);
    const auto at = [&](int v) -> const Eigen::Vector3d& { return vertices[static_cast<std::size_t>(v)]; };
    if ((at(c[0]) - at(c[2])).squaredNorm() <= (at(c[1]) - at(c[3])).squaredNorm()) {
      faces.emplace_back(c[0], c[1], c[2]), faces.emplace_back(c[0], c[2], c[3]);
    } else {
      faces.emplace_back(c[0], c[1], c[3]), faces.emplace_back(c[1], c[2], c[3]);
    }
  };
  const auto seen = [&](int i, int j, int k) { return weight_[index(i, j, k)] > 0.0f; };
  for (int k = 0; k + 1 < dims_.z(); ++k) {
    if (k % 16 == 0) progress.report(static_cast<double>(k) / dims_.z(), "extracting the surface");
    std::swap(layers[0], layers[1]);
    std::fill(layers[1].begin(), layers[1].end(), kNone);
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        std::array<float, 8> value{};
        bool allSeen = true, below = false, above = false;
        for (int c = 0; c < 8 && allSeen; ++c) {
          const int ci = i + (c & 1), cj = j + ((c >> 1) & 1), ck = k + ((c >> 2) & 1);
          allSeen = seen(ci, cj, ck);
          value[static_cast<std::size_t>(c)] = tsdf_[index(ci, cj, ck)];
          (value[static_cast<std::size_t>(c)] < 0.0f ? below : above) = true;
        }
        if (!allSeen || !below || !above) continue;
        const auto inside = [&](int c) { return value[static_cast<std::size_t>(c)] < 0.0f; };
        const auto crossed = [&](int e) { return inside(kEdges[static_cast<std::size_t>(e)][0]) != inside(kEdges[static_cast<std::size_t>(e)][1]); };
        // The sheets: crossed edges joined face by face (union–find over the twelve edges).
        std::array<int, 12> sheet{};
        for (int e = 0; e < 12; ++e) sheet[static_cast<std::size_t>(e)] = e;
        const auto root = [&](int e) {
          while (sheet[static_cast<std::size_t>(e)] != e) e = sheet[static_cast<std::size_t>(e)];
          return e;
        };
        const auto join = [&](int a, int b) { sheet[static_cast<std::size_t>(root(a))] = root(b); };
        for (const Face& f : kFaces) {
          std::array<int, 4> cut{};
          int n = 0;
          for (int e : f.edges) {
            if (crossed(e)) cut[static_cast<std::size_t>(n++)] = e;
          }
          if (n == 2) {
            join(cut[0], cut[1]);
          } else if (n == 4) {
            float centre = 0.0f;
            for (int c : f.corners) centre += 0.25f * value[static_cast<std::size_t>(c)];
            // Round each corner of the sign the centre has not: the two edges at corner q are
            // the one before it (q − 1 → q) and the one after (q → q + 1).
            for (int q = 0; q < 4; ++q) {
              if (inside(f.corners[static_cast<std::size_t>(q)]) != (centre < 0.0f)) {
                join(f.edges[static_cast<std::size_t>((q + 3) % 4)], f.edges[static_cast<std::size_t>(q)]);
              }
            }
          }
        }
        // A vertex per sheet, at the mean of its crossings.
        std::array<Eigen::Vector3d, 12> sum{};
        std::array<int, 12> count{};
        for (int e = 0; e < 12; ++e) {
          if (!crossed(e)) continue;
          const auto& [a, b] = kEdges[static_cast<std::size_t>(e)];
          const double fa = value[static_cast<std::size_t>(a)], fb = value[static_cast<std::size_t>(b)];
          const Eigen::Vector3d pa(a & 1, (a >> 1) & 1, (a >> 2) & 1), pb(b & 1, (b >> 1) & 1, (b >> 2) & 1);
          const auto r = static_cast<std::size_t>(root(e));
          if (count[r] == 0) sum[r].setZero();
          sum[r] += pa + fa / (fa - fb) * (pb - pa), ++count[r];
        }
        CellVertices& out = layers[1][static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i)];
        std::array<int, 12> made{};
        made.fill(-1);
        for (int e = 0; e < 12; ++e) {
          if (!crossed(e)) continue;
          const auto r = static_cast<std::size_t>(root(e));
          if (made[r] < 0) {
            made[r] = static_cast<int>(vertices.size());
            vertices.push_back(voxelCentre(i, j, k) + options_.voxelSize * sum[r] / count[r]);
          }
          out[static_cast<std::size_t>(e)] = made[r];
        }
      }
    }
    // The grid edges whose four cells are made: along z from grid level k (this layer's cells),
    // along x and y at grid level k (this layer's and the one below). Each cell's edge is the
    // one the grid edge is in that cell.
    for (int j = 0; j <= ny; ++j) {
      for (int i = 0; i <= nx; ++i) {
        if (!seen(i, j, k)) continue;
        const float f0 = tsdf_[index(i, j, k)];
        if (i > 0 && j > 0 && seen(i, j, k + 1) && (f0 < 0.0f) != (tsdf_[index(i, j, k + 1)] < 0.0f)) {
          quad({vertexOf(1, i - 1, j - 1, 11), vertexOf(1, i, j - 1, 10), vertexOf(1, i, j, 8), vertexOf(1, i - 1, j, 9)}, tsdf_[index(i, j, k + 1)] > f0);
        }
        if (k == 0) continue;
        if (i < nx && j > 0 && seen(i + 1, j, k) && (f0 < 0.0f) != (tsdf_[index(i + 1, j, k)] < 0.0f)) {
          quad({vertexOf(0, i, j - 1, 3), vertexOf(0, i, j, 2), vertexOf(1, i, j, 0), vertexOf(1, i, j - 1, 1)}, tsdf_[index(i + 1, j, k)] > f0);
        }
        if (j < ny && i > 0 && seen(i, j + 1, k) && (f0 < 0.0f) != (tsdf_[index(i, j + 1, k)] < 0.0f)) {
          quad({vertexOf(0, i - 1, j, 7), vertexOf(1, i - 1, j, 5), vertexOf(1, i, j, 4), vertexOf(0, i, j, 6)}, tsdf_[index(i, j + 1, k)] > f0);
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
