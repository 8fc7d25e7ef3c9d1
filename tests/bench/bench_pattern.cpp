// Drafting the basic blocks from a measurement set: each block, and the full set of four
// (target: under 1 ms for the set); grading a block over 8 sizes and writing them as DXF-AAMA
// with the grade rules (target: under 20 ms).
#include <benchmark/benchmark.h>

#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "sartor/geom/pattern/drafting.hpp"
#include "sartor/geom/pattern/dxf.hpp"
#include "sartor/geom/pattern/grading.hpp"
#include "sartor/geom/pattern/rul.hpp"

using namespace sartor::geom;
using namespace sartor::geom::pattern;

namespace {

// Typical adult female measurements (mm), the ANSUR II medians where the survey has them.
MeasurementSet typicalSet() {
  MeasurementSet set;
  for (const auto& [key, mm] : {std::pair{"bust_girth", 940.0}, {"waist_girth", 780.0}, {"hip_girth", 1018.0},
                                {"neck_base_girth", 370.0}, {"upper_arm_girth", 290.0}, {"wrist_girth", 154.0},
                                {"back_neck_to_waist", 410.0}, {"across_back_width", 340.0}, {"across_front_width", 320.0},
                                {"shoulder_length", 135.0}, {"arm_length", 560.0}, {"waist_height", 1022.0},
                                {"hip_height", 831.0}, {"crotch_height", 780.0}, {"knee_height", 448.0}}) {
    set.values[key].valueMm = mm;
  }
  return set;
}

constexpr Block kBlocks[] = {Block::Bodice, Block::Sleeve, Block::Skirt, Block::Trousers};

void BM_DraftBlock(benchmark::State& state) {
  const MeasurementSet set = typicalSet();
  const Block block = kBlocks[state.range(0)];
  size_t pieces = 0;
  for (auto _ : state) {
    const Pattern p = draftBlock(block, set);
    pieces = p.pieces.size();
    benchmark::DoNotOptimize(pieces);
  }
  state.SetLabel(std::string(toString(block)));
  state.counters["pieces"] = static_cast<double>(pieces);
}
BENCHMARK(BM_DraftBlock)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

// The four blocks one after the other, as a new customer's first drafts.
void BM_DraftFullBlockSet(benchmark::State& state) {
  const MeasurementSet set = typicalSet();
  size_t pieces = 0;
  for (auto _ : state) {
    pieces = 0;
    for (const Block b : kBlocks) pieces += draftBlock(b, set).pieces.size();
    benchmark::DoNotOptimize(pieces);
  }
  state.counters["pieces"] = static_cast<double>(pieces);
  state.counters["target_ms"] = 1.0;
}
BENCHMARK(BM_DraftFullBlockSet)->Unit(benchmark::kMicrosecond);

// Eight sizes about the typical set: each girth 40 mm a size, each length 5 mm (heights 10).
std::vector<SizeMeasurements> eightSizes() {
  std::vector<SizeMeasurements> run;
  for (int k = 0; k < 8; ++k) {
    MeasurementSet set = typicalSet();
    for (auto& [key, m] : set.values) {
      const bool girth = key.find("_girth") != std::string::npos, height = key.find("_height") != std::string::npos;
      m.valueMm += (k - 3) * (girth ? 40.0 : height ? 10.0 : 5.0);
    }
    run.push_back({std::to_string(34 + 2 * k), set});
  }
  return run;
}

// A block drafted in 8 sizes, then the graded pattern written as DXF-AAMA and its RUL table,
// as a cutting room receives a size run.
void BM_GradeEightSizesAndWriteDxfAama(benchmark::State& state) {
  const std::vector<SizeMeasurements> run = eightSizes();
  const Block block = kBlocks[state.range(0)];
  size_t bytes = 0;
  for (auto _ : state) {
    const GradedPattern graded = gradeBlock(block, run, "40");
    std::ostringstream dxf, rul;
    writeDxf(graded, dxf, DxfFlavour::Aama);
    writeRul(graded, rul);
    bytes = dxf.str().size() + rul.str().size();
    benchmark::DoNotOptimize(bytes);
  }
  state.SetLabel(std::string(toString(block)));
  state.counters["file_kB"] = static_cast<double>(bytes) / 1e3;
  state.counters["target_ms"] = 20.0;
}
BENCHMARK(BM_GradeEightSizesAndWriteDxfAama)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
