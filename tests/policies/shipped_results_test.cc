// The shipped policies' leaderboard rows are what this build computes: a few episodes of
// assets/policies/teacher.pt and student.pt, rerun now, give byte for byte the rows committed in
// results/leaderboard/swept/. A change of compiler, library or code that moves a trajectory (the
// fast path's arithmetic, the physics, the collision checks) fails here, and the leaderboard
// needs a rerun (results/leaderboard/make.sh).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "../evaluation/test_files.h"
#include "dodge/evaluation/run.h"
#include "dodge/evaluation/suite.h"
#include "dodge/physics/vehicle.h"
#include "dodge/policies/load.h"

namespace dodge {
namespace {

// The data rows of an episodes.csv (comment lines and the header skipped), keyed by suite and
// scenario index.
std::map<std::pair<std::string, std::string>, std::string> Rows(const std::string& file) {
  std::ifstream in(file);
  EXPECT_TRUE(in.good()) << file;
  std::map<std::pair<std::string, std::string>, std::string> rows;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::stringstream s(line);
    std::string policy, suite, index;
    std::getline(s, policy, ',');
    std::getline(s, suite, ',');
    std::getline(s, index, ',');
    rows[{suite, index}] = line;
  }
  return rows;
}

void ExpectLeaderboardRows(const std::string& policy, int first_scenarios) {
  const std::string root = DODGE_SOURCE_DIR;
  const VehicleParams vehicle = VehicleParams::Preset("dodgedrone");
  RunConfig config;
  for (const char* name : {"dodgedrone-medium", "dodgedrone-hard", "street-medium"}) {
    Suite suite = LoadSuiteByName(name);
    suite.entries.front().count = static_cast<size_t>(first_scenarios);
    suite.entries.resize(1);
    config.suites.push_back(suite);
  }
  config.threads = 2;
  config.progress = false;
  testing::TempDir dir;
  const std::string out = dir.File("run");
  config.out_dir = out;
  NamedPolicy p{policy, LoadPolicy(root + "/" + policy, vehicle), 1};
  p.action_delay_steps = p.policy->spec().action_delay_steps.value_or(1);
  RunBenchmark(config, {p}, vehicle);
  const auto now = Rows(out + "/episodes.csv");
  std::string folder = policy;
  for (char& c : folder)
    if (c == '/') c = '-';
  const auto committed = Rows(root + "/results/leaderboard/swept/" + folder + "/episodes.csv");
  ASSERT_EQ(now.size(), config.suites.size() * static_cast<size_t>(first_scenarios));
  int successes = 0;
  for (const auto& [key, row] : now) {
    const auto it = committed.find(key);
    ASSERT_NE(it, committed.end()) << key.first << " " << key.second;
    EXPECT_EQ(row, it->second) << policy << ": " << key.first << " scenario " << key.second
                               << " differs from the committed leaderboard row";
    successes += row.find(",swept,1,goal,") != std::string::npos;
  }
  EXPECT_GT(successes, 0);  // the rows compared include flights to the goal
}

TEST(ShippedResults, TeacherRowsAreWhatThisBuildComputes) {
  ExpectLeaderboardRows("assets/policies/teacher.pt", 3);
}

TEST(ShippedResults, StudentRowsAreWhatThisBuildComputes) {
  ExpectLeaderboardRows("assets/policies/student.pt", 3);
}

}  // namespace
}  // namespace dodge
