// What `dodgebench run` does to its --out folder when things go wrong: a bad input writes
// nothing, two runs cannot write one folder, a folder that cannot be written is named.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "../evaluation/test_files.h"
#include "cli.h"

namespace dodge {
namespace {

namespace fs = std::filesystem;
using cli_test::Dodgebench;
using cli_test::ReadFile;
using cli_test::Result;
using ::testing::HasSubstr;

const std::string kExample = std::string(DODGE_SOURCE_DIR) + "/assets/examples/gate_and_ball.yaml";

TEST(RunFolder, ABadScenarioWritesNothingAndTheCorrectedRunIsNotRefused) {
  testing::TempDir dir;
  std::string text = ReadFile(kExample);
  const size_t at = text.find("time_limit_s:");
  ASSERT_NE(at, std::string::npos);
  const std::string bad = dir.Write(
      "bad.yaml", text.substr(0, at) + "time_limit_s: -3" + text.substr(text.find('\n', at)));
  const std::string args =
      "run --policy builtin:straight --quiet --scenarios " + kExample + " --out " + dir.File("out");
  const Result r = Dodgebench(args + " --scenarios " + bad);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.output, HasSubstr("bad.yaml:"));
  EXPECT_THAT(r.output, HasSubstr("time_limit_s"));
  EXPECT_FALSE(fs::exists(dir.File("out"))) << "a failed run left its folder";
  const Result fixed = Dodgebench(args);
  EXPECT_EQ(fixed.exit_code, 0) << fixed.output;
}

TEST(RunFolder, ASecondRunIntoTheSameFolderIsRefusedWhileTheFirstWrites) {
  testing::TempDir dir;
  // builtin:lookahead decides in about a millisecond: the first run lasts seconds.
  const std::string args =
      "run --policy builtin:lookahead --suite dodgedrone-easy --threads 1 --quiet --out " +
      dir.File("out");
  const pid_t first = fork();
  if (first == 0) {
    execl("/bin/sh", "sh", "-c",
          (std::string(DODGEBENCH_BIN) + " " + args + " >/dev/null 2>&1").c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto begin = std::chrono::steady_clock::now();
  while (!fs::exists(dir.File("out/.dodgebench.lock")) &&
         std::chrono::steady_clock::now() - begin < std::chrono::seconds(30))
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const Result second = Dodgebench(args + " --resume");
  kill(-first, SIGKILL);
  kill(first, SIGKILL);
  system(("pkill -KILL -f '" + dir.File("out") + "'").c_str());
  EXPECT_EQ(second.exit_code, 1);
  EXPECT_THAT(second.output, HasSubstr("another dodgebench run is writing this folder"));
}

TEST(RunFolder, AFolderThatCannotBeWrittenIsNamed) {
  testing::TempDir dir;
  fs::create_directories(dir.File("file"));
  // A file where the run folder's parent should be: no user can write below it.
  cli_test::Shell("touch " + dir.File("file/plain"));
  const Result r = Dodgebench("run --policy builtin:straight --quiet --scenarios " + kExample +
                              " --out " + dir.File("file/plain/out"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr(dir.File("file/plain")));
  EXPECT_THAT(r.output, HasSubstr("writing the run folder"));
  EXPECT_THAT(r.output, ::testing::Not(HasSubstr("unexpected error")));
}

}  // namespace
}  // namespace dodge
