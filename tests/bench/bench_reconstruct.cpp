// The whole reconstruction (clean-up, registration, fusion, surface, remeshing, holes,
// levelling) of the standard mannequin standing on a floor, 24 turntable views of 640×480 by a
// column of two sensors 1.5 m away, against the targets (a remeshed watertight body
// by TSDF in under 15 s on two cores, peak memory under 4 GiB) and against Open3D on the same
// 48 frames in the same run: its point-to-plane ICP and pose graph, and its TSDF fusion and
// surface by its dense UniformTSDFVolume and by its sparse VoxelBlockGrid; every surface
// measured against the true body by the same code.
#include <benchmark/benchmark.h>

#include <nlohmann/json.hpp>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "open3d_peer.hpp"
#include "sartor/geom/body_measurement.hpp"
#include "sartor/geom/mannequin.hpp"
#include "sartor/geom/mesh.hpp"
#include "sartor/geom/mesh_io.hpp"
#include "sartor/geom/surface_distance.hpp"
#include "sartor/scan/capture_session.hpp"
#include "sartor/scan/reconstruction.hpp"
#include "sartor/scan/synthetic_capture.hpp"

namespace fs = std::filesystem;
using namespace sartor;

namespace {

constexpr double kVoxel = 4.0;  // mm, ReconstructionOptions' default, and the peer's
constexpr double kEdge = 5.0;   // mm, the remeshed surface's edges
constexpr double kMaxDepth = 3500.0;  // mm, ReconstructionOptions' default: the room behind is left out
const char* const kTrunk[] = {"stature", "bust_girth", "waist_girth", "hip_girth"};

struct Capture {
  geom::TriangleMesh truth;  // the body alone, without the floor it stands on
  geom::BodyMeasurement truthMeasured;
  std::vector<scan::TurntableView> views;
};

// The capture: 24 views from 1.5 m by two sensors one above the other (one sees 1.2 m
// of the body's height from there), the body standing on a floor that each view sees too.
const Capture& mannequin() {
  static const Capture c = [] {
    Capture out;
    out.truth = geom::buildMannequin(geom::defaultMannequin(geom::Sex::Female));
    out.truthMeasured = geom::measureBody(out.truth);
    scan::SyntheticSensorOptions options;
    options.colour = options.infrared = false;
    const scan::FramedTurntable framed = scan::framedTurntable(geom::boundingBox(out.truth), options.intrinsics, 24, 1500.0, 2);
    out.views = scan::captureTurntable(options, scan::prepareForRendering(scan::standingOnFloor(out.truth)), framed);
    return out;
  }();
  return c;
}

std::vector<scan::ReconstructionView> reconstructionViews() {
  std::vector<scan::ReconstructionView> views;
  for (size_t v = 0; v < mannequin().views.size(); ++v) {
    views.push_back({mannequin().views[v].frame, mannequin().views[v].cameraPoseInSubject, static_cast<int>(v)});
  }
  return views;
}

// A surface against the true body: each of its vertices' distance to the body's triangles.
struct Accuracy {
  double mean = 0.0, p95 = 0.0, largest = 0.0;
};

Accuracy accuracy(const geom::TriangleMesh& surface) {
  std::vector<double> off = geom::distancesToSurface(surface.vertices, mannequin().truth);
  std::sort(off.begin(), off.end());
  Accuracy a;
  for (double d : off) a.mean += d / static_cast<double>(off.size());
  a.p95 = off[off.size() * 95 / 100], a.largest = off.back();
  return a;
}

// The stature's and trunk's girths' errors against the true body's, measured by the same
// engine, and last the error of the bust point's height (the bust girth's level, which the
// engine finds on the surface); none where the surface cannot be measured as a standing body.
std::vector<double> trunkErrors(const geom::TriangleMesh& surface) {
  try {
    const geom::BodyMeasurement got = geom::measureBody(surface);
    std::vector<double> errors;
    for (const char* key : kTrunk) {
      errors.push_back(got.measurements.valueMm(key).value_or(NAN) - mannequin().truthMeasured.measurements.valueMm(key).value());
    }
    const geom::Landmark* bust = got.landmarks.find("bust_point_left");
    const geom::Landmark* trueBust = mannequin().truthMeasured.landmarks.find("bust_point_left");
    errors.push_back(bust && trueBust ? bust->position.y() - trueBust->position.y() : NAN);
    return errors;
  } catch (const std::exception&) {
    return {};
  }
}

double peakRssMiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // kB on Linux
}

struct Ours {
  double totalMs = 0.0;
  scan::Reconstruction::Times times;
  double truncation = 0.0;
  Eigen::Vector3i voxels = Eigen::Vector3i::Zero();
  Eigen::Index faces = 0, boundary = 0;
  int viewsFused = 0;
  double poseAngleDeg = NAN, poseShiftMm = NAN;  // the refined poses' largest departure from the true ones
  Accuracy accuracy;
  std::vector<double> trunk;  // empty where not measurable
  double peakMiB = 0.0;
  std::int64_t points = 0;  // Poisson's
};
Ours gTsdf;
bool gTsdfRan = false;

// One reconstruction of the capture with `options`, timed, its figures into `state`.
Ours runOurs(const scan::ReconstructionOptions& options, benchmark::State& state) {
  Ours o;
  for (auto _ : state) {
    state.PauseTiming();
    std::vector<scan::ReconstructionView> views = reconstructionViews();
    state.ResumeTiming();
    const auto t0 = std::chrono::steady_clock::now();
    const scan::Reconstruction r = scan::reconstruct(std::move(views), options);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    state.PauseTiming();
    // The process's peak, the capture's rendering included (it comes first).
    o.peakMiB = peakRssMiB();
    o.totalMs = ms, o.times = r.times, o.truncation = r.truncation, o.voxels = r.voxels, o.viewsFused = r.viewsFused, o.points = r.pointsUsed;
    if (r.registration) {
      o.poseAngleDeg = o.poseShiftMm = 0.0;
      for (const scan::ViewRegistration& v : r.registration->views) {
        o.poseAngleDeg = std::max(o.poseAngleDeg, v.angleDeg()), o.poseShiftMm = std::max(o.poseShiftMm, v.shiftMm());
      }
    }
    o.faces = r.mesh.nFaces(), o.boundary = geom::countEdges(r.mesh).boundary;
    o.accuracy = accuracy(r.mesh);
    o.trunk = trunkErrors(r.mesh);
    state.counters["total_ms"] = ms;
    state.counters["cleanup_ms"] = r.times.cleanUp, state.counters["registration_ms"] = r.times.registration;
    state.counters["fusion_ms"] = r.times.fusion, state.counters["surface_ms"] = r.times.surface;
    state.counters["remesh_ms"] = r.times.remeshing, state.counters["holes_ms"] = r.times.holes;
    state.counters["faces"] = static_cast<double>(o.faces), state.counters["boundary_edges"] = static_cast<double>(o.boundary);
    state.counters["mean_mm"] = o.accuracy.mean, state.counters["p95_mm"] = o.accuracy.p95;
    for (size_t k = 0; k < std::size(kTrunk); ++k) {
      state.counters[std::string(kTrunk[k]) + "_err_mm"] = o.trunk.empty() ? NAN : o.trunk[k];
    }
    state.counters["peak_rss_mib"] = o.peakMiB;
    state.ResumeTiming();
  }
  return o;
}

void BM_ReconstructTsdf(benchmark::State& state) {
  (void)mannequin();
  scan::ReconstructionOptions options;
  options.voxel = kVoxel, options.edge = kEdge, options.maxDepth = kMaxDepth;
  gTsdf = runOurs(options, state), gTsdfRan = true;
}
BENCHMARK(BM_ReconstructTsdf)->Unit(benchmark::kMillisecond)->Iterations(1);

// The same capture by Poisson reconstruction on the default point budget (300,000), against
// the 60 s.
Ours gPoisson;
bool gPoissonRan = false;

void BM_ReconstructPoisson(benchmark::State& state) {
  (void)mannequin();
  scan::ReconstructionOptions options;
  options.method = scan::SurfaceMethod::Poisson, options.edge = kEdge, options.maxDepth = kMaxDepth;
  gPoisson = runOurs(options, state), gPoissonRan = true;
}
BENCHMARK(BM_ReconstructPoisson)->Unit(benchmark::kMillisecond)->Iterations(1);

// Open3D on the same 48 frames, written as a capture session at their true poses, over the
// true body's box (two truncations round it, as ours fuses round what the views saw, and
// standing a voxel above the floor, which Open3D would fuse as well as the body); its two
// surfaces (the dense volume's and the sparse grid's) read back. None (and why) where it
// cannot run.
struct Peer {
  nlohmann::json figures;
  geom::TriangleMesh uniform, blocks;
};

std::optional<Peer> runPeer(const fs::path& work, double truncation) {
  const fs::path session = work / "mannequin_session";
  bench::writeTurntableSession(session, "mannequin", mannequin().views);
  const Eigen::AlignedBox3d body = geom::boundingBox(mannequin().truth);
  Eigen::Vector3d low = body.min().array() - 2.0 * truncation, high = body.max().array() + 2.0 * truncation;
  low.y() = kVoxel;
  const fs::path uniform = work / "open3d_uniform.ply", blocks = work / "open3d_blocks.ply";
  fs::remove(uniform), fs::remove(blocks);
  std::string arguments =
      session.string() + " " + std::to_string(kVoxel) + " " + std::to_string(truncation) + " " + std::to_string(kMaxDepth);
  for (int i = 0; i < 3; ++i) arguments += " " + std::to_string(low[i]);
  for (int i = 0; i < 3; ++i) arguments += " " + std::to_string(high[i]);
  arguments += " " + uniform.string() + " " + blocks.string() + " --icp";
  auto found = bench::runOpen3dPeer(work, "open3d_reconstruct.py", arguments);
  if (!found) return std::nullopt;
  return Peer{*found, geom::readMesh(uniform).mesh, geom::readMesh(blocks).mesh};
}

std::string format(const char* f, double v) {
  char text[64];
  std::snprintf(text, sizeof text, f, v);
  return text;
}

// `text` padded to `width` characters (UTF-8: "°" is one character of two bytes).
std::string padded(const std::string& text, size_t width) {
  const auto characters = static_cast<size_t>(
      std::count_if(text.begin(), text.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
  return text + std::string(width > characters ? width - characters : 0, ' ');
}

// A row of the table: ours, then each Open3D fusion's figure and its ratio to ours.
void row(const std::string& what, const std::string& ours, const std::string& uniform = "", const std::string& uniformRatio = "",
         const std::string& blocks = "", const std::string& blocksRatio = "") {
  std::printf("  %s %s %s %s %s %s\n", padded(what, 36).c_str(), padded(ours, 16).c_str(), padded(uniform, 16).c_str(),
              padded(uniformRatio, 8).c_str(), padded(blocks, 16).c_str(), blocksRatio.c_str());
}

// One of Open3D's surfaces, measured as ours.
struct PeerSurface {
  const nlohmann::json* figures = nullptr;
  const geom::TriangleMesh* mesh = nullptr;
  Accuracy accuracy;
  std::vector<double> trunk;
  double get(const char* key) const { return figures && figures->contains(key) ? (*figures)[key].get<double>() : NAN; }
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (!gTsdfRan) return 0;
  const Ours& o = gTsdf;

  const fs::path work = bench::peerWorkDir();
  const std::optional<Peer> found = runPeer(work, o.truncation);
  PeerSurface uniform, blocks;
  if (found) {
    uniform = {&found->figures["uniform"], &found->uniform, accuracy(found->uniform), trunkErrors(found->uniform)};
    blocks = {&found->figures["blocks"], &found->blocks, accuracy(found->blocks), trunkErrors(found->blocks)};
  }
  const auto shared = [&](const char* key) { return found && found->figures.contains(key) ? found->figures[key].get<double>() : NAN; };
  const auto s = [](double ms) { return std::isfinite(ms) ? format("%.2f s", ms / 1000.0) : std::string("-"); };
  const auto mm = [](double v) { return format("%.3f mm", v); };
  const auto ratio = [](double peer, double ours) { return std::isfinite(peer) ? format("%.2f x", peer / ours) : std::string(); };
  const auto count = [](double v) { return std::isfinite(v) ? format("%.0f", v) : std::string("-"); };

  const double registration = shared("icp_ms") + shared("pose_graph_ms");
  const double ourFusion = o.times.fusion + o.times.surface;
  const auto fusion = [](const PeerSurface& p) { return p.get("fuse_ms") + p.get("extract_ms"); };
  const auto orZero = [](double v) { return std::isfinite(v) ? v : 0.0; };
  const auto total = [&](const PeerSurface& p) { return orZero(registration) + orZero(p.get("crop_ms")) + fusion(p); };
  // A figure of each of Open3D's surfaces and its ratio to ours.
  const auto both = [&](const std::string& what, const std::string& ours, double ourValue, const auto& figure, const auto& text) {
    if (!found) return row(what, ours);
    const double u = figure(uniform), b = figure(blocks);
    row(what, ours, text(u), ratio(u, ourValue), text(b), ratio(b, ourValue));
  };

  std::printf("\nthe standard mannequin on a floor, 24 turntable views by two sensors from 1.5 m (%zu frames of 640×480, %d fused), "
              "voxel %.0f mm, truncation %.1f mm (as ours chose it), remeshed at %.0f mm\n",
              mannequin().views.size(), o.viewsFused, kVoxel, o.truncation, kEdge);
  if (!found) std::printf("  (Open3D not run)\n");
  row("", "ours", "Open3D uniform", "ratio", "Open3D blocks", "ratio");
  both("whole pipeline (target 15 s)", s(o.totalMs), o.totalMs, total, s);
  row("  clean-up", s(o.times.cleanUp), found ? "-" : "", "", found ? s(blocks.get("crop_ms")) + " crop" : "",
      found ? ratio(blocks.get("crop_ms"), o.times.cleanUp) : "");
  both("  registration", s(o.times.registration), o.times.registration, [&](const PeerSurface&) { return registration; }, s);
  // Both registrations start from the true poses: how far they move them is their error.
  const std::string theirs =
      std::isfinite(registration) ? format("%.2f°", shared("pose_angle_deg")) + format(" %.1f mm", shared("pose_shift_mm")) : "-";
  row("    poses left from the true ones", format("%.2f°", o.poseAngleDeg) + format(" %.1f mm", o.poseShiftMm), found ? theirs : "", "",
      found ? theirs : "");
  both("  fusion", s(o.times.fusion), o.times.fusion, [](const PeerSurface& p) { return p.get("fuse_ms"); }, s);
  both("  surface", s(o.times.surface), o.times.surface, [](const PeerSurface& p) { return p.get("extract_ms"); }, s);
  row("  remeshing", s(o.times.remeshing), found ? "-" : "", "", found ? "-" : "");
  row("  holes", s(o.times.holes), found ? "-" : "", "", found ? "-" : "");
  both("fusion + surface", s(ourFusion), ourFusion, fusion, s);
  both("voxels", format("%.1f M", o.voxels.cast<double>().prod() / 1e6), o.voxels.cast<double>().prod(),
       [](const PeerSurface& p) { return p.get("voxels"); }, [](double v) { return format("%.1f M", v / 1e6); });
  both("faces", count(static_cast<double>(o.faces)), static_cast<double>(o.faces), [](const PeerSurface& p) { return p.get("faces"); }, count);
  const auto boundary = [](const PeerSurface& p) { return static_cast<double>(geom::countEdges(*p.mesh).boundary); };
  if (found) {
    row("boundary edges (watertight: 0)", count(static_cast<double>(o.boundary)), count(boundary(uniform)), "", count(boundary(blocks)));
  } else {
    row("boundary edges (watertight: 0)", count(static_cast<double>(o.boundary)));
  }
  both("distance to the truth, mean (1.0)", mm(o.accuracy.mean), o.accuracy.mean, [](const PeerSurface& p) { return p.accuracy.mean; }, mm);
  both("  95th percentile (3.0)", mm(o.accuracy.p95), o.accuracy.p95, [](const PeerSurface& p) { return p.accuracy.p95; }, mm);
  both("  largest", format("%.1f mm", o.accuracy.largest), o.accuracy.largest, [](const PeerSurface& p) { return p.accuracy.largest; },
       [](double v) { return format("%.1f mm", v); });
  const double limits[] = {2.0, 4.0, 4.0, 4.0};
  const auto trunk = [](const std::vector<double>& errors, size_t k) {
    return errors.empty() ? std::string("unmeasurable") : format("%+.2f mm", errors[k]);
  };
  for (size_t k = 0; k < std::size(kTrunk); ++k) {
    const std::string what = std::string(kTrunk[k]) + format(" error (%.0f)", limits[k]);
    if (found) {
      row(what, trunk(o.trunk, k), trunk(uniform.trunk, k), "", trunk(blocks.trunk, k));
    } else {
      row(what, trunk(o.trunk, k));
    }
  }
  const auto level = [](const std::vector<double>& errors) {
    return errors.empty() ? std::string("-") : format("%+.1f mm", errors.back());
  };
  if (found) {
    row("  the bust girth's level (its point)", level(o.trunk), level(uniform.trunk), "", level(blocks.trunk));
  } else {
    row("  the bust girth's level (its point)", level(o.trunk));
  }
  both("peak memory (target 4096 MiB)", format("%.0f MiB", o.peakMiB), o.peakMiB, [](const PeerSurface& p) { return p.get("peak_mib"); },
       [](double v) { return format("%.0f MiB", v); });
  if (found) {
    std::printf("  Our peak memory is the process's, the capture's rendering included; Open3D's, its Python process's after each fusion (the\n"
                "  sparse grid first). Open3D's pipeline is its registration (%.0f pairs of point-to-plane ICP from the true poses, a pose\n"
                "  graph; median ICP residual %.2f mm), then its fusion and surface at the true poses: \"uniform\" a dense\n"
                "  UniformTSDFVolume, a cube round the body's box (the volume is one); \"blocks\" its tensor VoxelBlockGrid (blocks of 16³\n"
                "  voxels where the returns are, the floor and the room too), its surface cut to the box. Their fragments (%.0f and %.0f)\n"
                "  left out as ours are; no remeshing or hole filling, so their surfaces are open: their soles at the box's floor (the\n"
                "  stature short by it), and on them the engine may find the bust girth's level elsewhere than on the body.\n",
                shared("pairs"), shared("icp_rms_mm"), uniform.get("fragments"), blocks.get("fragments"));
  }
  std::printf("  targets: whole pipeline under 15 s: %s; peak under 4 GiB: %s; watertight: %s\n\n", o.totalMs < 15000.0 ? "met" : "NOT met",
              o.peakMiB < 4096.0 ? "met" : "NOT met", o.boundary == 0 ? "yes" : "NO");
  if (gPoissonRan) {
    const Ours& q = gPoisson;
    std::printf("the same by Poisson reconstruction of %lld points (the default budget), remeshed at %.0f mm\n", static_cast<long long>(q.points), kEdge);
    row("whole pipeline (target 60 s)", s(q.totalMs));
    row("  registration", s(q.times.registration));
    row("  points: gathering, thinning, outliers, normals", s(q.times.fusion));
    row("  Poisson surface and trimming", s(q.times.surface));
    row("  remeshing", s(q.times.remeshing));
    row("  holes", s(q.times.holes));
    row("faces", count(static_cast<double>(q.faces)));
    row("boundary edges (watertight: 0)", count(static_cast<double>(q.boundary)));
    row("distance to the truth, mean", mm(q.accuracy.mean));
    row("  95th percentile", mm(q.accuracy.p95));
    for (size_t k = 0; k < std::size(kTrunk); ++k) row(std::string(kTrunk[k]) + format(" error (%.0f)", limits[k]), trunk(q.trunk, k));
    row("peak memory (target 4096 MiB)", format("%.0f MiB", q.peakMiB));
    std::printf("  targets: whole pipeline under 60 s: %s; watertight: %s\n\n", q.totalMs < 60000.0 ? "met" : "NOT met", q.boundary == 0 ? "yes" : "NO");
  }
  return 0;
}
