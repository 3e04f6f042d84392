// `dodgebench run`: policies x suites, episodes in parallel, DodgeDrone-style metrics, CSV
// results with a provenance header, resumable; ends with the comparison table.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <thread>

#include "commands.h"
#include "dodge/evaluation/csv.h"
#include "dodge/evaluation/observation.h"
#include "dodge/evaluation/run.h"
#include "dodge/physics/errors.h"
#include "dodge/physics/libraries.h"
#include "dodge/policies/load.h"
#include "dodge/policies/torch_runtime.h"
#include "git_commit.h"
#include "mpi.h"

namespace dodge::cli {

namespace {

namespace fs = std::filesystem;

struct RunArgs {
  std::vector<std::string> policies;
  std::vector<std::string> suites;
  std::vector<std::string> scenarios;
  int episodes = 1;
  int threads = 0;
  std::string collision = "swept";
  std::string out;
  bool resume = false;
  bool record = false;
  bool record_observations = false;
  bool compat = false;
  std::string vehicle = "dodgedrone";
  int action_delay = -1;
  double control_hz = 50.0;  // every policy's control_hz must be this
  std::string latency_delay = "none";
  uint64_t seed = 0;
  PolicyLoadOptions plugin;  // --in-process, --policy-timeout, --policy-memory
  bool quiet = false;
  std::string shard;  // K/N
};

// `--shard K/N`.
RunShard ParseShard(const std::string& text) {
  RunShard shard;
  if (text.empty()) return shard;
  int k = 0, n = 0;
  char rest = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &k, &n, &rest) != 2 || n < 1 || k < 1 || k > n)
    throw InputError("--shard: expected K/N with 1 <= K <= N (e.g. 2/8), found '" + text + "'");
  shard.index = k - 1;
  shard.count = n;
  return shard;
}

std::string Machine() {
  std::ifstream cpu("/proc/cpuinfo");
  std::string line, model = "unknown CPU";
  while (std::getline(cpu, line)) {
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  }
  return model + ", " + std::to_string(std::thread::hardware_concurrency()) + " hardware threads";
}

Suite FilesSuite(const std::vector<std::string>& paths) {
  Suite s;
  s.name = "scenarios";
  s.description = "scenario files given with --scenarios";
  for (const std::string& p : paths) {
    std::vector<std::string> files;
    if (fs::is_directory(p)) {
      for (const auto& f : fs::directory_iterator(p))
        if (f.path().extension() == ".yaml") files.push_back(f.path().string());
      std::sort(files.begin(), files.end());
      if (files.empty()) throw InputError("--scenarios " + p + ": no .yaml files in the folder");
    } else if (fs::exists(p)) {
      files.push_back(p);
    } else {
      throw InputError("--scenarios " + p + ": no such file or folder");
    }
    for (const auto& f : files) {
      SuiteEntry e;
      e.file = f;
      s.entries.push_back(e);
    }
  }
  return s;
}

void RunRun(RunArgs args) {
  const bool default_out = args.out.empty();
  if (args.policies.empty())
    args.policies = {"builtin:hover", "builtin:straight", "builtin:reactive"};
  if (args.suites.empty() && args.scenarios.empty()) args.suites = {"dodgedrone-medium"};
  if (default_out) args.out = "runs/latest";
  MpiRanks* ranks = Ranks();
  const bool lead = !ranks || ranks->rank() == 0;  // the process that writes and reports
  const VehicleParams vehicle = VehicleParams::Load(args.vehicle);
  SetTorchThreads(1);
  RunConfig config;
  for (const std::string& s : args.suites) config.suites.push_back(LoadSuiteByName(s));
  if (!args.scenarios.empty()) config.suites.push_back(FilesSuite(args.scenarios));
  config.episodes_per_scenario = args.episodes;
  // Under mpirun, one thread per rank unless told otherwise (a rank per core is mpirun's way).
  config.threads = args.threads > 0 ? args.threads
                   : ranks          ? 1
                           : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  config.seed = args.seed;
  config.episode.mode = ParseCollisionMode(args.collision);
  config.episode.dodgedrone_compat = args.compat;
  config.episode.record = args.record || args.record_observations;
  config.episode.record_observations = args.record_observations;
  config.out_dir = args.out;
  config.resume = args.resume;
  config.progress = !args.quiet && lead;
  config.shard = ParseShard(args.shard);
  config.channel = ranks;
  std::vector<NamedPolicy> policies;
  for (const std::string& spec : args.policies) {
    NamedPolicy p{spec, LoadPolicy(spec, vehicle, args.plugin), 1};
    const PolicySpec& ps = p.policy->spec();
    CheckControlRate(ps, spec, args.control_hz);
    if (args.action_delay >= 0) {
      p.action_delay_steps = args.action_delay;
      if (lead && ps.action_delay_steps && *ps.action_delay_steps != args.action_delay)
        std::fprintf(stderr,
                     "warning: %s was trained with an action delay of %d steps; running with %d\n",
                     spec.c_str(), *ps.action_delay_steps, args.action_delay);
    } else if (ps.action_delay_steps) {
      p.action_delay_steps = *ps.action_delay_steps;
    }
    if (lead && ps.vehicle_mass &&
        std::abs(*ps.vehicle_mass - vehicle.dynamics().mass) > 1e-3 * vehicle.dynamics().mass)
      std::fprintf(stderr, "warning: %s assumes a %.4g kg vehicle; running on '%s' (%.4g kg)\n",
                   spec.c_str(), *ps.vehicle_mass, vehicle.name().c_str(), vehicle.dynamics().mass);
    policies.push_back(p);
  }
  if (args.latency_delay != "none") {
    // The compute time as a delay: measured once per policy (median of 200 calls on the first
    // scenario's start observation) or given in microseconds; written into the results header.
    for (NamedPolicy& p : policies) {
      double us = 0.0;
      if (args.latency_delay == "measure") {
        const Scenario scenario = SuiteScenario(config.suites.front(), 0).scenario;
        const CollisionWorld world(WorldObjects(scenario), vehicle);
        ObservationBuilder builder(p.policy->spec().observation, scenario, world);
        QuadState<double> state;
        state.p_WB = SampleStart(scenario.start, 0).p_WB;
        std::vector<double> obs(builder.size());
        builder.Build(state, 0.0, obs.data());
        auto episode = p.policy->NewEpisode();
        std::vector<double> times;
        for (int k = 0; k < 220; ++k) {
          const auto begin = std::chrono::steady_clock::now();
          p.policy->Act(obs.data(), episode.get());
          if (k >= 20)
            times.push_back(
                std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - begin)
                    .count());
        }
        std::nth_element(times.begin(), times.begin() + 100, times.end());
        us = times[100];
        // Every rank flies with rank 0's measurement.
        if (ranks) us = std::stod(ranks->Broadcast(FormatDouble(us)));
        if (lead)
          std::fprintf(stderr,
                       "%s: measured compute latency %.1f us (use --latency-delay %.1f to repeat "
                       "this run)\n",
                       p.label.c_str(), us, us);
      } else {
        try {
          size_t used = 0;
          us = std::stod(args.latency_delay, &used);
          if (used != args.latency_delay.size() || !(us >= 0)) throw std::invalid_argument("");
        } catch (const std::exception&) {
          throw InputError("--latency-delay: expected none, measure or microseconds, found '" +
                           args.latency_delay + "'");
        }
      }
      const double dt = 1.0 / p.policy->spec().control_hz;
      const double seconds = us * 1e-6;
      const int whole = static_cast<int>(std::floor(seconds / dt));
      p.action_delay_steps = (args.action_delay >= 0 ? args.action_delay : 0) + whole;
      p.latency = seconds - whole * dt;
    }
  }
  if (lead && default_out && !args.resume && fs::exists(args.out)) fs::remove_all(args.out);
  std::ostringstream h;
  h << "# dodgebench " << DODGE_VERSION << " (commit " << DODGE_GIT_COMMIT << ")\n";
  h << "# vehicle: " << vehicle.name() << " (" << vehicle.source() << ")\n";
  h << "# collision backends: " << CollisionBackendDescription() << "\n";
  h << "# libraries:";
  for (const auto& [name, version] : PhysicsLibraryVersions())
    h << " " << name << " " << version << ";";
  h << " LibTorch " << TorchVersion() << "\n";
  h << "# machine: " << Machine() << "\n";
  if (ranks)
    h << "# processes: " << ranks->ranks() << " MPI rank(s) x " << config.threads
      << " thread(s); rank 0 on " << ranks->Host() << " wrote this folder\n";
  config.header_comment = h.str();
  const auto rows = RunBenchmark(config, policies, vehicle);
  if (!lead) return;
  std::printf("%s", FormatSummaryTable(rows).c_str());
  std::printf("wrote %s/episodes.csv, summary.csv, latency.csv%s\n", args.out.c_str(),
              args.record ? " and recordings/" : "");
}

void RunPolicyInfo(const std::string& what, const std::string& vehicle_name) {
  const bool preset = what.find(':') == std::string::npos && !fs::exists(what);
  if (preset) {
    const ObservationLayout l = ObservationPreset(what);
    std::printf("observation preset %s: %zu values%s\n\n| index | value |\n|---|---|\n%s",
                what.c_str(), l.Size(), l.Privileged() ? " (privileged: obstacle velocities)" : "",
                l.Describe().c_str());
    return;
  }
  const VehicleParams vehicle = VehicleParams::Load(vehicle_name);
  const auto policy = LoadPolicy(what, vehicle);
  const PolicySpec& s = policy->spec();
  std::printf("policy %s\n  name: %s\n  control: %.6g Hz, %s\n", what.c_str(), s.name.c_str(),
              s.control_hz, s.recurrent ? "recurrent" : "feed-forward");
  if (s.recurrent && !s.state_shapes.empty()) {
    std::string shapes;
    for (const auto& shape : s.state_shapes) {
      std::string one;
      for (int64_t d : shape) one += (one.empty() ? "" : ", ") + std::to_string(d);
      shapes += (shapes.empty() ? "[" : ", [") + one + "]";
    }
    std::printf("  state_shapes: [%s] (zeros at each episode's start)\n", shapes.c_str());
  }
  if (!s.sha256.empty()) std::printf("  sha256: %s\n", s.sha256.c_str());
  if (s.action_delay_steps)
    std::printf("  trained with an action delay of %d steps\n", *s.action_delay_steps);
  if (s.vehicle_mass) std::printf("  assumes a %.6g kg vehicle\n", *s.vehicle_mass);
  std::printf("  privilege: %s\n", ToString(Privilege(s)));
  if (s.static_map)
    std::printf("  reads the static map (the scenario's static obstacles and environment)\n");
  const std::string stage = DescribeFeatureStage(*policy);
  if (!stage.empty())
    std::printf(
        "  feature stage (computed by the policy, inside its timed decision, from what it "
        "senses):\n    %s\n  network input: %s (policy-info's table below is what the evaluator "
        "senses for it)\n",
        stage.c_str(), s.runtime.c_str());
  std::printf("  observation%s: %s, %zu values%s\n\n| index | value |\n|---|---|\n%s",
              stage.empty() ? "" : " (sensed)", s.observation.name.c_str(), s.observation.Size(),
              s.observation.Privileged() ? " (privileged)" : "", s.observation.Describe().c_str());
}

}  // namespace

void AddRun(CLI::App* app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* sub = app->add_subcommand(
      "run", "Evaluate policies on suites (defaults: the built-ins on dodgedrone-medium)");
  sub->add_option(
      "--policy", args->policies,
      "builtin:hover|straight[:speed=S]|reactive[:speed=S,slots=N]|lookahead[:speed=S,slots=N,"
      "behind=D,slow=V,gate=G], replay:CMDS.csv, plugin:LIB.so or a TorchScript .pt "
      "(repeatable; docs/guide/policies.md)");
  sub->add_option("--suite", args->suites, "Built-in suite name or suite file (repeatable)");
  sub->add_option("--scenarios", args->scenarios, "Scenario files or folders of them (repeatable)");
  sub->add_option("--episodes-per-scenario", args->episodes, "Episodes per scenario and policy")
      ->capture_default_str();
  sub->add_option("--threads", args->threads,
                  "Worker threads (default: all cores; under mpirun, 1 per rank)");
  sub->add_option("--collision", args->collision, "swept, body or point")->capture_default_str();
  sub->add_option("--out", args->out, "Results folder (default runs/latest, replaced)");
  sub->add_flag("--resume", args->resume, "Continue an interrupted run in --out");
  sub->add_flag("--record", args->record, "Write one trajectory CSV per episode");
  sub->add_flag("--record-observations", args->record_observations,
                "Also write each policy call's observation and its returned and applied "
                "commands, one .observations.csv per episode (implies --record)");
  sub->add_flag(
      "--dodgedrone-compat", args->compat,
      "DodgeDrone's counting: contacts do not end episodes, each step in contact is a crash");
  sub->add_option("--vehicle", args->vehicle, "Vehicle preset or file")->capture_default_str();
  sub->add_option("--action-delay", args->action_delay,
                  "Control steps between computing and applying a command (default: the policy's "
                  "action_delay_steps, else 1)");
  sub->add_option("--control-hz", args->control_hz,
                  "Control rate of the run in Hz; every policy's control_hz must be this")
      ->capture_default_str();
  sub->add_option(
         "--latency-delay", args->latency_delay,
         "none; measure (each policy's median compute time); or microseconds: applied as a delay "
         "on top of --action-delay (default 0 then), the fraction of a step within the step")
      ->capture_default_str();
  sub->add_option("--seed", args->seed, "Run seed (start states)")->capture_default_str();
  sub->add_flag("--quiet", args->quiet, "No progress line");
  sub->add_flag("--in-process", args->plugin.in_process,
                "Run plugin: policies inside this process (trusted plug-ins: no time limit, no "
                "isolation; a crash ends the run)");
  sub->add_option("--policy-timeout", args->plugin.timeout_s,
                  "Seconds a plug-in's worker may take for one call (start-up and load, "
                  "episode_begin, each act, episode_end); longer ends the episode as a "
                  "policy_error")
      ->capture_default_str();
  sub->add_option("--policy-memory", args->plugin.memory_limit_gib,
                  "Address-space limit of a plug-in's worker process in GiB (0: none)")
      ->capture_default_str();
  sub->add_option("--shard", args->shard,
                  "K/N: fly only slice K of N (the scenarios j with j % N == K - 1), for job "
                  "arrays; `dodgebench merge` joins the N folders");
  sub->callback([args] { RunRun(*args); });

  auto merge_out = std::make_shared<std::string>();
  auto merge_dirs = std::make_shared<std::vector<std::string>>();
  CLI::App* merge = app->add_subcommand(
      "merge", "Join the folders of a run's shards (run --shard K/N) into the one-process files");
  merge->add_option("out", *merge_out, "The folder to write (new)")->required();
  merge->add_option("shards", *merge_dirs, "The shards' run folders, one per K")->required();
  merge->callback([merge_out, merge_dirs] {
    const auto rows = MergeRuns(*merge_out, *merge_dirs);
    std::printf("%s", FormatSummaryTable(rows).c_str());
    std::printf("wrote %s/episodes.csv, summary.csv, latency.csv from %zu shards\n",
                merge_out->c_str(), merge_dirs->size());
  });

  auto what = std::make_shared<std::string>();
  auto vehicle = std::make_shared<std::string>("dodgedrone");
  CLI::App* info = app->add_subcommand(
      "policy-info", "What a policy or an observation preset expects, index by index");
  info->add_option(
          "policy", *what,
          "A policy (as for run --policy) or a preset: dodgedrone-v1, teacher-v1, student-v1")
      ->required();
  info->add_option("--vehicle", *vehicle, "Vehicle preset or file")->capture_default_str();
  info->callback([what, vehicle] { RunPolicyInfo(*what, *vehicle); });
}

}  // namespace dodge::cli
