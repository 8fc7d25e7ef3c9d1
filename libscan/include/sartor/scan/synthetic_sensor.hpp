#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <vector>

#include "sartor/geom/mesh.hpp"
#include "sartor/scan/camera_intrinsics.hpp"
#include "sartor/scan/depth_frame.hpp"
#include "sartor/scan/depth_rasteriser.hpp"
#include "sartor/scan/structured_light_model.hpp"

namespace sartor::scan {

/// A PrimeSense-like depth camera (Kinect v1, Xtion): 640×480, 570.3 px focal length (58.5°
/// across), principal point at the image centre, no distortion.
[[nodiscard]] CameraIntrinsics primeSenseIntrinsics();

/// The camera-to-world pose of a camera at `eye` looking at `target` (project frame, mm), its
/// image's up (−Y of the camera frame) towards `up`. Throws sartor::InvalidInput when eye and
/// target coincide or the view is along `up`.
[[nodiscard]] Eigen::Isometry3d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                                       const Eigen::Vector3d& up = Eigen::Vector3d::UnitY());

struct SyntheticSensorOptions {
  CameraIntrinsics intrinsics = primeSenseIntrinsics();
  StructuredLightModel model;
  bool colour = true;    ///< render a registered colour image
  bool infrared = true;  ///< render a registered infrared image
  /// The surface's colour where the mesh has no vertex colours: a skin-like grey.
  std::array<std::uint8_t, 3> surfaceColour{198, 178, 166};
  /// Infrared of a surface facing the sensor at 1 m; it falls as cos(incidence) / z², at most 1023.
  double infraredAt1m = 600.0;
};

/// A structured-light depth sensor simulated on a mesh: the exact view from a z-buffer
/// rasteriser (see rasterise), then the error model (see StructuredLightModel) applied per pixel.
/// Colour is the vertex colours (else surfaceColour) lit from the sensor, infrared a speckle-free
/// intensity; both where the surface is seen, dropouts or not, black elsewhere.
/// Keeps its buffers between frames: reuse one sensor for a sequence. Not thread-safe.
///
///     const RenderMesh body = prepareForRendering(buildMannequin(defaultMannequin(Sex::Female)));
///     SyntheticSensor sensor;                            // PrimeSense-like, the error model
///     const DepthFrame frame = sensor.render(body, lookAt({0, 1000, 1500}, {0, 1000, 0}));
///     // frame.depth.at(320, 240): the body's front at waist height, about 1395 mm, with noise
class SyntheticSensor {
 public:
  /// Throws sartor::InvalidInput for intrinsics the rasteriser refuses or a model out of range.
  explicit SyntheticSensor(SyntheticSensorOptions options = {});

  [[nodiscard]] const SyntheticSensorOptions& options() const { return options_; }

  /// The frame the sensor gives of `mesh` from `cameraToWorld` (camera frame in the project
  /// frame, mm). The noise depends on the model's seed and `frameIndex` only. One thread;
  /// O(#V + #F + pixels).
  [[nodiscard]] DepthFrame render(const RenderMesh& mesh, const Eigen::Isometry3d& cameraToWorld,
                                  std::int64_t frameIndex = 0, std::int64_t timestampUs = 0);

  /// The exact view the last render was made from: 1/z and face per pixel.
  [[nodiscard]] const RasterView& exactView() const { return view_; }

 private:
  void applyModel(const RenderMesh& mesh, DepthFrame& frame, std::int64_t frameIndex);
  void shade(const RenderMesh& mesh, DepthFrame& frame) const;

  SyntheticSensorOptions options_;
  RasterView view_;
  std::vector<float> depth_;            // exact z per pixel (mm), 0 where no surface
  std::vector<std::uint8_t> silhouette_;  // 1 within the silhouette band
  std::vector<std::uint8_t> scratch_;
};

/// One frame of `mesh` seen from `cameraToWorld`: a SyntheticSensor used once.
[[nodiscard]] DepthFrame renderDepthFrame(const geom::TriangleMesh& mesh, const Eigen::Isometry3d& cameraToWorld,
                                          const SyntheticSensorOptions& options = {});

}  // namespace sartor::scan
