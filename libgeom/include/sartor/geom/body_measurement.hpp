#pragma once

#include <memory>

#include "sartor/geom/girth.hpp"
#include "sartor/geom/landmarks.hpp"
#include "sartor/geom/measurement_set.hpp"
#include "sartor/geom/mesh.hpp"
#include "sartor/geom/progress.hpp"

namespace sartor::geom {

struct BodyMeasurementOptions {
  double sectionSpacing = 5.0;  ///< the sweep of horizontal sections that finds the levels (mm)
  GirthOptions girth;
};

/// A body's landmarks and measurements.
struct BodyMeasurement {
  LandmarkSet landmarks;
  MeasurementSet measurements;
};

/// Finds the landmarks of a standing body (project frame: Y up, facing +Z, A-pose or arms
/// slightly apart) and takes every measurement it can, each with its method and landmarks;
/// what cannot be taken is listed with the reason. Throws sartor::InvalidInput, naming what
/// could not be found, for a mesh that is not a standing body (no head above two legs, a
/// body lying down).
[[nodiscard]] BodyMeasurement measureBody(const TriangleMesh& mesh, const BodyMeasurementOptions& options = {},
                                          const Progress& progress = {});

/// A body measured and kept so, to take its measurements again from landmarks corrected by
/// hand: the sweep of sections and what the landmark finders found are kept, so that each
/// time only the measurements are taken again, each by the same rule as measureBody's, from
/// the landmarks where they were put (a girth at its landmark's level, a tape over the surface
/// from where it starts to where it ends, an oblique girth in the plane through its
/// landmarks). A landmark that measureBody places while measuring (the front of the neck at its
/// narrowest level, the gluteal fold, the underbust level) is re-placed unless it was moved
/// too; one that was moved stays where it was put and its measurement is taken there.
/// Thread-safe: remeasured() may be called from any thread.
class MeasuredBody {
 public:
  /// Measures `mesh` as measureBody does, which it must outlive while remeasured() is used
  /// (the sweep is of a copy; isOf() compares the address).
  explicit MeasuredBody(const TriangleMesh& mesh, const BodyMeasurementOptions& options = {}, const Progress& progress = {});
  ~MeasuredBody();
  MeasuredBody(MeasuredBody&&) noexcept;
  MeasuredBody& operator=(MeasuredBody&&) noexcept;

  /// What measureBody gives for the mesh.
  [[nodiscard]] const BodyMeasurement& found() const;
  /// Whether this is the measurement of that very mesh object.
  [[nodiscard]] bool isOf(const TriangleMesh& mesh) const;
  /// Every measurement taken again with each landmark of `landmarks` that is not where found()
  /// has it put where it is (those `landmarks` lacks stay as found): the landmarks used and
  /// the measurements. Unmoved, it is found(). O(the measurements' sections), not the sweep:
  /// a stage of the measuring that read no landmark that moved gives its values of found()
  /// without running, unless `everyStage` (which takes longer and gives the same).
  [[nodiscard]] BodyMeasurement remeasured(const LandmarkSet& landmarks, bool everyStage = false) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sartor::geom
