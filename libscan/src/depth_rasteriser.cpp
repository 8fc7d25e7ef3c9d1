#include "sartor/scan/depth_rasteriser.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "sartor/geom/error.hpp"

namespace sartor::scan {
namespace {

constexpr int kSubpixelBits = 4;  // fixed point: 1/16 px
constexpr double kSubpixel = 1 << kSubpixelBits;
constexpr double kNearPlane = 10.0;  // mm
constexpr double kFixedLimit = 1 << 30;  // keeps the edge functions' products inside int64

using Projected = ProjectedVertex;

Projected project(const Eigen::Vector3f& p, const CameraIntrinsics& c) {
  Projected q;
  const double invz = 1.0 / p.z();
  const double u = c.fx * p.x() * invz + c.cx, v = c.fy * p.y() * invz + c.cy;
  q.u = static_cast<float>(u), q.v = static_cast<float>(v), q.inverseDepth = static_cast<float>(invz);
  q.inFront = true;
  q.uFixed = static_cast<std::int32_t>(std::lround(std::clamp(u * kSubpixel, -kFixedLimit, kFixedLimit)));
  q.vFixed = static_cast<std::int32_t>(std::lround(std::clamp(v * kSubpixel, -kFixedLimit, kFixedLimit)));
  return q;
}

/// An edge function p→q: positive inside a triangle of positive fixed-point area, stepped by
/// whole pixels. Pixel centres exactly on the edge count only for one of the edge's two
/// directions, so that two triangles sharing it never both or neither cover them.
struct Edge {
  std::int64_t value = 0;  // at the first pixel of the current row
  std::int64_t stepX = 0, stepY = 0;

  Edge(const Projected& p, const Projected& q, std::int64_t x0, std::int64_t y0) {
    const std::int64_t dx = std::int64_t{q.uFixed} - p.uFixed, dy = std::int64_t{q.vFixed} - p.vFixed;
    value = dx * ((y0 << kSubpixelBits) - p.vFixed) - dy * ((x0 << kSubpixelBits) - p.uFixed);
    const bool inclusive = dy > 0 || (dy == 0 && dx < 0);
    if (!inclusive) value -= 1;  // then value ≥ 0 means strictly inside
    stepX = -dy << kSubpixelBits;
    stepY = dx << kSubpixelBits;
  }
};

class Rasteriser {
 public:
  Rasteriser(RasterView& view) : view_(view) {}

  void triangle(Projected a, Projected b, Projected c, std::int32_t face) {
    const std::int64_t area = (std::int64_t{b.uFixed} - a.uFixed) * (std::int64_t{c.vFixed} - a.vFixed) -
                              (std::int64_t{b.vFixed} - a.vFixed) * (std::int64_t{c.uFixed} - a.uFixed);
    // Seen from the camera (image Y down) a front face turns the other way: negative area.
    if (area >= 0) return;
    std::swap(b, c);
    const int x0 = std::max(0, ceilPixel(std::min({a.uFixed, b.uFixed, c.uFixed})));
    const int x1 = std::min(view_.width - 1, floorPixel(std::max({a.uFixed, b.uFixed, c.uFixed})));
    const int y0 = std::max(0, ceilPixel(std::min({a.vFixed, b.vFixed, c.vFixed})));
    const int y1 = std::min(view_.height - 1, floorPixel(std::max({a.vFixed, b.vFixed, c.vFixed})));
    if (x0 > x1 || y0 > y1) return;

    // 1/z is affine over the image for a plane: its gradient from the exact projections.
    const double du1 = double{b.u} - a.u, dv1 = double{b.v} - a.v, dw1 = double{b.inverseDepth} - a.inverseDepth;
    const double du2 = double{c.u} - a.u, dv2 = double{c.v} - a.v, dw2 = double{c.inverseDepth} - a.inverseDepth;
    const double det = du1 * dv2 - dv1 * du2;
    double gu = 0, gv = 0;
    if (std::abs(det) > 1e-12) gu = (dw1 * dv2 - dw2 * dv1) / det, gv = (dw2 * du1 - dw1 * du2) / det;
    const float wMin = std::min({a.inverseDepth, b.inverseDepth, c.inverseDepth}), wMax = std::max({a.inverseDepth, b.inverseDepth, c.inverseDepth});

    Edge e0(b, c, x0, y0), e1(c, a, x0, y0), e2(a, b, x0, y0);
    double wRow = a.inverseDepth + gu * (x0 - double{a.u}) + gv * (y0 - double{a.v});
    for (int y = y0; y <= y1; ++y) {
      std::int64_t v0 = e0.value, v1 = e1.value, v2 = e2.value;
      double w = wRow;
      float* depth = view_.inverseDepth.data() + static_cast<std::size_t>(y) * view_.width;
      std::int32_t* faces = view_.face.data() + static_cast<std::size_t>(y) * view_.width;
      for (int x = x0; x <= x1; ++x) {
        if ((v0 | v1 | v2) >= 0) {
          const float wf = std::clamp(static_cast<float>(w), wMin, wMax);
          if (wf > depth[x]) depth[x] = wf, faces[x] = face;
        }
        v0 += e0.stepX, v1 += e1.stepX, v2 += e2.stepX;
        w += gu;
      }
      e0.value += e0.stepY, e1.value += e1.stepY, e2.value += e2.stepY;
      wRow += gv;
    }
  }

 private:
  static int ceilPixel(std::int32_t fixed) { return (fixed + (1 << kSubpixelBits) - 1) >> kSubpixelBits; }
  static int floorPixel(std::int32_t fixed) { return fixed >> kSubpixelBits; }

  RasterView& view_;
};

/// The part of triangle a, b, c (camera frame) in front of the near plane: 0, 3 or 4 points, in
/// the triangle's turning order. Each new point is computed from its edge's ends taken in index
/// order, so that the triangle across the edge gets the same point.
int clipToNearPlane(const std::array<Eigen::Vector3f, 3>& p, const std::array<int, 3>& index, std::array<Eigen::Vector3f, 4>& out) {
  int n = 0;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    const bool inI = p[i].z() >= kNearPlane, inJ = p[j].z() >= kNearPlane;
    if (inI) out[n++] = p[i];
    if (inI != inJ) {
      const bool ordered = index[i] < index[j];
      const Eigen::Vector3f& s = ordered ? p[i] : p[j];
      const Eigen::Vector3f& e = ordered ? p[j] : p[i];
      const float t = static_cast<float>((kNearPlane - s.z()) / (e.z() - s.z()));
      Eigen::Vector3f q = s + t * (e - s);
      q.z() = static_cast<float>(kNearPlane);
      out[n++] = q;
    }
  }
  return n;
}

}  // namespace

RenderMesh prepareForRendering(const geom::TriangleMesh& mesh, std::string_view what) {
  geom::checkIndices(mesh, what);
  const Eigen::Index nv = mesh.nVertices();
  if (mesh.normals.rows() != 0 && mesh.normals.rows() != nv) {
    throw InvalidInput(std::string(what) + ": " + std::to_string(mesh.normals.rows()) + " normals for " + std::to_string(nv) + " vertices");
  }
  if (mesh.colours.rows() != 0 && mesh.colours.rows() != nv) {
    throw InvalidInput(std::string(what) + ": " + std::to_string(mesh.colours.rows()) + " colours for " + std::to_string(nv) + " vertices");
  }
  RenderMesh r{mesh.vertices, mesh.faces, geom::Vertices(mesh.nFaces(), 3), mesh.normals, mesh.colours};
  for (Eigen::Index f = 0; f < mesh.nFaces(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.faces(f, 0)), b = mesh.vertices.row(mesh.faces(f, 1)),
                          c = mesh.vertices.row(mesh.faces(f, 2));
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double length = n.norm();
    r.faceNormals.row(f) = length > 0.0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
  }
  return r;
}

void checkRenderable(const CameraIntrinsics& c) {
  if (c.width <= 0 || c.height <= 0 || c.width > 16384 || c.height > 16384) {
    throw InvalidInput("synthetic sensor: image size " + std::to_string(c.width) + "×" + std::to_string(c.height) +
                       ", expected 1 to 16384 px each way");
  }
  if (!(c.fx > 0.0) || !(c.fy > 0.0) || !std::isfinite(c.cx) || !std::isfinite(c.cy)) {
    throw InvalidInput("synthetic sensor: focal lengths " + std::to_string(c.fx) + ", " + std::to_string(c.fy) +
                       " px, expected positive, and a finite principal point");
  }
  for (double k : c.distortion) {
    if (k != 0.0) throw InvalidInput("synthetic sensor: the camera has lens distortion, which it does not render; expected all five coefficients 0");
  }
}

void rasterise(const RenderMesh& mesh, const CameraIntrinsics& camera, const Eigen::Isometry3d& cameraToWorld, RasterView& view) {
  checkRenderable(camera);
  view.width = camera.width, view.height = camera.height;
  const std::size_t nPixels = static_cast<std::size_t>(camera.width) * camera.height;
  view.inverseDepth.assign(nPixels, 0.0f);
  view.face.assign(nPixels, -1);

  const Eigen::Isometry3d worldToCamera = cameraToWorld.inverse(Eigen::Isometry);
  view.worldToCamera = worldToCamera.linear();
  const Eigen::Matrix3f rotation = worldToCamera.linear().cast<float>();
  const Eigen::Vector3f translation = worldToCamera.translation().cast<float>();
  const Eigen::Index nv = mesh.vertices.rows();
  view.cameraVertices.resize(static_cast<std::size_t>(nv));
  std::vector<Projected>& projected = view.projected;
  projected.resize(static_cast<std::size_t>(nv));
  for (Eigen::Index i = 0; i < nv; ++i) {
    const Eigen::Vector3f p = rotation * mesh.vertices.row(i).transpose().cast<float>() + translation;
    view.cameraVertices[static_cast<std::size_t>(i)] = p;
    projected[static_cast<std::size_t>(i)] = p.z() >= kNearPlane ? project(p, camera) : Projected{};
  }

  Rasteriser raster(view);
  const Eigen::Index nf = mesh.faces.rows();
  for (Eigen::Index f = 0; f < nf; ++f) {
    const std::array<int, 3> index{mesh.faces(f, 0), mesh.faces(f, 1), mesh.faces(f, 2)};
    const int nInFront = int{projected[index[0]].inFront} + projected[index[1]].inFront + projected[index[2]].inFront;
    const auto face = static_cast<std::int32_t>(f);
    if (nInFront == 3) {
      raster.triangle(projected[index[0]], projected[index[1]], projected[index[2]], face);
    } else if (nInFront > 0) {
      std::array<Eigen::Vector3f, 4> clipped;
      const int n = clipToNearPlane({view.cameraVertices[index[0]], view.cameraVertices[index[1]], view.cameraVertices[index[2]]}, index, clipped);
      const Projected p0 = project(clipped[0], camera);
      for (int k = 1; k + 1 < n; ++k) raster.triangle(p0, project(clipped[k], camera), project(clipped[k + 1], camera), face);
    }
  }
}

}  // namespace sartor::scan
