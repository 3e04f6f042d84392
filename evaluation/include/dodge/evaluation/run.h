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
#pragma once

#include <cstdint>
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
};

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

// The console table (thesis Table 5.7 style).
std::string FormatSummaryTable(const std::vector<SummaryRow>& rows);

}  // namespace dodge
