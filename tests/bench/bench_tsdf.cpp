// TSDF fusion of turntable captures and its surface, against Open3D's UniformTSDFVolume on
// the same frames, poses, voxel and truncation: a ball of 150 mm from 1.5 m (24 views, the
// sensor's default error model), whose truth is closed-form, and the standard mannequin
// (24 turntable views from 1.5 m by a column of two sensors), timed.
#include <benchmark/benchmark.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <vector>

#include "sartor/geom/mannequin.hpp"
#include "sartor/geom/mesh.hpp"
#include "sartor/geom/mesh_components.hpp"
#include "sartor/geom/surface_distance.hpp"
#include "sartor/scan/capture_session.hpp"
#include "sartor/scan/synthetic_capture.hpp"
#include "sartor/scan/tsdf_volume.hpp"
#include "open3d_peer.hpp"
#include "synthetic_scenes.hpp"

namespace fs = std::filesystem;
using namespace sartor;

namespace {

const Eigen::Vector3d kBallCentre(0.0, 1000.0, 0.0);
constexpr double kBallRadius = 150.0;

struct Capture {
  std::vector<scan::TurntableView> views;
  Eigen::AlignedBox3d box;  // what the volume covers
  geom::TriangleMesh truth;
};

const Capture& ball() {
  static const Capture c = [] {
    scan::SyntheticSensorOptions options;
    options.colour = options.infrared = false;
    scan::SyntheticSensor sensor(options);
    Capture out;
    out.views = scan::captureTurntable(sensor, scan::prepareForRendering(scan::test::icosphere(kBallCentre, kBallRadius, 5)), scan::Turntable{{0, 0, 0}, 24},
                                       scan::lookAt({0, 1000, 1500}, kBallCentre));
    const double margin = kBallRadius + 16.0;
    out.box = Eigen::AlignedBox3d(kBallCentre.array() - margin, kBallCentre.array() + margin);
    return out;
  }();
  return c;
}

const Capture& mannequin() {
  static const Capture c = [] {
    const geom::TriangleMesh body = geom::buildMannequin(geom::defaultMannequin(geom::Sex::Female));
    scan::SyntheticSensorOptions options;
    options.colour = options.infrared = false;
    const Eigen::AlignedBox3d box = geom::boundingBox(body);
    // The capture: 24 turntable views at 1.5 m, a column of two sensors (one does not
    // see the whole height from there).
    const scan::FramedTurntable framed = scan::framedTurntable(box, options.intrinsics, 24, 1500.0, 2);
    Capture out;
    out.truth = body;
    out.views = scan::captureTurntable(options, scan::prepareForRendering(body), framed);
    const double radius = 0.5 * std::hypot(box.sizes().x(), box.sizes().z());
    out.box = Eigen::AlignedBox3d(Eigen::Vector3d(box.center().x() - radius, box.min().y() - 20.0, box.center().z() - radius) ,
                                  Eigen::Vector3d(box.center().x() + radius, box.max().y() + 20.0, box.center().z() + radius));
    return out;
  }();
  return c;
}

struct Result {
  double fuseMs = 0.0, extractMs = 0.0;
  geom::TriangleMesh surface;
  double voxels = 0.0;
};

Result fuse(const Capture& capture, double voxel) {
  scan::TsdfOptions options;
  options.voxelSize = voxel, options.truncation = 4.0 * voxel;
  scan::TsdfVolume volume(capture.box, options);
  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& v : capture.views) volume.integrate(v.frame, v.cameraPoseInSubject);
  const auto t1 = std::chrono::steady_clock::now();
  Result r;
  r.surface = geom::withoutSmallComponents(volume.extractSurface());
  const auto t2 = std::chrono::steady_clock::now();
  r.fuseMs = std::chrono::duration<double, std::milli>(t1 - t0).count();
  r.extractMs = std::chrono::duration<double, std::milli>(t2 - t1).count();
  r.voxels = static_cast<double>(volume.dimensions().prod());
  return r;
}

std::pair<double, double> ballError(const geom::TriangleMesh& m) {
  std::vector<double> off;
  for (Eigen::Index v = 0; v < m.nVertices(); ++v) off.push_back(std::abs((m.vertices.row(v).transpose() - kBallCentre).norm() - kBallRadius));
  double mean = 0.0;
  for (double d : off) mean += d / static_cast<double>(off.size());
  std::sort(off.begin(), off.end());
  return {mean, off[static_cast<size_t>(0.95 * static_cast<double>(off.size() - 1))]};
}

double gBallMs = 0.0, gBallMean = 0.0, gBallP95 = 0.0;

void BM_TsdfBall24Views2mm(benchmark::State& state) {
  (void)ball();
  for (auto _ : state) {
    const Result r = fuse(ball(), 2.0);
    const auto [mean, p95] = ballError(r.surface);
    gBallMs = gBallMs == 0.0 ? r.fuseMs + r.extractMs : std::min(gBallMs, r.fuseMs + r.extractMs);
    gBallMean = mean, gBallP95 = p95;
    state.counters["fuse_ms"] = r.fuseMs, state.counters["extract_ms"] = r.extractMs, state.counters["voxels"] = r.voxels;
    state.counters["mean_mm"] = mean, state.counters["p95_mm"] = p95;
  }
}
BENCHMARK(BM_TsdfBall24Views2mm)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_TsdfMannequin24Views(benchmark::State& state) {
  (void)mannequin();
  const double voxel = static_cast<double>(state.range(0));
  for (auto _ : state) {
    const Result r = fuse(mannequin(), voxel);
    state.counters["fuse_ms"] = r.fuseMs, state.counters["extract_ms"] = r.extractMs, state.counters["voxels"] = r.voxels;
    state.counters["faces"] = static_cast<double>(r.surface.nFaces()), state.counters["voxel_mm"] = voxel;
    state.counters["boundary_edges"] = static_cast<double>(geom::countEdges(r.surface).boundary);
    // The fused surface (before its holes are filled) against the true one, with the band of
    // four voxels (scan::reconstruct widens it where the noise is wider).
    std::vector<double> off = geom::distancesToSurface(r.surface.vertices, mannequin().truth);
    std::sort(off.begin(), off.end());
    double mean = 0.0;
    for (double d : off) mean += d / static_cast<double>(off.size());
    state.counters["mean_mm"] = mean, state.counters["p95_mm"] = off[off.size() * 95 / 100];
  }
}
BENCHMARK(BM_TsdfMannequin24Views)->Arg(3)->Arg(4)->Unit(benchmark::kMillisecond)->Iterations(1);

// Open3D on the ball's frames, written as a capture session; none (and why) where it cannot run.
std::optional<nlohmann::json> runPeer(const fs::path& work) {
  const fs::path session = work / "ball_session";
  bench::writeTurntableSession(session, "ball", ball().views);
  return bench::runOpen3dPeer(work, "open3d_tsdf.py",
                              session.string() + " 2 8 " + std::to_string(kBallCentre.x()) + " " + std::to_string(kBallCentre.y()) + " " +
                                  std::to_string(kBallCentre.z()) + " " + std::to_string(kBallRadius));
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (gBallMs == 0.0) return 0;
  std::printf("\nball, 24 views from 1.5 m, 2 mm voxels, 8 mm truncation: ours %.0f ms (fuse + surface), mean %.3f mm, 95th percentile %.3f mm\n",
              gBallMs, gBallMean, gBallP95);
  const fs::path work = bench::peerWorkDir();
  const auto found = runPeer(work);
  if (!found) return 0;
  const nlohmann::json& peer = *found;
  const double peerMs = peer["fuse_ms"].get<double>() + peer["extract_ms"].get<double>();
  std::printf("Open3D %s UniformTSDFVolume, the same frames, voxel, truncation and box: %.0f ms (fuse %.0f + surface %.0f), mean %.3f mm, 95th percentile %.3f mm\n",
              "0.20", peerMs, peer["fuse_ms"].get<double>(), peer["extract_ms"].get<double>(), peer["mean_mm"].get<double>(),
              peer["p95_mm"].get<double>());
  std::printf("ratio (Open3D / ours): time %.2f x, mean error %.2f x\n\n", peerMs / gBallMs, peer["mean_mm"].get<double>() / gBallMean);
  return 0;
}
