// The project file with a body of about a million triangles and its landmarks and
// measurements: loading it into the document (the target: under 1 s; the GUI's first
// render is timed by the GUI's own benchmark), saving it, and the PLY decoding inside the load.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <algorithm>
#include <filesystem>

#include "sartor/core/derivation.hpp"
#include "sartor/core/edits.hpp"
#include "sartor/core/project_file.hpp"
#include "sartor/geom/body_measurement.hpp"
#include "sartor/geom/mannequin.hpp"
#include "sartor/geom/mesh_io.hpp"
#include "sartor/geom/section.hpp"

using namespace sartor;

namespace {

// The standard mannequin meshed to about a million triangles (grid edges up to 3.5 mm).
const core::Project& project() {
  static const core::Project p = [] {
    core::Project out;
    core::ProjectObject body;
    body.id = out.newId(core::ObjectKind::Body);
    body.name = "a million triangles";
    body.provenance.operation = core::operation::kMannequin;
    body.data = core::Body{core::BodyKind::Mannequin, std::make_shared<const geom::TriangleMesh>(
                                                          geom::buildMannequin(geom::defaultMannequin(geom::Sex::Female), 0.5, 3.5))};
    const geom::BodyMeasurement measured = geom::measureBody(*core::bodyOf(body).mesh);
    core::ProjectObject landmarks = core::landmarksObject(out, body, measured);
    core::ProjectObject measurements = core::measurementsObject(out, body, landmarks, measured);
    out.insert(body), out.insert(std::move(landmarks)), out.insert(std::move(measurements));
    return out;
  }();
  return p;
}

std::filesystem::path file() {
  static const std::filesystem::path f = [] {
    const auto path = std::filesystem::temp_directory_path() / "sartor_bench_project.sartor";
    core::saveProject(project(), path);
    return path;
  }();
  return f;
}

void BM_LoadProjectWithAMillionTriangleBody(benchmark::State& state) {
  const auto path = file();  // written before the clock starts
  Eigen::Index faces = 0;
  for (auto _ : state) {
    const core::Project loaded = core::loadProject(path);
    faces = core::bodyOf(*loaded.ofKind(core::ObjectKind::Body).front()).mesh->nFaces();
    benchmark::DoNotOptimize(faces);
  }
  state.counters["triangles"] = static_cast<double>(faces);
  state.counters["file_MB"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
}
BENCHMARK(BM_LoadProjectWithAMillionTriangleBody)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_SaveProjectWithAMillionTriangleBody(benchmark::State& state) {
  const core::Project& p = project();
  const auto path = std::filesystem::temp_directory_path() / "sartor_bench_project_save.sartor";
  for (auto _ : state) core::saveProject(p, path);
  std::filesystem::remove(path), std::filesystem::remove(core::backupPathOf(path));
}
BENCHMARK(BM_SaveProjectWithAMillionTriangleBody)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// A landmark dragged on the million-triangle body: the command that moves it and re-takes
// the measurements from it (the waist's side: the waist height and the waist girth, a new
// section of the whole body), made and done. The target: under 50 ms.
void BM_LandmarkDragOnAMillionTriangleBody(benchmark::State& state) {
  core::Project p = project();
  const std::string landmarks = p.ofKind(core::ObjectKind::LandmarkSet).front()->id;
  const Eigen::Vector3d start = p.at(landmarks).as<core::Landmarks>()->set.found.at("waist_side_left").position;
  // The view keeps the shown body measured (made in the background when it is shown, timed
  // apart below).
  const geom::MeasuredBody measured(*core::bodyOf(*p.ofKind(core::ObjectKind::Body).front()).mesh);
  int step = 0;
  size_t retaken = 0;
  for (auto _ : state) {
    const Eigen::Vector3d to = start + Eigen::Vector3d(0, (step++ % 2 ? 5.0 : -5.0), 0);
    auto command = core::moveLandmark(p, landmarks, "waist_side_left", to, &measured);
    command->redo(p);
    benchmark::DoNotOptimize(p);
    retaken = 0;
    for (const auto& [key, m] : p.ofKind(core::ObjectKind::MeasurementSet).front()->as<core::Measurements>()->computed.values) {
      retaken += std::find(m.landmarks.begin(), m.landmarks.end(), "waist_side_left") != m.landmarks.end();
    }
  }
  state.counters["measurements_from_it"] = static_cast<double>(retaken);
}
BENCHMARK(BM_LandmarkDragOnAMillionTriangleBody)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// What showing the body adds for drags, in the background: the body kept measured.
void BM_KeepAMillionTriangleBodyMeasured(benchmark::State& state) {
  const geom::TriangleMesh& mesh = *core::bodyOf(*project().ofKind(core::ObjectKind::Body).front()).mesh;
  for (auto _ : state) benchmark::DoNotOptimize(geom::MeasuredBody(mesh).found().measurements.values.size());
}
BENCHMARK(BM_KeepAMillionTriangleBodyMeasured)->Unit(benchmark::kMillisecond);

// Inside the load: the body's binary PLY decoded from memory.
void BM_DecodeAMillionTrianglePly(benchmark::State& state) {
  const std::string bytes = geom::plyBytes(*core::bodyOf(*project().ofKind(core::ObjectKind::Body).front()).mesh);
  for (auto _ : state) benchmark::DoNotOptimize(geom::meshFromPlyBytes(bytes, "body").nFaces());
  state.counters["MB"] = static_cast<double>(bytes.size()) / 1e6;
}
BENCHMARK(BM_DecodeAMillionTrianglePly)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::filesystem::remove(file());
  std::printf("targets: a project with a 1,000,000-triangle body and its measurements loaded into the document in under 1 s; "
              "a landmark drag re-taking the measurements from it in under 50 ms\n");
  return 0;
}
