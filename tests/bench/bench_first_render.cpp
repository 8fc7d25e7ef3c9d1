// The workstation's first render of a body of about a million triangles (timed apart from
// loading the project, bench_project): the mesh handed to VTK, its normals, the first frame
// drawn. Needs an X server (./test.sh's Xvfb, or xvfb-run).
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QSurfaceFormat>
#include <QVTKOpenGLNativeWidget.h>
#include <cstdio>

#include "body_viewport.hpp"
#include "sartor/geom/mannequin.hpp"

using namespace sartor;

namespace {

const geom::TriangleMesh& body() {
  static const geom::TriangleMesh mesh = geom::buildMannequin(geom::defaultMannequin(geom::Sex::Female), 0.5, 3.5);
  return mesh;
}

void BM_FirstRenderOfAMillionTriangleBody(benchmark::State& state) {
  const geom::TriangleMesh& mesh = body();  // built before the clock starts
  for (auto _ : state) {
    state.PauseTiming();
    gui::BodyViewport viewport;
    viewport.resize(900, 900);
    viewport.show();
    QApplication::processEvents();
    state.ResumeTiming();
    viewport.setBody(mesh);
    benchmark::DoNotOptimize(viewport.grabViewport());
  }
  state.counters["triangles"] = static_cast<double>(mesh.nFaces());
}
BENCHMARK(BM_FirstRenderOfAMillionTriangleBody)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::printf("the first render is timed apart from the project's load (bench_project: under 1 s for the load)\n");
  return 0;
}
