// Speed of the scenario tools: importing the organisers' full DodgeDrone hard scene (988 static
// + 132 moving spheres, 132 trajectory CSVs), generating a hard scenario in the open field and
// in the forest, and the difficulty summary. docs/performance.md quotes the medians from:
//   build/bin/perf_scenarios --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "dodge/evaluation/dodgedrone.h"
#include "dodge/evaluation/generator.h"

namespace {

void BM_ImportDodgeDroneHardScene(benchmark::State& state) {
  const std::string dir =
      std::string(DODGE_SOURCE_DIR) + "/tests/data/dodgedrone/fm-hard-prerelease/environment_0";
  for (auto _ : state) benchmark::DoNotOptimize(dodge::ImportDodgeDrone(dir));
}
BENCHMARK(BM_ImportDodgeDroneHardScene)->Unit(benchmark::kMillisecond);

void Generate(benchmark::State& state, const char* environment, bool summarize) {
  const dodge::LevelConfig level = dodge::LoadLevelByName("hard");
  dodge::GenerateOptions options;
  options.environment = environment;
  options.summarize = summarize;
  uint64_t seed = 1000000;
  for (auto _ : state) {
    options.seed = seed++;
    benchmark::DoNotOptimize(dodge::GenerateScenario(level, options));
  }
}
void BM_GenerateHardOpenField(benchmark::State& state) { Generate(state, "none", false); }
void BM_GenerateHardForest(benchmark::State& state) { Generate(state, "forest", false); }
void BM_GenerateHardOpenFieldWithSummary(benchmark::State& state) { Generate(state, "none", true); }
BENCHMARK(BM_GenerateHardOpenField)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GenerateHardForest)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GenerateHardOpenFieldWithSummary)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
