#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "sartor/scan/board.hpp"
#include "sartor/scan/board_image.hpp"
#include "sartor/scan/board_layout.hpp"
#include "sartor/scan/camera_intrinsics.hpp"

namespace sartor::scan {

/// How BoardRenderer draws.
struct BoardRenderOptions {
  /// Samples per pixel (anti-aliasing), rounded up to a Fibonacci number (… 34, 55, 89, 144).
  int samplesPerPixel = 89;
  uint8_t black = 25;      ///< the grey of the board's black
  uint8_t white = 230;     ///< the grey of the paper
  uint8_t background = 110;  ///< the grey beyond the paper
};

/// Synthesises images of a calibration board as a camera with known intrinsics and lens
/// distortion sees it, for tests and training without a camera. Each output pixel is mapped
/// back: each of its samples (a Fibonacci lattice, so that no edge is snapped to a sub-pixel
/// step) is undistorted to a ray (cv::undistortPoints at the pixel's corners, interpolated
/// between them), the ray meets the board's plane, and the board's colour there is averaged
/// over the samples. No noise: the image is exact up to the anti-aliasing and 8-bit grey, so a
/// test adds noise where it measures it. Construction undistorts the pixel corners once; a
/// render costs about 0.2 s at 640×480 with 89 samples a pixel.
class BoardRenderer {
 public:
  explicit BoardRenderer(const CameraIntrinsics& camera, const BoardRenderOptions& options = {});

  /// The board seen at `boardToCamera` (board frame → camera frame, mm; OpenCV's camera axes:
  /// X right, Y down, Z forward), named `name`.
  [[nodiscard]] BoardImage render(const CalibrationBoard& board, const Eigen::Isometry3d& boardToCamera, const std::string& name = {}) const;

  [[nodiscard]] const CameraIntrinsics& camera() const { return camera_; }

 private:
  CameraIntrinsics camera_;
  BoardRenderOptions options_;
  std::vector<double> rays_;  ///< per pixel corner (width+1 × height+1): the undistorted x/z, y/z
  std::vector<Eigen::Vector2d> samples_;  ///< the samples' offsets within a pixel, in [0, 1)²
};

}  // namespace sartor::scan
