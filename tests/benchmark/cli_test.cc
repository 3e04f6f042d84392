// Smoke tests of the `dodgebench` executable as a user runs it: exit codes, messages, files.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../evaluation/test_files.h"
#include "dodge/evaluation/csv.h"
#include "dodge/evaluation/trajectory_files.h"

namespace dodge {
namespace {

using ::testing::HasSubstr;

struct Result {
  int exit_code;
  std::string output;  // stdout and stderr
};

Result Dodgebench(const std::string& args) {
  const std::string command = std::string(DODGEBENCH_BIN) + " " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return {-1, "popen failed"};
  std::string output;
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) output.append(buffer.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

const std::string kExamples = std::string(DODGE_SOURCE_DIR) + "/assets/examples";

TEST(Cli, SimulateExampleWritesTheTrajectoryAndASummary) {
  testing::TempDir dir;
  const std::string out = dir.File("traj.csv");
  const Result r =
      Dodgebench("simulate --vehicle dodgedrone --initial " + kExamples +
                 "/hover_start.yaml --commands " + kExamples + "/pitch_forward.csv --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("simulated 150 steps"));
  EXPECT_THAT(r.output, HasSubstr("wrote     " + out + " (151 rows)"));
  const NumericTable t = ReadNumericCsv(out, TrajectoryHeader());
  EXPECT_EQ(t.rows.size(), 151u);
  EXPECT_EQ(t.rows.back()[0], 3.0);
  EXPECT_GT(t.rows.back()[1], 2.0);  // it flew forward
}

TEST(Cli, SimulateBadInputNamesFileAndLineAndWritesNothing) {
  testing::TempDir dir;
  const std::string out = dir.File("traj.csv");
  std::ofstream(out) << "previous result\n";
  const std::string nan = dir.Write("nan.csv", "thrust,wx,wy,wz\n9.8,0,0,0\n9.8,nan,0,0\n");
  const std::string cols = dir.Write("cols.csv", "thrust,wx,wy,wz\n9.8,0,0\n");
  const std::string header = dir.Write("header.csv", "thrust,roll,pitch,yaw\n9.8,0,0,0\n");
  const std::string text = dir.Write("text.csv", "thrust,wx,wy,wz\n9.8,0,zero,0\n");
  const std::string bad_init = dir.Write("init.yaml", "position: [0, 0]\n");
  const std::string ok_cmds = dir.Write("ok.csv", "thrust,wx,wy,wz\n9.8,0,0,0\n");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--commands " + nan, nan + ":3: column 'wx' (2): expected a finite number, found 'nan'"},
      {"--commands " + cols, cols + ":2: expected 4 columns, found 3"},
      {"--commands " + header, header + ": expected header 'thrust,wx,wy,wz' or"},
      {"--commands " + text, text + ":2: column 'wy' (3): expected a number, found 'zero'"},
      {"--commands " + dir.File("missing.csv"), "missing.csv: cannot open file"},
      {"--commands " + ok_cmds + " --initial " + bad_init,
       bad_init + ":1: field 'position': expected a list of 3 numbers"},
      {"--commands " + ok_cmds + " --vehicle nosuch", "vehicle 'nosuch': neither a preset"},
      {"--commands " + ok_cmds + " --dt 0", "--dt: expected a positive step"},
      {"--commands " + ok_cmds + " --delay-steps -1", "--delay-steps: expected 0 or more"},
  };
  for (const auto& [args, message] : cases) {
    const Result r = Dodgebench("simulate " + args + " --out " + out);
    EXPECT_NE(r.exit_code, 0) << args;
    EXPECT_THAT(r.output, HasSubstr(message)) << args;
    std::ifstream in(out);
    std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(content, "previous result\n") << args;
    EXPECT_FALSE(std::filesystem::exists(out + ".partial"));
  }
  const Result no_out_dir =
      Dodgebench("simulate --commands " + ok_cmds + " --out " + dir.File("no/such/dir.csv"));
  EXPECT_NE(no_out_dir.exit_code, 0);
  EXPECT_THAT(no_out_dir.output, HasSubstr("cannot write"));
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(Cli, SimulateThroughAScenarioWritesTheVerdict) {
  testing::TempDir dir;
  const std::string base = "simulate --scenario " + kExamples + "/gate_and_ball.yaml --initial " +
                           kExamples + "/hover_start.yaml --commands " + kExamples +
                           "/pitch_forward.csv --out " + dir.File("t.csv");
  const Result swept = Dodgebench(base + " --summary " + dir.File("swept.json"));
  ASSERT_EQ(swept.exit_code, 0) << swept.output;
  EXPECT_THAT(swept.output, HasSubstr("contact   with 'ball' at t = 2.47"));
  const std::string json = ReadFile(dir.File("swept.json"));
  EXPECT_THAT(json, HasSubstr("\"collision_mode\": \"swept\""));
  EXPECT_THAT(json, HasSubstr("\"collided\": true"));
  EXPECT_THAT(json, HasSubstr("\"first_contact_obstacle\": \"ball\""));
  EXPECT_THAT(json, HasSubstr("\"first_contact_time_s\": 2.47"));
  EXPECT_THAT(json, HasSubstr("\"min_clearance_m\": "));
  // The flight stops at the contact: 124 steps of the 150.
  EXPECT_EQ(ReadNumericCsv(dir.File("t.csv"), TrajectoryHeader()).rows.size(), 125u);

  // DodgeDrone's point check sees the ball only at a control step, later.
  const Result point = Dodgebench(base + " --collision point --summary " + dir.File("point.json"));
  ASSERT_EQ(point.exit_code, 0) << point.output;
  EXPECT_THAT(ReadFile(dir.File("point.json")), HasSubstr("\"first_contact_time_s\": 2.5"));

  const Result on = Dodgebench(base + " --continue-after-contact");
  ASSERT_EQ(on.exit_code, 0) << on.output;
  EXPECT_THAT(on.output, HasSubstr("simulated 150 steps"));
}

TEST(Cli, SimulateScenarioErrors) {
  testing::TempDir dir;
  const std::string cmds = dir.Write("c.csv", "thrust,wx,wy,wz\n9.8,0,0,0\n");
  const std::string bad = dir.Write("bad.yaml", "format: dodgebench-scenario/1\nname: x\n");
  const Result r = Dodgebench("simulate --commands " + cmds + " --out " + dir.File("t.csv") +
                              " --scenario " + bad);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.output, HasSubstr(bad + ":1: field 'bounds': required field is missing"));
  EXPECT_FALSE(std::filesystem::exists(dir.File("t.csv")));
  const Result no_scenario = Dodgebench("simulate --commands " + cmds + " --out " +
                                        dir.File("t.csv") + " --summary x.json");
  EXPECT_THAT(no_scenario.output, HasSubstr("--summary and --collision need --scenario"));
  const Result mode =
      Dodgebench("simulate --commands " + cmds + " --out " + dir.File("t.csv") + " --scenario " +
                 kExamples + "/gate_and_ball.yaml --collision exact");
  EXPECT_THAT(mode.output, HasSubstr("collision mode: expected 'point', 'body' or 'swept'"));
}

TEST(Cli, CompareModesPrintsTheTableAndSweptMissesNothing) {
  const Result r = Dodgebench("compare-modes --passes 40 --seed 3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::istringstream lines(r.output);
  std::string line;
  int rows = 0;
  while (std::getline(lines, line)) {
    if (line.rfind("| ", 0) != 0 || line.find("speed") != std::string::npos) continue;
    std::vector<std::string> cells;
    std::stringstream cell_stream(line);
    std::string cell;
    while (std::getline(cell_stream, cell, '|')) cells.push_back(cell);
    ASSERT_EQ(cells.size(), 8u) << line;  // leading empty cell
    ++rows;
    if (std::stoi(cells[3]) > 0) {
      EXPECT_EQ(cells[6], " 100.0 % ") << line;
    }
    EXPECT_EQ(cells[7], " 0 ") << line;
  }
  EXPECT_EQ(rows, 16);
}

TEST(Cli, SimulateRequiresItsArguments) {
  const Result r = Dodgebench("simulate --out x.csv");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.output, HasSubstr("--commands is required"));
}

TEST(Cli, VersionCheckPassesForEveryLibrary) {
  const Result r = Dodgebench("version --check");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* lib : {"bullet", "fcl", "assimp", "ceres", "yaml-cpp"}) {
    EXPECT_THAT(r.output, HasSubstr(std::string("check ") + lib)) << r.output;
  }
  EXPECT_THAT(r.output, ::testing::Not(HasSubstr("FAILED")));
  EXPECT_THAT(r.output, HasSubstr("libtorch  1.13"));
  EXPECT_THAT(r.output, HasSubstr("vehicle presets: dodgedrone kingfisher"));
}

}  // namespace
}  // namespace dodge
