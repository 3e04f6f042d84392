// `dodgebench run` as a library: every policy on every scenario of every suite, episodes in
// parallel over scenarios, results appended and flushed per episode, resumable, and written in
// a canonical order so that the files do not depend on the thread count or on interruptions.
//
// OUT/episodes.csv   one row per episode (deterministic)
// OUT/summary.csv    per policy x suite x level x environment: success rate with a Wilson 95 %
// interval, times, speeds,
//                    clearance, failure-reason counts (deterministic)
// OUT/latency.csv    wall time of the policy calls per episode (measured: not deterministic)
// OUT/recordings/    with `record`: one CSV per episode, one row per control step
// OUT/scenarios/     with `record`: each recorded scenario as a scenario file (for replays)
//
// A run can be split: `shard` flies a deterministic slice of the scenarios into its own folder
// (MergeRuns joins the folders into the one-process files), and `channel` shares the scenarios
// with other processes (MPI ranks): rank 0 hands them out one at a time and writes the folder.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "dodge/evaluation/episode.h"
#include "dodge/evaluation/suite.h"

namespace dodge {

struct NamedPolicy {
  std::string label;  // as given on the command line ("builtin:straight", a file)
  std::shared_ptr<const Policy> policy;
  int action_delay_steps = 1;
  double latency = 0.0;  // s, below one step (EpisodeConfig::latency)
};

// Other processes of the same run (implemented over MPI by the `dodgebench` tool). Every rank
// builds the same RunConfig and policies; rank 0 (the coordinator) writes the run folder and
// serves the others, which fly the scenarios it hands them and send back each episode's output.
// Messages are opaque bytes.
class RunChannel {
 public:
  virtual ~RunChannel() = default;
  virtual int rank() const = 0;
  virtual int ranks() const = 0;

  struct ServeStats {
    size_t outputs = 0;    // episode outputs received from other ranks
    double seconds = 0.0;  // spent receiving them and in `output` (unpacking, writing)
  };
  // Rank 0, on one thread while its own worker threads run: answers the other ranks until each
  // has said Done; returns early once `stop` is set. `job` gives the next job's message (empty
  // when none are left), `output` takes an episode's output. Throws InputError naming the rank
  // when a rank reports a failure.
  virtual ServeStats Serve(const std::function<std::string()>& job,
                           const std::function<void(const std::string&)>& output,
                           const std::atomic<bool>& stop) = 0;
  // The other ranks, from any of their threads (calls are serialised):
  virtual std::string Fetch() = 0;  // the next job's message; empty when none are left
  virtual void Send(const std::string& output) = 0;
  virtual void Done() = 0;                            // once, after the rank's last Send
  virtual void Fail(const std::string& message) = 0;  // instead of Done
  // Every rank, collectively: rank 0's `value`.
  virtual std::string Broadcast(const std::string& value) = 0;
};

struct RunShard {
  int index = 0, count = 1;  // this is slice index + 1 of count (`--shard K/N`: index K - 1)
};

struct RunConfig {
  std::vector<Suite> suites;
  int episodes_per_scenario = 1;
  int threads = 1;
  uint64_t seed = 0;
  EpisodeConfig episode;  // mode, compatibility, recording; the delay comes per policy
  std::string out_dir;
  bool resume = false;
  bool progress = true;        // a progress line on stderr
  std::string header_comment;  // "# ..." lines: tool, commit, vehicle, backends, machine
  RunShard shard;              // the scenarios j with j % count == index (of all suites in order)
  RunChannel* channel = nullptr;  // other processes sharing this run (null: none)
};

// Header lines that describe where a run went, not what it computed: `--resume` and MergeRuns
// ignore them when they compare runs ("# machine: ...", "# processes: ...").
bool IsCircumstanceLine(const std::string& line);

struct SummaryRow {
  std::string policy, suite;
  std::string level, environment;  // the group inside the suite ("-" when a file says none)
  std::string privilege;           // the policy's class (ToString(PrivilegeClass))
  int episodes = 0, successes = 0;
  double success_rate = 0, ci_low = 0, ci_high = 0;
  double time_to_finish_mean = 0, time_to_finish_median = 0;  // successful episodes
  double average_speed_mean = 0, max_speed_mean = 0, min_clearance_median = 0;
  std::vector<std::pair<std::string, int>> ends;   // failure reason -> count
  double latency_mean_us = 0, latency_p99_us = 0;  // from latency.csv (this and resumed runs)
  double feature_mean_us = 0;                      // the feature stage's share of the mean
};

// Wilson score interval for k successes in n trials (95 %: z = 1.959963984540054).
std::pair<double, double> WilsonInterval(int k, int n, double z = 1.959963984540054);

std::vector<SummaryRow> RunBenchmark(const RunConfig& config,
                                     const std::vector<NamedPolicy>& policies,
                                     const VehicleParams& vehicle);

// `dodgebench merge`: joins the folders of a run's shards (`RunShard`) into `out_dir`, whose
// episodes.csv, latency.csv and summary.csv are those of the run in one process, and copies
// their recordings. Refuses shards of different runs, missing or repeated shards, and missing,
// repeated or misplaced episodes, saying which.
std::vector<SummaryRow> MergeRuns(const std::string& out_dir,
                                  const std::vector<std::string>& shard_dirs);

// The console table (thesis Table 5.7 style).
std::string FormatSummaryTable(const std::vector<SummaryRow>& rows);

}  // namespace dodge
