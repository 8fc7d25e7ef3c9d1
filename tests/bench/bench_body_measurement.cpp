// Landmarks and the measurement set of a body of about a million triangles, the file already
// loaded: the GarmentCode mean woman (public data, when present) split 1 → 4 twice.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <map>

#include "sartor/geom/body_measurement.hpp"
#include "sartor/geom/mannequin.hpp"
#include "sartor/geom/surface_curve_length.hpp"
#include "sartor/geom/mesh_io.hpp"

using namespace sartor::geom;

namespace {

// Each triangle into four by its edge midpoints (shared between neighbours).
TriangleMesh splitFaces(const TriangleMesh& m) {
  std::map<std::pair<int, int>, int> midpoint;
  std::vector<Eigen::Vector3d> vertices;
  for (Eigen::Index i = 0; i < m.nVertices(); ++i) vertices.emplace_back(m.vertices.row(i).transpose());
  const auto mid = [&](int a, int b) {
    const auto key = std::minmax(a, b);
    const auto [it, inserted] = midpoint.emplace(key, static_cast<int>(vertices.size()));
    if (inserted) vertices.push_back(0.5 * (vertices[static_cast<size_t>(a)] + vertices[static_cast<size_t>(b)]));
    return it->second;
  };
  TriangleMesh out;
  out.faces.resize(4 * m.nFaces(), 3);
  for (Eigen::Index f = 0; f < m.nFaces(); ++f) {
    const int a = m.faces(f, 0), b = m.faces(f, 1), c = m.faces(f, 2);
    const int ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
    out.faces.row(4 * f) << a, ab, ca;
    out.faces.row(4 * f + 1) << ab, b, bc;
    out.faces.row(4 * f + 2) << ca, bc, c;
    out.faces.row(4 * f + 3) << ab, bc, ca;
  }
  out.vertices.resize(static_cast<Eigen::Index>(vertices.size()), 3);
  for (size_t i = 0; i < vertices.size(); ++i) out.vertices.row(static_cast<Eigen::Index>(i)) = vertices[i].transpose();
  return out;
}

const std::filesystem::path kBody = std::filesystem::path(SARTOR_SHARED_DATA_DIR) / "garmentcode" / "bodies" / "mean_female.obj";

const TriangleMesh& body() {
  static const TriangleMesh mesh = splitFaces(splitFaces(readMesh(kBody, InputFrame{.units = LengthUnit::Metre}).mesh));
  return mesh;
}

void BM_LandmarksAndMeasurements(benchmark::State& state) {
  if (!std::filesystem::exists(kBody)) {
    state.SkipWithError("the GarmentCode body is not available (public test data)");
    return;
  }
  size_t measured = 0;
  for (auto _ : state) {
    const BodyMeasurement m = measureBody(body());
    measured = m.measurements.values.size();
    benchmark::DoNotOptimize(measured);
  }
  state.counters["triangles"] = static_cast<double>(body().nFaces());
  state.counters["measurements"] = static_cast<double>(measured);
}
BENCHMARK(BM_LandmarksAndMeasurements)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// The standard mannequin meshed to about a million triangles (grid edges up to 3.5 mm): the target's
// size without public data.
const TriangleMesh& mannequin() {
  static const TriangleMesh mesh = buildMannequin(defaultMannequin(Sex::Female), 0.5, 3.5);
  return mesh;
}

void BM_LandmarksAndMeasurementsOfTheMannequin(benchmark::State& state) {
  const TriangleMesh& body = mannequin();  // built before the clock starts
  size_t measured = 0;
  for (auto _ : state) {
    const BodyMeasurement m = measureBody(body);
    measured = m.measurements.values.size();
    benchmark::DoNotOptimize(measured);
  }
  state.counters["triangles"] = static_cast<double>(mannequin().nFaces());
  state.counters["measurements"] = static_cast<double>(measured);
}
BENCHMARK(BM_LandmarksAndMeasurementsOfTheMannequin)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// Timed apart from the measurement: reading the body's file.
void BM_LoadingTheBody(benchmark::State& state) {
  if (!std::filesystem::exists(kBody)) {
    state.SkipWithError("the GarmentCode body is not available (public test data)");
    return;
  }
  Eigen::Index faces = 0;
  for (auto _ : state) {
    faces = readMesh(kBody, InputFrame{.units = LengthUnit::Metre}).mesh.nFaces();
    benchmark::DoNotOptimize(faces);
  }
  state.counters["triangles"] = static_cast<double>(faces);
}
BENCHMARK(BM_LoadingTheBody)->Unit(benchmark::kMillisecond);

// Timed apart too: the exact geodesic alternative of a surface length, acromion to the side
// neck point (the shoulder length) on the million-triangle mannequin.
void BM_ExactGeodesicShoulderLength(benchmark::State& state) {
  const BodyMeasurement m = measureBody(mannequin());
  const Landmark* from = m.landmarks.find("side_neck_point_right");
  const Landmark* to = m.landmarks.find("acromion_right");
  if (!from || !to) {
    state.SkipWithError("the mannequin's shoulder landmarks were not found");
    return;
  }
  double length = 0.0;
  for (auto _ : state) {
    length = geodesic(mannequin(), from->position, to->position).length;
    benchmark::DoNotOptimize(length);
  }
  state.counters["geodesic_mm"] = length;
  state.counters["tape_mm"] = m.measurements.valueMm("shoulder_length").value_or(0.0);
}
BENCHMARK(BM_ExactGeodesicShoulderLength)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::printf("target: landmarks and the full measurement set of a 1,000,000-triangle body under 300 ms\n");
  return 0;
}
