#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "sartor/geom/mesh.hpp"
#include "sartor/geom/progress.hpp"
#include "sartor/scan/depth_frame.hpp"

namespace sartor::scan {

struct TsdfOptions {
  double voxelSize = 2.0;   ///< mm, the grid's spacing
  double truncation = 8.0;  ///< mm, the band either side of the surface that a frame writes; at least 2 voxels
  double maxWeight = 64.0;  ///< a voxel's weight stops growing there: later frames still move it
  double maxDepth = 4000.0;  ///< mm, returns beyond it are not fused
  /// Fuse the frames' registered colour too: each voxel within half the truncation of a
  /// frame's surface averages that pixel's colour in (12 more bytes a voxel).
  bool colour = false;
};

/// A truncated signed distance volume (Curless and Levoy 1996, as KinectFusion fuses depth
/// frames: Newcombe et al. 2011): a dense grid over a box of the subject's frame, each voxel
/// the running weighted mean of its signed distance to the surface along the sensor's rays,
/// divided by the truncation and clamped to [−1, 1] (positive in front of the surface, in
/// the free space a frame sees), and the weight of the frames that saw it.
///
///     TsdfVolume volume(Eigen::AlignedBox3d(lo, hi));
///     for (const TurntableView& v : views) volume.integrate(v.frame, v.cameraPoseInSubject);
///     const geom::TriangleMesh surface = volume.extractSurface();
class TsdfVolume {
 public:
  /// The grid covering `bounds` (mm, subject frame). Throws sartor::InvalidInput for an empty
  /// box, a voxel size or truncation out of range (truncation under two voxels), or a grid of
  /// more than 400 million voxels (3.2 GB).
  explicit TsdfVolume(const Eigen::AlignedBox3d& bounds, TsdfOptions options = {});

  [[nodiscard]] const TsdfOptions& options() const { return options_; }
  [[nodiscard]] Eigen::Vector3i dimensions() const { return dims_; }
  /// The centre of voxel (i, j, k) in the subject frame (mm).
  [[nodiscard]] Eigen::Vector3d voxelCentre(int i, int j, int k) const { return origin_ + options_.voxelSize * Eigen::Vector3d(i, j, k); }

  /// Fuses one depth frame seen from `cameraToSubject` (camera frame, OpenCV's axes: X right,
  /// Y down, Z forward, in the subject frame, mm). Each voxel in the camera's view is projected
  /// through the frame's intrinsics, lens distortion included; where its pixel has a return d
  /// and the voxel lies at most the truncation behind it, its signed distance along the ray,
  /// (d − z)·|ray| / truncation clamped to 1, is averaged in with weight 1 (and the pixel's
  /// colour, where the frame has registered colour and options.colour is set). Throws
  /// sartor::InvalidInput for a malformed frame. O(#voxels).
  void integrate(const DepthFrame& frame, const Eigen::Isometry3d& cameraToSubject);

  /// The voxel's normalised signed distance in [−1, 1] and its weight (0: never seen).
  [[nodiscard]] float distance(int i, int j, int k) const { return tsdf_[index(i, j, k)]; }
  [[nodiscard]] float weight(int i, int j, int k) const { return weight_[index(i, j, k)]; }

  /// The zero level set between seen voxels, by surface nets (Gibson 1998, as naive dual
  /// contouring): one vertex in each cell whose eight corners were seen and change sign, at the
  /// mean of the surface's crossings of its edges, and two triangles across each crossed grid
  /// edge, joining the four cells round it (neighbouring cells share their vertices, so that
  /// the surface has no cracks); faces counter-clockwise seen from the free side. Open where
  /// the frames never saw both sides of the surface. O(#voxels).
  [[nodiscard]] geom::TriangleMesh extractSurface(const geom::Progress& progress = {}) const;

  /// The fused colour at `p` (subject frame, mm): the trilinear mean of the coloured corners of
  /// the cell round it, or where none is, of the nearest coloured voxel within three voxels;
  /// none where nothing near was seen in colour, or the volume fuses no colour.
  [[nodiscard]] std::optional<std::array<std::uint8_t, 3>> colourAt(const Eigen::Vector3d& p) const;

 private:
  [[nodiscard]] std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * static_cast<std::size_t>(dims_.y()) + static_cast<std::size_t>(j)) * static_cast<std::size_t>(dims_.x()) +
           static_cast<std::size_t>(i);
  }

  TsdfOptions options_;
  Eigen::Vector3d origin_;  // centre of voxel (0, 0, 0)
  Eigen::Vector3i dims_;
  std::vector<float> tsdf_;
  std::vector<float> weight_;
  std::vector<std::array<float, 3>> colour_;  // RGB, where options_.colour
  std::vector<float> colourWeight_;
};

}  // namespace sartor::scan
