#include "dodge/evaluation/run.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "dodge/evaluation/csv.h"
#include "dodge/evaluation/random.h"
#include "dodge/evaluation/static_map.h"
#include "dodge/physics/errors.h"

namespace dodge {

namespace fs = std::filesystem;

std::pair<double, double> WilsonInterval(int k, int n, double z) {
  if (n == 0) return {0.0, 1.0};
  const double p = static_cast<double>(k) / n, z2 = z * z, nn = static_cast<double>(n);
  const double centre = (p + z2 / (2 * nn)) / (1 + z2 / nn);
  const double half = z * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn)) / (1 + z2 / nn);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

namespace {

const char* kEpisodeColumns =
    "policy,suite,scenario_index,scenario,level,environment,episode,seed,collision_mode,success,"
    "end_reason,"
    "time_to_finish_s,segment_10m_s,segment_20m_s,segment_30m_s,segment_40m_s,segment_50m_s,"
    "segment_60m_s,duration_s,max_speed_mps,avg_speed_mps,path_length_m,min_clearance_m,"
    "min_clearance_object,near_misses,crashes,contact_time_s,contact_object,contact_x_m,"
    "contact_y_m,contact_z_m,mean_jerk_mps3,policy_calls,error";
const char* kLatencyColumns =
    "policy,suite,scenario_index,episode,policy_calls,latency_mean_us,latency_p99_us,latency_max_"
    "us,feature_mean_us";

std::string Csv(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return out + "\"";
}

std::string Opt(const std::optional<double>& v) { return v ? FormatDouble(*v) : ""; }

struct Key {
  size_t policy, suite, scenario;
  int episode;
  auto operator<=>(const Key&) const = default;
};

double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t i =
      std::min(v.size() - 1, static_cast<size_t>(std::ceil(q * static_cast<double>(v.size())) - 1));
  return v[i];
}

// Lines of a results file after its header: complete lines only (a line cut by a kill is
// dropped and redone).
std::vector<std::string> ReadRows(const std::string& file, const std::string& header) {
  std::vector<std::string> rows;
  std::ifstream in(file, std::ios::binary);
  if (!in) return rows;
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.compare(0, header.size(), header) != 0) {
    throw InputError(file +
                     ": --resume needs the same run (header, policies, suites, options); this file "
                     "was written by a different one");
  }
  size_t start = header.size();
  while (start < text.size()) {
    const size_t end = text.find('\n', start);
    if (end == std::string::npos) break;  // incomplete last line
    rows.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return rows;
}

// The level and environment a scenario belongs to, for per-level summaries.
std::string LevelOf(const Scenario& s) {
  const auto it = s.provenance.find("level");
  if (it == s.provenance.end()) return "-";
  return it->second.substr(0, it->second.find(' '));
}

std::string EnvironmentOf(const Scenario& s) {
  if (!s.environment) return "none";
  return s.environment->name.empty() ? fs::path(s.environment->file).stem().string()
                                     : s.environment->name;
}

// OUT/recordings/<policy>/<suite>/<scenario>_<episode><suffix>, its folder made.
std::string RecordingFile(const RunConfig& config, const std::string& policy,
                          const std::string& suite, size_t scenario, int episode,
                          const std::string& suffix) {
  const fs::path dir =
      fs::path(config.out_dir) / "recordings" / SafeFileName(policy) / SafeFileName(suite);
  fs::create_directories(dir);
  return (dir / (std::to_string(scenario) + "_" + std::to_string(episode) + suffix)).string();
}

// recordings/<policy>/<suite>/<scenario>_<episode>.observations.csv: one row per policy call,
// the observation it received, the command it returned and the command applied during the
// step that followed (the one it returned `action_delay_steps` calls before).
void WriteDecisions(const RunConfig& config, const NamedPolicy& policy, const std::string& suite,
                    size_t scenario, int episode, const EpisodeResult& r) {
  AtomicFileWriter w(
      RecordingFile(config, policy.label, suite, scenario, episode, ".observations.csv"));
  const size_t n = policy.policy->spec().observation.Size();
  w.stream() << "# the observation each call of " << policy.label
             << " received (layout: dodgebench policy-info), the command it returned (out) and "
                "the command applied during the step from t (applied): with an action delay of "
             << policy.action_delay_steps << " step(s), row k applies the command that row k - "
             << policy.action_delay_steps << " returned, and the first "
             << policy.action_delay_steps << " row(s) apply a zero-thrust command\n";
  w.stream() << "t";
  for (size_t i = 0; i < n; ++i) w.stream() << ",obs_" << i;
  w.stream() << ",thrust_out,wx_out,wy_out,wz_out,thrust_applied,wx_applied,wy_applied,"
                "wz_applied\n";
  for (size_t k = 0; k < r.decisions.size(); ++k) {
    const EpisodeDecision& d = r.decisions[k];
    w.stream() << FormatDouble(d.t);
    for (double v : d.observation) w.stream() << ',' << FormatDouble(v);
    for (double v : {d.command.collective_thrust, d.command.w_cmd_B.x(), d.command.w_cmd_B.y(),
                     d.command.w_cmd_B.z()})
      w.stream() << ',' << FormatDouble(v);
    if (k < r.steps.size()) {
      const Command<double>& a = r.steps[k].command;
      for (double v : {a.collective_thrust, a.w_cmd_B.x(), a.w_cmd_B.y(), a.w_cmd_B.z()})
        w.stream() << ',' << FormatDouble(v);
    } else {
      w.stream() << ",,,,";  // the call whose step did not run (a policy error)
    }
    w.stream() << '\n';
  }
  w.Commit();
}

}  // namespace

std::vector<SummaryRow> RunBenchmark(const RunConfig& config,
                                     const std::vector<NamedPolicy>& policies,
                                     const VehicleParams& vehicle) {
  if (policies.empty()) throw InputError("no policy to run");
  if (config.suites.empty()) throw InputError("no suite to run");
  if (config.episodes_per_scenario < 1)
    throw InputError("--episodes-per-scenario: expected at least 1");
  fs::create_directories(config.out_dir);
  const std::string episodes_file = (fs::path(config.out_dir) / "episodes.csv").string();
  const std::string latency_file = (fs::path(config.out_dir) / "latency.csv").string();
  // The header says everything that decides the rows: resuming checks it.
  std::ostringstream h;
  h << config.header_comment;
  h << "# collision mode: " << ToString(config.episode.mode)
    << (config.episode.dodgedrone_compat
            ? " (DodgeDrone compatibility: contacts counted, not ending episodes)"
            : "")
    << "\n# episodes per scenario: " << config.episodes_per_scenario << ", seed: " << config.seed
    << "\n";
  for (const NamedPolicy& p : policies) {
    h << "# policy " << p.label << ": " << p.policy->spec().name << ", observation "
      << p.policy->spec().observation.name << " (" << p.policy->spec().observation.Size()
      << " values), " << FormatDouble(p.policy->spec().control_hz) << " Hz, action delay "
      << p.action_delay_steps << " steps"
      << (p.latency > 0 ? " + " + FormatDouble(p.latency * 1e6) + " us" : std::string())
      << (p.policy->spec().runtime.empty() ? std::string() : ", " + p.policy->spec().runtime)
      << ", privilege " << ToString(Privilege(p.policy->spec())) << "\n";
  }
  for (const Suite& s : config.suites)
    h << "# suite " << s.name << " version " << s.version << ": " << s.size() << " scenarios\n";
  const std::string episodes_header = h.str() + kEpisodeColumns + "\n";
  const std::string latency_header = h.str() + kLatencyColumns + "\n";

  std::map<Key, std::string> done, done_latency;
  auto key_of = [&](const std::vector<std::string>& cells, bool latency) -> std::optional<Key> {
    Key k{};
    const auto p = std::find_if(policies.begin(), policies.end(),
                                [&](const auto& x) { return x.label == cells[0]; });
    const auto s = std::find_if(config.suites.begin(), config.suites.end(),
                                [&](const auto& x) { return x.name == cells[1]; });
    if (p == policies.end() || s == config.suites.end()) return std::nullopt;
    k.policy = static_cast<size_t>(p - policies.begin());
    k.suite = static_cast<size_t>(s - config.suites.begin());
    k.scenario = std::stoul(cells[2]);
    k.episode = std::stoi(cells[latency ? 3 : 6]);
    return k;
  };
  if (config.resume) {
    for (const std::string& row : ReadRows(episodes_file, episodes_header)) {
      if (auto k = key_of(SplitCsvLine(row), false)) done[*k] = row;
    }
    for (const std::string& row : ReadRows(latency_file, latency_header)) {
      if (auto k = key_of(SplitCsvLine(row), true)) done_latency[*k] = row;
    }
  } else if (fs::exists(episodes_file)) {
    throw InputError(episodes_file +
                     " exists: use --resume to continue that run, or another --out");
  }
  // Rewrite what was kept (a cut last line is gone), then append.
  auto rewrite = [](const std::string& file, const std::string& header,
                    const std::map<Key, std::string>& rows) {
    AtomicFileWriter w(file);
    w.stream() << header;
    for (const auto& [k, row] : rows) w.stream() << row << '\n';
    w.Commit();
  };
  rewrite(episodes_file, episodes_header, done);
  rewrite(latency_file, latency_header, done_latency);
  std::ofstream episodes_out(episodes_file, std::ios::app | std::ios::binary);
  std::ofstream latency_out(latency_file, std::ios::app | std::ios::binary);

  struct Job {
    size_t suite, scenario;
  };
  std::vector<Job> jobs;
  size_t total = 0;
  for (size_t si = 0; si < config.suites.size(); ++si) {
    for (size_t i = 0; i < config.suites[si].size(); ++i) {
      jobs.push_back({si, i});
      total += policies.size() * static_cast<size_t>(config.episodes_per_scenario);
    }
  }
  std::atomic<size_t> next{0}, finished{done.size()};
  std::mutex out_mutex;
  std::exception_ptr failure;
  const size_t already = done.size();
  const auto begin = std::chrono::steady_clock::now();
  const bool tty = isatty(fileno(stderr)) != 0;
  double last_report = -1e9;
  auto report = [&](bool final_line) {
    if (!config.progress) return;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    // At most twice a second on a terminal (overwriting), every 10 s into a log.
    if (!final_line && elapsed - last_report < (tty ? 0.5 : 10.0)) return;
    last_report = elapsed;
    const size_t n = finished.load();
    const double rate = elapsed > 0 ? static_cast<double>(n - already) / elapsed : 0.0;
    const double eta = rate > 0 ? static_cast<double>(total - n) / rate : 0.0;
    std::fprintf(stderr, "%s[run] %zu/%zu episodes, %.1f episodes/s, ETA %.0f s%s", tty ? "\r" : "",
                 n, total, rate, eta, tty && !final_line ? "   " : "\n");
  };
  auto worker = [&]() {
    try {
      while (true) {
        const size_t j = next.fetch_add(1);
        if (j >= jobs.size()) return;
        const Job job = jobs[j];
        const Suite& suite = config.suites[job.suite];
        bool all_done = true;
        for (size_t p = 0; p < policies.size(); ++p)
          for (int e = 0; e < config.episodes_per_scenario; ++e)
            all_done = all_done && done.count(Key{p, job.suite, job.scenario, e});
        if (all_done) continue;
        const SuiteItem item = SuiteScenario(suite, job.scenario);
        const CollisionWorld world(WorldObjects(item.scenario), vehicle);
        std::optional<StaticMap> map;  // only for a policy that reads it
        for (const NamedPolicy& np : policies)
          if (np.policy->spec().static_map && !map) map.emplace(item.scenario, vehicle);
        // A recording is replayed against its scenario (`dodgebench report`): keep a copy, so
        // that the replay does not depend on the suite files or the generator staying as they
        // are. One job per scenario, so no two threads write the same file.
        if (config.episode.record) {
          const fs::path scenario_file = fs::path(config.out_dir) / "scenarios" /
                                         SafeFileName(suite.name) /
                                         (std::to_string(job.scenario) + ".yaml");
          if (!fs::exists(scenario_file)) {
            fs::create_directories(scenario_file.parent_path());
            SaveScenario(item.scenario, scenario_file.string());
          }
        }
        // Episode seeds come from the scenario's content (so the same scenario in two suites
        // gets the same starts); its fingerprint reads the environment file: once per scenario.
        const uint64_t scenario_seed =
            DeriveSeed(DeriveSeed(config.seed, Fingerprint(item.scenario)), job.scenario);
        for (size_t p = 0; p < policies.size(); ++p) {
          for (int e = 0; e < config.episodes_per_scenario; ++e) {
            const Key key{p, job.suite, job.scenario, e};
            if (done.count(key)) continue;
            const uint64_t seed = DeriveSeed(scenario_seed, static_cast<uint64_t>(e));
            EpisodeConfig ec = config.episode;
            ec.action_delay_steps = policies[p].action_delay_steps;
            ec.latency = policies[p].latency;
            const EpisodeResult r = RunEpisode(item.scenario, world, vehicle, *policies[p].policy,
                                               ec, seed, map ? &*map : nullptr);
            std::ostringstream row;
            row << Csv(policies[p].label) << ',' << Csv(suite.name) << ',' << job.scenario << ','
                << Csv(item.scenario.name) << ',' << Csv(LevelOf(item.scenario)) << ','
                << Csv(EnvironmentOf(item.scenario)) << ',' << e << ',' << seed << ','
                << ToString(config.episode.mode) << ',' << (r.success ? 1 : 0) << ','
                << ToString(r.end) << ',' << Opt(r.time_to_finish);
            for (const auto& seg : r.segment_times) row << ',' << Opt(seg);
            row << ',' << FormatDouble(r.duration) << ',' << FormatDouble(r.max_speed) << ','
                << FormatDouble(r.average_speed) << ',' << FormatDouble(r.path_length) << ','
                << FormatDouble(r.min_clearance) << ',' << Csv(r.min_clearance_object) << ','
                << r.near_misses << ',' << r.crashes << ',' << Opt(r.contact_time) << ','
                << Csv(r.contact_object) << ',';
            if (r.contact_time)
              row << FormatDouble(r.contact_point.x()) << ',' << FormatDouble(r.contact_point.y())
                  << ',' << FormatDouble(r.contact_point.z());
            else
              row << ",,";
            row << ',' << FormatDouble(r.mean_jerk) << ',' << r.policy_calls << ',' << Csv(r.error);
            double mean = 0;
            for (double l : r.latencies_us) mean += l;
            mean = r.latencies_us.empty() ? 0 : mean / static_cast<double>(r.latencies_us.size());
            double feature = 0;
            for (double l : r.feature_us) feature += l;
            feature = r.feature_us.empty() ? 0 : feature / static_cast<double>(r.feature_us.size());
            const double maximum =
                r.latencies_us.empty()
                    ? 0
                    : *std::max_element(r.latencies_us.begin(), r.latencies_us.end());
            std::ostringstream lat;
            lat << Csv(policies[p].label) << ',' << Csv(suite.name) << ',' << job.scenario << ','
                << e << ',' << r.policy_calls << ',' << FormatDouble(mean) << ','
                << FormatDouble(Percentile(r.latencies_us, 0.99)) << ',' << FormatDouble(maximum)
                << ',' << FormatDouble(feature);
            if (ec.record) {
              AtomicFileWriter w(
                  RecordingFile(config, policies[p].label, suite.name, job.scenario, e, ".csv"));
              w.stream() << "t,px,py,pz,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz,thrust_cmd,wx_cmd,wy_cmd,wz_"
                            "cmd,clearance_m\n";
              for (const EpisodeStep& st : r.steps) {
                const auto& s = st.state;
                w.stream() << FormatDouble(st.t);
                for (double v :
                     {s.p_WB.x(), s.p_WB.y(), s.p_WB.z(), s.q_WB.w(), s.q_WB.x(), s.q_WB.y(),
                      s.q_WB.z(), s.v_WB.x(), s.v_WB.y(), s.v_WB.z(), s.w_WB_B.x(), s.w_WB_B.y(),
                      s.w_WB_B.z(), st.command.collective_thrust, st.command.w_cmd_B.x(),
                      st.command.w_cmd_B.y(), st.command.w_cmd_B.z(), st.clearance})
                  w.stream() << ',' << FormatDouble(v);
                w.stream() << '\n';
              }
              w.Commit();
            }
            if (ec.record_observations)
              WriteDecisions(config, policies[p], suite.name, job.scenario, e, r);
            {
              std::lock_guard<std::mutex> lock(out_mutex);
              episodes_out << row.str() << '\n' << std::flush;
              latency_out << lat.str() << '\n' << std::flush;
              ++finished;
              report(false);
            }
          }
        }
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(out_mutex);
      if (!failure) failure = std::current_exception();
      next = jobs.size();
    }
  };
  const int threads = std::max(1, config.threads);
  std::vector<std::thread> pool;
  for (int i = 0; i < threads; ++i) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  report(true);
  if (failure) std::rethrow_exception(failure);
  episodes_out.close();
  latency_out.close();

  // Canonical order: every row re-read and sorted by (policy, suite, scenario, episode).
  std::map<Key, std::string> rows, latency_rows;
  for (const std::string& row : ReadRows(episodes_file, episodes_header))
    if (auto k = key_of(SplitCsvLine(row), false)) rows[*k] = row;
  for (const std::string& row : ReadRows(latency_file, latency_header))
    if (auto k = key_of(SplitCsvLine(row), true)) latency_rows[*k] = row;
  rewrite(episodes_file, episodes_header, rows);
  rewrite(latency_file, latency_header, latency_rows);

  // Summary per policy x suite.
  const std::vector<std::string> columns = SplitCsvLine(kEpisodeColumns);
  auto col = [&](const char* name) {
    return static_cast<size_t>(std::find(columns.begin(), columns.end(), name) - columns.begin());
  };
  // Groups: policy x suite x (level, environment), in the order scenarios first show them.
  std::map<Key, std::pair<std::string, std::string>> group_of;
  for (const auto& [k, row] : rows) {
    const auto c = SplitCsvLine(row);
    group_of[k] = {c[col("level")], c[col("environment")]};
  }
  std::vector<SummaryRow> summary;
  for (size_t p = 0; p < policies.size(); ++p) {
    for (size_t si = 0; si < config.suites.size(); ++si) {
      std::vector<std::pair<std::string, std::string>> groups;
      for (const auto& [k, g] : group_of) {
        if (k.policy == p && k.suite == si &&
            std::find(groups.begin(), groups.end(), g) == groups.end())
          groups.push_back(g);
      }
      for (const auto& group : groups) {
        SummaryRow s;
        s.policy = policies[p].label;
        s.privilege = ToString(Privilege(policies[p].policy->spec()));
        s.suite = config.suites[si].name;
        s.level = group.first;
        s.environment = group.second;
        std::vector<double> times, clearances, latencies, p99s, features;
        double avg = 0, maxs = 0;
        std::map<std::string, int> ends;
        for (const auto& [k, row] : rows) {
          if (k.policy != p || k.suite != si || group_of[k] != group) continue;
          const auto c = SplitCsvLine(row);
          ++s.episodes;
          const bool ok = c[col("success")] == "1";
          s.successes += ok;
          if (ok) times.push_back(std::stod(c[col("time_to_finish_s")]));
          ++ends[c[col("end_reason")]];
          avg += std::stod(c[col("avg_speed_mps")]);
          maxs += std::stod(c[col("max_speed_mps")]);
          clearances.push_back(std::stod(c[col("min_clearance_m")]));
        }
        for (const auto& [k, row] : latency_rows) {
          if (k.policy != p || k.suite != si || !group_of.count(k) || group_of[k] != group)
            continue;
          const auto c = SplitCsvLine(row);
          latencies.push_back(std::stod(c[5]));
          p99s.push_back(std::stod(c[6]));
          features.push_back(c.size() > 8 ? std::stod(c[8]) : 0.0);
        }
        if (s.episodes > 0) {
          s.success_rate = static_cast<double>(s.successes) / s.episodes;
          std::tie(s.ci_low, s.ci_high) = WilsonInterval(s.successes, s.episodes);
          s.average_speed_mean = avg / s.episodes;
          s.max_speed_mean = maxs / s.episodes;
          s.min_clearance_median = Percentile(clearances, 0.5);
        }
        if (!times.empty()) {
          double sum = 0;
          for (double t : times) sum += t;
          s.time_to_finish_mean = sum / static_cast<double>(times.size());
          s.time_to_finish_median = Percentile(times, 0.5);
        }
        if (!latencies.empty()) {
          double sum = 0;
          for (double l : latencies) sum += l;
          s.latency_mean_us = sum / static_cast<double>(latencies.size());
          s.latency_p99_us = Percentile(p99s, 0.99);
          double feature = 0;
          for (double l : features) feature += l;
          s.feature_mean_us = feature / static_cast<double>(features.size());
        }
        for (const auto& kv : ends) s.ends.push_back(kv);
        summary.push_back(s);
      }
    }
  }
  AtomicFileWriter w((fs::path(config.out_dir) / "summary.csv").string());
  w.stream()
      << h.str()
      << "policy,suite,level,environment,episodes,successes,success_rate,success_ci95_low,success_"
         "ci95_high,"
         "time_to_finish_mean_s,time_to_finish_median_s,avg_speed_mean_mps,max_speed_mean_mps,"
         "min_clearance_median_m,ends_goal,ends_contact,ends_out_of_bounds,ends_timeout,"
         "ends_policy_error,ends_diverged,privilege\n";
  for (const SummaryRow& s : summary) {
    auto count = [&](const char* e) {
      for (const auto& [k, v] : s.ends)
        if (k == e) return v;
      return 0;
    };
    w.stream() << Csv(s.policy) << ',' << Csv(s.suite) << ',' << Csv(s.level) << ','
               << Csv(s.environment) << ',' << s.episodes << ',' << s.successes << ','
               << FormatDouble(s.success_rate) << ',' << FormatDouble(s.ci_low) << ','
               << FormatDouble(s.ci_high) << ','
               << (s.successes ? FormatDouble(s.time_to_finish_mean) : "") << ','
               << (s.successes ? FormatDouble(s.time_to_finish_median) : "") << ','
               << FormatDouble(s.average_speed_mean) << ',' << FormatDouble(s.max_speed_mean) << ','
               << FormatDouble(s.min_clearance_median) << ',' << count("goal") << ','
               << count("contact") << ',' << count("out_of_bounds") << ',' << count("timeout")
               << ',' << count("policy_error") << ',' << count("diverged") << ',' << s.privilege
               << '\n';
  }
  w.Commit();
  return summary;
}

std::string FormatSummaryTable(const std::vector<SummaryRow>& rows) {
  std::ostringstream out;
  char line[1024];
  // A suite holding several levels or environments gets one line per group, named suite:level/env.
  std::vector<std::string> names;
  for (const SummaryRow& s : rows) {
    const auto same = std::count_if(rows.begin(), rows.end(), [&](const SummaryRow& o) {
      return o.policy == s.policy && o.suite == s.suite;
    });
    names.push_back(same > 1 ? s.suite + ":" + s.level + "/" + s.environment : s.suite);
  }
  int pw = 6, sw = 5;  // column widths fitted to the longest policy and suite names
  int cw = 11;         // "+velocities"
  for (size_t i = 0; i < rows.size(); ++i) {
    pw = std::max(pw, static_cast<int>(rows[i].policy.size()));
    sw = std::max(sw, static_cast<int>(names[i].size()));
  }
  std::snprintf(line, sizeof line, "%-*s  %-*s  %-*s %5s %-22s %9s %9s %9s %9s %12s %10s  %s\n", pw,
                "policy", cw, "privilege", sw, "suite", "n", "success [95% CI]", "time_s",
                "avg_mps", "max_mps", "clear_m", "latency_us", "feature_us", "ends");
  out << line;
  for (size_t i = 0; i < rows.size(); ++i) {
    const SummaryRow& s = rows[i];
    char success[64], time[32];
    std::snprintf(success, sizeof success, "%5.1f%% [%4.1f, %5.1f]", 100 * s.success_rate,
                  100 * s.ci_low, 100 * s.ci_high);
    if (s.successes)
      std::snprintf(time, sizeof time, "%.2f", s.time_to_finish_mean);
    else
      std::snprintf(time, sizeof time, "-");
    std::string ends;
    for (const auto& [k, v] : s.ends)
      ends += (ends.empty() ? "" : " ") + k + ":" + std::to_string(v);
    char latency[48];
    std::snprintf(latency, sizeof latency, "%.1f/%.1f", s.latency_mean_us, s.latency_p99_us);
    std::snprintf(line, sizeof line,
                  "%-*s  %-*s  %-*s %5d %-22s %9s %9.2f %9.2f %9.3f %12s %10.1f  %s\n", pw,
                  s.policy.c_str(), cw, s.privilege.c_str(), sw, names[i].c_str(), s.episodes,
                  success, time, s.average_speed_mean, s.max_speed_mean, s.min_clearance_median,
                  latency, s.feature_mean_us, ends.c_str());
    out << line;
  }
  out << "(success: goal reached without contact; time: mean time to finish of the successful "
         "episodes; "
         "avg/max: mean over episodes; clear: median of the minimum signed clearance; latency: "
         "mean/p99 wall time per policy decision, its feature stage included; feature: the feature "
         "stage's mean share)\n";
  return out.str();
}

}  // namespace dodge
