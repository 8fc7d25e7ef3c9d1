#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "sartor/geom/girth.hpp"
#include "sartor/geom/landmarks.hpp"
#include "sartor/geom/measurement_set.hpp"
#include "sartor/geom/mesh.hpp"
#include "sartor/geom/section.hpp"

namespace sartor::geom {

/// What moving landmarks by hand did to the measurements taken from them.
struct Remeasurement {
  std::map<std::string, Measurement> values;  ///< the measurements taken again, by key
  /// Measurements from a moved landmark that this cannot take again from landmarks alone
  /// (an oblique girth, a girth with no recorded tape, a surface curve of more than two
  /// landmarks or whose landmarks the plane does not join): they keep the engine's value.
  std::vector<std::string> notRemeasured;
};

/// The measurements of `measurements` taken from a landmark that moved (one named in
/// `previous`, which gives where each moved landmark was when they were taken) taken again
/// with the landmarks where `corrected` has them: a height by the landmarks' rise (over the
/// floor the engine found); a breadth or straight length between its two landmarks as
/// corrected; a horizontal girth at its level raised by its landmarks' mean rise, round the
/// section's loop whose centre is nearest the old tape's (the published method, as the engine
/// takes it); a surface curve between two landmarks changed by what the move changed the tape
/// over the surface between them (the shorter arc of the vertical plane through both, concavities
/// spanned, as a shoulder length is taken). O(#F) a girth or curve: what a landmark's drag recomputes.
/// `slicer`, where given, is the mesh's (kept while the body is on screen: a drag then cuts only
/// the faces near each plane instead of all of them).
[[nodiscard]] Remeasurement remeasureAfterMoves(const TriangleMesh& mesh, const MeasurementSet& measurements, const LandmarkSet& corrected,
                                                const std::map<std::string, Eigen::Vector3d>& previous, const GirthOptions& options = {},
                                                const MeshSlicer* slicer = nullptr);

}  // namespace sartor::geom
