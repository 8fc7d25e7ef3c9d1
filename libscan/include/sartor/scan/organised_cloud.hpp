#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "sartor/scan/camera_intrinsics.hpp"
#include "sartor/scan/depth_frame.hpp"

namespace sartor::scan {

/// Depth (mm) along the camera's Z axis as a float, 0 where there is no return: what temporal
/// averaging gives, finer than the sensor's millimetre.
using FloatDepthImage = Image<float, 1>;

/// The points a depth camera saw, one per pixel, in the camera frame (mm; OpenCV's axes: X
/// right, Y down, Z forward), kept in the image's order so that pixel neighbours are point
/// neighbours. Point (u, v) is points[v·width + u]; it is NaN (all three coordinates) where the
/// pixel had no return or was out of range, PCL's convention. Coordinates are floats: at the
/// 0.5–10 m of a depth camera their precision (under 0.001 mm) is far below the sensor's, and
/// they halve the memory a frame streams through.
struct OrganisedCloud {
  int width = 0;
  int height = 0;
  std::vector<Eigen::Vector3f> points;   ///< width·height, mm, NaN where no return
  std::vector<Eigen::Vector3f> normals;  ///< width·height unit normals towards the sensor, NaN where undefined; empty when not asked
  ColourImage colour;                    ///< the frame's registered colour, or empty

  [[nodiscard]] std::size_t nPixels() const { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height); }
  [[nodiscard]] std::size_t index(int u, int v) const { return static_cast<std::size_t>(v) * width + u; }
  [[nodiscard]] const Eigen::Vector3f& point(int u, int v) const { return points[index(u, v)]; }
  [[nodiscard]] bool valid(std::size_t i) const { return points[i].z() == points[i].z(); }  // false for NaN
  [[nodiscard]] bool valid(int u, int v) const { return valid(index(u, v)); }
  [[nodiscard]] bool hasNormals() const { return !normals.empty(); }
  /// Number of points with a return. O(#pixels).
  [[nodiscard]] std::size_t nValid() const;
};

/// How normals are estimated from the organised neighbourhood.
///
/// Definition (the average 3D gradient of PCL's IntegralImageNormalEstimation, kept off depth
/// discontinuities). A gap between two 4-neighbouring pixels is broken when either has no
/// return or their depths differ by more than maxDepthChange times their mean. With P(u, v) the
/// point of pixel (u, v) and r = radius, the horizontal pair of row w at column u is
/// Σₖ₌₁..ᵣ P(u+k, w) − Σₖ₌₁..ᵣ P(u−k, w) (r times the vector between the centroids of the r
/// points left and the r right of the column), counted only when none of the 2r gaps from
/// u−r to u+r is broken; the horizontal tangent at (u, v) is the sum of the counted pairs of the
/// rows v−r … v+r. The vertical tangent is the same over the columns u−r … u+r with the r points
/// below against the r above. The normal is the normalised cross product of the two tangents,
/// oriented towards the sensor (n · P < 0). It is NaN where the pixel's own row pair or column
/// pair does not count (so that every counted pair joins the pixel through unbroken gaps), where
/// fewer than r + 1 pairs count in either direction, and within r pixels of the image's border.
/// Centroids of r points average out the sensor's depth steps, which a difference of two single
/// points (a Prewitt operator) leaves in the normal. The column sums slide down the image, so
/// that the cost grows only with the r-point sums along each row. Work is kept to each row's
/// span of returns.
struct NormalOptions {
  int radius = 5;                ///< r (px), at least 1; 5 (±9 mm at 1 m) smooths the sensor's depth steps to ~0.4°
  double maxDepthChange = 0.03;  ///< a gap breaks beyond this fraction of the depth; 0.03 passes a surface seen at up to ~86° at 570 px focal length
};

struct CloudOptions {
  double minDepth = 0.0;  ///< mm; nearer returns are dropped
  double maxDepth = std::numeric_limits<double>::infinity();  ///< mm; farther returns are dropped
  bool normals = true;    ///< estimate normals (see NormalOptions)
  NormalOptions normal;
  bool colour = true;     ///< copy the frame's registered colour into the cloud
};

/// Turns depth frames into organised clouds. Each pixel's ray (x/z, y/z) is taken once per
/// intrinsics and cached: by the pinhole formula ((u − cx)/fx, (v − cy)/fy) when the camera has
/// no distortion, else the undistorted ray of the pixel (cv::undistortPoints). A point is then
/// z times its ray, with z the depth (mm). Reuse one builder for a sequence (and pass the same
/// cloud to build into): no allocation per frame once the sizes are set. Not thread-safe.
/// Cost (tests/bench/bench_depth_points, one core of the project's 2-core machine): a 640×480
/// frame of a standing body at 1.5 m about 1.9 ms with normals and 0.55 ms without; a frame with
/// a return at every pixel 3.2 ms with normals.
///
///     OrganisedCloudBuilder builder;                   // defaults: normals of radius 5 px
///     OrganisedCloud cloud;
///     builder.build(frame, cloud);                     // frame: a DepthFrame from any source
///     // cloud.point(320, 240): the point the centre pixel saw (mm), NaN if no return
class OrganisedCloudBuilder {
 public:
  /// Throws sartor::InvalidInput for a radius below 1, a negative maxDepthChange or an empty
  /// depth range.
  explicit OrganisedCloudBuilder(CloudOptions options = {});

  [[nodiscard]] const CloudOptions& options() const { return options_; }

  /// The cloud of a frame, through its intrinsics. Throws sartor::InvalidInput, naming the
  /// frame, for an empty frame or one checkFrame refuses, or intrinsics without a positive
  /// focal length. O(#pixels), plus O(#pixels) undistortions when the intrinsics change.
  void build(const DepthFrame& frame, OrganisedCloud& cloud);
  /// The same from float depth (mm, 0 for no return), e.g. an average of several frames.
  void build(const FloatDepthImage& depth, const CameraIntrinsics& intrinsics, OrganisedCloud& cloud);

  /// The cached rays: (x/z, y/z) of pixel (u, v) at index v·width + u.
  [[nodiscard]] const std::vector<float>& raysX() const { return raysX_; }
  [[nodiscard]] const std::vector<float>& raysY() const { return raysY_; }

 private:
  void prepareRays(const CameraIntrinsics& intrinsics);
  void finish(OrganisedCloud& cloud);
  void estimateNormals(OrganisedCloud& cloud);

  CloudOptions options_;
  CameraIntrinsics rayIntrinsics_;  // the intrinsics the rays were made for
  bool haveRays_ = false;
  bool separable_ = false;  // no distortion: x/z by column, y/z by row
  std::vector<float> raysX_, raysY_;
  std::vector<float> z_;   // the depth (mm), 0 where no return in range
  std::vector<float> xy_;  // the normal estimation's ring of x and y rows (see estimateNormals)
  std::vector<std::uint8_t> gh_, gv_;  // 1 where the gap to the right / lower neighbour breaks the surface
  std::vector<float> work_;       // the normal estimation's rows of sums (see estimateNormals)
  std::vector<std::uint8_t> brokenRun_;  // a row of "a broken gap among the next r"
  std::vector<int> first_, last_;  // per row, the first and last column with a return
  std::vector<std::pair<int, int>> slotRange_;  // per ring slot, the columns it may be non-zero in
};

/// The cloud of one frame with the given options: an OrganisedCloudBuilder used once.
[[nodiscard]] OrganisedCloud organisedCloud(const DepthFrame& frame, const CloudOptions& options = {});

}  // namespace sartor::scan
