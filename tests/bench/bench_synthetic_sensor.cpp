// The synthetic sensor rendering a body (issue target: a 100,000-triangle body at 640×480, at
// least 30 frames per second on one core). The standard woman, built dense enough, seen from
// 1.5 m at waist height. fps is per second of the benchmark thread's CPU time (one core).
#include <benchmark/benchmark.h>

#include <cstdio>

#include "sartor/geom/mannequin.hpp"
#include "sartor/scan/synthetic_sensor.hpp"

using namespace sartor;
using namespace sartor::scan;

namespace {

const geom::TriangleMesh& body() {
  static const geom::TriangleMesh mesh = [] {
    const double tolerance = 0.45;  // mm: about 109,000 triangles (0.5 gives 92,000)
    geom::TriangleMesh m = geom::buildMannequin(geom::defaultMannequin(geom::Sex::Female), tolerance);
    std::printf("mannequin: %lld triangles, %lld vertices (chordal tolerance %.2f mm)\n", static_cast<long long>(m.nFaces()),
                static_cast<long long>(m.nVertices()), tolerance);
    return m;
  }();
  return mesh;
}

void renderBody(benchmark::State& state, bool colourAndInfrared) {
  const RenderMesh mesh = prepareForRendering(body());
  SyntheticSensorOptions options;
  options.colour = options.infrared = colourAndInfrared;
  SyntheticSensor sensor(options);
  const Eigen::Isometry3d pose = lookAt({0.0, 1000.0, 1500.0}, {0.0, 1000.0, 0.0});
  std::int64_t frame = 0;
  std::size_t returns = 0;
  for (auto _ : state) {
    const DepthFrame f = sensor.render(mesh, pose, frame++);
    returns = nReturns(f.depth);
    benchmark::DoNotOptimize(f.depth.data.data());
  }
  state.counters["triangles"] = static_cast<double>(mesh.faces.rows());
  state.counters["returns"] = static_cast<double>(returns);
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["target_fps"] = 30.0;
}

void BM_SyntheticDepth640x480(benchmark::State& state) { renderBody(state, false); }
BENCHMARK(BM_SyntheticDepth640x480)->Unit(benchmark::kMillisecond);

void BM_SyntheticDepthColourInfrared640x480(benchmark::State& state) { renderBody(state, true); }
BENCHMARK(BM_SyntheticDepthColourInfrared640x480)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
