// sartor-cli scan reconstruct: a capture session's views fused into one surface in the
// subject's frame by TSDF, each view at the pose its calibration gave. This first version
// keeps each view's returns within the depth range and above the floor where one is seen,
// fuses them at the calibrated poses (no ICP refinement yet) and keeps the surface's large
// components; holes where no view saw the body stay open.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/mesh_components.hpp"
#include "sartor/geom/mesh_io.hpp"
#include "sartor/scan/capture_session.hpp"
#include "sartor/scan/floor_plane.hpp"
#include "sartor/scan/organised_cloud.hpp"
#include "sartor/scan/point_cloud.hpp"
#include "sartor/scan/structured_light_model.hpp"
#include "sartor/scan/temporal_average.hpp"
#include "sartor/scan/tsdf_volume.hpp"

namespace sartor::cli {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// The view's frames averaged per pixel (a still pose).
scan::DepthFrame viewFrame(const scan::CaptureSession& s, int view) {
  const auto& frames = s.views[static_cast<size_t>(view)].frames;
  if (frames.size() == 1) return scan::loadFrame(s, view, 0);
  std::vector<scan::DepthFrame> all;
  for (int k = 0; k < static_cast<int>(frames.size()); ++k) all.push_back(scan::loadFrame(s, view, k));
  return scan::averageFrames(all);
}

}  // namespace

void addScanReconstructCommand(CLI::App& scan, const Output& output, Action& action) {
  auto* command = scan.add_subcommand("reconstruct", "Fuse a capture session's views into one surface (TSDF) in the subject's frame");
  struct Args {
    std::string session;
    std::string method = "tsdf";
    double voxel = 4.0;
    double truncation = 0.0;
    double minDepth = 500.0, maxDepth = 3500.0;
    std::string output;
  };
  auto args = std::make_shared<Args>();
  command->add_option("session", args->session, "A session folder (scan record)")->required();
  command->add_option("--method", args->method, "tsdf (volumetric fusion of the depth frames)")->check(CLI::IsMember({"tsdf"}))->capture_default_str();
  command->add_option("--voxel", args->voxel, "The fusion grid's spacing (mm)")->check(CLI::Range(0.5, 50.0))->capture_default_str();
  command->add_option("--truncation", args->truncation,
                      "The band fused either side of the surface (mm; default four voxels, or three times the sensor's noise at the "
                      "views' median depth where that is more)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--min-depth", args->minDepth, "Nearer returns are left out (mm)")->capture_default_str();
  command->add_option("--max-depth", args->maxDepth, "Farther returns are left out (mm): the room behind the subject")->capture_default_str();
  command->add_option("-o,--output", args->output, "The surface to write (.ply, .obj, .stl, .off, .glb; mm)")->required();
  command->callback([&output, &action, args] {
    action = [&output, args] {
      const auto start = Clock::now();
      const scan::CaptureSession s = scan::readSession(args->session);
      if (s.views.empty() || s.nFrames() == 0) throw InvalidInput("scan reconstruct: " + args->session + " has no frames to fuse");
      // Clean-up: each view's returns within the depth range, without the floor where one is
      // seen; their points in the subject's frame give the box to fuse in.
      scan::CloudOptions cloudOptions;
      cloudOptions.minDepth = args->minDepth, cloudOptions.maxDepth = args->maxDepth, cloudOptions.normals = false, cloudOptions.colour = false;
      scan::OrganisedCloudBuilder builder(cloudOptions);
      scan::OrganisedCloud cloud;
      std::vector<std::pair<scan::DepthFrame, Eigen::Isometry3d>> kept;
      std::vector<float> depths;  // of every 16th return kept, for the median
      Eigen::AlignedBox3d box;
      int floors = 0;
      const geom::Progress progress = Output::progress();
      for (int v = 0; v < static_cast<int>(s.views.size()); ++v) {
        progress.subRange(0.0, 0.2).report(static_cast<double>(v) / static_cast<double>(s.views.size()), "cleaning up the views");
        const scan::SessionView& view = s.views[static_cast<size_t>(v)];
        if (view.frames.empty()) {
          Output::warning("view " + std::to_string(v) + " has no frames: left out");
          continue;
        }
        scan::DepthFrame frame = viewFrame(s, v);
        builder.build(frame, cloud);
        scan::FloorOptions floorOptions;
        floorOptions.up = view.cameraToSubject.linear().transpose() * Eigen::Vector3d::UnitY();
        std::vector<std::uint8_t> keep;
        if (const auto floor = scan::findFloor(cloud, floorOptions)) keep = scan::aboveFloor(cloud, floor->plane), ++floors;
        std::size_t points = 0;
        for (size_t i = 0; i < cloud.points.size(); ++i) {
          const Eigen::Vector3f& p = cloud.points[i];
          const bool valid = std::isfinite(p.x()) && (keep.empty() || keep[i]);
          if (!valid) {
            frame.depth.data[i] = 0;
            continue;
          }
          box.extend(view.cameraToSubject * p.cast<double>());
          if (++points % 16 == 0) depths.push_back(p.z());
        }
        if (points == 0) {
          Output::warning("view " + std::to_string(v) + ": no returns within " + std::to_string(static_cast<int>(args->minDepth)) + "–" +
                          std::to_string(static_cast<int>(args->maxDepth)) + " mm above the floor (an empty room?): left out");
          continue;
        }
        kept.emplace_back(std::move(frame), view.cameraToSubject);
      }
      if (kept.empty()) throw InvalidInput("scan reconstruct: no view of " + args->session + " saw anything within the depth range");
      if (kept.size() == 1) Output::warning("one view only: its surface is what that side of the subject shows, open behind");
      const double cleanMs = msSince(start);
      // Fusion, in the box of what the views saw and two truncations round it.
      scan::TsdfOptions options;
      // A band narrower than the noise drops the samples furthest behind the surface and pulls
      // it in (2.3 m away, σ 8 mm: the mannequin's girths came out 10–15 mm short at 16 mm).
      std::nth_element(depths.begin(), depths.begin() + static_cast<std::ptrdiff_t>(depths.size() / 2), depths.end());
      const double medianDepth = depths.empty() ? 0.0 : depths[depths.size() / 2];
      options.voxelSize = args->voxel;
      options.truncation = args->truncation > 0.0 ? args->truncation : std::max(4.0 * args->voxel, 3.0 * scan::StructuredLightModel{}.sigma(medianDepth));
      options.maxDepth = args->maxDepth;
      box = Eigen::AlignedBox3d(box.min().array() - 2.0 * options.truncation, box.max().array() + 2.0 * options.truncation);
      const auto fuseStart = Clock::now();
      scan::TsdfVolume volume(box, options);
      for (size_t k = 0; k < kept.size(); ++k) {
        progress.subRange(0.2, 0.8).report(static_cast<double>(k) / static_cast<double>(kept.size()), "fusing the views");
        volume.integrate(kept[k].first, kept[k].second);
      }
      const double fuseMs = msSince(fuseStart);
      const auto surfaceStart = Clock::now();
      const geom::TriangleMesh surface = geom::withoutSmallComponents(volume.extractSurface(progress.subRange(0.8, 1.0)));
      const double surfaceMs = msSince(surfaceStart);
      if (surface.nFaces() == 0) throw InvalidInput("scan reconstruct: the views fused to no surface (too few returns, or the voxel too large)");
      geom::writeMesh(args->output, surface);
      const geom::EdgeCounts edges = geom::countEdges(surface);
      const Eigen::Vector3i n = volume.dimensions();
      std::ostringstream text;
      text.precision(0);
      text << std::fixed << "wrote " << args->output << ": " << surface.nVertices() << " vertices, " << surface.nFaces() << " faces from " << kept.size()
           << " of " << s.views.size() << " views (" << floors << " with a floor removed), " << n.x() << "×" << n.y() << "×" << n.z() << " voxels of "
           << std::setprecision(1) << args->voxel << " mm, truncation " << options.truncation << " mm\n"
           << std::setprecision(0) << "times: clean-up " << cleanMs << " ms, fusion " << fuseMs << " ms, surface " << surfaceMs << " ms\n"
           << (edges.boundary > 0 ? "open where no view saw the subject: " + std::to_string(edges.boundary) + " boundary edges\n" : "closed\n");
      output.result(text.str(), {{"output", args->output},
                                 {"method", args->method},
                                 {"vertices", surface.nVertices()},
                                 {"faces", surface.nFaces()},
                                 {"views_fused", kept.size()},
                                 {"views", s.views.size()},
                                 {"floors_removed", floors},
                                 {"voxel_mm", args->voxel},
                                 {"truncation_mm", options.truncation},
                                 {"voxels", {n.x(), n.y(), n.z()}},
                                 {"boundary_edges", edges.boundary},
                                 {"times_ms", {{"clean_up", cleanMs}, {"fusion", fuseMs}, {"surface", surfaceMs}}}});
      return 0;
    };
  });
}

}  // namespace sartor::cli
