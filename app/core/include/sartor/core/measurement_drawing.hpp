#pragma once

#include <Eigen/Core>
#include <vector>

#include "sartor/geom/measurement_set.hpp"
#include "sartor/geom/mesh.hpp"

namespace sartor::core {

/// What a view draws of a measurement on its body (mm, the body's frame).
struct MeasurementDrawing {
  std::vector<Eigen::Vector3d> tape;     ///< the tape: a girth's convex envelope (closed), a breadth's two ends
  std::vector<Eigen::Vector3d> section;  ///< beside a girth's tape, the raw section loop it was taken round (closed)
};

/// The drawing of `measurement` on `body`: its recorded tape path and, for a girth, the loop
/// of the body's section in the tape's plane nearest to the tape. Empty where the engine
/// recorded no path. O(#F) for a girth (one section).
[[nodiscard]] MeasurementDrawing drawingOf(const geom::TriangleMesh& body, const geom::Measurement& measurement);

}  // namespace sartor::core
