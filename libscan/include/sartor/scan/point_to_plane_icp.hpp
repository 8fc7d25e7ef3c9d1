#pragma once

#include <Eigen/Geometry>

#include "sartor/scan/point_cloud.hpp"

namespace sartor::scan {

struct IcpOptions {
  int maxIterations = 40;
  double maxPairDistance = 50.0;   ///< mm: pairs further apart are not used at first
  double rejectBeyondRms = 3.0;    ///< then pairs further than this many times the last RMS residual are not used
  double minNormalCos = 0.5;       ///< pairs whose normals differ by more (60°) are not used
  int sampleEvery = 4;             ///< of the source's points, every n-th is paired
  double converged = 1e-4;         ///< stop when a step moves by less (rad, and mm / 1000)
};

/// What an ICP gave: the motion of the source onto the target (subject frame), its residual.
struct IcpResult {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();  ///< applied to the source's points
  double rms = 0.0;       ///< mm, point-to-plane, over the pairs of the last iteration
  std::size_t pairs = 0;  ///< of the last iteration
  int iterations = 0;
  bool converged = false;  ///< the last step was under options.converged
};

/// Point-to-plane ICP (Chen and Medioni 1992; linearised as Low 2004): the rigid motion that
/// brings `source` onto `target`, starting from `initial`. Each iteration pairs every
/// sampleEvery-th source point (moved by the motion so far) with its nearest target point
/// (nanoflann k-d tree), keeps pairs near enough and with agreeing normals, and solves the
/// small-angle 6×6 normal equations of Σ ((R p + t − q) · n_q)². The target needs normals
/// (the source's are used only to reject pairs, when it has them). Throws sartor::InvalidInput
/// for a target without normals or either cloud empty.
[[nodiscard]] IcpResult pointToPlaneIcp(const PointCloud& source, const PointCloud& target, const Eigen::Isometry3d& initial = Eigen::Isometry3d::Identity(),
                                        const IcpOptions& options = {});

}  // namespace sartor::scan
