// Speed of the quadrotor model: one 0.02 s control step (8 sub-steps of 2.5 ms) of the
// dodgedrone preset, from hover and under aggressive random commands. docs/performance.md quotes
// steps per second from:  build/bin/perf_physics --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "dodge/physics/quadrotor.h"
#include "dodge/physics/vehicle.h"

namespace {

void BM_StepHover(benchmark::State& bench) {
  const dodge::VehicleParams vehicle = dodge::VehicleParams::Preset("dodgedrone");
  const auto& p = vehicle.dynamics();
  dodge::QuadState<double> s;
  s.motor_speeds = vehicle.HoverMotorSpeeds();
  const auto cmd = dodge::Command<double>::Ctbr(p.gravity, Eigen::Vector3d::Zero());
  const dodge::DynamicsOptions options;
  for (auto _ : bench) {
    dodge::Step(p, cmd, 0.02, options, &s);
    benchmark::DoNotOptimize(s);
  }
  bench.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(bench.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StepHover);

void BM_StepRandomCommands(benchmark::State& bench) {
  const dodge::VehicleParams vehicle = dodge::VehicleParams::Preset("dodgedrone");
  const auto& p = vehicle.dynamics();
  std::mt19937_64 rng(7);  // fixed seed
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<dodge::Command<double>> commands;
  for (int i = 0; i < 1024; ++i) {
    commands.push_back(dodge::Command<double>::Ctbr(
        32.58025 * (u(rng) + 1.0), Eigen::Vector3d(6.0 * u(rng), 6.0 * u(rng), 2.0 * u(rng))));
  }
  const dodge::DynamicsOptions options;
  dodge::QuadState<double> s;
  size_t i = 0;
  for (auto _ : bench) {
    dodge::Step(p, commands[i++ & 1023], 0.02, options, &s);
    benchmark::DoNotOptimize(s);
  }
  bench.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(bench.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StepRandomCommands);

}  // namespace

BENCHMARK_MAIN();
