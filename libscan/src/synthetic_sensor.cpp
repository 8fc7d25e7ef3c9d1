#include "sartor/scan/synthetic_sensor.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sartor/geom/error.hpp"

namespace sartor::scan {
namespace {

// SplitMix64's finaliser (Steele, Lea and Flood 2014): a counter-based generator, so that a
// pixel's noise depends only on the seed, the frame and the pixel.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// A standard normal deviate from 64 random bits (Box–Muller).
double gaussian(std::uint64_t bits) {
  constexpr double kTwoTo32 = 4294967296.0;
  const double u1 = (static_cast<double>(bits >> 32) + 0.5) / kTwoTo32;
  const double u2 = static_cast<double>(bits & 0xFFFFFFFFull) / kTwoTo32;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

// Marks with 1 every pixel within `radius` (Chebyshev distance) of a marked one; separable.
void dilate(std::vector<std::uint8_t>& mask, std::vector<std::uint8_t>& scratch, int width, int height, int radius) {
  if (radius <= 0) return;
  scratch.assign(mask.size(), 0);
  for (int v = 0; v < height; ++v) {
    const std::uint8_t* in = mask.data() + static_cast<std::size_t>(v) * width;
    std::uint8_t* out = scratch.data() + static_cast<std::size_t>(v) * width;
    for (int u = 0; u < width; ++u) {
      if (!in[u]) continue;
      for (int k = std::max(0, u - radius); k <= std::min(width - 1, u + radius); ++k) out[k] = 1;
    }
  }
  std::fill(mask.begin(), mask.end(), 0);
  for (int v = 0; v < height; ++v) {
    const std::uint8_t* in = scratch.data() + static_cast<std::size_t>(v) * width;
    for (int u = 0; u < width; ++u) {
      if (!in[u]) continue;
      for (int k = std::max(0, v - radius); k <= std::min(height - 1, v + radius); ++k) mask[static_cast<std::size_t>(k) * width + u] = 1;
    }
  }
}

std::uint8_t toByte(double value) { return static_cast<std::uint8_t>(std::clamp(value, 0.0, 255.0) + 0.5); }

// r·n for a row of a #F×3 matrix, spelt out: Eigen's product over a row block is not inlined.
Eigen::Vector3d rotate(const Eigen::Matrix3d& r, const geom::Vertices& rows, Eigen::Index row) {
  const double x = rows(row, 0), y = rows(row, 1), z = rows(row, 2);
  return {r(0, 0) * x + r(0, 1) * y + r(0, 2) * z, r(1, 0) * x + r(1, 1) * y + r(1, 2) * z, r(2, 0) * x + r(2, 1) * y + r(2, 2) * z};
}

}  // namespace

CameraIntrinsics primeSenseIntrinsics() {
  CameraIntrinsics c;
  c.width = 640, c.height = 480;
  c.fx = c.fy = 570.3;
  c.cx = 319.5, c.cy = 239.5;
  return c;
}

Eigen::Isometry3d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up) {
  const Eigen::Vector3d forward = target - eye;
  if (!(forward.norm() > 0.0)) throw InvalidInput("lookAt: the eye and the target are the same point");
  const Eigen::Vector3d z = forward.normalized();
  const Eigen::Vector3d x = (-up).cross(z);  // camera X right = Y (down) × Z (forward)
  if (!(x.norm() > 1e-9 * up.norm()) || !(up.norm() > 0.0)) throw InvalidInput("lookAt: the view direction is along the up direction");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear().col(0) = x.normalized();
  pose.linear().col(2) = z;
  pose.linear().col(1) = z.cross(pose.linear().col(0));  // Y down
  pose.translation() = eye;
  return pose;
}

SyntheticSensor::SyntheticSensor(SyntheticSensorOptions options) : options_(std::move(options)) {
  checkModel(options_.model);
  checkRenderable(options_.intrinsics);
}

DepthFrame SyntheticSensor::render(const RenderMesh& mesh, const Eigen::Isometry3d& cameraToWorld, std::int64_t frameIndex,
                                   std::int64_t timestampUs) {
  rasterise(mesh, options_.intrinsics, cameraToWorld, view_);
  const CameraIntrinsics& c = options_.intrinsics;
  DepthFrame frame;
  frame.intrinsics = c;
  frame.index = frameIndex;
  frame.timestampUs = timestampUs;
  frame.depth = DepthImage::filled(c.width, c.height, 0);
  applyModel(mesh, frame, frameIndex);
  if (options_.colour) frame.colour = ColourImage::filled(c.width, c.height, 0);
  if (options_.infrared) frame.infrared = InfraredImage::filled(c.width, c.height, 0);
  if (options_.colour || options_.infrared) shade(mesh, frame);
  return frame;
}

void SyntheticSensor::applyModel(const RenderMesh& mesh, DepthFrame& frame, std::int64_t frameIndex) {
  const StructuredLightModel& m = options_.model;
  const CameraIntrinsics& c = options_.intrinsics;
  const int w = c.width, h = c.height;
  const std::size_t n = view_.face.size();
  depth_.resize(n);
  for (std::size_t i = 0; i < n; ++i) depth_[i] = view_.inverseDepth[i] > 0.0f ? 1.0f / view_.inverseDepth[i] : 0.0f;

  // Silhouettes: a pixel seeing the surface beside one that sees none or a surface beyond the jump.
  silhouette_.assign(n, 0);
  if (m.silhouetteBandPx > 0) {
    const auto ratio = static_cast<float>(m.discontinuityRatio);
    const auto jumps = [&](std::size_t i, std::size_t j) {
      const float a = depth_[i], b = depth_[j];
      return b == 0.0f || std::abs(a - b) > ratio * std::min(a, b);
    };
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        const std::size_t i = static_cast<std::size_t>(v) * w + u;
        if (depth_[i] == 0.0f) continue;
        silhouette_[i] = (u > 0 && jumps(i, i - 1)) || (u + 1 < w && jumps(i, i + 1)) ||
                         (v > 0 && jumps(i, i - w)) || (v + 1 < h && jumps(i, i + w));
      }
    }
    dilate(silhouette_, scratch_, w, h, m.silhouetteBandPx - 1);
  }

  const double cosMax = m.maxIncidenceDeg >= 90.0 ? -1.0 : std::cos(m.maxIncidenceDeg * std::numbers::pi / 180.0);
  const std::uint64_t key = mix(m.seed ^ mix(static_cast<std::uint64_t>(frameIndex)));
  const bool noisy = m.noiseAt1m > 0.0;
  const Eigen::Matrix3d& r = view_.worldToCamera;
  std::uint16_t* out = frame.depth.data.data();
  for (int v = 0; v < h; ++v) {
    const double ry = (v - c.cy) / c.fy;
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      const double z = depth_[i];
      if (z == 0.0 || silhouette_[i] || !m.inRange(z)) continue;
      if (cosMax > -1.0) {
        // Incidence: the angle between the face's normal and the ray back to the sensor.
        const double rx = (u - c.cx) / c.fx;
        const Eigen::Vector3d normal = rotate(r, mesh.faceNormals, view_.face[i]);
        const double cosIncidence = -(normal.x() * rx + normal.y() * ry + normal.z()) / std::sqrt(rx * rx + ry * ry + 1.0);
        if (cosIncidence < cosMax) continue;
      }
      double measured = z;
      if (noisy) measured += m.sigma(z) * gaussian(mix(key + i));
      measured = std::round(m.quantise(measured));
      if (measured >= 1.0 && measured <= 65535.0) out[i] = static_cast<std::uint16_t>(measured);
    }
  }
}

void SyntheticSensor::shade(const RenderMesh& mesh, DepthFrame& frame) const {
  const CameraIntrinsics& c = options_.intrinsics;
  const int w = c.width, h = c.height;
  const Eigen::Matrix3d& r = view_.worldToCamera;
  const bool vertexColours = mesh.colours.rows() > 0, vertexNormals = mesh.vertexNormals.rows() > 0;
  const Eigen::Vector3d surface(options_.surfaceColour[0], options_.surfaceColour[1], options_.surfaceColour[2]);
  for (int v = 0; v < h; ++v) {
    const double ry = (v - c.cy) / c.fy;
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      const double z = depth_[i];
      if (z == 0.0) continue;
      const int f = view_.face[i];
      const Eigen::Vector3d ray((u - c.cx) / c.fx, ry, 1.0);
      const double rayLength = ray.norm();
      Eigen::Vector3d base = surface, normal = rotate(r, mesh.faceNormals, f);
      if (vertexColours || vertexNormals) {
        // Barycentric coordinates of the surface point on the pixel's ray in its triangle.
        const int ia = mesh.faces(f, 0), ib = mesh.faces(f, 1), ic = mesh.faces(f, 2);
        const Eigen::Vector3d a = view_.cameraVertices[ia].cast<double>();
        const Eigen::Vector3d e1 = view_.cameraVertices[ib].cast<double>() - a, e2 = view_.cameraVertices[ic].cast<double>() - a;
        const Eigen::Vector3d p = z * ray - a;
        const double d11 = e1.dot(e1), d12 = e1.dot(e2), d22 = e2.dot(e2), p1 = p.dot(e1), p2 = p.dot(e2);
        const double det = d11 * d22 - d12 * d12;
        double beta = det > 0.0 ? std::clamp((d22 * p1 - d12 * p2) / det, 0.0, 1.0) : 1.0 / 3.0;
        double gamma = det > 0.0 ? std::clamp((d11 * p2 - d12 * p1) / det, 0.0, 1.0) : 1.0 / 3.0;
        if (beta + gamma > 1.0) beta /= beta + gamma, gamma = 1.0 - beta;
        const double alpha = 1.0 - beta - gamma;
        if (vertexColours) {
          base = alpha * mesh.colours.row(ia).transpose().cast<double>() + beta * mesh.colours.row(ib).transpose().cast<double>() +
                 gamma * mesh.colours.row(ic).transpose().cast<double>();
        }
        if (vertexNormals) {
          const Eigen::Vector3d smooth = alpha * mesh.vertexNormals.row(ia) + beta * mesh.vertexNormals.row(ib) + gamma * mesh.vertexNormals.row(ic);
          if (smooth.norm() > 0.0) normal = r * smooth.normalized();
        }
      }
      const double cosIncidence = std::max(0.0, -normal.dot(ray) / rayLength);
      if (frame.hasColour()) {
        const double light = 0.25 + 0.75 * cosIncidence;  // ambient and a lamp at the sensor
        std::uint8_t* rgb = frame.colour.data.data() + 3 * i;
        rgb[0] = toByte(light * base.x()), rgb[1] = toByte(light * base.y()), rgb[2] = toByte(light * base.z());
      }
      if (frame.hasInfrared()) {
        const double metres = z / 1000.0;
        frame.infrared.data[i] = static_cast<std::uint16_t>(std::min(1023.0, std::round(options_.infraredAt1m * cosIncidence / (metres * metres))));
      }
    }
  }
}

DepthFrame renderDepthFrame(const geom::TriangleMesh& mesh, const Eigen::Isometry3d& cameraToWorld, const SyntheticSensorOptions& options) {
  SyntheticSensor sensor(options);
  return sensor.render(prepareForRendering(mesh), cameraToWorld);
}

}  // namespace sartor::scan
