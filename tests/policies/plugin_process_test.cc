// Plug-ins out of process (policies/src/plugin.cc, plugin_worker.cc): the same bits as in
// process, and a plug-in that crashes, exits, hangs or returns nonsense costs one episode, with
// the reason in its error; load failures name the plug-in's file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "../evaluation/spheres.h"
#include "dodge/evaluation/episode.h"
#include "dodge/evaluation/static_map.h"
#include "dodge/physics/errors.h"
#include "dodge/policies/load.h"

namespace dodge {
namespace {

using ::testing::HasSubstr;

const VehicleParams& Drone() {
  static const VehicleParams v = VehicleParams::Preset("dodgedrone");
  return v;
}

std::string Lib(const std::string& name) { return std::string(DODGE_PLUGIN_DIR) + "/" + name; }

PolicyLoadOptions InProcess() {
  PolicyLoadOptions o;
  o.in_process = true;
  return o;
}

PolicyLoadOptions Timeout(double seconds) {
  PolicyLoadOptions o;
  o.timeout_s = seconds;
  return o;
}

Scenario Course(double time_limit) {
  Scenario s =
      testing::Spheres({{{8, 0.3, 2}, 0.5}, {{20, -0.5, 2.2}, 0.6}}, {{{30, -4, 2}, {0, 1, 0}}});
  s.name = "course";
  s.start.position_min = Eigen::Vector3d(0, -0.5, 1);
  s.start.position_max = Eigen::Vector3d(0, 0.5, 1.5);
  s.time_limit = time_limit;
  return s;
}

// Every number of two episodes, bit for bit (the wall-clock latencies aside).
void ExpectSameEpisode(const EpisodeResult& a, const EpisodeResult& b, const std::string& what) {
  EXPECT_EQ(a.end, b.end) << what;
  EXPECT_EQ(a.error, b.error) << what;
  EXPECT_EQ(a.policy_calls, b.policy_calls) << what;
  EXPECT_EQ(a.duration, b.duration) << what;
  EXPECT_EQ(a.path_length, b.path_length) << what;
  EXPECT_EQ(a.min_clearance, b.min_clearance) << what;
  EXPECT_EQ(a.mean_jerk, b.mean_jerk) << what;
  ASSERT_EQ(a.steps.size(), b.steps.size()) << what;
  for (size_t i = 0; i < a.steps.size(); ++i) {
    const EpisodeStep& x = a.steps[i];
    const EpisodeStep& y = b.steps[i];
    ASSERT_EQ(std::memcmp(x.state.p_WB.data(), y.state.p_WB.data(), 3 * sizeof(double)), 0)
        << what << " step " << i;
    ASSERT_EQ(x.state.q_WB.coeffs(), y.state.q_WB.coeffs()) << what << " step " << i;
    ASSERT_EQ(x.state.v_WB, y.state.v_WB) << what << " step " << i;
    ASSERT_EQ(x.command.collective_thrust, y.command.collective_thrust) << what << " step " << i;
    ASSERT_EQ(x.command.w_cmd_B, y.command.w_cmd_B) << what << " step " << i;
  }
}

TEST(PluginProcess, RunsOutOfProcessByDefaultWithTheSameBitsAsInProcess) {
  const Scenario s = Course(6.0);
  const CollisionWorld world(WorldObjects(s), Drone());
  EpisodeConfig config;
  config.record = true;
  for (const std::string name : {"libexample_policy.so", "libmisbehaving_good.so"}) {
    const auto out = LoadPolicy("plugin:" + Lib(name), Drone());
    const auto in = LoadPolicy("plugin:" + Lib(name), Drone(), InProcess());
    EXPECT_THAT(out->spec().runtime, HasSubstr("out of process (10 s per call, 16 GiB"));
    EXPECT_EQ(in->spec().runtime, "in process");
    // Several episodes in a row: the recurrent state starts afresh in each (episode_begin),
    // in the worker as in process.
    for (uint64_t seed = 0; seed < 3; ++seed) {
      const EpisodeResult a = RunEpisode(s, world, Drone(), *in, config, seed);
      const EpisodeResult b = RunEpisode(s, world, Drone(), *out, config, seed);
      EXPECT_NE(a.end, EpisodeEnd::kPolicyError) << a.error;
      EXPECT_GT(a.policy_calls, 100);
      ExpectSameEpisode(a, b, name + " seed " + std::to_string(seed));
    }
  }
}

// Episodes flown at once each get a worker of their own; the rows do not depend on it.
TEST(PluginProcess, ConcurrentEpisodesGetWorkersOfTheirOwn) {
  const Scenario s = Course(3.0);
  const CollisionWorld world(WorldObjects(s), Drone());
  EpisodeConfig config;
  config.record = true;
  const auto policy = LoadPolicy("plugin:" + Lib("libmisbehaving_good.so"), Drone());
  std::vector<EpisodeResult> alone, together(4);
  for (uint64_t seed = 0; seed < 4; ++seed)
    alone.push_back(RunEpisode(s, world, Drone(), *policy, config, seed));
  std::vector<std::thread> threads;
  for (uint64_t seed = 0; seed < 4; ++seed)
    threads.emplace_back(
        [&, seed] { together[seed] = RunEpisode(s, world, Drone(), *policy, config, seed); });
  for (auto& t : threads) t.join();
  for (size_t i = 0; i < 4; ++i)
    ExpectSameEpisode(alone[i], together[i], "seed " + std::to_string(i));
}

// The static map's queries are answered over the channel, with the map's own answers.
TEST(PluginProcess, AMapPluginGetsTheSameAnswersOverTheChannel) {
  Scenario sc = testing::Spheres({{{5, 0, 1}, 0.5}, {{1, 3, 1}, 0.25}}, {{{2, 0, 1}, {0, 1, 0}}});
  sc.start.position_min = sc.start.position_max = Eigen::Vector3d(0, 0.2, 1);
  sc.time_limit = 0.5;
  const StaticMap map(sc, Drone());
  const CollisionWorld world(WorldObjects(sc), Drone());
  const auto out = LoadPolicy("plugin:" + Lib("libmap_policy.so"), Drone());
  const auto in = LoadPolicy("plugin:" + Lib("libmap_policy.so"), Drone(), InProcess());
  EpisodeConfig config;
  config.record = true;
  const EpisodeResult a = RunEpisode(sc, world, Drone(), *in, config, 0, &map);
  const EpisodeResult b = RunEpisode(sc, world, Drone(), *out, config, 0, &map);
  ASSERT_FALSE(a.steps.empty());
  ExpectSameEpisode(a, b, "map plug-in");
  // The commands are the map's answers: a nearest distance, 2 parts, the ray's distance to the
  // sphere ahead, 2 static parts (the command applied in step k was returned in call k - 1).
  const Command<double>& c = b.steps[1].command;
  EXPECT_GT(c.collective_thrust, 0.0);
  EXPECT_EQ(c.w_cmd_B.x(), 2.0);
  EXPECT_GT(c.w_cmd_B.y(), 3.0);
  EXPECT_EQ(c.w_cmd_B.z(), 2.0);
}

struct Misbehaviour {
  const char* name;
  const char* error;  // the whole error text after "plugin FILE: " (or all of it, `whole`)
  bool whole;
  int policy_calls;  // counted calls (a command the episode stepped with)
};

TEST(PluginProcess, AMisbehavingPluginCostsItsEpisodeWithTheReason) {
  const Scenario s = Course(2.0);
  const CollisionWorld world(WorldObjects(s), Drone());
  const std::vector<Misbehaviour> cases = {
      {"segv", "the worker process was killed by SIGSEGV (Segmentation fault) during act", false,
       4},
      {"abort", "the worker process was killed by SIGABRT (Aborted) during act", false, 4},
      {"exit", "the worker process exited with code 3 during act", false, 4},
      {"sleep", "act did not return within 0.2 s (--policy-timeout); the worker process was killed",
       false, 4},
      {"sleep_first",
       "act did not return within 0.2 s (--policy-timeout); the worker process was killed", false,
       0},
      {"nan", "the policy returned a non-finite command", true, 5},
      {"fail", "policy threw: plugin act returned 2: refusing from call 5 on", true, 4},
  };
  for (const Misbehaviour& c : cases) {
    const std::string file = Lib(std::string("libmisbehaving_") + c.name + ".so");
    // The short limit only where it is what is tested.
    const bool sleeps = std::string(c.name).rfind("sleep", 0) == 0;
    const auto policy =
        LoadPolicy("plugin:" + file, Drone(), sleeps ? Timeout(0.2) : PolicyLoadOptions{});
    const std::string expected = c.whole ? c.error : "plugin " + file + ": " + c.error;
    // Twice: the second episode gets a fresh worker and fails the same way.
    for (uint64_t seed = 0; seed < 2; ++seed) {
      const EpisodeResult r = RunEpisode(s, world, Drone(), *policy, EpisodeConfig{}, seed);
      EXPECT_EQ(r.end, EpisodeEnd::kPolicyError) << c.name;
      EXPECT_EQ(r.error, expected) << c.name;
      EXPECT_EQ(r.policy_calls, c.policy_calls) << c.name;
    }
  }
  // In process, a plug-in that fails by its return value or a NaN ends the same way.
  for (const char* name : {"nan", "fail"}) {
    const std::string file = Lib(std::string("libmisbehaving_") + name + ".so");
    const EpisodeResult in = RunEpisode(
        s, world, Drone(), *LoadPolicy("plugin:" + file, Drone(), InProcess()), EpisodeConfig{}, 0);
    const EpisodeResult out =
        RunEpisode(s, world, Drone(), *LoadPolicy("plugin:" + file, Drone()), EpisodeConfig{}, 0);
    EXPECT_EQ(in.error, out.error) << name;
    EXPECT_EQ(in.policy_calls, out.policy_calls) << name;
  }
}

std::string LoadError(const std::string& file, const PolicyLoadOptions& options) {
  try {
    LoadPolicy("plugin:" + file, Drone(), options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(PluginProcess, LoadFailuresNameThePluginFile) {
  const std::string null_metadata = Lib("libmisbehaving_null_metadata.so");
  for (const PolicyLoadOptions& o : {PolicyLoadOptions{}, InProcess()}) {
    EXPECT_EQ(LoadError(null_metadata, o),
              "plugin " + null_metadata +
                  ": dodgebench_policy_metadata returned NULL (expected the metadata text)");
    EXPECT_THAT(LoadError(Lib("libexample_policy_v99.so"), o),
                HasSubstr(": built for ABI version 99; this benchmark offers version 1"));
    EXPECT_THAT(LoadError("/nonexistent/libx.so", o),
                HasSubstr("plugin /nonexistent/libx.so: cannot load: "));
  }
  const std::string slow = Lib("libmisbehaving_sleep_create.so");
  EXPECT_EQ(LoadError(slow, Timeout(0.2)),
            "plugin " + slow +
                ": dodgebench_policy_create did not return within 0.2 s (--policy-timeout); the "
                "worker process was killed");
  EXPECT_THAT(LoadError(Lib("libexample_policy.so"), Timeout(0)),
              HasSubstr("--policy-timeout: expected seconds in (0, 1e6], found 0"));
  PolicyLoadOptions memory;
  memory.memory_limit_gib = -1;
  EXPECT_THAT(LoadError(Lib("libexample_policy.so"), memory), HasSubstr("--policy-memory: "));
  // A worker it cannot find, or one that cannot start under its memory limit, is named too.
  setenv("DODGEBENCH_PLUGIN_WORKER", "/nonexistent/worker", 1);
  const std::string missing = LoadError(Lib("libexample_policy.so"), PolicyLoadOptions{});
  unsetenv("DODGEBENCH_PLUGIN_WORKER");
  EXPECT_THAT(missing, HasSubstr("DODGEBENCH_PLUGIN_WORKER=/nonexistent/worker: not an "
                                 "executable file"));
}

// The worker's address space is limited: a plug-in that cannot allocate 512 MiB under a 64 MiB
// limit fails its act (it returns 3 then), and allocates it without a limit.
TEST(PluginProcess, TheAddressSpaceLimitHoldsInTheWorker) {
  const Scenario s = Course(0.5);
  const CollisionWorld world(WorldObjects(s), Drone());
  const std::string plugin = "plugin:" + Lib("libmisbehaving_alloc.so");
  PolicyLoadOptions small;
  small.memory_limit_gib = 0.0625;
  const auto limited = LoadPolicy(plugin, Drone(), small);
  EXPECT_THAT(limited->spec().runtime, HasSubstr("0.0625 GiB address space"));
  const EpisodeResult r = RunEpisode(s, world, Drone(), *limited, EpisodeConfig{}, 0);
  EXPECT_EQ(r.end, EpisodeEnd::kPolicyError);
  EXPECT_THAT(r.error, HasSubstr("plugin act returned 3"));
  PolicyLoadOptions none;
  none.memory_limit_gib = 0;
  const auto unlimited = LoadPolicy(plugin, Drone(), none);
  EXPECT_THAT(unlimited->spec().runtime, HasSubstr("no address-space limit"));
  EXPECT_NE(RunEpisode(s, world, Drone(), *unlimited, EpisodeConfig{}, 0).end,
            EpisodeEnd::kPolicyError);
}

}  // namespace
}  // namespace dodge
