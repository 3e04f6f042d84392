#include "dodge/evaluation/scenario.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "dodge/physics/errors.h"
#include "dodge/physics/mesh_loading.h"
#include "test_files.h"

namespace dodge {
namespace {

using ::testing::HasSubstr;

const char* kExample = R"(format: dodgebench-scenario/1
name: example
environment: none
bounds: {min: [-5, -10, 0], max: [65, 10, 10]}
start: {position: [0, 0, 1]}
goal: {x: 60}
time_limit_s: 30
obstacles:
  - id: s1
    shape: {type: sphere, radius: 0.5}
    pose: {position: [10, 0, 2], orientation_wxyz: [1, 0, 0, 0]}
    motion: {type: static}
  - id: d1
    shape: {type: sphere, radius: 0.3}
    pose: {position: [20, -5, 3]}
    motion: {type: constant_velocity, velocity: [0, 4, 0], reflect_in: {min: [15, -8, 0], max: [25, 8, 6]}}
  - id: spinner
    shape: {type: box, size: [1, 0.2, 3]}
    pose: {position: [30, 0, 2]}
    motion: {type: constant_velocity, velocity: [0, 0, 0], angular_velocity: [0, 0, 1.5]}
  - id: orbit
    shape: {type: capsule, radius: 0.2, length: 1}
    pose: {position: [35, 0, 4]}
    motion: {type: periodic, path: circle, radius: 2, period: 4, axis: [1, 0, 0]}
  - id: wave
    shape: {type: cylinder, radius: 0.3, length: 2}
    pose: {position: [40, 0, 4]}
    motion: {type: periodic, path: sine, amplitude: [0, 3, 0], frequency_hz: 0.5}
  - id: figure8
    shape: {type: sphere, radius: 0.4}
    pose: {position: [45, 0, 5]}
    motion: {type: periodic, path: lissajous, amplitude: [0, 4, 2], frequency_hz: [0, 0.5, 1], phase: [0, 0, 1.5]}
  - id: thrown
    shape: {type: sphere, radius: 0.2}
    pose: {position: [50, -9, 1]}
    motion: {type: ballistic, launch_time: 2, velocity: [0, 8, 7], before_launch: absent, bounce: {z: 0.2, restitution: 0.5}}
  - id: scripted
    shape: {type: sphere, radius: 0.5}
    motion:
      type: samples
      ends: pingpong
      rows: [[0, 55, 0, 2], [1, 55, 2, 2], [2, absent], [3, 55, -2, 2, 1, 0, 0, 0]]
)";

TEST(Scenario, ParsesEveryMotionModel) {
  const Scenario s = ParseScenario(kExample, "example.yaml", ".");
  EXPECT_EQ(s.name, "example");
  EXPECT_FALSE(s.environment.has_value());
  EXPECT_EQ(s.bounds.min, Eigen::Vector3d(-5, -10, 0));
  EXPECT_EQ(s.start.position_min, Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(s.start.position_max, Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(s.start.motors, StartMotors::kHover);
  EXPECT_EQ(s.goal_x, 60.0);
  EXPECT_EQ(s.time_limit, 30.0);
  ASSERT_EQ(s.obstacles.size(), 8u);
  const char* types[] = {"static",   "constant_velocity", "constant_velocity", "periodic",
                         "periodic", "periodic",          "ballistic",         "samples"};
  for (size_t i = 0; i < 8; ++i) EXPECT_STREQ(s.obstacles[i].motion->type(), types[i]) << i;
  // d1 bounces off y = 8 after 3.25 s: at t = 4 it is back at y = 8 - 4 * 0.75 = 5.
  EXPECT_NEAR(s.obstacles[1].motion->At(4.0).p_WO.y(), 5.0, 1e-12);
  EXPECT_NEAR(s.obstacles[2].motion->At(1.0).w_WO_W.z(), 1.5, 1e-12);
  EXPECT_NEAR((s.obstacles[3].motion->At(1.3).p_WO - Eigen::Vector3d(35, 0, 4)).norm(), 2.0, 1e-12);
  EXPECT_FALSE(s.obstacles[6].motion->At(1.0).present);
  EXPECT_TRUE(s.obstacles[6].motion->At(2.5).present);
  EXPECT_FALSE(s.obstacles[7].motion->At(1.5).present);
  EXPECT_NEAR(s.obstacles[7].motion->At(0.5).p_WO.y(), 1.0, 1e-12);
  EXPECT_EQ(WorldObjects(s).size(), 8u);
}

std::string ErrorOf(const std::string& yaml) {
  try {
    ParseScenario(yaml, "s.yaml", ".");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

TEST(Scenario, ErrorsNameTheField) {
  const std::string ex = kExample;
  EXPECT_THAT(ErrorOf(Replace(ex, "radius: 0.5}", "radius: -0.5}")),
              HasSubstr("s.yaml:10: field 'obstacles[0].shape.radius': expected a positive number "
                        "(m), found -0.5"));
  EXPECT_THAT(ErrorOf(Replace(ex, "radius: 0.5}", "radius: .nan}")),
              HasSubstr("field 'obstacles[0].shape.radius': expected a finite number"));
  EXPECT_THAT(ErrorOf(Replace(ex, "type: sphere, radius: 0.3", "type: ball, radius: 0.3")),
              HasSubstr("field 'obstacles[1].shape.type': expected sphere, box, capsule, cylinder "
                        "or mesh, found 'ball'"));
  EXPECT_THAT(ErrorOf(Replace(ex, "velocity: [0, 4, 0]", "speed: [0, 4, 0]")),
              HasSubstr("field 'obstacles[1].motion.velocity': required field is missing"));
  EXPECT_THAT(ErrorOf(Replace(ex, "time_limit_s: 30", "time_limit_s: 30\ncolour: red")),
              HasSubstr("unknown field 'colour'"));
  EXPECT_THAT(ErrorOf(Replace(ex, "id: d1", "id: s1")),
              HasSubstr("field 'obstacles[1].id': expected a unique id, found 's1' again"));
  EXPECT_THAT(ErrorOf(Replace(ex, "max: [25, 8, 6]", "max: [25, 8, 2]")),
              HasSubstr("field 'obstacles[1].motion.reflect_in': expected a box containing the "
                        "obstacle's start position"));
  EXPECT_THAT(ErrorOf(Replace(ex, "[2, absent]", "[2, gone]")),
              HasSubstr("field 'obstacles[7].motion.rows[2]': expected [t, x, y, z], [t, x, y, z, "
                        "qw, qx, qy, qz] or [t, absent], found a list of 2"));
  EXPECT_THAT(ErrorOf(Replace(ex, "[1, 55, 2, 2]", "[0, 55, 2, 2]")),
              HasSubstr("sample times must increase"));
  EXPECT_THAT(ErrorOf(Replace(ex, "      type: samples", "      type: samples\n      file: x.csv")),
              HasSubstr("expected either 'rows' or 'file', found both"));
  EXPECT_THAT(ErrorOf(Replace(ex, "start: {position: [0, 0, 1]}",
                              "start: {position: [0, 0, 1], motors: off}")),
              HasSubstr("field 'start.motors': expected 'hover' or 'rest', found 'off'"));
  EXPECT_THAT(ErrorOf(Replace(ex, "start: {position: [0, 0, 1]}", "start: sky")),
              HasSubstr("expected a mapping, 'dodgedrone_evaluation' or 'dodgedrone_training'"));
  EXPECT_THAT(ErrorOf(Replace(ex, "start: {position: [0, 0, 1]}", "start: {position: [0, 0, -1]}")),
              HasSubstr("field 'start.position': expected start positions inside the bounds"));
  EXPECT_THAT(
      ErrorOf(Replace(ex, "orientation_wxyz: [1, 0, 0, 0]", "orientation_wxyz: [1, 1, 0, 0]")),
      HasSubstr("field 'obstacles[0].pose.orientation_wxyz': expected a unit quaternion"));
  EXPECT_THAT(ErrorOf(Replace(ex, "motion: {type: static}", "motion: {type: teleport}")),
              HasSubstr("expected static, constant_velocity, periodic, ballistic or samples"));
  EXPECT_THAT(ErrorOf(Replace(ex, "format: dodgebench-scenario/1", "format: dodgedrone")),
              HasSubstr("field 'format': expected 'dodgebench-scenario/1'"));
}

// Numbers outside the physical ranges are refused with the field, the range and the value: the
// absurd ones that once ran a 0 s "timeout", ran out of memory or hung.
TEST(Scenario, AbsurdNumbersAreRefusedWithTheirRange) {
  const std::string ex = kExample;
  EXPECT_THAT(ErrorOf(Replace(ex, "time_limit_s: 30", "time_limit_s: 1e19")),
              HasSubstr("s.yaml:7: field 'time_limit_s': expected a number in [0, 3600] (s), "
                        "found 1e+19"));
  EXPECT_THAT(ErrorOf(Replace(ex, "time_limit_s: 30", "time_limit_s: 4.3e8")),
              HasSubstr("expected a number in [0, 3600] (s)"));
  EXPECT_THAT(ErrorOf(Replace(ex, "radius: 0.3, length: 2", "radius: 1e20, length: 2")),
              HasSubstr("field 'obstacles[4].shape.radius': expected a number in [0, 10000] (m), "
                        "found 1e+20"));
  EXPECT_THAT(ErrorOf(Replace(ex, "size: [1, 0.2, 3]", "size: [1e300, 0.2, 3]")),
              HasSubstr("field 'obstacles[2].shape.size': expected three extents in (0, 10000] "
                        "(m), found 1e+300"));
  EXPECT_THAT(ErrorOf(Replace(ex, "velocity: [0, 8, 7]", "velocity: [0, 1e300, 7]")),
              HasSubstr("field 'obstacles[6].motion.velocity': expected a number in [-1000, 1000] "
                        "(m/s), found 1e+300"));
  EXPECT_THAT(
      ErrorOf(Replace(ex, "angular_velocity: [0, 0, 1.5]", "angular_velocity: [0, 0, 1e9]")),
      HasSubstr("field 'obstacles[2].motion.angular_velocity': expected a number in "
                "[-1000, 1000] (rad/s)"));
  EXPECT_THAT(ErrorOf(Replace(ex, "max: [65, 10, 10]", "max: [1e7, 10, 10]")),
              HasSubstr("field 'bounds.max': expected a number in [-1e+05, 1e+05] (m)"));
  EXPECT_THAT(ErrorOf(Replace(ex, "[1, 55, 2, 2]", "[1e9, 55, 2, 2]")),
              HasSubstr("field 'obstacles[7].motion.rows[1]': expected a number in [-1e+05, "
                        "1e+05] (s)"));
  EXPECT_THAT(ErrorOf(Replace(ex, "frequency_hz: 0.5}", "frequency_hz: 1e6}")),
              HasSubstr("field 'obstacles[4].motion.frequency_hz': expected a number in [0, "
                        "1000] (Hz)"));
  EXPECT_THAT(ErrorOf(Replace(ex, "launch_time: 2,", "launch_time: 1e12,")),
              HasSubstr("field 'obstacles[6].motion.launch_time': expected a number in [0, "
                        "1e+05] (s)"));
  // The limits themselves are accepted.
  EXPECT_EQ(ErrorOf(Replace(ex, "time_limit_s: 30", "time_limit_s: 3600")), "(no error)");
}

TEST(Scenario, FilesResolveAgainstTheScenarioFolder) {
  testing::TempDir dir;
  // A two-node environment mesh and a sampled trajectory in CSV next to the scenario.
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh->triangles = {{0, 1, 2}};
  auto mesh2 = std::make_shared<TriangleMesh>(*mesh);
  for (auto& v : mesh2->vertices) v.x() += 5;
  WriteGlb(dir.File("env.glb"), {{"floor", mesh}, {"shelf", mesh2}});
  dir.Write("traj.csv", "t,px,py,pz,present\n0,1,2,3,1\n1,2,2,3,1\n2,3,2,3,0\n");
  const std::string file = dir.Write("s.yaml", std::string(R"(format: dodgebench-scenario/1
name: files
environment: env.glb
bounds: {min: [-5, -10, 0], max: [65, 10, 10]}
start: {position: [0, 0, 1]}
goal: {x: 60}
time_limit_s: 30
obstacles:
  - id: csv
    shape: {type: sphere, radius: 0.5}
    motion: {type: samples, file: traj.csv, ends: loop}
)"));
  const Scenario s = LoadScenario(file);
  ASSERT_TRUE(s.environment.has_value());
  const auto objects = WorldObjects(s);
  ASSERT_EQ(objects.size(), 3u);
  EXPECT_EQ(objects[0].id, "env/floor");
  EXPECT_EQ(objects[1].id, "env/shelf");
  EXPECT_EQ(objects[2].id, "csv");
  EXPECT_NEAR(objects[2].motion->At(0.5).p_WO.x(), 1.5, 1e-12);
  EXPECT_FALSE(objects[2].motion->At(1.5).present);
  EXPECT_THAT(ErrorOf("format: dodgebench-scenario/1\nname: x\n"),
              HasSubstr("field 'bounds': required field is missing"));
}

TEST(Scenario, StartDistributionsAreSampledFromTheSeed) {
  const Scenario s = ParseScenario(
      Replace(kExample, "start: {position: [0, 0, 1]}",
              "start: {position_min: [-1, -9, 1], position_max: [1, 9, 9], yaw_range: [-0.5, 0.5], "
              "motors: rest}"),
      "s.yaml", ".");
  EXPECT_EQ(s.start.motors, StartMotors::kRest);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
  for (uint64_t seed = 0; seed < 2000; ++seed) {
    const StartState a = SampleStart(s.start, seed);
    const StartState b = SampleStart(s.start, seed);
    ASSERT_EQ(a.p_WB, b.p_WB);
    ASSERT_EQ(a.yaw, b.yaw);
    lo = lo.cwiseMin(a.p_WB);
    hi = hi.cwiseMax(a.p_WB);
    ASSERT_LE(std::abs(a.yaw), 0.5);
  }
  // 2000 uniform draws come within 1 % of every face of the box.
  EXPECT_LT((lo - Eigen::Vector3d(-1, -9, 1)).maxCoeff(), 0.09);
  EXPECT_GE(lo.minCoeff() - Eigen::Vector3d(-1, -9, 1).minCoeff(), 0.0);
  EXPECT_LT((Eigen::Vector3d(1, 9, 9) - hi).maxCoeff(), 0.09);
  EXPECT_NE(SampleStart(s.start, 1).p_WB, SampleStart(s.start, 2).p_WB);
  const Scenario named =
      ParseScenario(Replace(kExample, "start: {position: [0, 0, 1]}", "start: dodgedrone_training"),
                    "s.yaml", ".");
  EXPECT_EQ(named.start.position_max, Eigen::Vector3d(1, 9, 9));
  EXPECT_EQ(named.start.motors, StartMotors::kRest);
}

TEST(Scenario, SaveThenLoadGivesTheSameScenario) {
  testing::TempDir dir;
  // Long sampled motions go to CSV files; a time offset, absent rows and orientations survive.
  std::string yaml = kExample;
  std::string rows = "[";
  for (int k = 0; k < 40; ++k) {
    rows += (k ? ", " : "") + std::string("[") + std::to_string(0.02 * k) + ", " +
            std::to_string(50 + 0.1 * k) + ", 1.0000000000000002, 3" + (k == 20 ? "" : "") + "]";
  }
  rows += ", [0.81, absent], [0.9, 1, 2, 3, 0.6, 0.8, 0, 0]]";
  yaml += R"(  - id: long/recorded
    shape: {type: sphere, radius: 0.1}
    pose: {orientation_wxyz: [0, 0, 0, 1]}
    motion: {type: samples, ends: pingpong, time_offset_s: 0.3, rows: )" +
          rows + "}\n";
  const Scenario a = ParseScenario(yaml, "a.yaml", ".");
  SaveScenario(a, dir.File("b.yaml"));
  EXPECT_TRUE(std::filesystem::exists(dir.File("b.samples/long_recorded.csv")));
  const Scenario b = LoadScenario(dir.File("b.yaml"));
  std::string difference;
  EXPECT_TRUE(SameScenario(a, b, &difference)) << difference;
  // Same motion, every obstacle, at odd times.
  for (size_t i = 0; i < a.obstacles.size(); ++i) {
    for (double t : {0.0, 0.37, 1.91, 4.2}) {
      EXPECT_EQ(a.obstacles[i].motion->At(t).p_WO, b.obstacles[i].motion->At(t).p_WO) << i;
    }
  }
  // The offset plays the recording from 0.3 s on.
  EXPECT_NEAR(a.obstacles.back().motion->At(0.0).p_WO.x(), 51.5, 1e-9);
  // Writing again gives the same bytes.
  SaveScenario(b, dir.File("c.yaml"));
  auto read = [](const std::string& f) {
    std::ifstream in(f);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  std::string b_text = read(dir.File("b.yaml")), c_text = read(dir.File("c.yaml"));
  b_text = Replace(b_text, "b.samples", "c.samples");
  EXPECT_EQ(b_text, c_text);
  EXPECT_EQ(read(dir.File("b.samples/long_recorded.csv")),
            read(dir.File("c.samples/long_recorded.csv")));
  // A change is found and named.
  Scenario changed =
      ParseScenario(Replace(yaml, "radius: 0.3}", "radius: 0.30000000000000004}"), "a.yaml", ".");
  EXPECT_FALSE(SameScenario(a, changed, &difference));
  EXPECT_EQ(difference, "obstacles[1] (d1).shape.radius");
}

}  // namespace
}  // namespace dodge
