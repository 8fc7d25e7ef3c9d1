#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <string_view>
#include <vector>

#include "sartor/geom/mesh.hpp"
#include "sartor/scan/camera_intrinsics.hpp"

namespace sartor::scan {

/// A mesh prepared once for rendering many views: its faces' unit normals computed.
/// Project frame (mm, Y up); faces counter-clockwise seen from outside.
struct RenderMesh {
  geom::Vertices vertices;      ///< #V×3 (mm)
  geom::Triangles faces;        ///< #F×3
  geom::Vertices faceNormals;   ///< #F×3 unit outward normals; zero for a degenerate face
  geom::Vertices vertexNormals; ///< #V×3 unit vertex normals (for shading), or empty
  geom::Colours colours;        ///< #V×3 vertex colours, or empty
};

/// The mesh prepared for rendering. Throws sartor::InvalidInput, naming the mesh as `what`,
/// for an out-of-range index, a vertex that is not finite, or normals or colours whose count is
/// not the vertices'. O(#V + #F).
[[nodiscard]] RenderMesh prepareForRendering(const geom::TriangleMesh& mesh, std::string_view what = "mesh");

/// A vertex's projection in a RasterView: pixel position, exact and in fixed point (1/16 px),
/// and 1/z (1/mm); meaningful only where inFront (in front of the near plane).
struct ProjectedVertex {
  float u = 0, v = 0, inverseDepth = 0;
  std::int32_t uFixed = 0, vFixed = 0;
  bool inFront = false;
};

/// The exact view of a mesh from a pinhole camera: per pixel, the nearest front-facing surface
/// on the pixel's centre ray. Pixel (u, v) sees the ray ((u − cx) / fx, (v − cy) / fy, 1) in the
/// camera frame (OpenCV axes: X right, Y down, Z forward, mm).
struct RasterView {
  int width = 0;
  int height = 0;
  std::vector<float> inverseDepth;  ///< 1 / z (1/mm) of the surface seen, 0 where none
  std::vector<std::int32_t> face;   ///< the face seen, −1 where none
  /// Camera-frame vertex positions (mm) of the last render, for shading.
  std::vector<Eigen::Vector3f> cameraVertices;
  std::vector<ProjectedVertex> projected;  ///< of the last render's vertices
  Eigen::Matrix3d worldToCamera = Eigen::Matrix3d::Identity();  ///< rotation part, for normals

  /// The exact depth z (mm, the camera frame's Z) seen at pixel index i = v·width + u, 0 where none.
  [[nodiscard]] double depth(std::size_t i) const { return inverseDepth[i] > 0.0f ? 1.0 / inverseDepth[i] : 0.0; }
};

/// Throws sartor::InvalidInput unless `camera` can be rendered: a size of 1 to 16384 px each
/// way, positive focal lengths, a finite principal point and no lens distortion.
void checkRenderable(const CameraIntrinsics& camera);

/// Renders `mesh` seen by `camera` at `cameraToWorld` (the camera frame's pose in the project
/// frame, mm) into `view`, reusing its storage: a z-buffer rasteriser over the triangles in
/// fixed point (1/16 px, watertight: a pixel centre on an edge shared by two triangles belongs to
/// exactly one), back faces culled, triangles crossing the camera's near plane (10 mm) clipped.
/// The depth is perspective-correct: 1/z interpolated linearly over the image from the exact
/// vertex projections. Lens distortion is not rendered: throws as checkRenderable for a
/// camera with any. One thread; O(#V + #F + covered pixels).
void rasterise(const RenderMesh& mesh, const CameraIntrinsics& camera, const Eigen::Isometry3d& cameraToWorld, RasterView& view);

}  // namespace sartor::scan
