// What running a plug-in out of process (a worker process over shared memory,
// policies/src/plugin.cc) adds to each act call, against the same plug-in in process: the
// example C plug-in (build/lib/libexample_policy.so), whose act itself takes a few nanoseconds,
// so the difference is the channel's round trip. Each iteration times one Act; between two
// calls the benchmark does `gap_us` microseconds of other work (untimed), as an episode's
// physics step does between two decisions: 0 (back to back), 20 (a typical step), 200 (about
// the 200 us a waiting side spins before it sleeps) and 1000 (the worker sleeps between calls).
// The worker runs where the scheduler puts it, on a core of its own, or on the benchmark's
// core (as when every core runs an episode thread). And whole episodes of the plug-in on the
// example scene; and a worker's start and end. docs/performance.md quotes the medians from:
//   build/bin/perf_plugin --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <sched.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "dodge/evaluation/episode.h"
#include "dodge/evaluation/scenario.h"
#include "dodge/policies/load.h"

namespace {

using Clock = std::chrono::steady_clock;

// Where the worker runs: as the scheduler places it, on a core of its own (the worker pinned to
// CPU 1, the benchmark to CPU 0), or on the benchmark's core (both pinned to CPU 0). A worker
// inherits its evaluator's CPU set when it starts; the benchmark sets its own afterwards.
enum class Placement { kInProcess, kAnyCore, kOwnCore, kSharedCore };

bool Pin(size_t cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return sched_setaffinity(0, sizeof set, &set) == 0;
}

// The example plug-in, its worker placed as asked; restores the CPU set at the end.
class Placed {
 public:
  Placed(benchmark::State& state, Placement placement) {
    sched_getaffinity(0, sizeof saved_, &saved_);
    const bool pinned = placement == Placement::kOwnCore || placement == Placement::kSharedCore;
    if (pinned && (std::thread::hardware_concurrency() < 2 ||
                   !Pin(placement == Placement::kOwnCore ? 1u : 0u))) {
      state.SkipWithError("needs two CPUs");
      return;
    }
    dodge::PolicyLoadOptions options;
    options.in_process = placement == Placement::kInProcess;
    policy = dodge::LoadPolicy(std::string("plugin:") + DODGE_PLUGIN_DIR + "/libexample_policy.so",
                               dodge::VehicleParams::Preset("dodgedrone"), options);
    if (pinned) Pin(0);
  }
  ~Placed() { sched_setaffinity(0, sizeof saved_, &saved_); }
  std::shared_ptr<const dodge::Policy> policy;

 private:
  cpu_set_t saved_;
};

void Work(double us) {
  if (us <= 0) return;
  const Clock::time_point until = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                     std::chrono::duration<double, std::micro>(us));
  while (Clock::now() < until) {
  }
}

void BM_PluginAct(benchmark::State& state, Placement placement) {
  const Placed placed(state, placement);
  if (placed.policy == nullptr) return;
  const auto episode = placed.policy->NewEpisode();
  // A hovering drone at 1 m: the example's 15 values (position, velocity, R_WB).
  std::vector<double> obs(15, 0.0);
  obs[2] = 1.0;
  obs[6] = obs[10] = obs[14] = 1.0;
  const double gap = static_cast<double>(state.range(0));
  for (auto _ : state) {
    Work(gap);
    const Clock::time_point begin = Clock::now();
    benchmark::DoNotOptimize(placed.policy->Act(obs.data(), episode.get()));
    state.SetIterationTime(std::chrono::duration<double>(Clock::now() - begin).count());
  }
}
// Fixed counts: a time-based count would be set by the short timed part and repeat the gap
// millions of times.
#define DODGE_PLUGIN_ACT(name, placement)          \
  BENCHMARK_CAPTURE(BM_PluginAct, name, placement) \
      ->ArgName("gap_us")                          \
      ->Arg(0)                                     \
      ->UseManualTime()                            \
      ->Iterations(100000)                         \
      ->Unit(benchmark::kMicrosecond);             \
  BENCHMARK_CAPTURE(BM_PluginAct, name, placement) \
      ->ArgName("gap_us")                          \
      ->Arg(20)                                    \
      ->Arg(200)                                   \
      ->Arg(1000)                                  \
      ->UseManualTime()                            \
      ->Iterations(3000)                           \
      ->Unit(benchmark::kMicrosecond)
DODGE_PLUGIN_ACT(in_process, Placement::kInProcess);
DODGE_PLUGIN_ACT(out_of_process, Placement::kAnyCore);
DODGE_PLUGIN_ACT(out_of_process_own_core, Placement::kOwnCore);
DODGE_PLUGIN_ACT(out_of_process_shared_core, Placement::kSharedCore);

// Whole episodes on the example scene (a gate and a ball, 60 m at 3 m/s: 1035 calls).
void BM_PluginEpisode(benchmark::State& state, Placement placement) {
  const Placed placed(state, placement);
  if (placed.policy == nullptr) return;
  const dodge::VehicleParams vehicle = dodge::VehicleParams::Preset("dodgedrone");
  const dodge::Scenario scenario =
      dodge::LoadScenario(std::string(DODGE_SOURCE_DIR) + "/assets/examples/gate_and_ball.yaml");
  const dodge::CollisionWorld world(dodge::WorldObjects(scenario), vehicle);
  double calls = 0, wall = 0;
  for (auto _ : state) {
    const Clock::time_point begin = Clock::now();
    const dodge::EpisodeResult r =
        dodge::RunEpisode(scenario, world, vehicle, *placed.policy, dodge::EpisodeConfig{}, 0);
    wall += std::chrono::duration<double>(Clock::now() - begin).count();
    calls += r.policy_calls;
  }
  state.counters["us_per_step"] = wall / calls * 1e6;
}
BENCHMARK_CAPTURE(BM_PluginEpisode, in_process, Placement::kInProcess)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(20);
BENCHMARK_CAPTURE(BM_PluginEpisode, out_of_process, Placement::kAnyCore)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(20);
BENCHMARK_CAPTURE(BM_PluginEpisode, out_of_process_own_core, Placement::kOwnCore)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(20);
BENCHMARK_CAPTURE(BM_PluginEpisode, out_of_process_shared_core, Placement::kSharedCore)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(20);

// A worker's whole life without an episode: start, load, metadata, create, then destroy and
// exit (what loading a plug-in costs, and each fresh worker after a failed episode).
void BM_PluginWorkerStartAndQuit(benchmark::State& state) {
  for (auto _ : state) {
    const Placed placed(state, Placement::kAnyCore);
    benchmark::DoNotOptimize(placed.policy.get());
  }
}
BENCHMARK(BM_PluginWorkerStartAndQuit)->Unit(benchmark::kMillisecond)->Iterations(50);

}  // namespace

BENCHMARK_MAIN();
