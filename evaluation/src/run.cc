#include "dodge/evaluation/run.h"

#include <fcntl.h>
#include <sys/file.h>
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
#include "dodge/evaluation/generator.h"
#include "dodge/evaluation/random.h"
#include "dodge/evaluation/static_map.h"
#include "dodge/physics/check.h"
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

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The header lines that decide the rows: the circumstance lines dropped.
std::string Identity(const std::string& header) {
  std::string out;
  for (const std::string& line : Lines(header))
    if (!IsCircumstanceLine(line)) out += line + '\n';
  return out;
}

// A results file: its header (the "#" lines and the column line) and its complete rows (a line
// cut by a kill is dropped and redone).
struct ResultsFile {
  std::string header;
  std::vector<std::string> rows;
};

ResultsFile ReadResults(const std::string& file) {
  ResultsFile f;
  std::ifstream in(file, std::ios::binary);
  if (!in) return f;
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  bool in_header = true;
  size_t start = 0;
  while (start < text.size()) {
    const size_t end = text.find('\n', start);
    if (end == std::string::npos) break;  // incomplete last line
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    if (in_header) {
      f.header += line + '\n';
      in_header = line.rfind('#', 0) == 0;
    } else {
      f.rows.push_back(line);
    }
  }
  return f;
}

// The rows of a results file written by the run whose header is `header`.
std::vector<std::string> ReadRows(const std::string& file, const std::string& header) {
  ResultsFile f = ReadResults(file);
  if (f.header.empty() && f.rows.empty()) return {};
  if (Identity(f.header) != Identity(header)) {
    throw InputError(file +
                     ": --resume needs the same run (header, policies, suites, options); this file "
                     "was written by a different one");
  }
  return f.rows;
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

// recordings/<policy>/<suite>/<scenario>_<episode><suffix>, relative to the run folder.
std::string RecordingFile(const std::string& policy, const std::string& suite, size_t scenario,
                          int episode, const std::string& suffix) {
  return (fs::path("recordings") / SafeFileName(policy) / SafeFileName(suite) /
          (std::to_string(scenario) + "_" + std::to_string(episode) + suffix))
      .string();
}

// recordings/<policy>/<suite>/<scenario>_<episode>.observations.csv: one row per policy call,
// the observation it received, the command it returned and the command applied during the
// step that followed (the one it returned `action_delay_steps` calls before).
std::string DecisionsCsv(const NamedPolicy& policy, const EpisodeResult& r) {
  std::ostringstream w;
  const size_t n = policy.policy->spec().observation.Size();
  w << "# the observation each call of " << policy.label
    << " received (layout: dodgebench policy-info), the command it returned (out) and "
       "the command applied during the step from t (applied): with an action delay of "
    << policy.action_delay_steps << " step(s), row k applies the command that row k - "
    << policy.action_delay_steps << " returned, and the first " << policy.action_delay_steps
    << " row(s) apply a zero-thrust command\n";
  w << "t";
  for (size_t i = 0; i < n; ++i) w << ",obs_" << i;
  w << ",thrust_out,wx_out,wy_out,wz_out,thrust_applied,wx_applied,wy_applied,wz_applied\n";
  for (size_t k = 0; k < r.decisions.size(); ++k) {
    const EpisodeDecision& d = r.decisions[k];
    w << FormatDouble(d.t);
    for (double v : d.observation) w << ',' << FormatDouble(v);
    for (double v : {d.command.collective_thrust, d.command.w_cmd_B.x(), d.command.w_cmd_B.y(),
                     d.command.w_cmd_B.z()})
      w << ',' << FormatDouble(v);
    if (k < r.steps.size()) {
      const Command<double>& a = r.steps[k].command;
      for (double v : {a.collective_thrust, a.w_cmd_B.x(), a.w_cmd_B.y(), a.w_cmd_B.z()})
        w << ',' << FormatDouble(v);
    } else {
      w << ",,,,";  // the call whose step did not run (a policy error)
    }
    w << '\n';
  }
  return w.str();
}

// recordings/<policy>/<suite>/<scenario>_<episode>.csv: one row per control step.
std::string TrajectoryCsv(const EpisodeResult& r) {
  std::ostringstream w;
  w << "t,px,py,pz,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz,thrust_cmd,wx_cmd,wy_cmd,wz_cmd,clearance_m\n";
  for (const EpisodeStep& st : r.steps) {
    const auto& s = st.state;
    w << FormatDouble(st.t);
    for (double v : {s.p_WB.x(), s.p_WB.y(), s.p_WB.z(), s.q_WB.w(), s.q_WB.x(), s.q_WB.y(),
                     s.q_WB.z(), s.v_WB.x(), s.v_WB.y(), s.v_WB.z(), s.w_WB_B.x(), s.w_WB_B.y(),
                     s.w_WB_B.z(), st.command.collective_thrust, st.command.w_cmd_B.x(),
                     st.command.w_cmd_B.y(), st.command.w_cmd_B.z(), st.clearance})
      w << ',' << FormatDouble(v);
    w << '\n';
  }
  return w.str();
}

// What one episode leaves: its rows and its recording files (paths relative to the run folder).
// Episodes flown by another rank travel packed.
struct EpisodeOutput {
  Key key{};
  std::string row, latency;
  std::vector<std::pair<std::string, std::string>> files;
};

void PutField(std::string* out, const std::string& field) {
  *out += std::to_string(field.size()) + ':' + field;
}

std::string TakeField(const std::string& in, size_t* at) {
  const size_t colon = in.find(':', *at);
  DODGE_CHECK(colon != std::string::npos, "a packed episode output is cut");
  const size_t n = std::stoul(in.substr(*at, colon - *at));
  DODGE_CHECK(colon + 1 + n <= in.size(), "a packed episode output is cut");
  *at = colon + 1 + n;
  return in.substr(colon + 1, n);
}

std::string Pack(const EpisodeOutput& o) {
  std::string out;
  for (size_t v : {o.key.policy, o.key.suite, o.key.scenario, static_cast<size_t>(o.key.episode),
                   o.files.size()})
    PutField(&out, std::to_string(v));
  PutField(&out, o.row);
  PutField(&out, o.latency);
  for (const auto& [path, text] : o.files) {
    PutField(&out, path);
    PutField(&out, text);
  }
  return out;
}

EpisodeOutput Unpack(const std::string& in) {
  EpisodeOutput o;
  size_t at = 0;
  auto number = [&] { return std::stoul(TakeField(in, &at)); };
  o.key.policy = number();
  o.key.suite = number();
  o.key.scenario = number();
  o.key.episode = static_cast<int>(number());
  const size_t files = number();
  o.row = TakeField(in, &at);
  o.latency = TakeField(in, &at);
  for (size_t i = 0; i < files; ++i) {
    std::string path = TakeField(in, &at);
    o.files.emplace_back(std::move(path), TakeField(in, &at));
  }
  return o;
}

struct Job {
  size_t suite, scenario;
};

// Flies the episodes of one scenario (every policy, every episode index) that `done` does not
// skip, handing each one's output to `emit` as soon as it ends.
void FlyJob(const RunConfig& config, const std::vector<NamedPolicy>& policies,
            const VehicleParams& vehicle, const Job& job,
            const std::function<bool(size_t policy, int episode)>& done,
            const std::function<void(EpisodeOutput&&, const Scenario&)>& emit) {
  const Suite& suite = config.suites[job.suite];
  const SuiteItem item = SuiteScenario(suite, job.scenario);
  const CollisionWorld world(WorldObjects(item.scenario), vehicle);
  std::optional<StaticMap> map;  // only for a policy that reads it
  for (const NamedPolicy& np : policies)
    if (np.policy->spec().static_map && !map) map.emplace(item.scenario, vehicle);
  // Episode seeds come from the scenario's content (so the same scenario in two suites gets the
  // same starts); its fingerprint reads the environment file: once per scenario.
  const uint64_t scenario_seed =
      DeriveSeed(DeriveSeed(config.seed, Fingerprint(item.scenario)), job.scenario);
  for (size_t p = 0; p < policies.size(); ++p) {
    for (int e = 0; e < config.episodes_per_scenario; ++e) {
      if (done(p, e)) continue;
      const uint64_t seed = DeriveSeed(scenario_seed, static_cast<uint64_t>(e));
      EpisodeConfig ec = config.episode;
      ec.action_delay_steps = policies[p].action_delay_steps;
      ec.latency = policies[p].latency;
      const EpisodeResult r = RunEpisode(item.scenario, world, vehicle, *policies[p].policy, ec,
                                         seed, map ? &*map : nullptr);
      EpisodeOutput out;
      out.key = Key{p, job.suite, job.scenario, e};
      std::ostringstream row;
      row << Csv(policies[p].label) << ',' << Csv(suite.name) << ',' << job.scenario << ','
          << Csv(item.scenario.name) << ',' << Csv(LevelOf(item.scenario)) << ','
          << Csv(EnvironmentOf(item.scenario)) << ',' << e << ',' << seed << ','
          << ToString(config.episode.mode) << ',' << (r.success ? 1 : 0) << ',' << ToString(r.end)
          << ',' << Opt(r.time_to_finish);
      for (const auto& seg : r.segment_times) row << ',' << Opt(seg);
      row << ',' << FormatDouble(r.duration) << ',' << FormatDouble(r.max_speed) << ','
          << FormatDouble(r.average_speed) << ',' << FormatDouble(r.path_length) << ','
          << FormatDouble(r.min_clearance) << ',' << Csv(r.min_clearance_object) << ','
          << r.near_misses << ',' << r.crashes << ',' << Opt(r.contact_time) << ','
          << Csv(r.contact_object) << ',';
      if (r.contact_time)
        row << FormatDouble(r.contact_point.x()) << ',' << FormatDouble(r.contact_point.y()) << ','
            << FormatDouble(r.contact_point.z());
      else
        row << ",,";
      row << ',' << FormatDouble(r.mean_jerk) << ',' << r.policy_calls << ',' << Csv(r.error);
      out.row = row.str();
      double mean = 0;
      for (double l : r.latencies_us) mean += l;
      mean = r.latencies_us.empty() ? 0 : mean / static_cast<double>(r.latencies_us.size());
      double feature = 0;
      for (double l : r.feature_us) feature += l;
      feature = r.feature_us.empty() ? 0 : feature / static_cast<double>(r.feature_us.size());
      const double maximum = r.latencies_us.empty()
                                 ? 0
                                 : *std::max_element(r.latencies_us.begin(), r.latencies_us.end());
      std::ostringstream lat;
      lat << Csv(policies[p].label) << ',' << Csv(suite.name) << ',' << job.scenario << ',' << e
          << ',' << r.policy_calls << ',' << FormatDouble(mean) << ','
          << FormatDouble(Percentile(r.latencies_us, 0.99)) << ',' << FormatDouble(maximum) << ','
          << FormatDouble(feature);
      out.latency = lat.str();
      if (ec.record)
        out.files.emplace_back(
            RecordingFile(policies[p].label, suite.name, job.scenario, e, ".csv"),
            TrajectoryCsv(r));
      if (ec.record_observations)
        out.files.emplace_back(
            RecordingFile(policies[p].label, suite.name, job.scenario, e, ".observations.csv"),
            DecisionsCsv(policies[p], r));
      emit(std::move(out), item.scenario);
    }
  }
}

// What a run folder's header says about the run: enough to know every episode it must hold
// and to summarise them.
struct RunLayout {
  std::string header;  // the "#" lines (episodes.csv's and latency.csv's, before the columns)
  std::vector<std::string> policies, privileges, suites;
  std::vector<size_t> suite_sizes;
  int episodes_per_scenario = 1;
  RunShard shard;

  std::optional<Key> KeyOf(const std::vector<std::string>& cells, bool latency) const {
    if (cells.size() < (latency ? 4u : 7u)) return std::nullopt;
    const auto p = std::find(policies.begin(), policies.end(), cells[0]);
    const auto s = std::find(suites.begin(), suites.end(), cells[1]);
    if (p == policies.end() || s == suites.end()) return std::nullopt;
    Key k{};
    k.policy = static_cast<size_t>(p - policies.begin());
    k.suite = static_cast<size_t>(s - suites.begin());
    try {
      k.scenario = std::stoul(cells[2]);
      k.episode = std::stoi(cells[latency ? 3 : 6]);
    } catch (const std::exception&) {
      return std::nullopt;
    }
    return k;
  }
  // Scenario j of all suites in order is in shard j % count.
  size_t JobIndex(const Key& k) const {
    size_t j = k.scenario;
    for (size_t s = 0; s < k.suite; ++s) j += suite_sizes[s];
    return j;
  }
};

std::string ShardLine(const RunShard& shard) {
  return "# shard " + std::to_string(shard.index + 1) + "/" + std::to_string(shard.count) +
         ": the scenarios j (of all suites in order) with j % " + std::to_string(shard.count) +
         " == " + std::to_string(shard.index) + "\n";
}

void Rewrite(const std::string& file, const std::string& header,
             const std::map<Key, std::string>& rows) {
  AtomicFileWriter w(file);
  w.stream() << header;
  for (const auto& [k, row] : rows) w.stream() << row << '\n';
  w.Commit();
}

// summary.csv from the rows, per policy x suite x (level, environment).
std::vector<SummaryRow> WriteSummary(const std::string& out_dir, const RunLayout& layout,
                                     const std::map<Key, std::string>& rows,
                                     const std::map<Key, std::string>& latency_rows) {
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
  for (size_t p = 0; p < layout.policies.size(); ++p) {
    for (size_t si = 0; si < layout.suites.size(); ++si) {
      std::vector<std::pair<std::string, std::string>> groups;
      for (const auto& [k, g] : group_of) {
        if (k.policy == p && k.suite == si &&
            std::find(groups.begin(), groups.end(), g) == groups.end())
          groups.push_back(g);
      }
      for (const auto& group : groups) {
        SummaryRow s;
        s.policy = layout.policies[p];
        s.privilege = layout.privileges[p];
        s.suite = layout.suites[si];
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
  AtomicFileWriter w((fs::path(out_dir) / "summary.csv").string());
  w.stream()
      << layout.header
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

// Writes an episode's recording files into the run folder.
void WriteFiles(const std::string& out_dir, const EpisodeOutput& o) {
  for (const auto& [path, text] : o.files) {
    const fs::path file = fs::path(out_dir) / path;
    fs::create_directories(file.parent_path());
    AtomicFileWriter w(file.string());
    w.stream() << text;
    w.Commit();
  }
}

// Another rank's share of a run: fly the scenarios rank 0 hands out, send back every episode.
void ServeAsWorker(const RunConfig& config, const std::vector<NamedPolicy>& policies,
                   const VehicleParams& vehicle, const std::vector<Job>& jobs) {
  RunChannel& channel = *config.channel;
  std::mutex failure_mutex;
  std::exception_ptr failure;
  std::atomic<bool> stop{false};
  auto worker = [&]() {
    try {
      while (!stop) {
        // "<job> <done flags>": the flags say which (policy, episode) pairs rank 0 already has.
        const std::string message = channel.Fetch();
        if (message.empty()) return;
        const size_t space = message.find(' ');
        const size_t j = std::stoul(message.substr(0, space));
        const std::string flags = message.substr(space + 1);
        DODGE_CHECK(j < jobs.size(), "rank 0 handed out a job this rank does not have");
        FlyJob(
            config, policies, vehicle, jobs[j],
            [&](size_t p, int e) {
              return flags[p * static_cast<size_t>(config.episodes_per_scenario) +
                           static_cast<size_t>(e)] == '1';
            },
            [&](EpisodeOutput&& o, const Scenario&) { channel.Send(Pack(o)); });
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      stop = true;
    }
  };
  std::vector<std::thread> pool;
  for (int i = 0; i < std::max(1, config.threads); ++i) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (failure) {
    try {
      std::rethrow_exception(failure);
    } catch (const std::exception& e) {
      channel.Fail(e.what());
      throw;
    }
  }
  channel.Done();
}

// An advisory lock on a run folder (OUT/.dodgebench.lock) for as long as the run writes it:
// a second run into the same folder is refused instead of interleaving its rows.
class FolderLock {
 public:
  explicit FolderLock(const std::string& dir) {
    const std::string file = (fs::path(dir) / ".dodgebench.lock").string();
    fd_ = ::open(file.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
    if (fd_ < 0) throw InputError(file + ": cannot create the run's lock file");
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      throw InputError(dir + ": another dodgebench run is writing this folder (" + file +
                       " is locked); wait for it, or choose another --out");
    }
  }
  ~FolderLock() { ::close(fd_); }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

// Every scenario file and level of the run read once before anything is written, so that a bad
// input fails the run with nothing in --out.
void CheckInputs(const std::vector<Suite>& suites) {
  std::set<std::string> levels;
  for (const Suite& suite : suites)
    for (const SuiteEntry& e : suite.entries) {
      if (!e.file.empty())
        LoadScenario(e.file);
      else if (levels.insert(e.level).second)
        LoadLevelByName(e.level);
    }
}

std::vector<SummaryRow> RunAsCoordinator(const RunConfig& config,
                                         const std::vector<NamedPolicy>& policies,
                                         const VehicleParams& vehicle, const std::vector<Job>& jobs,
                                         size_t total);

}  // namespace

bool IsCircumstanceLine(const std::string& line) {
  return line.rfind("# machine:", 0) == 0 || line.rfind("# processes:", 0) == 0;
}

std::vector<SummaryRow> RunBenchmark(const RunConfig& config,
                                     const std::vector<NamedPolicy>& policies,
                                     const VehicleParams& vehicle) {
  if (policies.empty()) throw InputError("no policy to run");
  if (config.suites.empty()) throw InputError("no suite to run");
  if (config.episodes_per_scenario < 1)
    throw InputError("--episodes-per-scenario: expected at least 1");
  if (config.shard.count < 1 || config.shard.index < 0 || config.shard.index >= config.shard.count)
    throw InputError("--shard: expected K/N with 1 <= K <= N");
  // The scenarios of this run (of this shard), the same list on every rank.
  std::vector<Job> jobs;
  size_t total = 0;
  {
    size_t j = 0;
    for (size_t si = 0; si < config.suites.size(); ++si) {
      for (size_t i = 0; i < config.suites[si].size(); ++i, ++j) {
        if (j % static_cast<size_t>(config.shard.count) != static_cast<size_t>(config.shard.index))
          continue;
        jobs.push_back({si, i});
        total += policies.size() * static_cast<size_t>(config.episodes_per_scenario);
      }
    }
  }
  if (config.channel && config.channel->rank() != 0) {
    ServeAsWorker(config, policies, vehicle, jobs);
    return {};
  }
  CheckInputs(config.suites);
  try {
    return RunAsCoordinator(config, policies, vehicle, jobs, total);
  } catch (const fs::filesystem_error& e) {
    // Reported as bad input (rc 1), naming the path: a read-only or full disk, a missing folder.
    throw InputError((e.path1().empty() ? config.out_dir : e.path1().string()) + ": " +
                     e.code().message() + " (writing the run folder " + config.out_dir + ")");
  }
}

namespace {

std::vector<SummaryRow> RunAsCoordinator(const RunConfig& config,
                                         const std::vector<NamedPolicy>& policies,
                                         const VehicleParams& vehicle, const std::vector<Job>& jobs,
                                         size_t total) {
  const bool new_folder = !fs::exists(config.out_dir);
  fs::create_directories(config.out_dir);
  const FolderLock folder_lock(config.out_dir);
  const std::string episodes_file = (fs::path(config.out_dir) / "episodes.csv").string();
  const std::string latency_file = (fs::path(config.out_dir) / "latency.csv").string();
  // The header says everything that decides the rows: resuming checks it.
  RunLayout layout;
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
      << (p.policy->spec().sha256.empty() ? std::string() : ", sha256 " + p.policy->spec().sha256)
      << ", privilege " << ToString(Privilege(p.policy->spec())) << "\n";
    layout.policies.push_back(p.label);
    layout.privileges.push_back(ToString(Privilege(p.policy->spec())));
  }
  for (const Suite& s : config.suites) {
    h << "# suite " << s.name << " version " << s.version << ": " << s.size() << " scenarios\n";
    layout.suites.push_back(s.name);
    layout.suite_sizes.push_back(s.size());
  }
  if (config.shard.count > 1) h << ShardLine(config.shard);
  layout.header = h.str();
  layout.episodes_per_scenario = config.episodes_per_scenario;
  layout.shard = config.shard;
  const std::string episodes_header = layout.header + kEpisodeColumns + "\n";
  const std::string latency_header = layout.header + kLatencyColumns + "\n";

  std::map<Key, std::string> done, done_latency;
  if (config.resume) {
    for (const std::string& row : ReadRows(episodes_file, episodes_header))
      if (auto k = layout.KeyOf(SplitCsvLine(row), false)) done[*k] = row;
    for (const std::string& row : ReadRows(latency_file, latency_header))
      if (auto k = layout.KeyOf(SplitCsvLine(row), true)) done_latency[*k] = row;
  } else if (fs::exists(episodes_file)) {
    throw InputError(episodes_file +
                     " exists: use --resume to continue that run, or another --out");
  }
  // Rewrite what was kept (a cut last line is gone, the header's circumstances are this run's),
  // then append.
  Rewrite(episodes_file, episodes_header, done);
  Rewrite(latency_file, latency_header, done_latency);
  std::ofstream episodes_out(episodes_file, std::ios::app | std::ios::binary);
  std::ofstream latency_out(latency_file, std::ios::app | std::ios::binary);

  std::atomic<size_t> next{0}, finished{done.size()};
  std::mutex out_mutex;
  std::exception_ptr failure;
  std::atomic<bool> stop{false};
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
  auto is_done = [&](const Job& job, size_t p, int e) {
    return done.count(Key{p, job.suite, job.scenario, e}) > 0;
  };
  // The next job with episodes left (for this process's threads and for the other ranks).
  auto take_job = [&]() -> std::optional<size_t> {
    while (true) {
      const size_t j = next.fetch_add(1);
      if (j >= jobs.size()) return std::nullopt;
      for (size_t p = 0; p < policies.size(); ++p)
        for (int e = 0; e < config.episodes_per_scenario; ++e)
          if (!is_done(jobs[j], p, e)) return j;
    }
  };
  // A recording is replayed against its scenario (`dodgebench report`): keep a copy, so that
  // the replay does not depend on the suite files or the generator staying as they are.
  std::set<std::pair<size_t, size_t>> saved_scenarios;
  auto write = [&](const EpisodeOutput& o, const Scenario* scenario) {
    WriteFiles(config.out_dir, o);
    bool save = false;
    {
      std::lock_guard<std::mutex> lock(out_mutex);
      save = config.episode.record && saved_scenarios.insert({o.key.suite, o.key.scenario}).second;
    }
    if (save) {
      const Suite& suite = config.suites[o.key.suite];
      const fs::path scenario_file = fs::path(config.out_dir) / "scenarios" /
                                     SafeFileName(suite.name) /
                                     (std::to_string(o.key.scenario) + ".yaml");
      if (!fs::exists(scenario_file)) {
        fs::create_directories(scenario_file.parent_path());
        SaveScenario(scenario ? *scenario : SuiteScenario(suite, o.key.scenario).scenario,
                     scenario_file.string());
      }
    }
    std::lock_guard<std::mutex> lock(out_mutex);
    episodes_out << o.row << '\n' << std::flush;
    latency_out << o.latency << '\n' << std::flush;
    ++finished;
    report(false);
  };
  auto worker = [&]() {
    try {
      while (!stop) {
        const std::optional<size_t> j = take_job();
        if (!j) return;
        const Job job = jobs[*j];
        FlyJob(
            config, policies, vehicle, job, [&](size_t p, int e) { return is_done(job, p, e); },
            [&](EpisodeOutput&& o, const Scenario& s) { write(o, &s); });
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(out_mutex);
      if (!failure) failure = std::current_exception();
      stop = true;
    }
  };
  const int threads = std::max(1, config.threads);
  std::vector<std::thread> pool;
  for (int i = 0; i < threads; ++i) pool.emplace_back(worker);
  RunChannel::ServeStats served;
  if (config.channel) {
    try {
      served = config.channel->Serve(
          [&]() -> std::string {
            const std::optional<size_t> j = take_job();
            if (!j) return "";
            std::string flags;
            for (size_t p = 0; p < policies.size(); ++p)
              for (int e = 0; e < config.episodes_per_scenario; ++e)
                flags += is_done(jobs[*j], p, e) ? '1' : '0';
            return std::to_string(*j) + ' ' + flags;
          },
          [&](const std::string& packed) { write(Unpack(packed), nullptr); }, stop);
    } catch (...) {
      std::lock_guard<std::mutex> lock(out_mutex);
      if (!failure) failure = std::current_exception();
      stop = true;
    }
  }
  for (auto& t : pool) t.join();
  report(true);
  if (config.channel && config.progress && served.outputs > 0)
    std::fprintf(stderr,
                 "[run] %d ranks; rank 0 received and wrote %zu episodes of the others, %.1f us "
                 "each (one writer: at most %.0f episodes/s)\n",
                 config.channel->ranks(), served.outputs,
                 1e6 * served.seconds / static_cast<double>(served.outputs),
                 static_cast<double>(served.outputs) / served.seconds);
  if (failure) {
    // A run that failed before its first episode leaves no folder behind (a corrected rerun is
    // then not refused as "exists").
    if (finished.load() == 0 && !config.resume) {
      episodes_out.close();
      latency_out.close();
      std::error_code ignored;
      fs::remove(episodes_file, ignored);
      fs::remove(latency_file, ignored);
      if (new_folder) fs::remove_all(config.out_dir, ignored);
    }
    std::rethrow_exception(failure);
  }
  episodes_out.close();
  latency_out.close();

  // Canonical order: every row re-read and sorted by (policy, suite, scenario, episode).
  std::map<Key, std::string> rows, latency_rows;
  for (const std::string& row : ReadRows(episodes_file, episodes_header))
    if (auto k = layout.KeyOf(SplitCsvLine(row), false)) rows[*k] = row;
  for (const std::string& row : ReadRows(latency_file, latency_header))
    if (auto k = layout.KeyOf(SplitCsvLine(row), true)) latency_rows[*k] = row;
  Rewrite(episodes_file, episodes_header, rows);
  Rewrite(latency_file, latency_header, latency_rows);
  return WriteSummary(config.out_dir, layout, rows, latency_rows);
}

// The "#" lines of a header.
std::string CommentLines(const std::string& header) {
  std::string out;
  for (const std::string& line : Lines(header))
    if (line.rfind('#', 0) == 0) out += line + '\n';
  return out;
}

// The run a shard folder's header describes.
RunLayout ReadLayout(const std::string& dir, const std::string& header) {
  RunLayout layout;
  const std::string where = (fs::path(dir) / "episodes.csv").string();
  bool shard_seen = false;
  for (const std::string& line : Lines(header)) {
    if (line.rfind('#', 0) != 0) break;  // the column line
    if (line.rfind("# shard ", 0) == 0) {
      int k = 0, n = 0;
      if (std::sscanf(line.c_str(), "# shard %d/%d", &k, &n) != 2 || n < 1 || k < 1 || k > n)
        throw InputError(where + ": unreadable shard line '" + line + "'");
      layout.shard = RunShard{k - 1, n};
      shard_seen = true;
      continue;
    }
    layout.header += line + '\n';
    if (line.rfind("# episodes per scenario: ", 0) == 0) {
      layout.episodes_per_scenario = std::atoi(line.c_str() + 25);
    } else if (line.rfind("# policy ", 0) == 0) {
      const size_t colon = line.find(": ", 9);
      const size_t privilege = line.rfind(", privilege ");
      if (colon == std::string::npos || privilege == std::string::npos)
        throw InputError(where + ": unreadable policy line '" + line + "'");
      layout.policies.push_back(line.substr(9, colon - 9));
      layout.privileges.push_back(line.substr(privilege + 12));
    } else if (line.rfind("# suite ", 0) == 0) {
      const size_t colon = line.rfind(": ");
      const size_t version = line.rfind(" version ", colon);
      if (colon == std::string::npos || version == std::string::npos || version < 8)
        throw InputError(where + ": unreadable suite line '" + line + "'");
      layout.suites.push_back(line.substr(8, version - 8));
      layout.suite_sizes.push_back(std::stoul(line.substr(colon + 2)));
    }
  }
  if (!shard_seen)
    throw InputError(where + ": not a shard (no '# shard K/N' line: run it with --shard K/N)");
  if (layout.policies.empty() || layout.suites.empty() || layout.episodes_per_scenario < 1)
    throw InputError(where + ": not a dodgebench run header");
  return layout;
}

std::string Describe(const RunLayout& layout, const Key& k) {
  return "policy " + layout.policies[k.policy] + ", suite " + layout.suites[k.suite] +
         ", scenario " + std::to_string(k.scenario) + ", episode " + std::to_string(k.episode);
}

}  // namespace

std::vector<SummaryRow> MergeRuns(const std::string& out_dir,
                                  const std::vector<std::string>& shard_dirs) {
  if (shard_dirs.empty()) throw InputError("merge: no shard folders given");
  if (fs::exists(fs::path(out_dir) / "episodes.csv"))
    throw InputError(out_dir + "/episodes.csv exists: merge into a new folder");
  struct Shard {
    std::string dir;
    RunLayout layout;
    ResultsFile episodes, latency;
  };
  std::vector<Shard> shards;
  for (const std::string& dir : shard_dirs) {
    Shard s;
    s.dir = dir;
    for (const char* name : {"episodes.csv", "latency.csv"})
      if (!fs::exists(fs::path(dir) / name))
        throw InputError(dir + ": no " + name + " (not a run folder)");
    s.episodes = ReadResults((fs::path(dir) / "episodes.csv").string());
    s.latency = ReadResults((fs::path(dir) / "latency.csv").string());
    s.layout = ReadLayout(dir, s.episodes.header);
    shards.push_back(std::move(s));
  }
  const RunLayout& first = shards.front().layout;
  const int count = first.shard.count;
  std::vector<std::string> seen(static_cast<size_t>(count));
  for (const Shard& s : shards) {
    if (Identity(s.layout.header) != Identity(first.header)) {
      const auto a = Lines(Identity(first.header)), b = Lines(Identity(s.layout.header));
      size_t i = 0;
      while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
      throw InputError(s.dir + " is a shard of a different run than " + shards.front().dir + ": '" +
                       (i < b.size() ? b[i] : "") + "' against '" + (i < a.size() ? a[i] : "") +
                       "'");
    }
    if (s.layout.shard.count != count)
      throw InputError(s.dir + " is shard " + std::to_string(s.layout.shard.index + 1) + "/" +
                       std::to_string(s.layout.shard.count) + ", " + shards.front().dir +
                       " one of " + std::to_string(count));
    std::string& other = seen[static_cast<size_t>(s.layout.shard.index)];
    if (!other.empty())
      throw InputError("shard " + std::to_string(s.layout.shard.index + 1) + "/" +
                       std::to_string(count) + " given twice: " + other + " and " + s.dir);
    other = s.dir;
    if (s.episodes.header != CommentLines(s.episodes.header) + kEpisodeColumns + "\n")
      throw InputError(s.dir + "/episodes.csv: not the columns of this version's episodes.csv");
    if (s.latency.header != CommentLines(s.episodes.header) + kLatencyColumns + "\n")
      throw InputError(s.dir + "/latency.csv: its header is not that of the folder's episodes.csv");
  }
  for (int k = 0; k < count; ++k)
    if (seen[static_cast<size_t>(k)].empty())
      throw InputError("shard " + std::to_string(k + 1) + "/" + std::to_string(count) +
                       " is missing (run it with --shard " + std::to_string(k + 1) + "/" +
                       std::to_string(count) + ")");
  // Every episode of the run exactly once, each in its own shard.
  std::map<Key, std::string> rows, latency_rows;
  for (const Shard& s : shards) {
    for (const auto& [file, latency] :
         {std::pair{&s.episodes, false}, std::pair{&s.latency, true}}) {
      std::map<Key, std::string>& into = latency ? latency_rows : rows;
      const std::string name = s.dir + (latency ? "/latency.csv" : "/episodes.csv");
      for (const std::string& row : file->rows) {
        const std::optional<Key> k = first.KeyOf(SplitCsvLine(row), latency);
        if (!k || k->scenario >= first.suite_sizes[k->suite] || k->episode < 0 ||
            k->episode >= first.episodes_per_scenario)
          throw InputError(name + ": a row of no episode of this run: '" + row.substr(0, 80) + "'");
        if (first.JobIndex(*k) % static_cast<size_t>(count) !=
            static_cast<size_t>(s.layout.shard.index))
          throw InputError(name + ": " + Describe(first, *k) + " is not in shard " +
                           std::to_string(s.layout.shard.index + 1) + "/" + std::to_string(count));
        if (!into.emplace(*k, row).second)
          throw InputError(name + ": " + Describe(first, *k) + " appears twice");
      }
    }
  }
  size_t missing = 0;
  std::optional<Key> example;
  for (size_t p = 0; p < first.policies.size(); ++p)
    for (size_t si = 0; si < first.suites.size(); ++si)
      for (size_t i = 0; i < first.suite_sizes[si]; ++i)
        for (int e = 0; e < first.episodes_per_scenario; ++e) {
          const Key k{p, si, i, e};
          if (rows.count(k) && latency_rows.count(k)) continue;
          ++missing;
          if (!example) example = k;
        }
  if (missing) {
    const size_t k = first.JobIndex(*example) % static_cast<size_t>(count);
    throw InputError(std::to_string(missing) + " episode(s) missing, the first " +
                     Describe(first, *example) + " of shard " + std::to_string(k + 1) + "/" +
                     std::to_string(count) + " (" + seen[k] +
                     "): finish that shard with --resume, then merge again");
  }
  fs::create_directories(out_dir);
  for (const Shard& s : shards)
    for (const char* sub : {"recordings", "scenarios"})
      if (fs::exists(fs::path(s.dir) / sub))
        fs::copy(fs::path(s.dir) / sub, fs::path(out_dir) / sub,
                 fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  Rewrite((fs::path(out_dir) / "episodes.csv").string(), first.header + kEpisodeColumns + "\n",
          rows);
  Rewrite((fs::path(out_dir) / "latency.csv").string(), first.header + kLatencyColumns + "\n",
          latency_rows);
  return WriteSummary(out_dir, first, rows, latency_rows);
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
