// `dodgebench report`'s data: obstacle poses in a replay against the closed-form motion, outlines
// against the shape, and what a damaged results folder produces.
#include "dodge/evaluation/report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "dodge/evaluation/csv.h"
#include "dodge/evaluation/run.h"
#include "dodge/physics/errors.h"
#include "test_files.h"

namespace dodge {
namespace {

namespace fs = std::filesystem;
using ::testing::Contains;
using ::testing::HasSubstr;

const char* kScenario = R"(format: dodgebench-scenario/1
name: wave-scene
environment: none
bounds: {min: [-5, -10, 0], max: [65, 10, 10]}
start: {position: [0, 0, 1]}
goal: {x: 60}
time_limit_s: 30
obstacles:
  - id: post
    shape: {type: box, size: [1, 2, 3]}
    pose: {position: [10, 1, 1.5]}
    motion: {type: static}
  - id: wave
    shape: {type: sphere, radius: 0.4}
    pose: {position: [20, 0, 2]}
    motion: {type: periodic, path: sine, amplitude: [0, 3, 0], frequency_hz: 0.5}
)";

const char* kEpisodeColumns =
    "policy,suite,scenario_index,scenario,level,environment,episode,seed,collision_mode,success,"
    "end_reason,time_to_finish_s,min_clearance_m,contact_time_s,contact_object,contact_x_m,"
    "contact_y_m,contact_z_m";

void WriteFile(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

std::string ReadFile(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The numbers of the JSON array that follows `key` after the first occurrence of `anchor`.
std::vector<double> ArrayAfter(const std::string& text, const std::string& anchor,
                               const std::string& key) {
  const size_t a = text.find(anchor);
  EXPECT_NE(a, std::string::npos) << anchor;
  const size_t k = text.find("\"" + key + "\":[", a);
  EXPECT_NE(k, std::string::npos) << key;
  // To the matching bracket; nested arrays ([[x, y], ...]) are flattened.
  size_t end = text.find('[', k);
  std::string flat;
  for (int depth = 0; end < text.size(); ++end) {
    const char c = text[end];
    if (c == '[') ++depth;
    if (c == ']' && --depth == 0) break;
    flat += c == '[' || c == ']' ? ' ' : c;
  }
  std::vector<double> out;
  std::stringstream cells(flat);
  std::string cell;
  while (std::getline(cells, cell, ','))
    if (cell.find_first_not_of(' ') != std::string::npos) out.push_back(std::stod(cell));
  return out;
}

// A results folder as `dodgebench run --record` leaves it: one episode of one policy, flown
// along x at 5 m/s for 4 s, with its scenario kept beside.
struct Folder {
  testing::TempDir dir;
  fs::path root() const { return fs::path(dir.File("")); }
  Folder() {
    WriteFile(root() / "scenarios" / "mine" / "0.yaml", kScenario);
    std::ostringstream rec;
    rec << "t,px,py,pz,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz,thrust_cmd,wx_cmd,wy_cmd,wz_cmd,clearance_m\n";
    for (int k = 0; k <= 200; ++k) {
      const double t = 0.02 * k;
      rec << t << "," << 5 * t << ",0,1,1,0,0,0,5,0,0,0,0,0,9.81,0,0,0,1\n";
    }
    WriteFile(root() / "recordings" / "builtin_straight" / "mine" / "0_0.csv", rec.str());
    WriteFile(root() / "episodes.csv",
              std::string("# dodgebench test\n# vehicle: dodgedrone (preset dodgedrone)\n") +
                  kEpisodeColumns +
                  "\nbuiltin:straight,mine,0,wave-scene,-,none,0,12345678901234567890,swept,0,"
                  "contact,,-0.01,2.5,wave,20,0.4,2\n");
  }
};

TEST(Report, ConvexHullKeepsTheCornersCounterClockwise) {
  const auto hull = ConvexHull2d({{0, 0}, {2, 0}, {1, 1}, {2, 2}, {0, 2}, {1, 0}, {0, 0}});
  const std::vector<std::pair<double, double>> expected = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_EQ(hull, expected);
}

TEST(Report, ReplayPosesFollowTheScenarioMotionInClosedForm) {
  Folder f;
  const fs::path out = f.root() / "report";
  const ReportDataSummary s = WriteReportData(f.root().string(), out.string(), {});
  EXPECT_EQ(s.recordings, 1);
  EXPECT_EQ(s.episodes, 1);
  const std::string ep = ReadFile(out / "data" / "episode-0.js");
  const std::vector<double> t = ArrayAfter(ep, "{\"t\"", "t");
  ASSERT_EQ(t.size(), 201u);
  // The wave: y = 3 sin(2 pi 0.5 t), written every recorded instant, rounded to 0.1 mm.
  // Obstacle poses every second instant and at the last one.
  const std::vector<double> ot = ArrayAfter(ep, "\"obstacle_t\"", "obstacle_t");
  ASSERT_EQ(ot.size(), 101u);
  EXPECT_EQ(ot.back(), t.back());
  const std::vector<double> p = ArrayAfter(ep, "\"id\":\"wave\"", "p");
  ASSERT_EQ(p.size(), 3 * ot.size());
  for (size_t k = 0; k < ot.size(); ++k) {
    EXPECT_NEAR(p[3 * k], 20.0, 1e-9);
    EXPECT_NEAR(p[3 * k + 1], 3.0 * std::sin(M_PI * ot[k]), 5.1e-5) << "t = " << ot[k];
    EXPECT_NEAR(p[3 * k + 2], 2.0, 1e-9);
  }
  // The wave was hit: its top outline is drawn at the contact time (2.5 s: y = 3 sin(2.5 pi)
  // = 3), a circle of radius 0.4 about (20, 3).
  EXPECT_EQ(ArrayAfter(ep, "\"id\":\"wave\"", "top_c"), (std::vector<double>{20, 3}));
  EXPECT_EQ(ArrayAfter(ep, "\"id\":\"wave\"", "side_c"), (std::vector<double>{20, 2}));
  EXPECT_THAT(ep, HasSubstr("\"id\":\"wave\",\"env\":false,\"view_t\":2.5,\"r\":0.4,"));
  // The static box: its top outline is the 1 x 2 rectangle about (10, 1).
  const std::vector<double> box = ArrayAfter(ep, "\"id\":\"post\"", "top");
  EXPECT_EQ(box, (std::vector<double>{9.5, 0, 10.5, 0, 10.5, 2, 9.5, 2}));
  EXPECT_THAT(ep, HasSubstr("\"contact\":{\"t\":2.5,\"object\":\"wave\",\"point\":[20,0.4,2]}"));
  // Reporting again into the same folder leaves no replay of the last report behind.
  WriteFile(out / "data" / "episode-7.js", "stale");
  WriteReportData(f.root().string(), out.string(), {});
  EXPECT_FALSE(fs::exists(out / "data" / "episode-7.js"));
  EXPECT_TRUE(fs::exists(out / "data" / "episode-0.js"));
  // The table keeps the seed as text (beyond a double's exact integers).
  EXPECT_THAT(ReadFile(out / "data" / "results.js"), HasSubstr("\"12345678901234567890\""));
}

TEST(Report, DamagedFoldersAreReportedNotGuessed) {
  Folder f;
  // A second row cut by a kill, no summary.csv, a recording without a row, a recording of a
  // scenario that was not kept and is in no built-in suite.
  {
    std::ofstream(f.root() / "episodes.csv", std::ios::app)
        << "builtin:straight,mine,2,third,-,none,0,1,swept,1,goal,9,0.5,,,,,\n"
        << "builtin:straight,mine,1,other,-,none,0,1,swept,1,go";
  }
  WriteFile(f.root() / "recordings" / "builtin_hover" / "mine" / "0_0.csv",
            ReadFile(f.root() / "recordings" / "builtin_straight" / "mine" / "0_0.csv"));
  const ReportDataSummary s =
      WriteReportData(f.root().string(), (f.root() / "report").string(), {});
  EXPECT_EQ(s.episodes, 2);
  EXPECT_EQ(s.recordings, 1);
  EXPECT_THAT(s.problems, Contains(HasSubstr("builtin:straight on mine: 1 of 2 episodes have no "
                                             "recording (the first: "
                                             "recordings/builtin_straight/mine/2_0.csv)")));
  EXPECT_THAT(s.problems, Contains(HasSubstr("episodes.csv line 6: 11 cells, expected 18 (the "
                                             "file ends inside this row")));
  EXPECT_THAT(s.problems, Contains(HasSubstr("summary.csv: missing")));
  EXPECT_THAT(s.problems, Contains(HasSubstr("recomputed from episodes.csv")));
  EXPECT_THAT(s.problems,
              Contains(HasSubstr("recording recordings/builtin_hover/mine/0_0.csv has no row")));
  // The recomputed leaderboard: 1 of 2 with the Wilson interval.
  const auto [lo, hi] = WilsonInterval(1, 2);
  const std::string results = ReadFile(f.root() / "report" / "data" / "results.js");
  EXPECT_THAT(results, HasSubstr("[\"builtin:straight\",\"mine\",\"-\",\"none\",2,1,0.5," +
                                 FormatDouble(lo) + "," + FormatDouble(hi) + "]"));

  // Without its kept scenario the replay shows the flight only, and says so.
  fs::remove(f.root() / "scenarios" / "mine" / "0.yaml");
  const ReportDataSummary s2 =
      WriteReportData(f.root().string(), (f.root() / "report2").string(), {});
  EXPECT_THAT(s2.problems, Contains(HasSubstr("scenario 0 of suite mine (wave-scene) is not in the "
                                              "folder")));
  EXPECT_THAT(ReadFile(f.root() / "report2" / "data" / "episode-0.js"),
              HasSubstr("\"scene\":null"));
  EXPECT_THROW(WriteReportData((f.root() / "nope").string(), (f.root() / "r3").string(), {}),
               InputError);
}

TEST(Report, AnEditedSummaryBadNumbersAndACutRecordingAreNamed) {
  Folder f;
  // A summary whose episode count agrees with episodes.csv but whose successes do not.
  WriteFile(f.root() / "summary.csv",
            "# dodgebench test\npolicy,suite,level,environment,episodes,successes,success_rate,"
            "success_ci95_low,success_ci95_high\nbuiltin:straight,mine,-,none,1,1,1,0.2,1\n");
  // A number that is not one, and a recording cut inside its last number.
  {
    std::string e = ReadFile(f.root() / "episodes.csv");
    e.replace(e.find(",-0.01,"), 7, ",abc,");
    WriteFile(f.root() / "episodes.csv", e);
    std::string r = ReadFile(f.root() / "recordings" / "builtin_straight" / "mine" / "0_0.csv");
    WriteFile(f.root() / "recordings" / "builtin_straight" / "mine" / "0_0.csv",
              r.substr(0, r.size() - 3));
  }
  const ReportDataSummary s =
      WriteReportData(f.root().string(), (f.root() / "report").string(), {});
  EXPECT_THAT(s.problems,
              Contains(HasSubstr("summary.csv gives builtin:straight on mine "
                                 "successes 1 but its episodes in episodes.csv give 0")));
  EXPECT_THAT(s.problems, Contains(HasSubstr("episodes.csv column min_clearance_m: 1 cell(s) not a "
                                             "finite number (the first, row 1: 'abc')")));
  EXPECT_THAT(s.problems, Contains(HasSubstr("0_0.csv: the file ends inside its last row")));
  EXPECT_EQ(s.recordings, 0);
}

}  // namespace
}  // namespace dodge
