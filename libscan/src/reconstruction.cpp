#include "sartor/scan/reconstruction.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <type_traits>
#include <chrono>
#include <cmath>
#include <string>

#include "point_tree.hpp"
#include "sartor/geom/body_heading.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/mesh_components.hpp"
#include "sartor/geom/mesh_repair.hpp"
#include "sartor/geom/point_set.hpp"
#include "sartor/scan/depth_smoothing.hpp"
#include "sartor/scan/floor_plane.hpp"
#include "sartor/scan/organised_cloud.hpp"
#include "sartor/scan/point_cloud.hpp"
#include "sartor/scan/structured_light_model.hpp"
#include "sartor/scan/subject_segmentation.hpp"
#include "sartor/scan/tsdf_volume.hpp"

namespace sartor::scan {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// The plane n·x + d = 0 of the camera frame in the subject's: n' = R n, d' = d − n'·t.
Plane inSubject(const Plane& p, const Eigen::Isometry3d& cameraToSubject) {
  Plane out;
  out.normal = cameraToSubject.linear() * p.normal;
  out.offset = p.offset - out.normal.dot(cameraToSubject.translation());
  return out;
}

// A floor a view saw, in the subject's frame, and how closely its points lie on it.
struct SeenFloor {
  Plane plane;
  double rms = 0.0;  // mm
};

// The floors the views saw, as one plane: their normals and offsets averaged with weights
// 1 / rms². A sensor high above the floor sees it only far away, where the noise is wide and
// the depth range cuts the far side of it (its floor came out 5.6 mm high from 1.2 m up, 1.5 m
// from the subject; the lower sensor's, 0.5 mm).
std::optional<Plane> averageFloor(const std::vector<SeenFloor>& floors) {
  if (floors.empty()) return std::nullopt;
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  double offset = 0.0, weights = 0.0;
  for (const SeenFloor& f : floors) {
    const double w = 1.0 / std::max(f.rms * f.rms, 1e-6);
    n += w * f.plane.normal, offset += w * f.plane.offset, weights += w;
  }
  Plane out;
  out.normal = n.normalized();
  out.offset = offset / weights;
  return out;
}

// The motion that puts `floor` at Y = 0 with its normal +Y, turning about the point of the
// floor under the subject's middle (`centre` dropped onto it): the least turn, no heading change.
Eigen::Isometry3d levelling(const Plane& floor, const Eigen::Vector3d& centre) {
  const Eigen::Vector3d onFloor = centre - floor.signedDistance(centre) * floor.normal;
  const Eigen::Quaterniond turn = Eigen::Quaterniond::FromTwoVectors(floor.normal, Eigen::Vector3d::UnitY());
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.linear() = turn.toRotationMatrix();
  m.translation() = Eigen::Vector3d(onFloor.x(), 0.0, onFloor.z()) - m.linear() * onFloor;
  return m;
}


// What the clean-up made of one view: its frame's depth cut to the subject (in place), and
// what the rest of the reconstruction takes from it.
struct CleanView {
  std::size_t points = 0;  // returns kept
  std::int64_t outliers = 0;
  std::optional<SeenFloor> floor;
  Eigen::AlignedBox3d box;     // of the returns kept, in the subject's frame
  std::vector<float> depths;   // of every 16th return kept
  DepthFrame forRegistration;  // the subject and the floor round it
};

// One view's clean-up: range; the floor (RANSAC, removed within three times its own noise);
// the subject (the component at the image's centre and those beside it); the statistical
// outliers. Its frame's depth keeps only what is left.
CleanView cleanView(ReconstructionView& view, const ReconstructionOptions& options, OrganisedCloudBuilder& builder, OrganisedCloud& cloud) {
  CleanView out;
  builder.build(view.frame, cloud);
  FloorOptions floorOptions;
  floorOptions.up = view.cameraToSubject.linear().transpose() * Eigen::Vector3d::UnitY();
  std::vector<std::uint8_t> keep;
  std::optional<PlaneFit> floor = findFloor(cloud, floorOptions);
  if (floor) {
    // Just above the floor's noise: what is higher is the subject's (its soles are filled).
    keep = aboveFloor(cloud, floor->plane, std::clamp(3.0 * floor->rms, 8.0, 20.0));
    out.floor = SeenFloor{floor->plane, floor->rms};
  }
  // The subject alone: the floor's noisy far edge and what else stands in range are other
  // components of the image than the one at its centre and those beside it (an arm before
  // the trunk, apart from it in depth).
  if (options.segmentSubject) {
    SubjectOptions subject;
    subject.joinWithin = 150.0;
    keep = segmentSubject(cloud, keep, subject).mask;
  }
  // The returns that lie apart from their neighbours (statistical outlier removal, on CGAL's
  // k-d tree): what flies off an edge, and speckle.
  if (options.removeOutliers) {
    std::vector<std::size_t> at;
    std::vector<Eigen::Vector3d> seen;
    for (size_t i = 0; i < cloud.points.size(); ++i) {
      if (std::isfinite(cloud.points[i].x()) && (keep.empty() || keep[i])) at.push_back(i), seen.push_back(cloud.points[i].cast<double>());
    }
    if (seen.size() > 16) {
      if (keep.empty()) keep.assign(cloud.points.size(), 1);
      const std::vector<std::uint8_t> inliers = geom::statisticalInliers(seen, 8, 3.0);
      for (size_t k = 0; k < at.size(); ++k) {
        if (!inliers[k]) keep[at[k]] = 0, ++out.outliers;
      }
    }
  }
  if (options.refinePoses) out.forRegistration = view.frame;
  Eigen::Vector3d middle = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < cloud.points.size(); ++i) {
    const Eigen::Vector3f& p = cloud.points[i];
    if (!std::isfinite(p.x()) || (!keep.empty() && !keep[i])) {
      view.frame.depth.data[i] = 0;
      continue;
    }
    out.box.extend(view.cameraToSubject * p.cast<double>());
    middle += p.cast<double>();
    if (++out.points % 16 == 0) out.depths.push_back(p.z());
  }
  if (options.refinePoses && out.points > 0) {
    // The subject, and the floor within 350 mm round its middle: a plane every view sees
    // where it is (the turntable turns it in itself), which holds each view's tilt and height
    // where the subject alone holds them weakly (a leg slides along itself).
    middle /= static_cast<double>(out.points);
    std::vector<std::uint8_t> use(view.frame.depth.data.size(), 0);
    for (size_t i = 0; i < use.size(); ++i) use[i] = view.frame.depth.data[i] != 0;
    if (floor) {
      for (std::size_t i : floor->inliers) {
        const Eigen::Vector3d d = cloud.points[i].cast<double>() - middle;
        if ((d - d.dot(floor->plane.normal) * floor->plane.normal).norm() < 350.0) use[i] = 1;
      }
    }
    for (size_t i = 0; i < use.size(); ++i) {
      if (!use[i]) out.forRegistration.depth.data[i] = 0;
    }
  }
  return out;
}

// The Poisson surface of the views (Kazhdan et al. 2006, on CGAL): each view's subject, its
// noise smoothed within `range` mm, as points in the subject's frame; thinned on a grid to
// twice the budget, the statistical outliers left out, thinned to the budget, their normals
// by PCA turned towards the sensor each was seen from; the surface through them, less what
// lies more than four point spacings from every point (Poisson closes over what no view saw:
// those holes are filled as the fusion's are).
geom::TriangleMesh poissonOfViews(const std::vector<ReconstructionView>& views, double range, bool colour, const ReconstructionOptions& options,
                                  Reconstruction& out, PointCloud& coloured, const geom::Progress& progress) {
  const auto start = Clock::now();
  CloudOptions cloudOptions;
  cloudOptions.normals = false, cloudOptions.colour = colour;
  OrganisedCloudBuilder builder(cloudOptions);
  OrganisedCloud cloud;
  std::vector<Eigen::Vector3d> points, sensors;
  std::vector<std::array<std::uint8_t, 3>> colours;  // where the views have colour
  for (size_t k = 0; k < views.size(); ++k) {
    progress.subRange(0.0, 0.05).report(static_cast<double>(k) / static_cast<double>(views.size()), "gathering the views' points");
    DepthFrame smooth = smoothDepth(views[k].frame, std::max(range, 2.0));
    if (!smooth.registered) smooth.colour = {};
    builder.build(smooth, cloud);
    for (std::size_t i = 0; i < cloud.points.size(); ++i) {
      const Eigen::Vector3f& p = cloud.points[i];
      if (!std::isfinite(p.x())) continue;
      points.push_back(views[k].cameraToSubject * p.cast<double>());
      sensors.push_back(views[k].cameraToSubject.translation());
      if (colour) {
        const bool has = !cloud.colour.empty();
        colours.push_back(has ? std::array<std::uint8_t, 3>{cloud.colour.data[3 * i], cloud.colour.data[3 * i + 1], cloud.colour.data[3 * i + 2]}
                              : std::array<std::uint8_t, 3>{0, 0, 0});
      }
    }
  }
  const auto pick = [](auto& from, const std::vector<std::size_t>& index) {
    std::remove_reference_t<decltype(from)> to;
    to.reserve(index.size());
    for (std::size_t i : index) to.push_back(from[i]);
    from = std::move(to);
  };
  const auto pickMask = [](auto& from, const std::vector<std::uint8_t>& mask) {
    std::remove_reference_t<decltype(from)> to;
    for (std::size_t i = 0; i < from.size(); ++i) {
      if (mask[i]) to.push_back(from[i]);
    }
    from = std::move(to);
  };
  progress.report(0.05, "thinning the points");
  {
    const std::vector<std::size_t> coarse = geom::thinToBudget(points, 2 * options.pointBudget);
    pick(points, coarse), pick(sensors, coarse);
    if (colour) pick(colours, coarse);
  }
  progress.report(0.1, "leaving out the outliers");
  {
    const std::vector<std::uint8_t> inliers = geom::statisticalInliers(points);
    pickMask(points, inliers), pickMask(sensors, inliers);
    if (colour) pickMask(colours, inliers);
  }
  {
    const std::vector<std::size_t> budget = geom::thinToBudget(points, options.pointBudget);
    pick(points, budget), pick(sensors, budget);
    if (colour) pick(colours, budget);
  }
  if (colour) {
    coloured.points.clear();
    for (const Eigen::Vector3d& p : points) coloured.points.push_back(p.cast<float>());
    coloured.colours = colours;
  }
  progress.report(0.15, "estimating the normals");
  geom::OrientedPoints oriented;
  oriented.normals = geom::estimateNormals(points, sensors);
  oriented.points = std::move(points);
  out.pointsUsed = static_cast<std::int64_t>(oriented.points.size());
  out.times.fusion = msSince(start);
  const auto surfaceStart = Clock::now();
  // Meshed finer than CGAL's defaults (Delaunay balls up to 30 spacings, 0.375 spacings off
  // the level set): a body's hip came out 5 mm short between 10,000 coarse faces. (3 and 0.2
  // spacings: 30,000 faces on 120,000 points, 5 s more on 300,000 for the same girths.)
  geom::PoissonOptions poisson;
  poisson.radius = 6.0, poisson.distance = 0.25;
  geom::TriangleMesh surface = geom::poissonSurface(oriented, poisson, progress.subRange(0.2, 0.95));
  // Four spacings: the spacing of points spread evenly over the surface's area.
  const double spacing = std::sqrt(geom::surfaceArea(surface) / static_cast<double>(oriented.points.size()));
  surface = geom::withoutSmallComponents(geom::trimFarFromPoints(surface, oriented.points, 4.0 * spacing));
  out.times.surface = msSince(surfaceStart);
  if (surface.nFaces() == 0) throw InvalidInput("reconstruction: the Poisson surface lies nowhere near the views' points");
  return surface;
}
}  // namespace

Reconstruction reconstruct(std::vector<ReconstructionView> views, const ReconstructionOptions& options, const geom::Progress& progress) {
  if (!(options.voxel > 0.0) || !(options.truncation >= 0.0) || !(options.edge >= 0.0) || !(options.maxDepth > options.minDepth)) {
    throw InvalidInput("reconstruction: the voxel must be positive, the truncation and edge length not negative, the depth range not empty");
  }
  if (options.method == SurfaceMethod::Poisson && options.pointBudget < 1000) {
    throw InvalidInput("reconstruction: a point budget of " + std::to_string(options.pointBudget) + " is too small for a surface (at least 1000)");
  }
  Reconstruction out;
  const auto start = Clock::now();
  // Clean-up, view by view on two threads: each view's returns within the depth range,
  // without the floor where one is seen, of the subject, without outliers; their points in the
  // subject's frame give the box to fuse in.
  std::vector<CleanView> cleaned(views.size());
  CloudOptions cleanUpCloud;
  cleanUpCloud.minDepth = options.minDepth, cleanUpCloud.maxDepth = options.maxDepth, cleanUpCloud.normals = false, cleanUpCloud.colour = false;
  {
    std::atomic<std::size_t> next{0}, done{0};
    std::atomic<bool> stop{false};
    std::exception_ptr failure;
    std::mutex failureLock;
    // The calling thread reports the progress (and so hears a cancel), the other only works.
    const auto work = [&](bool reporting) {
      OrganisedCloudBuilder builder(cleanUpCloud);
      OrganisedCloud cloud;
      for (std::size_t v = next++; v < views.size() && !stop; v = next++) {
        try {
          cleaned[v] = cleanView(views[v], options, builder, cloud);
          ++done;
          if (reporting) progress.subRange(0.0, 0.2).report(static_cast<double>(done) / static_cast<double>(views.size()), "cleaning up the views");
        } catch (...) {
          const std::lock_guard lock(failureLock);
          if (!failure) failure = std::current_exception();
          stop = true;
        }
      }
    };
    std::thread other(work, false);
    work(true);
    other.join();
    if (failure) std::rethrow_exception(failure);
    progress.subRange(0.0, 0.2).report(1.0, "cleaning up the views");
  }
  std::vector<ReconstructionView> kept;
  std::vector<float> depths;  // of every 16th return kept, for the median
  std::vector<std::optional<SeenFloor>> floors;  // each kept view's, in its camera's frame
  std::vector<DepthFrame> forRegistration;        // each kept view's subject and the floor round it
  std::vector<Eigen::AlignedBox3d> boxes;         // each kept view's returns'
  Eigen::AlignedBox3d box;
  // What warnings call a view: its number in the session, else its place in the list.
  const auto nameOf = [](const ReconstructionView& view, std::size_t place) { return view.number >= 0 ? view.number : static_cast<int>(place); };
  for (size_t v = 0; v < views.size(); ++v) {
    CleanView& c = cleaned[v];
    out.floorsRemoved += c.floor.has_value(), out.outliersRemoved += c.outliers;
    if (c.points == 0) {
      out.warnings.push_back("view " + std::to_string(nameOf(views[v], v)) + ": no returns within " +
                             std::to_string(static_cast<int>(options.minDepth)) + "–" + std::to_string(static_cast<int>(options.maxDepth)) +
                             " mm above the floor (an empty room?): left out");
      continue;
    }
    box.extend(c.box), boxes.push_back(c.box);
    depths.insert(depths.end(), c.depths.begin(), c.depths.end());
    kept.push_back(std::move(views[v]));
    floors.push_back(c.floor);
    forRegistration.push_back(std::move(c.forRegistration));
  }
  if (kept.empty()) {
    throw InvalidInput("reconstruction: none of the " + std::to_string(views.size()) + " views has returns within " +
                       std::to_string(static_cast<int>(options.minDepth)) + "–" + std::to_string(static_cast<int>(options.maxDepth)) +
                       " mm above the floor (an empty room, or the subject outside the depth range?)");
  }
  if (kept.size() == 1) out.warnings.emplace_back("one view only: its surface is what that side of the subject shows, open behind");
  out.times.cleanUp = msSince(start);
  std::nth_element(depths.begin(), depths.begin() + static_cast<std::ptrdiff_t>(depths.size() / 2), depths.end());
  const double medianDepth = depths.empty() ? 0.0 : depths[depths.size() / 2];
  // Three σ of the sensor's noise at the views' median depth: the smoothing's range, the
  // fusion's least band.
  const double noiseBand = 3.0 * StructuredLightModel{}.sigma(medianDepth);

  // The poses refined: each view's subject, its noise smoothed (within three σ of the
  // sensor's noise at the views' median depth), as points with normals at its pose, all
  // registered together. A view that does not register is left out.
  if (options.refinePoses && kept.size() > 1) {
    const auto registrationStart = Clock::now();
    CloudOptions withNormals = cleanUpCloud;
    withNormals.normals = true;
    OrganisedCloudBuilder normalsBuilder(withNormals);
    OrganisedCloud cloud;
    std::vector<PointCloud> clouds(kept.size());
    for (size_t k = 0; k < kept.size(); ++k) {
      progress.subRange(0.2, 0.25).report(static_cast<double>(k) / static_cast<double>(kept.size()), "smoothing the views for registration");
      normalsBuilder.build(smoothDepth(forRegistration[k], std::max(noiseBand, 2.0)), cloud);
      appendValidPoints(cloud, kept[k].cameraToSubject, clouds[k]);
    }
    out.registration = registerViews(clouds, options.registration, progress.subRange(0.25, 0.35));
    std::vector<ReconstructionView> registered;
    std::vector<std::optional<SeenFloor>> registeredFloors;
    box.setEmpty();  // of the views' boxes moved by their corrections
    for (size_t k = 0; k < kept.size(); ++k) {
      const ViewRegistration& r = out.registration->views[k];
      out.registeredViews.push_back(nameOf(kept[k], k));
      if (!r.registered) {
        out.warnings.push_back("view " + std::to_string(nameOf(kept[k], k)) + " does not register with the others (" + r.problem +
                               "; did the subject move?): left out");
        continue;
      }
      kept[k].cameraToSubject = r.correction * kept[k].cameraToSubject;
      for (int corner = 0; corner < 8; ++corner) box.extend(r.correction * boxes[k].corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)));
      registered.push_back(std::move(kept[k]));
      registeredFloors.push_back(floors[k]);
    }
    kept = std::move(registered), floors = std::move(registeredFloors);
    out.times.registration = msSince(registrationStart);
  }
  out.viewsFused = static_cast<int>(kept.size());

  // Fusion, in the box of what the views saw and two truncations round it. A band narrower
  // than the noise drops the samples furthest behind the surface and pulls it in (2.7 m away,
  // σ 11 mm: the mannequin's waist and hip came out 11 and 7 mm short at 16 mm).
  geom::TriangleMesh fused;
  std::optional<TsdfVolume> volume;
  PointCloud colouredPoints;  // Poisson's points with the colour they were seen in
  const bool colour = options.colour && std::any_of(kept.begin(), kept.end(), [](const ReconstructionView& v) { return v.frame.hasColour() && v.frame.registered; });
  if (options.method == SurfaceMethod::Poisson) {
    fused = poissonOfViews(kept, noiseBand, colour, options, out, colouredPoints, progress.subRange(0.35, 0.85));
  } else {
    TsdfOptions tsdf;
    tsdf.voxelSize = options.voxel;
    tsdf.truncation = options.truncation > 0.0 ? options.truncation : std::max(4.0 * options.voxel, noiseBand);
    tsdf.maxDepth = options.maxDepth;
    tsdf.colour = colour;
    out.truncation = tsdf.truncation;
    box = Eigen::AlignedBox3d(box.min().array() - 2.0 * tsdf.truncation, box.max().array() + 2.0 * tsdf.truncation);
    const auto fuseStart = Clock::now();
    volume.emplace(box, tsdf);
    out.voxels = volume->dimensions();
    for (size_t k = 0; k < kept.size(); ++k) {
      progress.subRange(0.35, 0.8).report(static_cast<double>(k) / static_cast<double>(kept.size()), "fusing the views");
      volume->integrate(kept[k].frame, kept[k].cameraToSubject);
    }
    out.times.fusion = msSince(fuseStart);
    const auto surfaceStart = Clock::now();
    fused = geom::withoutSmallComponents(volume->extractSurface(progress.subRange(0.8, 0.85)));
    out.times.surface = msSince(surfaceStart);
    if (fused.nFaces() == 0) throw InvalidInput("reconstruction: the views fused to no surface (too few returns, or the voxel too large)");
  }
  // Remeshed where asked (the holes' rims kept), then the holes where no view saw the body
  // closed at the density round them (remeshing a filled surface opened it again here).
  const auto remeshStart = Clock::now();
  const geom::TriangleMesh remeshed = options.edge > 0.0 ? geom::remeshIsotropic(fused, options.edge, 3, progress.subRange(0.85, 0.95)) : fused;
  out.times.remeshing = msSince(remeshStart);
  const auto holesStart = Clock::now();
  // One view shows one side: its rim is no hole, and closing it took 90 s on a ball.
  geom::HoleFilling filling = geom::fillHoles(remeshed, kept.size() == 1 ? 0 : options.largestHole, progress.subRange(0.95, 1.0));
  out.times.holes = msSince(holesStart);
  out.holes = filling.holes, out.holesFilled = filling.filled;
  out.mesh = std::move(filling.mesh);
  // The colour the views saw at each vertex: of the volume (the holes' patches that of the
  // nearest seen), or of the nearest of Poisson's points.
  if (!colouredPoints.colours.empty()) {
    const PointsAdaptor adaptor{colouredPoints.points};
    const PointTree tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16));
    out.mesh.colours.resize(out.mesh.nVertices(), 3);
    for (Eigen::Index v = 0; v < out.mesh.nVertices(); ++v) {
      const Eigen::Vector3f q = out.mesh.vertices.row(v).transpose().cast<float>();
      std::size_t nearest = 0;
      float d2 = 0.0f;
      tree.knnSearch(q.data(), 1, &nearest, &d2);
      const auto& c = colouredPoints.colours[nearest];
      out.mesh.colours.row(v) << c[0], c[1], c[2];
    }
  } else if (volume && volume->options().colour) {
    out.mesh.colours.resize(out.mesh.nVertices(), 3);
    constexpr std::array<std::uint8_t, 3> kUnseen{198, 178, 166};
    for (Eigen::Index v = 0; v < out.mesh.nVertices(); ++v) {
      const auto c = volume->colourAt(out.mesh.vertices.row(v).transpose()).value_or(kUnseen);
      out.mesh.colours.row(v) << c[0], c[1], c[2];
    }
  }
  // The floor as the views saw it, each at its pose as fused.
  std::vector<SeenFloor> inSubjectFrame;
  for (size_t k = 0; k < kept.size(); ++k) {
    if (floors[k]) inSubjectFrame.push_back({inSubject(floors[k]->plane, kept[k].cameraToSubject), floors[k]->rms});
  }
  out.floor = averageFloor(inSubjectFrame);
  if (options.levelOnFloor && out.floor) {
    out.toProjectFrame = levelling(*out.floor, geom::boundingBox(out.mesh).center());
    for (Eigen::Index i = 0; i < out.mesh.vertices.rows(); ++i) {
      Eigen::Vector3d v = out.toProjectFrame * Eigen::Vector3d(out.mesh.vertices.row(i).transpose());
      v.y() = std::max(v.y(), 0.0);  // the subject stands on the floor: nothing of it is below
      out.mesh.vertices.row(i) = v.transpose();
    }
    // Facing +Z: as calibrated, unless the feet say the subject stood turned from it.
    // (Feet less than 15 mm before the ankles say nothing: a ball on the floor has none.)
    if (const auto heading = geom::headingFromFeet(out.mesh); heading && heading->reach >= 15.0) {
      out.headingDeg = heading->angle * 180.0 / M_PI;
      if (std::abs(*out.headingDeg) > 30.0) {
        const Eigen::Vector3d middle = geom::boundingBox(out.mesh).center();
        const Eigen::Isometry3d turn = Eigen::Translation3d(middle.x(), 0.0, middle.z()) * Eigen::AngleAxisd(-heading->angle, Eigen::Vector3d::UnitY()) *
                                       Eigen::Translation3d(-middle.x(), 0.0, -middle.z());
        for (Eigen::Index i = 0; i < out.mesh.vertices.rows(); ++i) out.mesh.vertices.row(i) = (turn * Eigen::Vector3d(out.mesh.vertices.row(i).transpose())).transpose();
        out.toProjectFrame = turn * out.toProjectFrame;
        out.turnedToFace = true;
      }
    }
  }
  progress.report(1.0, "done");
  return out;
}

Reconstruction reconstruct(const CaptureSession& session, const ReconstructionOptions& options, const geom::Progress& progress) {
  if (session.views.empty() || session.nFrames() == 0) throw InvalidInput("reconstruction: " + session.folder.string() + " has no frames to fuse");
  std::vector<ReconstructionView> views;
  std::vector<std::string> warnings;
  for (int v = 0; v < static_cast<int>(session.views.size()); ++v) {
    const SessionView& view = session.views[static_cast<size_t>(v)];
    if (view.frames.empty()) {
      warnings.push_back("view " + std::to_string(v) + " has no frames: left out");
      continue;
    }
    views.push_back({loadViewFrame(session, v), view.cameraToSubject, v});
  }
  Reconstruction out = reconstruct(std::move(views), options, progress);
  out.warnings.insert(out.warnings.begin(), warnings.begin(), warnings.end());
  return out;
}

}  // namespace sartor::scan
