#include "dodge/evaluation/dodgedrone.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "dodge/physics/errors.h"
#include "test_files.h"

namespace dodge {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kData = std::string(DODGE_TEST_DATA_DIR) + "/dodgedrone";
const std::string kHard = kData + "/fm-hard-prerelease/environment_0";
const std::string kMedian = kData + "/fm-median/environment_0";

// Rows of a DodgeDrone CSV as numbers, read independently of the importer (stringstream).
std::vector<std::vector<double>> NumbersOf(const std::string& file, bool has_prefab) {
  std::ifstream in(file);
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream cells(line);
    std::string cell;
    std::vector<double> row;
    bool first = true;
    while (std::getline(cells, cell, ',')) {
      if (!(first && has_prefab)) row.push_back(std::stod(cell));
      first = false;
    }
    rows.push_back(row);
  }
  return rows;
}

std::string TrajectoryOf(const std::string& dir, int object) {
  std::ifstream in(dir + "/dynamic_obstacles.yaml");
  std::string line;
  const std::string key = "Object" + std::to_string(object) + ":";
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.rfind("Object", 0) == 0) inside = line == key;
    if (inside && line.find("csvtraj:") != std::string::npos)
      return dir + "/csvtrajs/" + line.substr(line.find(':') + 2) + ".csv";
  }
  return "";
}

TEST(DodgeDrone, ImportsTheHardSceneAsDodgeDroneLoadedIt) {
  const Scenario s = ImportDodgeDrone(kHard);
  ASSERT_EQ(s.obstacles.size(), 988u + 132u);
  // Moving ones first, Object1 .. Object132 in number order, then static ones in file order.
  EXPECT_EQ(s.obstacles[0].id, "Object1");
  EXPECT_EQ(s.obstacles[9].id, "Object10");
  EXPECT_EQ(s.obstacles[132].id, "static_1");
  const auto statics = NumbersOf(kHard + "/static_obstacles.csv", true);
  ASSERT_EQ(statics.size(), 988u);
  for (size_t i = 0; i < statics.size(); ++i) {
    const ObstacleSpec& o = s.obstacles[132 + i];
    const auto& r = statics[i];
    ASSERT_EQ(o.shape.radius(), r[7] / 2.0) << i;
    const ObstacleState st = o.motion->At(3.0);
    ASSERT_EQ(st.p_WO, Eigen::Vector3d(r[0], r[1], r[2]));
    // w first in the file.
    ASSERT_NEAR(std::abs(st.q_WO.w()), std::abs(r[3]), 1e-12);
    ASSERT_NEAR(std::abs(st.q_WO.dot(Eigen::Quaterniond(r[3], r[4], r[5], r[6]))), 1.0, 1e-12);
  }
  // Object k plays its CSV one row per 0.02 s, then backwards.
  for (int k : {1, 10, 77, 132}) {
    const auto rows = NumbersOf(TrajectoryOf(kHard, k), false);
    const ObstacleSpec& o = s.obstacles[static_cast<size_t>(k - 1)];
    ASSERT_EQ(o.motion_spec.rows.size(), rows.size());
    const size_t n = rows.size();
    for (size_t j : {size_t{0}, n / 2, n - 1}) {
      EXPECT_NEAR((o.motion->At(0.02 * static_cast<double>(j)).p_WO -
                   Eigen::Vector3d(rows[j][1], rows[j][2], rows[j][3]))
                      .norm(),
                  0.0, 1e-9)
          << k;
    }
    if (n > 3) {  // two steps past the end: two rows back from the last
      const double t = 0.02 * static_cast<double>(n - 1 + 2);
      EXPECT_NEAR(
          (o.motion->At(t).p_WO - Eigen::Vector3d(rows[n - 3][1], rows[n - 3][2], rows[n - 3][3]))
              .norm(),
          0.0, 1e-9);
    }
  }
}

TEST(DodgeDrone, OnlyObjectsOneToNAndRowsAtThousandAreAbsent) {
  const Scenario s = ImportDodgeDrone(kMedian);
  EXPECT_EQ(s.obstacles.size(), 50u + 50u);  // the file lists 132 objects but says N: 50
  size_t absent_rows = 0;
  for (const ObstacleSpec& o : s.obstacles) {
    for (size_t j = 0; j < o.motion_spec.rows.size(); ++j) {
      if (o.motion_spec.rows[j].present) continue;
      ++absent_rows;
      EXPECT_FALSE(o.motion->At(0.02 * static_cast<double>(j)).present) << o.id << " row " << j;
    }
  }
  EXPECT_GT(absent_rows, 0u);
}

TEST(DodgeDrone, PlaybackModesAndStartStep) {
  const auto rows = NumbersOf(TrajectoryOf(kHard, 5), false);
  ASSERT_GT(rows.size(), 12u);
  DodgeDroneImportOptions ros;
  ros.playback = DodgeDronePlayback::kRos;
  const Scenario fast = ImportDodgeDrone(kHard, ros);
  DodgeDroneImportOptions shifted;
  shifted.start_step = 7;
  const Scenario late = ImportDodgeDrone(kHard, shifted);
  const Eigen::Vector3d row10(rows[10][1], rows[10][2], rows[10][3]);
  EXPECT_NEAR((fast.obstacles[4].motion->At(0.10).p_WO - row10).norm(), 0.0, 1e-9);
  EXPECT_NEAR((late.obstacles[4].motion->At(0.06).p_WO - row10).norm(), 0.0, 1e-9);
  EXPECT_EQ(late.obstacles[4].motion_spec.time_offset, 7 * 0.02);
}

TEST(DodgeDrone, EverySampleRoundTrips) {
  std::vector<std::string> scenes = {kHard, kMedian, kData + "/empty/environment_0"};
  for (const auto& s : FindDodgeDroneScenes(kData + "/static-only")) scenes.push_back(s.dir);
  ASSERT_EQ(scenes.size(), 6u);
  for (const std::string& scene : scenes) {
    testing::TempDir dir;
    const Scenario x = ImportDodgeDrone(scene);
    const DodgeDroneExportReport report = ExportDodgeDrone(x, dir.File("out"));
    EXPECT_TRUE(report.resampled.empty()) << scene;
    const Scenario y = ImportDodgeDrone(dir.File("out"));
    std::string difference;
    EXPECT_TRUE(SameScenario(x, y, &difference)) << scene << ": " << difference;
    // The exported files hold the same numbers as the originals (static rows at 1000 dropped).
    auto kept = NumbersOf(scene + "/static_obstacles.csv", true);
    std::erase_if(kept, [](const auto& r) { return r[0] == 1000 && r[1] == 1000 && r[2] == 1000; });
    EXPECT_EQ(NumbersOf(dir.File("out/static_obstacles.csv"), true), kept) << scene;
    for (size_t k = 1; k <= report.dynamic_obstacles; ++k) {
      const auto a = NumbersOf(TrajectoryOf(scene, static_cast<int>(k)), false);
      const auto b = NumbersOf(TrajectoryOf(dir.File("out"), static_cast<int>(k)), false);
      ASSERT_EQ(a.size(), b.size());
      for (size_t j = 0; j < a.size(); ++j) {
        for (size_t c = 1; c < 8; ++c) ASSERT_EQ(a[j][c], b[j][c]) << scene << " " << k;
      }
    }
    // And the scenario survives our own file format too.
    SaveScenario(x, dir.File("s.yaml"));
    EXPECT_TRUE(SameScenario(x, LoadScenario(dir.File("s.yaml")), &difference)) << difference;
  }
}

TEST(DodgeDrone, ExportResamplesOtherMotionsAndRefusesOtherShapes) {
  testing::TempDir dir;
  Scenario s = ImportDodgeDrone(kData + "/empty/environment_0");
  ObstacleSpec ball{"ball", Shape::Sphere(0.2), "", {}, {}, nullptr};
  ball.motion_spec.type = MotionSpec::Type::kConstantVelocity;
  ball.motion_spec.position = Eigen::Vector3d(10, 0, 2);
  ball.motion_spec.velocity = Eigen::Vector3d(0, 1, 0);
  ball.motion = MakeMotion(ball.motion_spec, "ball");
  s.obstacles.push_back(ball);
  const DodgeDroneExportReport report = ExportDodgeDrone(s, dir.File("out"));
  EXPECT_EQ(report.resampled, std::vector<std::string>{"ball"});
  const Scenario back = ImportDodgeDrone(dir.File("out"));
  ASSERT_EQ(back.obstacles.size(), 3u);
  EXPECT_EQ(back.obstacles[1].id, "Object2");
  for (double t : {0.0, 1.3, 29.0}) {
    EXPECT_NEAR((back.obstacles[1].motion->At(t).p_WO - ball.motion->At(t).p_WO).norm(), 0.0, 1e-9);
  }
  s.obstacles.push_back({"crate",
                         Shape::Box(Eigen::Vector3d(1, 1, 1)),
                         "",
                         {},
                         s.obstacles.back().motion_spec,
                         s.obstacles.back().motion});
  try {
    ExportDodgeDrone(s, dir.File("out2"));
    ADD_FAILURE() << "exported a box";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("obstacle 'crate' is a box; DodgeDrone's format has spheres only"));
  }
}

std::string ImportError(const std::string& dir) {
  try {
    ImportDodgeDrone(dir);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(DodgeDrone, BadFilesNameTheFileAndLine) {
  testing::TempDir dir;
  const std::string scene = dir.File("scene");
  fs::copy(kData + "/empty/environment_0", scene, fs::copy_options::recursive);
  const std::string statics = scene + "/static_obstacles.csv";
  std::string text;
  {
    std::ifstream in(statics);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  // Truncated in the middle of the row.
  std::ofstream(statics) << text.substr(0, text.size() / 2);
  EXPECT_THAT(ImportError(scene), HasSubstr("static_obstacles.csv:1: expected 11 fields"));
  std::ofstream(statics) << text << "\nrpg_box01, 1, 2, x, 1, 0, 0, 0, 1, 1, 1";
  EXPECT_THAT(ImportError(scene),
              HasSubstr("static_obstacles.csv:2: column 'z': expected a number, found 'x'"));
  std::ofstream(statics) << text;
  const std::string traj = scene + "/csvtrajs/traj_501743091401155677.csv";
  std::ofstream(traj, std::ios::app) << "0.5,1,2,3,1,0,0\n";
  EXPECT_THAT(ImportError(scene), HasSubstr("traj_501743091401155677.csv:"));
  EXPECT_THAT(ImportError(scene),
              HasSubstr("expected 8 fields (t, x, y, z, qw, qx, qy, qz), found 7"));
  fs::remove(traj);
  EXPECT_THAT(ImportError(scene),
              HasSubstr("field 'Object1.csvtraj': expected a trajectory file csvtrajs/"));
  std::ofstream(scene + "/dynamic_obstacles.yaml") << "N: 2\nObject1: {}\n";
  EXPECT_THAT(ImportError(scene), HasSubstr("field 'Object1.scale': required field is missing"));
  std::ofstream(scene + "/dynamic_obstacles.yaml") << "N: 1\n";
  EXPECT_THAT(ImportError(scene),
              HasSubstr("field 'Object1': expected Object1 .. Object1 (N: 1), found no Object1"));
  EXPECT_THAT(ImportError(dir.File("nothing")), HasSubstr("not a folder"));
}

}  // namespace
}  // namespace dodge
