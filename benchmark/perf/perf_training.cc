// The training environment alone (training/env.h), for comparison with the Python module's
// python/benchmarks/vecenv_speed.py on the same configuration: 64 environments, dodgedrone-v1,
// the easy level in the open field, random ctbr actions, 2 threads.
//   build/bin/perf_training --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "dodge/physics/vehicle.h"
#include "dodge/training/env.h"

namespace {

void BM_VecEnvStep64DodgeDroneV1(benchmark::State& state) {
  // The text the Python module builds from VecEnv(64, scenarios=["easy"],
  // observation="dodgedrone-v1", threads=2, seed=1, scenarios_per_level=50).
  const dodge::EnvConfig c = dodge::ParseEnvConfig(
      R"({"num_envs": 64, "threads": 2, "seed": 1, "observation": "dodgedrone-v1",
          "scenarios_per_level": 50, "action_delay_steps": 1,
          "curriculum": [{"levels": [{"level": "easy", "environment": "none"}]}],
          "action": {"mode": "ctbr"}})",
      "benchmark");
  const dodge::VehicleParams vehicle = dodge::VehicleParams::Preset("dodgedrone");
  dodge::VecEnv env(c, vehicle);
  std::mt19937 rng(0);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<float> actions(64 * 4);
  double steps = 0;
  for (auto _ : state) {
    for (float& a : actions) a = u(rng);
    env.Step(actions.data(), steps);
    steps += 64;
    benchmark::DoNotOptimize(env.observations().data());
  }
  state.counters["env_steps_per_s"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_VecEnvStep64DodgeDroneV1)->Unit(benchmark::kMicrosecond)->MinTime(3.0)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
