// Episode throughput on the dodgedrone-hard test suite, one core: builtin:straight (the goal:
// at least 1000x real time), the reactive and lookahead planners and DodgeDrone's own TorchScript
// MLP baseline (55 -> 256 -> 256 -> 4); and the cost of one control step of the shipped policies
// (assets/policies/), on the Eigen fast path and through the TorchScript interpreter; the cost of
// building two observations; and the 48-nearest query in the environments, with forest episodes
// of the shipped student. Each iteration flies one episode of the next
// scenario; `x_realtime` is simulated seconds per wall second, `steps_per_s` control steps per
// second. docs/performance.md quotes the medians from:
//   build/bin/perf_episodes --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <optional>

#include "dodge/evaluation/episode.h"
#include "dodge/evaluation/observation.h"
#include "dodge/evaluation/suite.h"
#include "dodge/policies/load.h"
#include "dodge/policies/planning/feature_stage.h"
#include "dodge/policies/torch_runtime.h"
#include "fast_kernels.h"

namespace {

struct World {
  dodge::Scenario scenario;
  std::unique_ptr<dodge::CollisionWorld> world;
};

// The first `count` scenarios of a test suite, with their worlds.
std::vector<World> MakeWorlds(const std::string& suite_name, size_t count) {
  const dodge::VehicleParams vehicle = dodge::VehicleParams::Preset("dodgedrone");
  const dodge::Suite suite = dodge::LoadSuiteByName(suite_name);
  std::vector<World> out;
  for (size_t i = 0; i < count; ++i) {
    World w{dodge::SuiteScenario(suite, i).scenario, nullptr};
    w.world = std::make_unique<dodge::CollisionWorld>(dodge::WorldObjects(w.scenario), vehicle);
    out.push_back(std::move(w));
  }
  return out;
}

const std::vector<World>& HardWorlds() {
  static const std::vector<World> worlds = MakeWorlds("dodgedrone-hard", 10);
  return worlds;
}

void Episodes(benchmark::State& state, const std::string& policy_spec,
              const std::vector<World>& worlds = HardWorlds()) {
  dodge::SetTorchThreads(1);
  const dodge::VehicleParams vehicle = dodge::VehicleParams::Preset("dodgedrone");
  const auto policy = dodge::LoadPolicy(policy_spec, vehicle);
  dodge::EpisodeConfig config;
  size_t i = 0;
  double simulated = 0, steps = 0, wall = 0;
  for (auto _ : state) {
    const World& w = worlds[i++ % worlds.size()];
    const auto begin = std::chrono::steady_clock::now();
    const dodge::EpisodeResult r =
        dodge::RunEpisode(w.scenario, *w.world, vehicle, *policy, config, i);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    simulated += r.duration;
    steps += r.policy_calls;
  }
  state.counters["x_realtime"] = simulated / wall;
  state.counters["steps_per_s"] = steps / wall;
}

void BM_EpisodeStraightHard(benchmark::State& state) { Episodes(state, "builtin:straight"); }
void BM_EpisodeReactiveHard(benchmark::State& state) { Episodes(state, "builtin:reactive"); }
void BM_EpisodeLookaheadHard(benchmark::State& state) { Episodes(state, "builtin:lookahead"); }
void BM_EpisodeTorchScriptMlpHard(benchmark::State& state) {
  Episodes(state,
           std::string(DODGE_SOURCE_DIR) + "/tests/data/policies/dodgedrone_ppo_iter00800.pt");
}
BENCHMARK(BM_EpisodeStraightHard)->Unit(benchmark::kMillisecond)->Iterations(40);
BENCHMARK(BM_EpisodeReactiveHard)->Unit(benchmark::kMillisecond)->Iterations(40);
BENCHMARK(BM_EpisodeLookaheadHard)->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK(BM_EpisodeTorchScriptMlpHard)->Unit(benchmark::kMillisecond)->Iterations(40);

// One Act call on the observation of the first medium test scenario's start. `whole`: the
// policy's whole decision (its feature stage and its network, from what it senses); otherwise
// the network alone, on the input its feature stage computed once.
void Act(benchmark::State& state, const std::string& file, bool torchscript_only,
         bool whole = false) {
  dodge::SetTorchThreads(1);
  const dodge::VehicleParams vehicle = dodge::VehicleParams::Preset("dodgedrone");
  const std::string path = std::string(DODGE_SOURCE_DIR) + "/assets/policies/" + file;
  if (torchscript_only) setenv("DODGEBENCH_TORCHSCRIPT_ONLY", "1", 1);
  std::shared_ptr<const dodge::Policy> policy, network;
  try {
    policy = dodge::LoadPolicy(path, vehicle);
    network = dodge::LoadNetworkPolicy(path);
  } catch (const std::exception& e) {
    unsetenv("DODGEBENCH_TORCHSCRIPT_ONLY");
    state.SkipWithError(e.what());
    return;
  }
  unsetenv("DODGEBENCH_TORCHSCRIPT_ONLY");
  const dodge::Scenario scenario =
      dodge::SuiteScenario(dodge::LoadSuiteByName("dodgedrone-medium"), 0).scenario;
  const dodge::CollisionWorld world(dodge::WorldObjects(scenario), vehicle);
  dodge::ObservationBuilder builder(policy->spec().observation, scenario, world);
  dodge::QuadState<double> s;
  s.p_WB = dodge::SampleStart(scenario.start, 0).p_WB;
  std::vector<double> obs(builder.size());
  builder.Build(s, 0.0, obs.data());
  if (whole) {
    auto episode = policy->NewEpisode();
    for (auto _ : state) benchmark::DoNotOptimize(policy->Act(obs.data(), episode.get()));
    return;
  }
  std::vector<double> input = obs;
  const dodge::ObservationLayout& layout = network->spec().observation;
  if (layout.HasFeatures()) {
    const dodge::FeatureStage stage(layout, vehicle);
    input.assign(layout.Size(), 0.0);
    stage.Compute(obs.data(), input.data(), stage.NewScratch().get());
  }
  auto episode = network->NewEpisode();
  for (auto _ : state) benchmark::DoNotOptimize(network->Act(input.data(), episode.get()));
}
void BM_ActTeacherFastPath(benchmark::State& state) { Act(state, "teacher.pt", false); }
void BM_ActTeacherTorchScript(benchmark::State& state) { Act(state, "teacher.pt", true); }
void BM_ActStudentFastPath(benchmark::State& state) { Act(state, "student.pt", false); }
void BM_ActStudentTorchScript(benchmark::State& state) { Act(state, "student.pt", true); }
// The shipped pair's whole decision: the feature stage and the network.
void BM_DecideTeacher(benchmark::State& state) { Act(state, "teacher.pt", false, true); }
void BM_DecideStudent(benchmark::State& state) { Act(state, "student.pt", false, true); }
BENCHMARK(BM_DecideTeacher)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DecideStudent)->Unit(benchmark::kMicrosecond);
// The candidate head's layers alone, at the shipped teacher's sizes: 32 units over 288 columns
// (270 candidates padded to a multiple of 32), the first layer, the 32 -> 32 layer with its tanh,
// and the tanh alone; fast_kernels.h's arithmetic on this CPU's widest instruction set.
// BM_HeadSecondLayer/C/T: the 32 -> 32 layer over C columns, with its tanh when T is 1 (C = 272:
// the padding to a multiple of 8 used before, whose two blocks of 8 columns cost more than 32).
struct HeadLayers {
  static constexpr size_t kUnits = 32;
  size_t columns;
  std::vector<float> wc, v, s, c, w, b, h, y;
  explicit HeadLayers(size_t k) : columns(k) {
    auto fill = [](std::vector<float>& x, size_t n, float scale, float phase) {
      x.resize(n);
      for (size_t i = 0; i < n; ++i) x[i] = scale * std::sin(phase + 0.37f * static_cast<float>(i));
    };
    fill(wc, kUnits, 1, 0.1f);
    fill(v, kUnits * columns, 1, 0.2f);
    fill(s, kUnits, 1, 0.3f);
    fill(c, columns, 2, 0.4f);
    fill(w, kUnits * kUnits, 0.3f, 0.5f);
    fill(b, kUnits, 0.1f, 0.6f);
    h.resize(kUnits * columns);
    y.resize(kUnits * columns);
  }
  void First() {
    dodge::kernels::CandidateFirstLayer(dodge::kernels::Selected(), wc.data(), v.data(), s.data(),
                                        c.data(), kUnits, columns, h.data());
  }
};
void BM_HeadFirstLayer(benchmark::State& state) {
  HeadLayers l(static_cast<size_t>(state.range(0)));
  for (auto _ : state) {
    l.First();
    benchmark::DoNotOptimize(l.h.data());
  }
}
void BM_HeadSecondLayer(benchmark::State& state) {
  HeadLayers l(static_cast<size_t>(state.range(0)));
  l.First();
  const bool tanh_after = state.range(1) != 0;
  for (auto _ : state) {
    dodge::kernels::ColumnsAffine(dodge::kernels::Selected(), l.w.data(), l.b.data(), l.h.data(),
                                  l.kUnits, l.kUnits, l.columns, tanh_after, l.y.data());
    benchmark::DoNotOptimize(l.y.data());
  }
}
void BM_HeadTanh(benchmark::State& state) {
  HeadLayers l(static_cast<size_t>(state.range(0)));
  for (auto _ : state) {
    l.y = l.v;
    dodge::kernels::Tanh(dodge::kernels::Selected(), l.y.data(), l.y.size());
    benchmark::DoNotOptimize(l.y.data());
  }
}
BENCHMARK(BM_HeadFirstLayer)->Arg(288)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_HeadSecondLayer)
    ->Args({288, 1})
    ->Args({288, 0})
    ->Args({272, 0})
    ->Args({256, 0})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_HeadTanh)->Arg(288)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ActTeacherFastPath)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ActTeacherTorchScript)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ActStudentFastPath)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ActStudentTorchScript)->Unit(benchmark::kMicrosecond);

// Building one observation component at the start of the first medium test scenario, flying
// at 6 m/s: the 48 nearest obstacles as slots, and the clearance of the 135 candidates from them
// (which queries the same 48 and scores every candidate against each). A feature component
// (candidate_clearance) is sensed for and computed by the feature stage, as a policy does:
// `stage_only` times the stage alone, without the sensing.
void Observe(benchmark::State& state, const std::string& layout_yaml, double t = 0.0,
             bool stage_only = false) {
  const dodge::VehicleParams vehicle = dodge::VehicleParams::Preset("dodgedrone");
  const dodge::ObservationLayout layout =
      dodge::ParseObservationLayout(layout_yaml, "benchmark");
  const dodge::Scenario scenario =
      dodge::SuiteScenario(dodge::LoadSuiteByName("dodgedrone-medium"), 0).scenario;
  const dodge::CollisionWorld world(dodge::WorldObjects(scenario), vehicle);
  std::optional<dodge::FeatureStage> stage;
  if (layout.HasFeatures()) stage.emplace(layout, vehicle);
  dodge::ObservationBuilder builder(stage ? stage->sensing() : layout, scenario, world);
  dodge::QuadState<double> s;
  s.p_WB = dodge::SampleStart(scenario.start, 0).p_WB + Eigen::Vector3d(8, 0, 1);
  s.v_WB = Eigen::Vector3d(6, 0, 0);
  s.motor_speeds = vehicle.HoverMotorSpeeds();
  std::vector<double> sensed(builder.size()), obs(layout.Size());
  const auto scratch = stage ? stage->NewScratch() : nullptr;
  if (stage_only) builder.Build(s, t, sensed.data());
  for (auto _ : state) {
    if (!stage_only) builder.Build(s, t, sensed.data());
    if (stage) stage->Compute(sensed.data(), obs.data(), scratch.get());
    benchmark::DoNotOptimize(stage ? obs.data() : sensed.data());
  }
}
// The planners' slots (FanObstacles): `count` of them, and `extra` keys.
std::string FanSlots(int count, const std::string& extra = "") {
  return "[{component: obstacles, count: " + std::to_string(count) +
         ", fields: [relative_position_world, radius, velocity_world, surface_distance, "
         "closest_point_world], clip_range: 12" +
         extra + "}]";
}
void BM_Observe48Slots(benchmark::State& state) { Observe(state, FanSlots(48)); }
// builtin:lookahead's slots: the 160 nearest.
void BM_Observe160Slots(benchmark::State& state) { Observe(state, FanSlots(160)); }
void BM_Observe135CandidateClearances(benchmark::State& state) {
  Observe(state, "[{component: candidate_clearance, count: 48}]");
}
// The same 1 s into the episode, with the obstacles' velocities and with the velocities
// estimated from their positions 0.02 s before (the shipped student's).
void BM_Observe135CandidateClearancesAt1s(benchmark::State& state) {
  Observe(state, "[{component: candidate_clearance, count: 48}]", 1.0);
}
void BM_Observe135CandidateClearancesEstimatedAt1s(benchmark::State& state) {
  Observe(state, "[{component: candidate_clearance, count: 48, obstacle_velocities: estimated}]",
          1.0);
}
// builtin:lookahead's two-segment model for its 225 candidates (at 16 m/s, from the 160 nearest
// not more than 1 m behind), and the same slots alone.
void BM_Observe160SlotsAhead(benchmark::State& state) {
  Observe(state, FanSlots(160, ", behind: 1"));
}
void BM_Observe225LookaheadClearances(benchmark::State& state) {
  Observe(state,
          "[{component: candidate_clearance, count: 160, behind: 1, model: lookahead, "
          "speeds: [16, 13.6, 11.2, 8, 4.8]}]");
}
// The environment teacher's: 270 candidates (the fan at 17 m/s and a sixth speed, 2.5 m/s), and
// its student's, with estimated obstacle velocities.
void BM_Observe270LookaheadClearances(benchmark::State& state) {
  Observe(state,
          "[{component: candidate_clearance, count: 160, model: lookahead, "
          "speeds: [17, 14.45, 11.9, 8.5, 5.1, 2.5]}]");
}
void BM_Observe270LookaheadClearancesEstimatedAt1s(benchmark::State& state) {
  Observe(state,
          "[{component: candidate_clearance, count: 160, model: lookahead, "
          "speeds: [17, 14.45, 11.9, 8.5, 5.1, 2.5], obstacle_velocities: estimated}]",
          1.0);
}
// The shipped teacher's feature stage alone, from what it senses.
void BM_FeatureStage270Lookahead(benchmark::State& state) {
  Observe(state,
          "[{component: candidate_clearance, count: 160, model: lookahead, "
          "speeds: [17, 14.45, 11.9, 8.5, 5.1, 2.5]}]",
          0.0, true);
}
BENCHMARK(BM_FeatureStage270Lookahead)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Observe270LookaheadClearances)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Observe270LookaheadClearancesEstimatedAt1s)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Observe160SlotsAhead)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Observe225LookaheadClearances)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Observe48Slots)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Observe160Slots)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Observe135CandidateClearances)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Observe135CandidateClearancesAt1s)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Observe135CandidateClearancesEstimatedAt1s)->Unit(benchmark::kMicrosecond);

// The 48-nearest query the observations make every control step, in the first medium test
// scenario of an environment: 200 drone poses along the straight line from the start to the
// goal at 1.5 m height, 1 s into the episode (meshes are the environment's nodes; the moving
// obstacles are primitives). And one episode of the shipped student in the same suite.
void Nearest48(benchmark::State& state, const std::string& suite_name) {
  const dodge::VehicleParams vehicle = dodge::VehicleParams::Preset("dodgedrone");
  const dodge::Scenario scenario =
      dodge::SuiteScenario(dodge::LoadSuiteByName(suite_name), 0).scenario;
  const dodge::CollisionWorld world(dodge::WorldObjects(scenario), vehicle);
  const Eigen::Vector3d a = dodge::SampleStart(scenario.start, 0).p_WB;
  const Eigen::Vector3d b(scenario.goal_x, a.y(), a.z());
  std::vector<Eigen::Vector3d> poses;
  for (int i = 0; i < 200; ++i) poses.push_back(a + (b - a) * (i / 199.0));
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        world.Nearest(poses[i++ % poses.size()], Eigen::Quaterniond::Identity(), 1.0, 48));
  }
}
void BM_Nearest48ForestMedium(benchmark::State& state) { Nearest48(state, "forest-medium"); }
void BM_Nearest48WarehouseMedium(benchmark::State& state) { Nearest48(state, "warehouse-medium"); }
void BM_Nearest48OpenFieldMedium(benchmark::State& state) { Nearest48(state, "dodgedrone-medium"); }
BENCHMARK(BM_Nearest48ForestMedium)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Nearest48WarehouseMedium)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Nearest48OpenFieldMedium)->Unit(benchmark::kMicrosecond);

// Episodes of the shipped student (assets/policies/student.pt) in the forest: its observation, its
// network and the nearest query together. It used to fly the student shipped before this one
// (135 clearances, a cheaper observation): figures measured with that one are not comparable.
void BM_EpisodeStudentForestMedium(benchmark::State& state) {
  static const std::vector<World> worlds = MakeWorlds("forest-medium", 4);
  Episodes(state, std::string(DODGE_SOURCE_DIR) + "/assets/policies/student.pt", worlds);
}
BENCHMARK(BM_EpisodeStudentForestMedium)->Unit(benchmark::kMillisecond)->Iterations(8);

}  // namespace

BENCHMARK_MAIN();
