// Depth to points (issue target: a 640×480 depth frame to an organised point cloud with normals
// in under 2 ms). The standard woman seen by the synthetic sensor from 1.5 m at waist height,
// its frame turned into a cloud with normals by one builder reused frame after frame, one
// thread; then the same without normals, and a frame with a return at every pixel (a wall).
// ms is per frame of the benchmark thread's CPU time.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <ctime>

#include "sartor/geom/mannequin.hpp"
#include "sartor/scan/organised_cloud.hpp"
#include "sartor/scan/synthetic_sensor.hpp"

using namespace sartor;
using namespace sartor::scan;

namespace {

double threadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

const DepthFrame& bodyFrame() {
  static const DepthFrame frame = [] {
    const geom::TriangleMesh body = geom::buildMannequin(geom::defaultMannequin(geom::Sex::Female));
    SyntheticSensorOptions options;
    options.colour = options.infrared = false;
    SyntheticSensor sensor(options);
    DepthFrame f = sensor.render(prepareForRendering(body), lookAt({0.0, 1000.0, 1500.0}, {0.0, 1000.0, 0.0}));
    std::printf("frame: %d×%d, %zu returns (the mannequin at 1.5 m)\n", f.depth.width, f.depth.height, nReturns(f.depth));
    return f;
  }();
  return frame;
}

// A wall 1.5 m away filling the whole view, every pixel a return: the most work a frame can ask.
const DepthFrame& wallFrame() {
  static const DepthFrame frame = [] {
    geom::TriangleMesh wall;
    wall.vertices.resize(4, 3);
    wall.vertices << -4000, -3000, 0, 4000, -3000, 0, 4000, 3000, 0, -4000, 3000, 0;
    wall.faces.resize(2, 3);
    wall.faces << 0, 1, 2, 0, 2, 3;
    SyntheticSensorOptions options;
    options.colour = options.infrared = false;
    SyntheticSensor sensor(options);
    return sensor.render(prepareForRendering(wall), lookAt({300.0, 200.0, 1500.0}, {0.0, 0.0, 0.0}));
  }();
  return frame;
}

void cloudOf(benchmark::State& state, const DepthFrame& frame, bool normals) {
  CloudOptions options;
  options.normals = normals;
  OrganisedCloudBuilder builder(options);
  OrganisedCloud cloud;
  builder.build(frame, cloud);  // rays and buffers made once, as in a live sequence
  const double start = threadCpuMs();
  for (auto _ : state) {
    builder.build(frame, cloud);
    benchmark::DoNotOptimize(cloud.points.data());
    benchmark::DoNotOptimize(cloud.normals.data());
    benchmark::ClobberMemory();
  }
  const double ms = (threadCpuMs() - start) / static_cast<double>(state.iterations());
  std::size_t nNormals = 0;
  for (const auto& n : cloud.normals) nNormals += n.x() == n.x();
  state.counters["points"] = static_cast<double>(cloud.nValid());
  state.counters["normals"] = static_cast<double>(nNormals);
  state.counters["ms"] = ms;
  state.counters["target_ms"] = 2.0;
}

void BM_DepthToCloudWithNormals640x480(benchmark::State& state) { cloudOf(state, bodyFrame(), true); }
BENCHMARK(BM_DepthToCloudWithNormals640x480)->Unit(benchmark::kMillisecond);

void BM_DepthToCloud640x480(benchmark::State& state) { cloudOf(state, bodyFrame(), false); }
BENCHMARK(BM_DepthToCloud640x480)->Unit(benchmark::kMillisecond);

void BM_FullFrameToCloudWithNormals640x480(benchmark::State& state) { cloudOf(state, wallFrame(), true); }
BENCHMARK(BM_FullFrameToCloudWithNormals640x480)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
