// Point-to-plane ICP of two turntable views of the mannequin (15° apart, 1.5 m, the default
// error model), the source 5° and 30 mm off, against Open3D's registration_icp on the same
// clouds from the same start: time, and how far each leaves the source's points from where
// they belong.
#include <benchmark/benchmark.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "open3d_peer.hpp"
#include "sartor/geom/mannequin.hpp"
#include "sartor/scan/organised_cloud.hpp"
#include "sartor/scan/point_cloud.hpp"
#include "sartor/scan/point_to_plane_icp.hpp"
#include "sartor/scan/synthetic_capture.hpp"

namespace fs = std::filesystem;
using namespace sartor;

namespace {

struct Pair {
  scan::PointCloud source, target, original;  // original: the source before the error
  Eigen::Isometry3d error = Eigen::Isometry3d::Identity();
};

const Pair& views() {
  static const Pair p = [] {
    const geom::TriangleMesh body = geom::buildMannequin(geom::defaultMannequin(geom::Sex::Female));
    const Eigen::AlignedBox3d box = geom::boundingBox(body);
    scan::SyntheticSensorOptions options;
    options.colour = options.infrared = false;
    scan::SyntheticSensor sensor(options);
    const Eigen::Vector3d target(box.center().x(), 1250.0, box.center().z());
    const auto v = scan::captureTurntable(sensor, scan::prepareForRendering(body), scan::Turntable{{target.x(), 0, target.z()}, 24},
                                          scan::lookAt(target + Eigen::Vector3d(0, 0, 1500.0), target));
    scan::OrganisedCloudBuilder builder;
    scan::OrganisedCloud cloud;
    Pair out;
    builder.build(v[0].frame, cloud), scan::appendValidPoints(cloud, v[0].cameraPoseInSubject, out.target);
    builder.build(v[1].frame, cloud), scan::appendValidPoints(cloud, v[1].cameraPoseInSubject, out.original);
    out.error = Eigen::Translation3d(18.0, -12.0, 21.0) * Eigen::AngleAxisd(5.0 * std::numbers::pi / 180.0, Eigen::Vector3d(1, 2, 0.5).normalized());
    out.source = out.original;
    for (auto& q : out.source.points) q = (out.error * q.cast<double>()).cast<float>();
    for (auto& n : out.source.normals) n = (out.error.linear() * n.cast<double>()).cast<float>();
    return out;
  }();
  return p;
}

double gMs = 0.0, gAngle = 0.0, gWorst = 0.0;

void BM_PointToPlaneIcpTwoViews(benchmark::State& state) {
  const Pair& p = views();
  scan::IcpOptions options;
  options.sampleEvery = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const scan::IcpResult r = scan::pointToPlaneIcp(p.source, p.target, Eigen::Isometry3d::Identity(), options);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const Eigen::Isometry3d left = r.motion * p.error;
    double worst = 0.0;
    for (const auto& q : p.original.points) worst = std::max(worst, (left * q.cast<double>() - q.cast<double>()).norm());
    // The figures against the peer are every point's, as Open3D pairs every point.
    if (options.sampleEvery == 1) {
      gMs = gMs == 0.0 ? ms : std::min(gMs, ms);
      gAngle = Eigen::AngleAxisd(left.linear()).angle() * 180.0 / std::numbers::pi, gWorst = worst;
    }
    state.counters["iterations"] = r.iterations, state.counters["pairs"] = static_cast<double>(r.pairs), state.counters["rms_mm"] = r.rms;
    state.counters["angle_deg"] = Eigen::AngleAxisd(left.linear()).angle() * 180.0 / std::numbers::pi, state.counters["worst_mm"] = worst;
  }
  state.counters["points"] = static_cast<double>(p.source.points.size()), state.counters["sample_every"] = options.sampleEvery;
}
BENCHMARK(BM_PointToPlaneIcpTwoViews)->Arg(1)->Arg(4)->Unit(benchmark::kMillisecond)->Iterations(3);

// Open3D on the same two clouds, written as PLY; none (and why) where it cannot run.
std::optional<nlohmann::json> runPeer(const fs::path& work) {
  const Pair& p = views();
  scan::writePointCloudPly(work / "source.ply", p.source);
  scan::writePointCloudPly(work / "target.ply", p.target);
  nlohmann::json error = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) error.push_back(p.error.matrix()(r, c));
  }
  std::ofstream(work / "error.json") << error.dump();
  return bench::runOpen3dPeer(work, "open3d_icp.py",
                              (work / "source.ply").string() + " " + (work / "target.ply").string() + " " + (work / "error.json").string() + " 50 40");
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (gMs == 0.0) return 0;
  std::printf("\ntwo views, %zu and %zu points, 5° and 30 mm off, every point paired: ours %.1f ms, left %.3f° and %.2f mm at the points (target 0.5°, 2 mm)\n",
              views().source.points.size(), views().target.points.size(), gMs, gAngle, gWorst);
  const fs::path work = bench::peerWorkDir();
  const auto found = runPeer(work);
  if (!found) return 0;
  const nlohmann::json& peer = *found;
  std::printf("Open3D 0.20 registration_icp, point-to-plane, same clouds, start, 50 mm and 40 iterations: %.1f ms, left %.3f° and %.2f mm at the points\n",
              peer["ms"].get<double>(), peer["angle_deg"].get<double>(), peer["worst_mm"].get<double>());
  std::printf("ratio (Open3D / ours): time %.2f x\n\n", peer["ms"].get<double>() / gMs);
  return 0;
}
