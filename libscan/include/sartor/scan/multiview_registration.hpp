#pragma once

#include <Eigen/Geometry>

#include <cstddef>
#include <string>
#include <vector>

#include "sartor/geom/progress.hpp"
#include "sartor/scan/point_cloud.hpp"

namespace sartor::scan {

struct RegistrationOptions {
  int maxRounds = 40;
  std::size_t pointsPerView = 1500;  ///< of each view's points, this many evenly spread are paired
  double maxPairDistance = 50.0;     ///< mm: pairs further apart are not used at first
  double rejectBeyondRms = 3.0;      ///< then pairs further than this many times the views' median residual
  double minNormalCos = 0.5;         ///< pairs whose normals differ by more (60°) are not used
  double converged = 0.05;           ///< stop when no view's step is over this (degrees, and mm)
  /// A view whose residual is over this many times the views' median, or whose points lie on
  /// the others' surface less often than poorOverlap times the views' median share (or than
  /// minOverlap), is reported as not registered: a subject that moved (the arms lowered 60 mm
  /// in one view of 48: its share 0.72 of the median, the others' at least 0.88, their
  /// residuals alike).
  double poorResidual = 3.0;
  double poorOverlap = 0.8;
  double minOverlap = 0.2;
};

/// What registration made of one view.
struct ViewRegistration {
  /// The motion of the view's points in the subject's frame: its refined pose is
  /// correction · (the pose it had). The identity for the first view, which holds the frame.
  Eigen::Isometry3d correction = Eigen::Isometry3d::Identity();
  Eigen::Vector3d middle = Eigen::Vector3d::Zero();  ///< mm, the mean of its points at the pose it had
  /// How far the correction moves the view: its angle (degrees), and the shift of its middle (mm).
  [[nodiscard]] double angleDeg() const;
  [[nodiscard]] double shiftMm() const { return (correction * middle - middle).norm(); }
  double rms = 0.0;       ///< mm, point-to-plane, to the other views, over the pairs of the last round
  std::size_t pairs = 0;  ///< of the last round
  double overlap = 0.0;   ///< of its paired points' share of those it offered, in the last round
  bool registered = true;
  std::string problem;  ///< why not, where not
};

struct Registration {
  std::vector<ViewRegistration> views;
  int rounds = 0;
  bool converged = false;
  double medianRms = 0.0;      ///< mm, of the views' residuals
  double medianOverlap = 0.0;  ///< of the views' overlaps
};

/// The views' poses refined together, each against all the others at once (simultaneous
/// multi-view point-to-plane ICP: Chen and Medioni 1992 for the pairs, Bergevin et al. 1996
/// for registering every view to all the others, so that no error accumulates round the
/// subject as it does when each view is registered to the one before). `views` holds each
/// view's points with normals in the subject's frame at the pose calibration gave; the first
/// view stays where it is and holds the frame. Each round pairs pointsPerView points of every
/// other view with the nearest point of another view (one k-d tree of all the views' points
/// as they are), keeps pairs near enough and with agreeing normals, and solves for each view
/// the small-motion 6×6 normal equations of Σ ((R (p − c) + c + t − q) · n_q)² about its
/// centroid c; every view then moves at once. Stops when no step is over options.converged.
/// A view unlike the others (the subject moved while it was taken) keeps a large residual or
/// few pairs: it is marked not registered, with the reason. Throws sartor::InvalidInput for
/// fewer than two views, a view without normals, or options out of range; sartor::Cancelled
/// through `progress`.
[[nodiscard]] Registration registerViews(const std::vector<PointCloud>& views, const RegistrationOptions& options = {},
                                         const geom::Progress& progress = {});

}  // namespace sartor::scan
