#pragma once

#include <optional>
#include <vector>

#include "sartor/geom/mesh.hpp"
#include "sartor/geom/plane.hpp"

namespace sartor::geom {

/// How a section contour came to be.
enum class ContourKind {
  Closed,   ///< the mesh closes it
  Bridged,  ///< closed by bridging gaps (holes in a scan) up to SectionOptions::maxGap
  Open,     ///< a polyline that no bridging within maxGap closes
};

/// One contour of a plane section: points (mm, project frame) in order; for closed and
/// bridged contours the last point joins the first (it is not repeated).
struct SectionContour {
  std::vector<Eigen::Vector3d> points;
  ContourKind kind = ContourKind::Closed;
  double bridgedLength = 0.0;  ///< total length of the bridges (mm)

  [[nodiscard]] bool isLoop() const { return kind != ContourKind::Open; }
};

struct SectionOptions {
  double maxGap = 40.0;           ///< bridge gaps up to this size (mm)
  double minContourLength = 1.0;  ///< drop contours shorter than this (mm): slivers
};

/// The section of a mesh by a plane: its contours.
struct Section {
  Plane plane;
  std::vector<SectionContour> contours;
};

/// Cuts the mesh by the plane. A vertex exactly on the plane counts as on its positive side
/// (symbolic perturbation), so vertices on the plane and coplanar faces give one consistent
/// contour, never a doubled one. O(#F) plus chaining.
/// Throws sartor::InvalidInput for an empty mesh or a non-finite vertex.
[[nodiscard]] Section sectionMesh(const TriangleMesh& mesh, const Plane& plane, const SectionOptions& options = {});

/// The sections by the planes through `direction`·x = level for each level (say every 5 mm
/// up a body), in one pass over the faces that buckets each face under the levels its height
/// range reaches, rather than one pass over the mesh per plane. O(#F log #levels) plus the
/// crossing faces. Sections come back in the order of `levels`.
[[nodiscard]] std::vector<Section> sectionsAtLevels(const TriangleMesh& mesh, const Eigen::Vector3d& direction,
                                                    const std::vector<double>& levels, const SectionOptions& options = {});

/// Cuts one mesh by many planes: checks the mesh once (sectionMesh checks it on every call)
/// and, for a cut near a point (a limb, the neck), looks only at the faces of a grid's cells
/// around it. Keeps a reference to the mesh, which must outlive it.
class MeshSlicer {
 public:
  /// Throws sartor::InvalidInput for an empty mesh or a non-finite vertex. O(#F).
  explicit MeshSlicer(const TriangleMesh& mesh, double cellSize = 25.0);

  /// The whole section by the plane, as sectionMesh gives it, from the faces of the grid's
  /// cells that the plane passes through (for a horizontal cut of a standing body, a few
  /// per cent of them).
  [[nodiscard]] Section section(const Plane& plane, const SectionOptions& options = {}) const;
  /// The part of the section within `radius` of `centre` (faces whose grid cell reaches the
  /// ball): the loop round a limb without the rest of the body the plane also cuts.
  [[nodiscard]] Section sectionNear(const Plane& plane, const Eigen::Vector3d& centre, double radius,
                                    const SectionOptions& options = {}) const;

  [[nodiscard]] const TriangleMesh& mesh() const { return mesh_; }

 private:
  const TriangleMesh& mesh_;
  Eigen::Vector3d origin_;
  double cell_;
  Eigen::Vector3i cells_;
  // Every face in each cell its bounding box overlaps, cell after cell (x fastest, then y, z):
  // the faces of cell c are cellFaces_[cellStart_[c], cellStart_[c + 1]), in index order.
  std::vector<size_t> cellStart_;
  std::vector<int> cellFaces_;

  [[nodiscard]] std::vector<int> facesNear(const Plane& plane, const Eigen::Vector3i& lo, const Eigen::Vector3i& hi) const;
};

/// Length (mm) of a contour, its closing segment included for a loop.
[[nodiscard]] double contourLength(const SectionContour& contour);
/// The contour in the plane's 2D frame.
[[nodiscard]] std::vector<Eigen::Vector2d> contourInPlane(const SectionContour& contour, const Plane& plane);
/// Enclosed area (mm², ≥ 0) and centroid (project frame) of a loop; zero area for an open one.
[[nodiscard]] double contourArea(const SectionContour& contour, const Plane& plane);
[[nodiscard]] Eigen::Vector3d contourCentroid(const SectionContour& contour, const Plane& plane);

/// The loop with the largest enclosed area, or none.
[[nodiscard]] std::optional<size_t> largestLoop(const Section& section);
/// The loop passing nearest to `point` (mm), or none.
[[nodiscard]] std::optional<size_t> loopNear(const Section& section, const Eigen::Vector3d& point);

}  // namespace sartor::geom
