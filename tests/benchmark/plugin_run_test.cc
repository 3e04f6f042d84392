// `dodgebench run` with plug-ins that misbehave (tests/policies/plugins/misbehaving_plugin.c):
// each costs its own episodes, with the reason in their rows, and nothing else; such a run
// resumes; --in-process flies the same bits as the default out-of-process workers.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../evaluation/test_files.h"
#include "cli.h"
#include "dodge/evaluation/csv.h"

extern char** environ;

namespace dodge {
namespace {

using ::testing::HasSubstr;

using cli_test::Dodgebench;
using Output = cli_test::Result;
const auto& Slurp = cli_test::ReadFile;

std::string Plugin(const std::string& name) {
  return std::string("plugin:") + DODGE_PLUGIN_DIR + "/lib" + name + ".so";
}

// The rows of episodes.csv after its header, by policy label (in file order).
std::map<std::string, std::vector<std::string>> RowsByPolicy(const std::string& file) {
  std::map<std::string, std::vector<std::string>> rows;
  std::istringstream in(Slurp(file));
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    rows[SplitCsvLine(line)[0]].push_back(line);
  }
  return rows;
}

const std::string kScene = std::string(DODGE_SOURCE_DIR) + "/assets/examples/gate_and_ball.yaml";
const std::string kCommon =
    "run --scenarios " + kScene + " --episodes-per-scenario 2 --threads 2 --quiet ";

TEST(PluginRun, AMisbehavingPluginCostsOnlyItsOwnEpisodes) {
  testing::TempDir dir;
  const Output alone = Dodgebench(kCommon + "--policy builtin:straight --out " + dir.File("alone"));
  ASSERT_EQ(alone.exit_code, 0) << alone.output;
  // The way each misbehaves, and what its rows say (after "plugin FILE: " for a worker's end).
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"misbehaving_segv",
       "the worker process was killed by SIGSEGV (Segmentation fault) during act"},
      {"misbehaving_abort", "the worker process was killed by SIGABRT (Aborted) during act"},
      {"misbehaving_exit", "the worker process exited with code 3 during act"},
      {"misbehaving_sleep",
       "act did not return within 0.2 s (--policy-timeout); the worker process was killed"},
      {"misbehaving_sleep_first",
       "act did not return within 0.2 s (--policy-timeout); the worker process was killed"},
      {"misbehaving_nan", "the policy returned a non-finite command"},
  };
  std::string args = kCommon + "--policy-timeout 0.2 --policy builtin:straight";
  for (const auto& [name, why] : bad) args += " --policy " + Plugin(name);
  const Output mixed = Dodgebench(args + " --out " + dir.File("mixed"));
  ASSERT_EQ(mixed.exit_code, 0) << mixed.output;
  EXPECT_THAT(mixed.output, HasSubstr("success [95% CI]"));
  const std::string episodes = Slurp(dir.File("mixed/episodes.csv"));
  EXPECT_THAT(episodes, HasSubstr("out of process (0.2 s per call, 16 GiB address space)"));
  auto rows = RowsByPolicy(dir.File("mixed/episodes.csv"));
  // The built-in's rows are those of a run without the plug-ins.
  EXPECT_EQ(rows["builtin:straight"],
            RowsByPolicy(dir.File("alone/episodes.csv"))["builtin:straight"]);
  for (const auto& [name, why] : bad) {
    const std::string label = Plugin(name);
    ASSERT_EQ(rows[label].size(), 2u) << name;
    for (const std::string& row : rows[label]) {
      const std::vector<std::string> cells = SplitCsvLine(row);
      EXPECT_EQ(cells[10], "policy_error") << name;
      const std::string expected =
          name == "misbehaving_nan" ? why : "plugin " + label.substr(7) + ": " + why;
      EXPECT_EQ(cells.back(), expected) << name;
    }
  }
  EXPECT_THAT(Slurp(dir.File("mixed/summary.csv")), HasSubstr("misbehaving_segv.so"));

  // Resuming the finished run changes nothing; resuming it cut short (its last rows gone, the
  // last one half written) gives the same files as the uninterrupted run.
  const std::string summary = Slurp(dir.File("mixed/summary.csv"));
  const Output again = Dodgebench(args + " --out " + dir.File("mixed") + " --resume");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(Slurp(dir.File("mixed/episodes.csv")), episodes);
  const size_t keep = episodes.size() * 2 / 3;
  std::ofstream(dir.File("mixed/episodes.csv"), std::ios::trunc) << episodes.substr(0, keep);
  std::filesystem::remove(dir.File("mixed/summary.csv"));
  const Output resumed = Dodgebench(args + " --out " + dir.File("mixed") + " --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(Slurp(dir.File("mixed/episodes.csv")), episodes);
  EXPECT_EQ(Slurp(dir.File("mixed/summary.csv")), summary);

  // --in-process: well-behaved plug-ins (the example, and one with a recurrent state) fly the
  // same rows in the evaluator's process as in their workers.
  const std::string good =
      "--policy " + Plugin("example_policy") + " --policy " + Plugin("misbehaving_good");
  const Output out = Dodgebench(kCommon + good + " --out " + dir.File("out"));
  ASSERT_EQ(out.exit_code, 0) << out.output;
  const Output in = Dodgebench(kCommon + "--in-process " + good + " --out " + dir.File("in"));
  ASSERT_EQ(in.exit_code, 0) << in.output;
  EXPECT_THAT(Slurp(dir.File("in/episodes.csv")), HasSubstr(", in process, privilege state"));
  const auto out_rows = RowsByPolicy(dir.File("out/episodes.csv"));
  auto in_rows = RowsByPolicy(dir.File("in/episodes.csv"));
  for (const char* name : {"example_policy", "misbehaving_good"}) {
    ASSERT_EQ(in_rows[Plugin(name)].size(), 2u) << name;
    EXPECT_EQ(SplitCsvLine(in_rows[Plugin(name)][0])[10], "goal") << name;
    EXPECT_EQ(in_rows[Plugin(name)], out_rows.at(Plugin(name))) << name;
  }
}

TEST(PluginRun, APluginThatCannotLoadStopsTheRunBeforeAnyResultNamingItsFile) {
  testing::TempDir dir;
  const std::string file = std::string(DODGE_PLUGIN_DIR) + "/libmisbehaving_null_metadata.so";
  for (const std::string mode : {"", "--in-process "}) {
    const Output r =
        Dodgebench(kCommon + mode + "--policy builtin:straight --policy plugin:" + file +
                   " --out " + dir.File("out"));
    EXPECT_EQ(r.exit_code, 1) << mode;
    EXPECT_THAT(r.output, HasSubstr("plugin " + file +
                                    ": dodgebench_policy_metadata returned NULL (expected the "
                                    "metadata text)"))
        << mode;
    EXPECT_FALSE(std::filesystem::exists(dir.File("out/episodes.csv"))) << mode;
  }
  const Output slow = Dodgebench(kCommon + "--policy-timeout 0.2 --policy " +
                                 Plugin("misbehaving_sleep_create") + " --out " + dir.File("out"));
  EXPECT_EQ(slow.exit_code, 1);
  EXPECT_THAT(slow.output, HasSubstr("libmisbehaving_sleep_create.so: dodgebench_policy_create did "
                                     "not return within 0.2 s (--policy-timeout)"));
  const Output flag = Dodgebench(kCommon + "--policy-timeout -1 --policy " +
                                 Plugin("example_policy") + " --out " + dir.File("out"));
  EXPECT_EQ(flag.exit_code, 1);
  EXPECT_THAT(flag.output, HasSubstr("--policy-timeout: expected seconds in (0, 1e6], found -1"));
}

// The process ids whose parent is `parent` (from /proc).
std::vector<pid_t> Children(pid_t parent) {
  std::vector<pid_t> out;
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(entry.path() / "stat");
    std::string line;
    std::getline(stat, line);
    const size_t close = line.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(line.substr(close + 2));
    char state = 0;
    pid_t ppid = 0;
    rest >> state >> ppid;
    if (ppid == parent) out.push_back(std::stoi(name));
  }
  return out;
}

// 'Z' for a process that has ended and not been reaped, 0 when it is gone.
char State(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return 0;
  const size_t close = line.rfind(')');
  return close == std::string::npos || close + 2 >= line.size() ? 0 : line[close + 2];
}

// While a plug-in hangs in act: its worker ignores the terminal's Ctrl-C (SIGINT goes to the
// whole process group; the evaluator decides), and it exits as soon as its evaluator has gone
// (here killed), not at its time limit.
TEST(PluginRun, AWorkerIgnoresCtrlCAndEndsWhenItsEvaluatorDies) {
  testing::TempDir dir;
  const std::string out = dir.File("out");
  std::vector<std::string> args = {
      DODGEBENCH_BIN,     "run", "--scenarios", kScene,  "--policy", Plugin("misbehaving_sleep"),
      "--policy-timeout", "100", "--quiet",     "--out", out};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  pid_t evaluator = 0;
  ASSERT_EQ(posix_spawn(&evaluator, argv[0], &actions, &attr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  // Its worker, once it is there (it hangs from its fifth act call on).
  std::vector<pid_t> workers;
  for (int i = 0; i < 200 && workers.empty(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
    workers = Children(evaluator);
  }
  ASSERT_EQ(workers.size(), 1u);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_EQ(kill(workers[0], SIGINT), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(State(workers[0]), 'S');  // asleep in the plug-in's act, not ended
  ASSERT_EQ(kill(evaluator, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(waitpid(evaluator, &status, 0), evaluator);
  char state = 'S';
  for (int i = 0; i < 100 && state != 0 && state != 'Z'; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    state = State(workers[0]);
  }
  EXPECT_TRUE(state == 0 || state == 'Z') << "the worker is still running: " << state;
  EXPECT_EQ(RowsByPolicy(out + "/episodes.csv").size(), 0u);
}

}  // namespace
}  // namespace dodge
