#pragma once
// Synthetic views of calibration boards for the calibration tests: a camera with known
// intrinsics and distortion, and a spread of board poses.
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "sartor/scan/board.hpp"
#include "sartor/scan/board_detection.hpp"
#include "sartor/scan/camera_intrinsics.hpp"

namespace sartor::testing {

/// The truth the synthetic calibrations must recover: 640×480, fx ≠ fy, an off-centre principal
/// point, barrel distortion with some tangential.
inline scan::CameraIntrinsics trueCamera() {
  return {640, 480, 600.0, 603.0, 318.5, 241.2, {-0.12, 0.04, 0.0008, -0.0005, 0.0}};
}

inline double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

/// Board frame → camera frame: the board's centre at `centreInCamera` (mm), turned by `rx`, `ry`,
/// `rz` (degrees, about the camera's X, then Y, then Z), its front towards the camera.
inline Eigen::Isometry3d boardPose(const scan::CalibrationBoard& board, double rx, double ry, double rz, const Eigen::Vector3d& centreInCamera) {
  const std::vector<Eigen::Vector3d> corners = scan::boardCorners(board);
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& c : corners) centre += c;
  centre /= static_cast<double>(corners.size());
  // ChArUco's board frame has Y up on the printed board: turn it over the X axis so that it faces
  // the camera the right way up like the chessboard.
  const Eigen::Matrix3d facing = board.kind == scan::BoardKind::Charuco ? Eigen::Matrix3d::Identity()
                                                                        : Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(radians(rz), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(radians(ry), Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(radians(rx), Eigen::Vector3d::UnitX()))
                                .toRotationMatrix() *
                            facing;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = r;
  pose.translation() = centreInCamera - r * centre;
  return pose;
}

/// Twenty-five poses of a 250 mm board 0.3–0.4 m from the camera (× `scale`), tilted up to 40°
/// and moved about the image so that corners reach its edges, where distortion shows (farther,
/// the distortion is poorly seen and the noisy calibrations miss the principal point by 2–3 px).
inline std::vector<Eigen::Isometry3d> calibrationPoses(const scan::CalibrationBoard& board, double scale = 1.0) {
  struct P { double rx, ry, rz, x, y, z; };
  const std::vector<P> poses{{0, 0, 0, 0, 0, 336},       {25, 0, 5, 0, 0, 344},      {-25, 0, -5, 0, 0, 344},
                             {0, 30, 0, 0, 0, 352},      {0, -30, 3, 0, 0, 352},     {20, 20, 10, -48, -36, 344},
                             {-20, 20, -10, 48, -36, 344}, {20, -20, -10, -48, 36, 344}, {-20, -20, 10, 48, 36, 344},
                             {10, -35, 0, -32, 0, 368},  {-35, 10, 0, 0, 32, 368},   {15, 15, 30, 0, 0, 384},
                             {0, 0, -20, 40, 28, 312},   {30, -10, 0, -40, -24, 328}, {-10, 30, 45, 16, -16, 400},
                             {40, 0, 0, 0, -20, 376},    {-40, 0, 0, 0, 20, 376},    {0, 40, 0, -28, 0, 376},
                             {0, -40, 0, 28, 0, 376},    {30, 30, -15, -24, -20, 360}, {-30, 30, 15, 24, -20, 360},
                             {30, -30, 15, -24, 20, 360}, {-30, -30, -15, 24, 20, 360}, {0, 0, 90, 0, 0, 368},
                             {25, 25, 80, 0, 0, 384}};
  std::vector<Eigen::Isometry3d> out;
  for (const P& p : poses) out.push_back(boardPose(board, p.rx, p.ry, p.rz, scale * Eigen::Vector3d(p.x, p.y, p.z)));
  return out;
}

}  // namespace sartor::testing
