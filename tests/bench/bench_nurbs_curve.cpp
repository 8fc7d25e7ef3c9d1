// NURBS curves against OpenCASCADE in the same run: point evaluation (sequential and random
// parameters) vs Geom_BSplineCurve::D0 and the cached GeomAdaptor_Curve::Value, global
// interpolation vs GeomAPI_Interpolate, and arc length of a 1,000-span curve.
// Prints each figure and, at the end, ours/OCCT throughput ratios.
#include <benchmark/benchmark.h>

#include <GeomAPI_Interpolate.hxx>
#include <GeomAdaptor_Curve.hxx>
#include <Geom_BSplineCurve.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <TColgp_HArray1OfPnt.hxx>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "sartor/geom/nurbs/arc_length.hpp"
#include "sartor/geom/nurbs/curve_evaluator.hpp"
#include "sartor/geom/nurbs/interpolation.hpp"
#include "../geom/nurbs/curve_test_support.hpp"

namespace {

using namespace sartor::geom::nurbs;

constexpr int kEvaluations = 10000;

// A cubic with 100 control points and non-uniform interior knots on [0, 1].
Curve testCurve() {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int n = 100;
  Knots U(4, 0.0);
  std::vector<double> inner;
  for (int i = 0; i < n - 4; ++i) inner.push_back(unit(rng));
  std::sort(inner.begin(), inner.end());
  U.insert(U.end(), inner.begin(), inner.end());
  U.insert(U.end(), 4, 1.0);
  Eigen::MatrixXd P(n, 3);
  for (int i = 0; i < n; ++i) P.row(i) << 10.0 * i, 50.0 * std::sin(0.3 * i), 20.0 * unit(rng);
  return {3, U, P};
}

using test::toOcct;  // the curve tests' conversion

std::vector<double> parameters(bool random) {
  std::vector<double> u(kEvaluations);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < kEvaluations; ++i) u[static_cast<size_t>(i)] = random ? unit(rng) : i / (kEvaluations - 1.0);
  return u;
}

void setRate(benchmark::State& state, int64_t items) {
  state.counters["items/s"] = benchmark::Counter(static_cast<double>(items), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_EvalOurs(benchmark::State& state) {
  const Curve c = testCurve();
  const std::vector<double> u = parameters(state.range(0) != 0);
  double out[3];
  for (auto _ : state) {
    for (double t : u) {
      c.point(t, out);
      benchmark::DoNotOptimize(out);
    }
  }
  setRate(state, kEvaluations);
}

void BM_EvalOursEvaluator(benchmark::State& state) {
  CurveEvaluator c(testCurve());
  const std::vector<double> u = parameters(state.range(0) != 0);
  double out[3];
  for (auto _ : state) {
    for (double t : u) {
      c.point(t, out);
      benchmark::DoNotOptimize(out);
    }
  }
  setRate(state, kEvaluations);
}

void BM_EvalOcctD0(benchmark::State& state) {
  const Handle(Geom_BSplineCurve) c = toOcct(testCurve());
  const std::vector<double> u = parameters(state.range(0) != 0);
  gp_Pnt p;
  for (auto _ : state) {
    for (double t : u) {
      c->D0(t, p);
      benchmark::DoNotOptimize(p);
    }
  }
  setRate(state, kEvaluations);
}

void BM_EvalOcctAdaptor(benchmark::State& state) {
  GeomAdaptor_Curve c(toOcct(testCurve()));
  const std::vector<double> u = parameters(state.range(0) != 0);
  for (auto _ : state) {
    for (double t : u) {
      gp_Pnt p = c.Value(t);
      benchmark::DoNotOptimize(p);
    }
  }
  setRate(state, kEvaluations);
}

Eigen::MatrixXd dataPoints(int count) {
  Eigen::MatrixXd Q(count, 3);
  for (int k = 0; k < count; ++k) {
    const double x = k + 0.3 * std::sin(1.7 * k);
    Q.row(k) << 10.0 * x, 50.0 * std::sin(0.07 * x), 30.0 * std::cos(0.05 * x);
  }
  return Q;
}

void BM_InterpolateOurs(benchmark::State& state) {
  const Eigen::MatrixXd Q = dataPoints(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    Interpolation fit = interpolate(Q, {3, Parameterization::ChordLength, {}, {}});
    benchmark::DoNotOptimize(fit);
  }
  setRate(state, state.range(0));
}

void BM_InterpolateOcct(benchmark::State& state) {
  const Eigen::MatrixXd Q = dataPoints(static_cast<int>(state.range(0)));
  const auto n = static_cast<int>(Q.rows());
  Handle(TColgp_HArray1OfPnt) pts = new TColgp_HArray1OfPnt(1, n);
  for (int k = 0; k < n; ++k) pts->SetValue(k + 1, gp_Pnt(Q(k, 0), Q(k, 1), Q(k, 2)));
  for (auto _ : state) {
    GeomAPI_Interpolate interpolation(pts, Standard_False, 1e-9);  // chord-length parameters, cubic
    interpolation.Perform();
    Handle(Geom_BSplineCurve) c = interpolation.Curve();
    benchmark::DoNotOptimize(c);
  }
  setRate(state, state.range(0));
}

void BM_ArcLength1000Spans(benchmark::State& state) {
  const Curve c = interpolate(dataPoints(1003), {3, Parameterization::ChordLength, {}, {}}).curve;
  for (auto _ : state) {
    double length = arcLength(c, 1e-10);
    benchmark::DoNotOptimize(length);
  }
  state.counters["spans"] = static_cast<double>(c.nControlPoints() - 3);
}

BENCHMARK(BM_EvalOurs)->ArgName("random")->Arg(0)->Arg(1);
BENCHMARK(BM_EvalOursEvaluator)->ArgName("random")->Arg(0)->Arg(1);
BENCHMARK(BM_EvalOcctD0)->ArgName("random")->Arg(0)->Arg(1);
BENCHMARK(BM_EvalOcctAdaptor)->ArgName("random")->Arg(0)->Arg(1);
BENCHMARK(BM_InterpolateOurs)->Arg(30)->Arg(1000)->Arg(100000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_InterpolateOcct)->Arg(30)->Arg(1000)->Arg(100000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ArcLength1000Spans)->Unit(benchmark::kMicrosecond);

// Keeps each run's time per iteration, to print the ratios at the end.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      // One run, or the median of repetitions.
      if (r.run_type == Run::RT_Iteration && !times.contains(r.run_name.str())) times[r.run_name.str()] = r.GetAdjustedRealTime();
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name == "median") times[r.run_name.str()] = r.GetAdjustedRealTime();
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, double> times;  // in each benchmark's unit
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const auto& t = reporter.times;
  const auto ratio = [&](const std::string& ours, const std::string& theirs, const char* label, double perIteration,
                         const char* unit) {
    if (!t.contains(ours) || !t.contains(theirs)) return;
    std::printf("%-52s ours %10.2f  OCCT %10.2f %-12s ratio %.2fx\n", label, t.at(ours) * perIteration,
                t.at(theirs) * perIteration, unit, t.at(theirs) / t.at(ours));
  };
  std::printf("\nSummary (ratio = OCCT time / our time; > 1 means we are faster)\n");
  const double perPoint = 1.0 / kEvaluations;  // ns per evaluation
  ratio("BM_EvalOurs/random:0", "BM_EvalOcctD0/random:0", "point, sequential, vs Geom_BSplineCurve::D0", perPoint, "ns/point");
  ratio("BM_EvalOurs/random:1", "BM_EvalOcctD0/random:1", "point, random, vs Geom_BSplineCurve::D0", perPoint, "ns/point");
  ratio("BM_EvalOurs/random:0", "BM_EvalOcctAdaptor/random:0", "point, sequential, Curve vs GeomAdaptor_Curve", perPoint, "ns/point");
  ratio("BM_EvalOurs/random:1", "BM_EvalOcctAdaptor/random:1", "point, random, Curve vs GeomAdaptor_Curve", perPoint, "ns/point");
  ratio("BM_EvalOursEvaluator/random:0", "BM_EvalOcctAdaptor/random:0", "point, sequential, CurveEvaluator vs GeomAdaptor", perPoint,
        "ns/point");
  ratio("BM_EvalOursEvaluator/random:1", "BM_EvalOcctAdaptor/random:1", "point, random, CurveEvaluator vs GeomAdaptor", perPoint,
        "ns/point");
  ratio("BM_EvalOursEvaluator/random:0", "BM_EvalOcctD0/random:0", "point, sequential, CurveEvaluator vs D0", perPoint, "ns/point");
  ratio("BM_EvalOursEvaluator/random:1", "BM_EvalOcctD0/random:1", "point, random, CurveEvaluator vs D0", perPoint, "ns/point");
  for (const char* n : {"30", "1000", "100000"}) {
    const std::string label = std::string("interpolation of ") + n + " points vs GeomAPI_Interpolate";
    ratio(std::string("BM_InterpolateOurs/") + n, std::string("BM_InterpolateOcct/") + n, label.c_str(), 1.0, "us");
  }
  if (t.contains("BM_ArcLength1000Spans")) std::printf("arc length, 1000 spans, tolerance 1e-10: %.1f us\n", t.at("BM_ArcLength1000Spans"));
  return 0;
}
