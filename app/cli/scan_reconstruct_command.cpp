// sartor-cli scan reconstruct: a capture session's views fused into one surface in the
// subject's frame (scan::reconstruct), at the poses calibration gave (no ICP refinement yet),
// levelled on the floor the views saw.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "commands.hpp"
#include "sartor/geom/mesh_io.hpp"
#include "sartor/scan/capture_session.hpp"
#include "sartor/scan/reconstruction.hpp"

namespace sartor::cli {
namespace {

double tiltDeg(const scan::Plane& floor) { return std::acos(std::clamp(floor.normal.y(), -1.0, 1.0)) * 180.0 / std::numbers::pi; }

// How the surface was made: the fusion's grid, or Poisson's points.
std::string surfaceLine(const scan::Reconstruction& r, double voxel) {
  std::ostringstream line;
  line << std::fixed;
  if (r.pointsUsed > 0) {
    line << "Poisson reconstruction of " << r.pointsUsed << " points\n";
  } else {
    line << r.voxels.x() << "×" << r.voxels.y() << "×" << r.voxels.z() << " voxels of " << std::setprecision(1) << voxel << " mm, truncation "
         << r.truncation << " mm\n";
  }
  return line.str();
}

// Where the views' floor lay in the calibration's frame, and whether the surface was levelled on it.
std::string floorLine(const scan::Reconstruction& r, bool level) {
  std::ostringstream line;
  if (!r.floor) return "no floor seen: the surface is in the calibration's frame\n";
  line << std::fixed << std::setprecision(2) << "floor: tilted " << tiltDeg(*r.floor) << "° from the calibration's up, at Y = " << -r.floor->offset
       << " mm" << (level ? "; the surface levelled on it (Y = 0, +Y up)" : "") << '\n';
  if (r.headingDeg) {
    line << std::setprecision(1) << "heading: the feet point " << *r.headingDeg << "° from +Z"
         << (r.turnedToFace ? "; the body turned to face +Z (the subject stood turned at the first view)" : "") << '\n';
  }
  return line.str();
}

// The registration's residual per view, and the views it left out.
std::string registrationLines(const scan::Reconstruction& r) {
  if (!r.registration) return "poses: the calibration's, not refined\n";
  const scan::Registration& g = *r.registration;
  std::ostringstream out;
  out << std::fixed << std::setprecision(2) << "registration: " << g.rounds << " rounds" << (g.converged ? "" : " (not converged)")
      << ", median residual " << g.medianRms << " mm\n";
  out << "  view  residual mm  overlap  correction\n";
  for (size_t k = 0; k < g.views.size(); ++k) {
    const scan::ViewRegistration& v = g.views[k];
    out << std::setw(6) << r.registeredViews[k] << std::setw(13) << std::setprecision(2) << v.rms << std::setw(8) << std::setprecision(0)
        << 100.0 * v.overlap << " %" << std::setw(7) << std::setprecision(2) << v.angleDeg() << "° " << std::setprecision(1) << v.shiftMm()
        << " mm" << (v.registered ? "" : "  left out: " + v.problem) << '\n';
  }
  return out.str();
}

}  // namespace

void addScanReconstructCommand(CLI::App& scan, const Output& output, Action& action) {
  auto* command = scan.add_subcommand("reconstruct", "Make one closed surface of a capture session's views (TSDF fusion or Poisson), levelled on the floor");
  struct Args {
    std::string session;
    std::string method = "tsdf";
    std::size_t points = 300000;
    double voxel = 4.0;
    double truncation = 0.0;
    double minDepth = 500.0, maxDepth = 3500.0;
    double edge = 0.0;
    bool noLevel = false;
    bool noRefine = false;
    std::string output;
  };
  auto args = std::make_shared<Args>();
  command->add_option("session", args->session, "A session folder (scan record)")->required();
  command->add_option("--method", args->method,
                      "tsdf (volumetric fusion of the depth frames) or poisson (Poisson reconstruction of their points, thinned to --points)")
      ->check(CLI::IsMember({"tsdf", "poisson"}))
      ->capture_default_str();
  command->add_option("--points", args->points, "Poisson: the views' points thinned to at most this many (300,000 take about 40 s)")
      ->check(CLI::Range(1000, 5000000))
      ->capture_default_str();
  command->add_option("--voxel", args->voxel, "The fusion grid's spacing (mm)")->check(CLI::Range(0.5, 50.0))->capture_default_str();
  command->add_option("--truncation", args->truncation,
                      "The band fused either side of the surface (mm; default four voxels, or three times the sensor's noise at the "
                      "views' median depth where that is more)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--min-depth", args->minDepth, "Nearer returns are left out (mm)")->capture_default_str();
  command->add_option("--max-depth", args->maxDepth, "Farther returns are left out (mm): the room behind the subject")->capture_default_str();
  command->add_option("--edge", args->edge,
                      "The surface remeshed to edges of about this length (mm), e.g. 5; 0 keeps the fusion's faces (remeshing a body at 5 mm "
                      "takes about 5 s)")
      ->check(CLI::Range(0.0, 50.0))
      ->capture_default_str();
  command->add_flag("--no-refine", args->noRefine,
                    "Fuse at the calibration's poses; by default they are refined by registering the views together first");
  command->add_flag("--no-level", args->noLevel,
                    "Keep the surface in the calibration's frame; by default it is levelled on the floor the views see (Y = 0, +Y up)");
  command->add_option("-o,--output", args->output, "The surface to write (.ply, .obj, .stl, .off, .glb; mm)")->required();
  command->callback([&output, &action, args] {
    action = [&output, args] {
      const scan::CaptureSession s = scan::readSession(args->session);
      scan::ReconstructionOptions options;
      options.voxel = args->voxel, options.truncation = args->truncation, options.minDepth = args->minDepth, options.maxDepth = args->maxDepth;
      options.method = args->method == "poisson" ? scan::SurfaceMethod::Poisson : scan::SurfaceMethod::Tsdf, options.pointBudget = args->points;
      options.edge = args->edge, options.levelOnFloor = !args->noLevel, options.refinePoses = !args->noRefine;
      const scan::Reconstruction r = scan::reconstruct(s, options, Output::progress());
      for (const std::string& w : r.warnings) Output::warning(w);
      geom::writeMesh(args->output, r.mesh);
      const geom::EdgeCounts edges = geom::countEdges(r.mesh);
      const auto& t = r.times;
      std::ostringstream text;
      text.precision(0);
      text << std::fixed << "wrote " << args->output << ": " << r.mesh.nVertices() << " vertices, " << r.mesh.nFaces() << " faces from " << r.viewsFused
           << " of " << s.views.size() << " views (" << r.floorsRemoved << " with a floor removed, " << r.outliersRemoved << " outlying returns left out); " << surfaceLine(r, args->voxel)
           << registrationLines(r) << std::setprecision(0) << "times: clean-up " << t.cleanUp << " ms, registration " << t.registration << " ms, "
           << (r.pointsUsed > 0 ? "points " : "fusion ") << t.fusion << " ms, surface " << t.surface << " ms, remeshing "
           << t.remeshing << " ms, holes " << t.holes << " ms\n"
           << r.holesFilled << " of " << r.holes << " holes filled\n" << floorLine(r, !args->noLevel)
           << (r.mesh.colours.rows() > 0 ? "vertex colours from the views' colour frames\n" : "")
           << (edges.boundary > 0 ? "open: " + std::to_string(edges.boundary) + " boundary edges\n" : "closed\n");
      nlohmann::json registration = nullptr;
      if (r.registration) {
        registration = {{"rounds", r.registration->rounds},
                        {"converged", r.registration->converged},
                        {"median_rms_mm", r.registration->medianRms},
                        {"median_overlap", r.registration->medianOverlap},
                        {"views", nlohmann::json::array()}};
        for (size_t k = 0; k < r.registration->views.size(); ++k) {
          const scan::ViewRegistration& v = r.registration->views[k];
          registration["views"].push_back({{"view", r.registeredViews[k]},
                                           {"rms_mm", v.rms},
                                           {"overlap", v.overlap},
                                           {"correction_deg", v.angleDeg()},
                                           {"correction_mm", v.shiftMm()},
                                           {"registered", v.registered},
                                           {"problem", v.problem}});
        }
      }
      nlohmann::json floor = nullptr;
      if (r.floor) {
        floor = {{"normal", {r.floor->normal.x(), r.floor->normal.y(), r.floor->normal.z()}},
                 {"y_mm", -r.floor->offset},
                 {"tilt_deg", tiltDeg(*r.floor)},
                 {"levelled", !args->noLevel}};
        if (r.headingDeg) floor["heading_deg"] = *r.headingDeg, floor["turned_to_face"] = r.turnedToFace;
      }
      output.result(text.str(), {{"output", args->output},
                                 {"method", args->method},
                                 {"vertices", r.mesh.nVertices()},
                                 {"faces", r.mesh.nFaces()},
                                 {"views_fused", r.viewsFused},
                                 {"views", s.views.size()},
                                 {"floors_removed", r.floorsRemoved},
                                 {"outliers_removed", r.outliersRemoved},
                                 {"floor", floor},
                                 {"registration", registration},
                                 {"voxel_mm", args->voxel},
                                 {"points", r.pointsUsed},
                                 {"coloured", r.mesh.colours.rows() == r.mesh.nVertices() && r.mesh.nVertices() > 0},
                                 {"truncation_mm", r.truncation},
                                 {"voxels", {r.voxels.x(), r.voxels.y(), r.voxels.z()}},
                                 {"boundary_edges", edges.boundary},
                                 {"holes", r.holes},
                                 {"holes_filled", r.holesFilled},
                                 {"edge_mm", args->edge},
                                 {"warnings", r.warnings},
                                 {"times_ms",
                                  {{"clean_up", t.cleanUp}, {"registration", t.registration}, {"fusion", t.fusion}, {"surface", t.surface}, {"remeshing", t.remeshing}, {"holes", t.holes}}}});
      return 0;
    };
  });
}

}  // namespace sartor::cli
