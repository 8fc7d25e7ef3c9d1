#pragma once

#include <map>
#include <memory>
#include <string>

#include "sartor/core/project.hpp"
#include "sartor/geom/body_measurement.hpp"
#include "sartor/geom/progress.hpp"

namespace sartor::core {

/// The operations that derive one object from others, by the names provenance records.
namespace operation {
inline constexpr const char* kImport = "import";                ///< a body read from a mesh file (no sources)
inline constexpr const char* kFindLandmarks = "find_landmarks";  ///< body → landmarks
inline constexpr const char* kMeasure = "measure";               ///< body, landmarks → measurements
inline constexpr const char* kReconstruct = "reconstruct";       ///< capture session [, calibration] → body
inline constexpr const char* kMannequin = "mannequin";           ///< [measurements] → body (parameters: sex, edge)
}  // namespace operation

/// What a recompute run has measured already: a body's landmarks and measurements come from
/// one run of the measurement engine, and a mannequin's fit measured its body already.
class DerivationCache {
 public:
  /// The engine's landmarks and measurements of the body `body`, measured once.
  const geom::BodyMeasurement& measurementOf(const ProjectObject& body, const geom::Progress& progress);
  /// What the engine gave for `mesh` elsewhere (a fit measures the body it built).
  void put(std::shared_ptr<const geom::TriangleMesh> mesh, geom::BodyMeasurement measurement);
  /// The body measured and kept so, to take its measurements again from landmarks moved by
  /// hand (made once, when first needed).
  const geom::MeasuredBody& measuredBodyOf(const ProjectObject& body, const geom::Progress& progress);

 private:
  struct Measured {
    std::shared_ptr<const geom::TriangleMesh> mesh;  // keeps the key valid
    geom::BodyMeasurement measurement;
  };
  std::map<const geom::TriangleMesh*, Measured> measured_;
  struct Kept {
    std::shared_ptr<const geom::TriangleMesh> mesh;  // outlives the measured body made of it
    std::unique_ptr<geom::MeasuredBody> body;
  };
  std::map<const geom::TriangleMesh*, Kept> kept_;
};

/// The data of `object` derived again from its sources in `project` by its provenance's
/// operation (what recompute does): landmarks keep those moved by hand, measurements keep
/// their overrides. Throws sartor::Error for an operation that cannot run (a source gone,
/// a body that is not a standing body); sartor::InvalidInput for an object that is not
/// derived (a customer, an import).
[[nodiscard]] ObjectData derive(const Project& project, const ProjectObject& object, DerivationCache& cache, const geom::Progress& progress = {});

/// The landmarks object of a body (operation find_landmarks) and its measurements object
/// (operation measure), with ids from `project`, from the engine's result.
[[nodiscard]] ProjectObject landmarksObject(Project& project, const ProjectObject& body, const geom::BodyMeasurement& measured);
[[nodiscard]] ProjectObject measurementsObject(Project& project, const ProjectObject& body, const ProjectObject& landmarks,
                                               const geom::BodyMeasurement& measured);

/// What was taken of a body: its newest landmarks and the newest measurements from them.
struct BodyResults {
  const ProjectObject* landmarks = nullptr;
  const ProjectObject* measurements = nullptr;
};
/// The results of the body `body`, or of the body a landmark or measurement set `body` was
/// taken from; none where there are none.
[[nodiscard]] BodyResults resultsOf(const Project& project, std::string_view body);

/// The body data of `object`; throws sartor::InvalidInput naming it when it is not a body with a mesh.
[[nodiscard]] const Body& bodyOf(const ProjectObject& object);

}  // namespace sartor::core
