// A run split over processes gives the files of the run in one process: shards joined by
// `dodgebench merge`, and ranks under mpirun (tests skipped, saying why, in a build without MPI).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "../evaluation/test_files.h"
#include "cli.h"
#include "dodge/evaluation/csv.h"

namespace dodge {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

using cli_test::Dodgebench;
using cli_test::ReadFile;
using cli_test::Result;
using cli_test::Shell;

// mpirun as root (CI runs as root), more ranks than cores allowed.
std::string Mpirun(int ranks) {
  return std::string(DODGE_MPIEXEC) + " --allow-run-as-root --oversubscribe -n " +
         std::to_string(ranks) + " " + DODGEBENCH_BIN + " ";
}

#define SKIP_WITHOUT_MPI()                                                                     \
  if (std::string(DODGE_MPIEXEC).empty())                                                      \
  GTEST_SKIP() << "built without MPI (CMake found no MPI; setup.sh installs libopenmpi-dev): " \
                  "the tests of runs over mpirun are skipped"

// A file without its circumstance lines (machine, processes), which may differ between runs.
std::string Deterministic(const std::string& file) {
  std::istringstream in(ReadFile(file));
  std::string out;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("# machine:", 0) != 0 && line.rfind("# processes:", 0) != 0) out += line + '\n';
  return out;
}

// latency.csv without its measured columns (the keys and the call count stay).
std::string LatencyKeys(const std::string& file) {
  std::istringstream in(ReadFile(file));
  std::string out;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind('#', 0) == 0) continue;
    const auto cells = SplitCsvLine(line);
    for (size_t i = 0; i < 5 && i < cells.size(); ++i) out += cells[i] + ',';
    out += '\n';
  }
  return out;
}

std::string Suite(const testing::TempDir& dir, int count) {
  return dir.Write("tiny.yaml",
                   "format: dodgebench-suite/1\nname: tiny\nversion: 1\nsplit: any\n"
                   "scenarios:\n  - generate: {level: easy, first_seed: 3, count: " +
                       std::to_string(count) + "}\n  - generate: {level: medium, first_seed: 1, " +
                       "count: 2}\n");
}

void ExpectSameRun(const std::string& a, const std::string& b) {
  EXPECT_EQ(Deterministic(a + "/episodes.csv"), Deterministic(b + "/episodes.csv"));
  EXPECT_EQ(Deterministic(a + "/summary.csv"), Deterministic(b + "/summary.csv"));
  EXPECT_EQ(LatencyKeys(a + "/latency.csv"), LatencyKeys(b + "/latency.csv"));
}

TEST(ScaleOut, ShardsMergeIntoTheOneProcessFiles) {
  testing::TempDir dir;
  const std::string args = "run --policy builtin:straight --policy builtin:reactive --suite " +
                           Suite(dir, 5) +
                           " --episodes-per-scenario 2 --threads 1 --quiet --record";
  ASSERT_EQ(Dodgebench(args + " --out " + dir.File("one")).exit_code, 0);
  std::string shards;
  for (int k = 1; k <= 3; ++k) {
    const std::string out = dir.File("shard" + std::to_string(k));
    const Result r = Dodgebench(args + " --shard " + std::to_string(k) + "/3 --out " + out);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_THAT(ReadFile(out + "/episodes.csv"), HasSubstr("# shard " + std::to_string(k) + "/3"));
    shards += " " + out;
  }
  // Given in any order.
  const Result merged = Dodgebench("merge " + dir.File("merged") + " " + dir.File("shard3") + " " +
                                   dir.File("shard1") + " " + dir.File("shard2"));
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  EXPECT_THAT(merged.output, HasSubstr("from 3 shards"));
  // Byte for byte, the header included: shards of one machine have the same machine line.
  EXPECT_EQ(ReadFile(dir.File("one/episodes.csv")), ReadFile(dir.File("merged/episodes.csv")));
  EXPECT_EQ(ReadFile(dir.File("one/summary.csv")), ReadFile(dir.File("merged/summary.csv")));
  EXPECT_EQ(LatencyKeys(dir.File("one/latency.csv")), LatencyKeys(dir.File("merged/latency.csv")));
  size_t recordings = 0;
  for (const auto& f : fs::recursive_directory_iterator(dir.File("one/recordings"))) {
    if (!f.is_regular_file()) continue;
    ++recordings;
    const fs::path rel = fs::relative(f.path(), dir.File("one"));
    EXPECT_EQ(ReadFile(f.path().string()), ReadFile(dir.File("merged/" + rel.string()))) << rel;
  }
  EXPECT_EQ(recordings, 2u * 7u * 2u);
  EXPECT_TRUE(fs::exists(dir.File("merged/scenarios/tiny/6.yaml")));
}

TEST(ScaleOut, MergeRefusesWhatDoesNotMakeOneRun) {
  testing::TempDir dir;
  const std::string args =
      "run --policy builtin:straight --suite " + Suite(dir, 3) + " --threads 1 --quiet";
  for (int k = 1; k <= 2; ++k)
    ASSERT_EQ(Dodgebench(args + " --shard " + std::to_string(k) + "/2 --out " +
                         dir.File("s" + std::to_string(k)))
                  .exit_code,
              0);
  ASSERT_EQ(Dodgebench(args + " --seed 9 --shard 2/2 --out " + dir.File("seed9")).exit_code, 0);
  ASSERT_EQ(Dodgebench(args + " --out " + dir.File("whole")).exit_code, 0);
  auto merge = [&](const std::string& out, const std::string& shards) {
    return Dodgebench("merge " + dir.File(out) + " " + shards);
  };
  const Result missing = merge("m1", dir.File("s1"));
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_THAT(missing.output, HasSubstr("shard 2/2 is missing (run it with --shard 2/2)"));
  const Result twice = merge("m2", dir.File("s1") + " " + dir.File("s1"));
  EXPECT_EQ(twice.exit_code, 1);
  EXPECT_THAT(twice.output, HasSubstr("shard 1/2 given twice"));
  const Result other = merge("m3", dir.File("s1") + " " + dir.File("seed9"));
  EXPECT_EQ(other.exit_code, 1);
  EXPECT_THAT(other.output, HasSubstr("is a shard of a different run"));
  EXPECT_THAT(other.output, HasSubstr("seed: 9"));
  const Result not_shard = merge("m4", dir.File("whole"));
  EXPECT_EQ(not_shard.exit_code, 1);
  EXPECT_THAT(not_shard.output, HasSubstr("not a shard"));
  // A shard cut short (its last two rows gone) is named, with what to do.
  const std::string s2 = ReadFile(dir.File("s2/episodes.csv"));
  fs::create_directories(dir.File("cut"));
  fs::copy(dir.File("s2/latency.csv"), dir.File("cut/latency.csv"));
  std::ofstream(dir.File("cut/episodes.csv")) << s2.substr(0, s2.rfind('\n', s2.size() - 2) + 1);
  const Result cut = merge("m5", dir.File("s1") + " " + dir.File("cut"));
  EXPECT_EQ(cut.exit_code, 1);
  EXPECT_THAT(cut.output, HasSubstr("1 episode(s) missing"));
  EXPECT_THAT(cut.output, HasSubstr("finish that shard with --resume"));
  // A row of shard 1 inside shard 2's file, and a row twice.
  const std::string s1 = ReadFile(dir.File("s1/episodes.csv"));
  const std::string first_row = s1.substr(s1.rfind('\n', s1.size() - 2) + 1);
  fs::create_directories(dir.File("stray"));
  fs::copy(dir.File("s2/latency.csv"), dir.File("stray/latency.csv"));
  std::ofstream(dir.File("stray/episodes.csv")) << s2 << first_row;
  const Result stray = merge("m6", dir.File("s1") + " " + dir.File("stray"));
  EXPECT_EQ(stray.exit_code, 1);
  EXPECT_THAT(stray.output, HasSubstr("is not in shard 2/2"));
  const std::string s2_last = s2.substr(s2.rfind('\n', s2.size() - 2) + 1);
  std::ofstream(dir.File("stray/episodes.csv"), std::ios::trunc) << s2 << s2_last;
  const Result repeated = merge("m7", dir.File("s1") + " " + dir.File("stray"));
  EXPECT_EQ(repeated.exit_code, 1);
  EXPECT_THAT(repeated.output, HasSubstr("appears twice"));
  // Nothing was written by the refused merges; a good one is not written over.
  for (const char* m : {"m1", "m2", "m3", "m4", "m5", "m6", "m7"})
    EXPECT_FALSE(fs::exists(dir.File(std::string(m) + "/episodes.csv"))) << m;
  ASSERT_EQ(merge("good", dir.File("s1") + " " + dir.File("s2")).exit_code, 0);
  EXPECT_EQ(ReadFile(dir.File("whole/episodes.csv")), ReadFile(dir.File("good/episodes.csv")));
  const Result exists = merge("good", dir.File("s1") + " " + dir.File("s2"));
  EXPECT_EQ(exists.exit_code, 1);
  EXPECT_THAT(exists.output, HasSubstr("exists: merge into a new folder"));
  const Result bad = Dodgebench(args + " --shard 3/2 --out " + dir.File("bad"));
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_THAT(bad.output, HasSubstr("--shard: expected K/N with 1 <= K <= N"));
}

TEST(ScaleOut, MpiRanksWriteTheOneProcessFiles) {
  SKIP_WITHOUT_MPI();
  testing::TempDir dir;
  const std::string args = "run --policy builtin:straight --policy builtin:reactive --suite " +
                           Suite(dir, 5) + " --episodes-per-scenario 2 --threads 1 --record";
  ASSERT_EQ(Dodgebench(args + " --quiet --out " + dir.File("one")).exit_code, 0);
  const Result three = Shell(Mpirun(3) + args + " --out " + dir.File("three"));
  ASSERT_EQ(three.exit_code, 0) << three.output;
  // One table and one progress line counting every rank's episodes.
  EXPECT_THAT(three.output, HasSubstr("[run] 28/28 episodes"));
  EXPECT_EQ(three.output.find("success [95% CI]"), three.output.rfind("success [95% CI]"));
  EXPECT_THAT(three.output, HasSubstr("rank 0 received and wrote"));
  EXPECT_THAT(ReadFile(dir.File("three/episodes.csv")),
              HasSubstr("# processes: 3 MPI rank(s) x 1 thread(s)"));
  ExpectSameRun(dir.File("one"), dir.File("three"));
  for (const auto& f : fs::recursive_directory_iterator(dir.File("one/recordings"))) {
    if (!f.is_regular_file()) continue;
    const fs::path rel = fs::relative(f.path(), dir.File("one"));
    EXPECT_EQ(ReadFile(f.path().string()), ReadFile(dir.File("three/" + rel.string()))) << rel;
  }
  // Resumed on 2 ranks, a finished run stays as it is.
  const Result again = Shell(Mpirun(2) + args + " --quiet --resume --out " + dir.File("three"));
  ASSERT_EQ(again.exit_code, 0) << again.output;
  ExpectSameRun(dir.File("one"), dir.File("three"));
  // Commands that do not share their work refuse more than one rank.
  const Result simulate = Shell(Mpirun(2) + "version");
  EXPECT_NE(simulate.exit_code, 0);
  EXPECT_THAT(simulate.output, HasSubstr("'version' runs in one process"));
}

TEST(ScaleOut, TrainingOverRanksIsDeterministicAndOneRankIsOneProcess) {
  SKIP_WITHOUT_MPI();
  testing::TempDir dir;
  const std::string config = dir.Write(
      "teacher.yaml",
      "format: dodgebench-train/1\nkind: teacher\nenvironment:\n  num_envs: 4\n  threads: 1\n"
      "  seed: 5\n  observation: teacher-v1\n  scenarios_per_level: 2\n"
      "  curriculum: [{levels: [{level: easy}]}]\n"
      "ppo: {total_steps: 512, n_steps: 32, epochs: 2, minibatch: 64, hidden: [16, 16]}\n"
      "validation: {level: easy, episodes: 2, every: 2}\n");
  auto train = [&](const std::string& launcher, const std::string& name) {
    const Result r = Shell(launcher + "train teacher --config " + config + " --out " +
                           dir.File(name + ".pt") + " --curve " + dir.File(name + ".csv"));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return r.output;
  };
  // The networks compared by what they fly: the same rows, the same network.
  auto flown = [&](const std::string& name) {
    const Result r =
        Dodgebench("run --policy " + dir.File(name + ".pt") +
                   " --suite dodgedrone-easy --threads 1 --quiet --out " + dir.File("run-" + name));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    std::string rows;
    std::istringstream in(ReadFile(dir.File("run-" + name + "/episodes.csv")));
    for (std::string line; std::getline(in, line);)
      if (line.rfind('#', 0) != 0) rows += line.substr(line.find(',')) + '\n';
    return rows;
  };
  train(std::string(DODGEBENCH_BIN) + " ", "plain");
  train(Mpirun(1), "one");
  const std::string log = train(Mpirun(2), "two");
  train(Mpirun(2), "two_again");
  EXPECT_THAT(log, HasSubstr("4 environments on each of 2 ranks"));
  EXPECT_THAT(log, HasSubstr("steps       512"));  // the ranks' steps counted together
  const std::string plain = flown("plain"), two = flown("two");
  EXPECT_EQ(plain, flown("one"));
  EXPECT_EQ(two, flown("two_again"));
  EXPECT_NE(plain, two);  // two ranks saw other episodes
  // The student (DAgger): the same, its episodes collected by every rank.
  const std::string student = dir.Write(
      "student.yaml",
      "format: dodgebench-train/1\nkind: student\nenvironment:\n  num_envs: 4\n  threads: 1\n"
      "  seed: 5\n  observation: student-v1\n  scenarios_per_level: 2\n"
      "  curriculum: [{levels: [{level: easy}]}]\n"
      "dagger: {iterations: 2, episodes_per_iteration: 4, chunk: 8, batch: 2, hidden: [16], "
      "lstm: 8}\nvalidation: {level: easy, episodes: 2, every: 1}\n");
  auto train_student = [&](const std::string& launcher, const std::string& name) {
    const Result r = Shell(launcher + "train student --config " + student +
                           " --teacher builtin:straight --out " + dir.File(name + ".pt"));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return r.output;
  };
  train_student(std::string(DODGEBENCH_BIN) + " ", "s_plain");
  train_student(Mpirun(1), "s_one");
  EXPECT_THAT(train_student(Mpirun(2), "s_two"), HasSubstr("4 environments on each of 2 ranks"));
  train_student(Mpirun(2), "s_two_again");
  const std::string s_plain = flown("s_plain"), s_two = flown("s_two");
  EXPECT_EQ(s_plain, flown("s_one"));
  EXPECT_EQ(s_two, flown("s_two_again"));
  EXPECT_NE(s_plain, s_two);
}

TEST(ScaleOut, ARankThatFailsIsNamedByRankZero) {
  SKIP_WITHOUT_MPI();
  testing::TempDir dir;
  // Rank 1 is given a suite file that does not exist; rank 0 a good one and waits for it.
  const std::string script = dir.Write(
      "rank.sh", "#!/bin/sh\nif [ \"$OMPI_COMM_WORLD_RANK\" = 1 ]; then suite=" +
                     dir.File("missing.yaml") + "; else suite=dodgedrone-easy; fi\nexec " +
                     DODGEBENCH_BIN + " run --policy builtin:straight --suite $suite --quiet " +
                     "--out " + dir.File("out") + "\n");
  const Result r =
      Shell(std::string(DODGE_MPIEXEC) + " --allow-run-as-root --oversubscribe -n 2 sh " + script);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.output, HasSubstr("dodgebench: error: rank 1 failed: (on "));
  EXPECT_THAT(r.output, HasSubstr("missing.yaml"));
}

// The rows of a results file (its complete lines after the header).
int Rows(const std::string& file) {
  std::istringstream in(fs::exists(file) ? ReadFile(file) : "");
  int rows = -1;  // the column line
  for (std::string line; std::getline(in, line) && !in.eof();)
    if (line.rfind('#', 0) != 0) ++rows;
  return std::max(rows, 0);
}

// The pid of the dodgebench process of MPI rank `rank` writing to `out`.
int RankPid(int rank, const std::string& out) {
  for (const auto& p : fs::directory_iterator("/proc")) {
    const std::string cmdline = ReadFile((p.path() / "cmdline").string());
    if (cmdline.find(out) == std::string::npos || cmdline.rfind(DODGEBENCH_BIN, 0) != 0) continue;
    const std::string environ = ReadFile((p.path() / "environ").string());
    if (environ.find(std::string("OMPI_COMM_WORLD_RANK=") + std::to_string(rank) + '\0') !=
        std::string::npos)
      return std::stoi(p.path().filename().string());
  }
  return 0;
}

TEST(ScaleOut, ARankKilledMidRunEndsTheJobAndResumeFinishesIt) {
  SKIP_WITHOUT_MPI();
  testing::TempDir dir;
  // builtin:lookahead decides in about a millisecond: long enough episodes to kill a rank in.
  const std::string args =
      "run --policy builtin:lookahead --suite " + Suite(dir, 10) + " --threads 1 --quiet --out ";
  ASSERT_EQ(Dodgebench(args + dir.File("one")).exit_code, 0);
  const std::string out = dir.File("killed");
  const std::string log = dir.File("mpirun.log");
  ASSERT_EQ(std::system(("(" + Mpirun(3) + args + out + " > " + log + " 2>&1; echo $? > " +
                         dir.File("rc") + ") &")
                            .c_str()),
            0);
  // Kill rank 1 once rank 0 has written some rows (and before the run ends).
  int pid = 0;
  const auto begin = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - begin < std::chrono::seconds(60)) {
    if (Rows(out + "/episodes.csv") >= 2 && (pid = RankPid(1, out))) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_GT(pid, 0) << ReadFile(log);
  kill(pid, SIGKILL);
  while (!fs::exists(dir.File("rc")) || ReadFile(dir.File("rc")).empty())
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_NE(std::stoi(ReadFile(dir.File("rc"))), 0);
  // mpirun names the rank and how it ended.
  EXPECT_THAT(ReadFile(log), HasSubstr("rank 1"));
  EXPECT_THAT(ReadFile(log), HasSubstr("signal 9"));
  EXPECT_LT(Rows(out + "/episodes.csv"), 12) << "the run ended before the kill";
  // Finished in one process (a change of the number of ranks): the one-process files.
  const Result resumed = Dodgebench(args + out + " --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  ExpectSameRun(dir.File("one"), out);
}

}  // namespace
}  // namespace dodge
