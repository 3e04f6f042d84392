// `dodgebench train teacher|student`: trains a policy from a dodgebench-train/1 configuration
// and writes it as a dodgebench-policy/1 archive (docs/reference/train.md).
#include <iostream>
#include <memory>

#include "commands.h"
#include "dodge/physics/errors.h"
#include "dodge/physics/vehicle.h"
#include "dodge/training/train.h"
#include "git_commit.h"
#include "mpi.h"

namespace dodge::cli {

namespace {

struct TrainArgs {
  std::string config, out, curve, vehicle = "dodgedrone", teacher;
  double steps = 0, max_wall = 0, stop_steps = 0;
  int envs = 0, iterations = 0;
};

void Train(const TrainArgs& a, const std::string& kind) {
  TrainConfig config = LoadTrainConfig(a.config);
  if (config.kind != kind)
    throw InputError(a.config + ": a '" + config.kind + "' configuration; this is 'train " + kind +
                     "'");
  if (a.steps > 0) config.ppo.total_steps = a.steps;
  if (a.stop_steps > 0) config.ppo.stop_steps = a.stop_steps;
  if (a.max_wall > 0) config.ppo.max_wall_s = config.dagger.max_wall_s = a.max_wall;
  if (a.envs > 0) config.env.num_envs = a.envs;
  if (a.iterations > 0) config.dagger.iterations = a.iterations;
  const VehicleParams vehicle = VehicleParams::Load(a.vehicle);
  TrainRun run;
  run.out = a.out;
  run.curve_csv = a.curve;
  run.git_commit = DODGE_GIT_COMMIT;
  run.teacher = a.teacher;
  run.progress = &std::cerr;
  if (MpiRanks* ranks = Ranks()) {
    run.ranks.rank = ranks->rank();
    run.ranks.count = ranks->ranks();
    run.ranks.sum = [ranks](double* values, size_t n) { ranks->SumDoubles(values, n); };
  }
  if (kind == "teacher")
    TrainTeacher(config, vehicle, run);
  else
    TrainStudent(config, vehicle, run);
}

}  // namespace

void AddTrain(CLI::App* app) {
  CLI::App* sub = app->add_subcommand(
      "train", "Train the PPO teacher or the DAgger LSTM student on training-split scenarios");
  sub->require_subcommand(1);
  for (const std::string kind : {"teacher", "student"}) {
    auto a = std::make_shared<TrainArgs>();
    CLI::App* s = sub->add_subcommand(
        kind, kind == "teacher" ? "PPO with privileged obstacle velocities (teacher-v1)"
                                : "LSTM student by DAgger from a teacher (student-v1)");
    s->add_option("--config", a->config, "dodgebench-train/1 file (assets/training/*.yaml)")
        ->required()
        ->check(CLI::ExistingFile);
    s->add_option("--out", a->out, "The policy archive to write (.pt)")->required();
    s->add_option("--curve", a->curve, "Learning curve CSV (one row per iteration)");
    s->add_option("--vehicle", a->vehicle, "Vehicle preset or file")->capture_default_str();
    s->add_option("--envs", a->envs, "Override the number of environments");
    s->add_option("--max-wall", a->max_wall, "Stop after this many seconds (and save)");
    if (kind == "teacher") {
      s->add_option("--steps", a->steps, "Override the total environment steps");
      s->add_option("--stop-steps", a->stop_steps,
                    "Stop after this many steps (the learning-rate schedule keeps its length)");
    } else {
      s->add_option("--teacher", a->teacher,
                    "The teacher: any policy run --policy takes (a .pt archive, builtin:reactive)")
          ->required();
      s->add_option("--iterations", a->iterations, "Override the DAgger iterations");
    }
    s->callback([a, kind] { Train(*a, kind); });
  }
}

}  // namespace dodge::cli
