// `dodgebench train teacher|student`: PPO for the privileged teacher and DAgger for the
// recurrent student, both on VecEnv (the evaluator's episode code), both written out as
// dodgebench-policy/1 TorchScript archives that `dodgebench run` loads like any submission.
//
// Configuration files (`dodgebench-train/1`, assets/training/*.yaml) hold every setting:
// environment (envs, curriculum, start, reward), and the learner's. Runs are seeded; with the
// same configuration, seed and thread counts they repeat exactly.
#pragma once

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "dodge/training/env.h"

namespace dodge {

// Optional warm start of the teacher's actor by imitation (DAgger) of an expert policy before
// PPO: iteration 0 the expert flies, later iterations the actor flies and the expert labels;
// the actor's mean is regressed on the labels. PPO then trains the critic alone for
// `critic_iterations` rollouts before the actor moves.
struct WarmStartConfig {
  std::string expert;  // a policy as `run --policy` takes it; "" = no warm start
  int iterations = 4;
  int episodes = 128;  // per iteration
  int epochs = 10;
  int minibatch = 2048;
  double learning_rate = 1e-3;
  int critic_iterations = 10;
  // > 0 (candidates action): soft labels, softmax(preference / label_temperature) of the expert's
  // preferences over its candidates, learnt by cross-entropy to the whole distribution; 0: the
  // expert's choice alone.
  double label_temperature = 0.0;
};

struct PpoConfig {
  double total_steps = 20e6;  // environment steps
  int n_steps = 150;          // per environment per rollout
  int epochs = 5;
  int minibatch = 2400;
  double learning_rate = 7e-4;  // linear schedule to 0 over total_steps
  double gamma = 0.99, gae_lambda = 0.95, clip_range = 0.2;
  double ent_coef = 0.0, vf_coef = 0.3, max_grad_norm = 0.5;
  std::vector<int> hidden = {256, 256};
  // Empty: the actor is an MLP on the whole observation. Otherwise the actor reads the obstacle
  // slots through one encoder shared by every slot (layer widths; input: the slot's values and
  // the drone's world velocity), max-pooled over the slots, and its MLP (`hidden`) reads the
  // pooled features with the rest of the observation: the same for any order of the slots, as
  // the planners' min over obstacles is. The slots' columns share one normalisation per field.
  std::vector<int> slot_encoder;
  // Empty: the candidates action's logits are the actor MLP's outputs. Otherwise every
  // candidate's logit is one function shared by all candidates (these hidden widths, tanh) of its
  // clearance (the candidate_clearance component with the action's fan), its velocity (scaled by
  // the fastest candidate's speed) and the actor MLP's last hidden layer (the state): as the
  // planner scores each candidate with one rule. The clearances share one normalisation.
  std::vector<int> candidate_head;
  double init_log_std = -1.2;
  int torch_threads = 1;  // LibTorch's intra-op threads
  int blas_threads = 2;   // OpenBLAS's threads (matrix products)
  double max_wall_s = 0;  // > 0: stop (and save) after this much wall time
  double stop_steps = 0;  // > 0: stop after this many steps; the schedule still spans total_steps
  WarmStartConfig warm_start;
};

struct DaggerConfig {
  int iterations = 8;
  int episodes_per_iteration = 64;  // flown in lockstep by the environment's num_envs
  double beta0 = 1.0;               // probability that the teacher flies an episode, iteration 0
  double beta_decay = 0.5;          // beta_k = beta0 * decay^k
  int epochs = 3;                   // passes over the aggregated data per iteration
  int chunk = 50;                   // truncated BPTT length (steps)
  int batch = 32;                   // sequences (rows) per gradient step
  // How episodes fill the rows: "episodes" (one episode a row, a batch padded to its longest)
  // or "streams" (episodes end to end in each row, the LSTM's memory reset at each one's start,
  // each episode to the shortest row: one batch an epoch, padded only at its end).
  std::string packing = "episodes";
  // The most steps trained on per iteration (0: the whole aggregate): the newest iteration's
  // episodes and, drawn at random, older ones up to it.
  int64_t max_train_steps = 0;
  double learning_rate = 1e-3;
  std::vector<int> hidden = {256, 256};  // the MLP before the LSTM
  std::vector<int> slot_encoder;         // as PpoConfig's, before the MLP; empty: none
  // As PpoConfig's (candidates action): the LSTM's output is the state features the shared
  // scorer reads, and the MLP before the LSTM reads the observation without the clearances.
  std::vector<int> candidate_head;
  int lstm = 256;
  // The candidate head reads the MLP's features beside the LSTM's output (a connection around
  // the LSTM; needs candidate_head).
  bool skip = false;
  // "teacher": the MLP and the candidate head start as the teacher archive's (a dodgebench MLP
  // teacher with a candidate head of these widths on an observation of this size), the head's
  // weights on the LSTM's output at zero, and the teacher's observation normalisation is used,
  // frozen: before any training the student commands what the teacher would on its inputs.
  // Needs skip. "none": a fresh initialisation, the normalisation of the first iteration's data.
  std::string warm_start = "none";
  int torch_threads = 2;
  double max_wall_s = 0;
  // A student reads no obstacle velocities; a privileged observation is refused unless this is
  // set (an ablation: what imitation reaches with the teacher's own inputs).
  bool privileged = false;
};

// Validation during training: the current policy, exported, flown by the evaluator itself
// (RunEpisode, swept, the test start) on training-split seeds set apart from the pool. One suite
// (`level`, `environment`, `episodes`) or several (`suites`); the archive kept is the one with the
// most successes over all of them (ties: the faster).
struct ValidationSuite {
  std::string level = "medium";
  std::string environment = "none";
  int episodes = 32;
  std::string Name() const;  // "medium", "warehouse-medium"
};
struct ValidationConfig {
  std::vector<ValidationSuite> suites{ValidationSuite{}};
  uint64_t first_seed = 900000;  // each suite's episodes fly seeds first_seed, first_seed + 1, ...
  int every = 20;                // iterations (teacher) / every iteration (student)
  std::string Name() const;      // the suites' names joined by '+'
};

struct TrainConfig {
  std::string source;  // the file
  std::string text;    // its contents, stored in the policy's metadata
  std::string kind;    // teacher | student
  EnvConfig env;
  PpoConfig ppo;
  DaggerConfig dagger;
  ValidationConfig validation;
};
TrainConfig LoadTrainConfig(const std::string& file);

struct ValidationResult {
  int episodes = 0, successes = 0;   // over all the suites
  std::vector<int> suite_successes;  // per suite, in the config's order
  double average_speed = 0;          // mean over successful episodes, m/s
  double progress = 0;               // mean furthest 10 m mark passed, m
};
// Flies `policy_file` through the validation scenarios with the evaluator.
ValidationResult Validate(const std::string& policy_file, const ValidationConfig& config,
                          const VehicleParams& vehicle, int threads);
// "26/32" for one suite; "60/96 (medium 26/32, warehouse-medium 9/16, ...)" for several.
std::string ValidationSummary(const ValidationConfig& config, const ValidationResult& v);

// Data-parallel training over processes (MPI ranks: `mpirun dodgebench train`): each rank steps
// its own environments (rank 0 those of one process, the others with seeds of their own) and
// computes gradients on its own minibatches (the student: on its own episodes, each rank
// collecting episodes_per_iteration); gradients are combined and normalisation statistics pooled
// with `sum`, which adds a vector element-wise over the ranks (collective, the same bits on
// every rank). Rank 0 validates, logs and writes the archive.
struct TrainRanks {
  int rank = 0, count = 1;
  std::function<void(double* values, size_t n)> sum;  // needed when count > 1
};

struct TrainRun {
  std::string out;         // the policy archive to write
  std::string curve_csv;   // learning curve (one row per iteration); "" for none
  std::string git_commit;  // for the metadata
  std::string teacher;     // student: the teacher's archive
  std::ostream* progress = nullptr;
  TrainRanks ranks;
};

// Generalised advantage estimation (Schulman et al. 2016) over a rollout stored step-major
// (index t * n + i for step t of environment i): done = 1 where the episode ended with that step
// (nothing is carried across it; time-limit bootstraps are already in the reward),
// `last_value` the values of the states after the last step. Returns the advantages.
std::vector<float> Gae(const std::vector<float>& rewards, const std::vector<float>& values,
                       const std::vector<float>& done, const std::vector<float>& last_value, int n,
                       double gamma, double lambda);

void TrainTeacher(const TrainConfig& config, const VehicleParams& vehicle, const TrainRun& run);
void TrainStudent(const TrainConfig& config, const VehicleParams& vehicle, const TrainRun& run);

}  // namespace dodge
