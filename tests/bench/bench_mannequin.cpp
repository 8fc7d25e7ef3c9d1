// The standard mannequin: building the body, and fitting it to a measurement set (issue
// target: under 1 s including the fit).
#include <benchmark/benchmark.h>

#include <map>
#include <string>

#include "sartor/geom/mannequin_fit.hpp"

using namespace sartor::geom;

namespace {

// Chordal tolerance in hundredths of a millimetre.
void BM_BuildMannequin(benchmark::State& state) {
  const MannequinParameters p = defaultMannequin(Sex::Female);
  const double tolerance = static_cast<double>(state.range(0)) / 100.0;
  Eigen::Index faces = 0;
  for (auto _ : state) {
    const TriangleMesh body = buildMannequin(p, tolerance);
    faces = body.nFaces();
    benchmark::DoNotOptimize(faces);
  }
  state.counters["tolerance_mm"] = tolerance;
  state.counters["triangles"] = static_cast<double>(faces);
}
BENCHMARK(BM_BuildMannequin)->Arg(50)->Arg(100)->Arg(200)->Unit(benchmark::kMillisecond)->Iterations(3);

// Fits a woman to `request` each iteration; the builds it took and whether it converged.
void timeFits(benchmark::State& state, const std::map<std::string, double>& request) {
  int builds = 0;
  bool converged = false;
  for (auto _ : state) {
    const MannequinFit fit = fitMannequin(Sex::Female, request);
    builds = fit.builds, converged = fit.converged;
    benchmark::DoNotOptimize(builds);
  }
  state.counters["builds"] = builds;
  state.counters["converged"] = converged;
  state.counters["target_ms"] = 1000.0;
}

// A woman given by the four numbers a shop takes first.
void BM_FitMannequinFourMeasurements(benchmark::State& state) {
  const std::map<std::string, double> request{{"stature", 1700.0}, {"bust_girth", 1000.0}, {"waist_girth", 800.0}, {"hip_girth", 1050.0}};
  timeFits(state, request);
}
BENCHMARK(BM_FitMannequinFourMeasurements)->Unit(benchmark::kMillisecond)->Iterations(3);

// Every steered key at once: heights, trunk, leg and arm girths, the bust-point breadth and
// the shoulder length (a larger woman's).
void BM_FitMannequinEverySteeredKey(benchmark::State& state) {
  const MannequinFit base = fitMannequin(Sex::Female, {});
  std::map<std::string, double> request;
  for (const std::string& key : steeredMeasurementKeys()) {
    if (const auto v = base.measurement.measurements.valueMm(key); v && key != "inside_leg_length") {
      const MeasurementDefinition* d = findMeasurement(key);
      // Girths and the breadth across the bust 6 % larger, lengths 2 %.
      const bool across = d->method == MeasurementMethod::Girth || key == "bust_point_to_bust_point";
      request[key] = *v * (across ? 1.06 : 1.02);
    }
  }
  state.counters["keys"] = static_cast<double>(request.size());
  timeFits(state, request);
}
BENCHMARK(BM_FitMannequinEverySteeredKey)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
