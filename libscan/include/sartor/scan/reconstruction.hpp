#pragma once

#include <Eigen/Geometry>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sartor/geom/mesh.hpp"
#include "sartor/geom/progress.hpp"
#include "sartor/scan/capture_session.hpp"
#include "sartor/scan/depth_frame.hpp"
#include "sartor/scan/floor_plane.hpp"
#include "sartor/scan/multiview_registration.hpp"

namespace sartor::scan {

/// One view to reconstruct from: its depth frame (several frames of a still pose averaged
/// first) and the camera's pose in the subject's frame that calibration gave.
struct ReconstructionView {
  DepthFrame frame;
  Eigen::Isometry3d cameraToSubject = Eigen::Isometry3d::Identity();
  int number = -1;  ///< what warnings call it ("view 3": the session's view); its place in the list when negative
};

/// How the views become one surface.
enum class SurfaceMethod {
  Tsdf,     ///< their depth fused into a truncated signed distance volume, its zero level set
  Poisson,  ///< their points, oriented, through Poisson surface reconstruction
};

struct ReconstructionOptions {
  SurfaceMethod method = SurfaceMethod::Tsdf;
  std::size_t pointBudget = 300000;  ///< Poisson: the views' points thinned to at most this many
  double voxel = 4.0;       ///< mm, the fusion grid's spacing
  double truncation = 0.0;  ///< mm; 0: four voxels, or three times the sensor's noise at the views' median depth where that is more
  double minDepth = 500.0;  ///< mm; nearer returns are left out
  double maxDepth = 3500.0;  ///< mm; farther returns are left out (the room behind the subject)
  double edge = 0.0;        ///< mm; the surface remeshed to edges of about this length, 0 to keep the fusion's faces
  int largestHole = 1500;   ///< edges; a longer boundary loop is left open (the rim of a partial scan)
  /// The surface turned and moved so that the floor the views saw is Y = 0 with +Y up, and
  /// what lies below it (the soles' filled holes bulge down) set on it. The subject's heading
  /// (+Z its front) is the calibration's (the subject faces the sensor at the turntable's 0°),
  /// unless its feet say it faces more than 30° away from that (geom::headingFromFeet): a
  /// customer who stood turned is turned to face +Z.
  bool levelOnFloor = true;
  /// Each view's returns cut down to the subject: the connected part of the image at its
  /// centre (segmentSubject), without the floor.
  bool segmentSubject = true;
  /// Each view's returns that lie apart from their 8 nearest neighbours by more than 3σ of
  /// such distances left out (geom::statisticalInliers): a flying pixel off an edge, speckle.
  bool removeOutliers = true;
  /// The calibration's poses refined by registering the views together (registerViews, on
  /// each view's depth smoothed by smoothDepth); a view that does not register is left out.
  bool refinePoses = true;
  RegistrationOptions registration;
  /// The vertices coloured as the views' registered colour frames saw them, where the views
  /// have colour: from the fusion's volume (a patch no view saw takes the nearest seen colour),
  /// or from the nearest of Poisson's points.
  bool colour = true;
};

/// What reconstruct made, and how.
struct Reconstruction {
  geom::TriangleMesh mesh;  ///< subject frame, mm
  int viewsFused = 0;
  int floorsRemoved = 0;
  std::int64_t outliersRemoved = 0;  ///< returns, over all views
  double truncation = 0.0;  ///< mm, as used
  Eigen::Vector3i voxels = Eigen::Vector3i::Zero();
  int holes = 0, holesFilled = 0;
  std::int64_t pointsUsed = 0;  ///< Poisson: the points it went through
  /// The floor in the subject's frame (the views' floors averaged), where a view saw one.
  std::optional<Plane> floor;
  /// The poses' refinement, view by view in the order of the views fused and left out by it
  /// (ReconstructionView::number says which each is), where it was made.
  std::optional<Registration> registration;
  std::vector<int> registeredViews;  ///< the number of each of registration->views
  /// What levelling on the floor moved the surface by (subject frame to project frame):
  /// identity where it was not asked or no floor was seen.
  Eigen::Isometry3d toProjectFrame = Eigen::Isometry3d::Identity();
  /// Degrees about +Y from +Z to the way the levelled body's feet point, where they were found
  /// (before it was turned), and whether it was turned to face +Z.
  std::optional<double> headingDeg;
  bool turnedToFace = false;
  struct Times {
    /// ms; for Poisson, fusion is the points' gathering, thinning and normals, surface the solve and meshing
    double cleanUp = 0.0, registration = 0.0, fusion = 0.0, surface = 0.0, remeshing = 0.0, holes = 0.0;
  } times;
  std::vector<std::string> warnings;  ///< views left out and why
};

/// The views fused into one surface in the subject's frame. Each view's returns within the
/// depth range, above its floor (where findFloor sees one, up being the subject's +Y) and of
/// the subject (options.segmentSubject), at their poses refined (options.refinePoses), are
/// fused at the view's pose into a TSDF volume over the box they span (TsdfVolume); its zero
/// level set without the small components noise leaves; remeshed where options.edge is set;
/// or, with SurfaceMethod::Poisson, their points (smoothed, thinned to options.pointBudget, the
/// statistical outliers left out, PCA normals turned to their sensors) through CGAL's Poisson
/// reconstruction, trimmed where no point is near;
/// its holes filled (geom::fillHoles; not for a single view, whose rim is no hole); levelled
/// on the floor (options.levelOnFloor). A view with nothing left is left out with a warning.
/// Throws sartor::InvalidInput when no view has anything in range, or nothing fuses to a
/// surface, and for options out of range; sartor::Cancelled through `progress`.
[[nodiscard]] Reconstruction reconstruct(std::vector<ReconstructionView> views, const ReconstructionOptions& options = {},
                                         const geom::Progress& progress = {});

/// The same for a capture session: each view's frames averaged per pixel, a view without
/// frames left out with a warning. Throws sartor::InvalidInput for a session with no frames.
[[nodiscard]] Reconstruction reconstruct(const CaptureSession& session, const ReconstructionOptions& options = {},
                                         const geom::Progress& progress = {});

}  // namespace sartor::scan
