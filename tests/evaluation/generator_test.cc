#include "dodge/evaluation/generator.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "dodge/physics/errors.h"
#include "test_files.h"

namespace dodge {
namespace {

using ::testing::HasSubstr;

const std::string kConfigs = std::string(DODGE_TEST_DATA_DIR) + "/dodgedrone/generator_configs";

double BoxDistance(const Eigen::Vector3d& p, const Box6& b) {
  double d2 = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double lo = b[static_cast<size_t>(2 * i)], hi = b[static_cast<size_t>(2 * i + 1)];
    const double d = std::max({lo - p(i), 0.0, p(i) - hi});
    d2 += d * d;
  }
  return std::sqrt(d2);
}

// Independent of the generator: the motion model evaluated every 5 ms over the time limit.
double MinDistanceToBox(const ObstacleSpec& o, const Box6& box, double time_limit) {
  double best = 1e9;
  for (double t = 0.0; t <= time_limit; t += 0.005) {
    const ObstacleState s = o.motion->At(t);
    if (s.present) best = std::min(best, BoxDistance(s.p_WO, box) - o.shape.radius());
  }
  return best;
}

size_t GroupOf(const LevelConfig& level, const ObstacleSpec& o) {
  const std::string name = o.id.substr(0, o.id.find('/'));
  for (size_t g = 0; g < level.groups.size(); ++g)
    if (level.groups[g].name == name) return g;
  ADD_FAILURE() << "no group for " << o.id;
  return 0;
}

TEST(Generator, CountsScalesSpeedsAndBoxesFollowTheLevel) {
  for (const char* name : {"easy", "medium", "hard"}) {
    const LevelConfig level = LoadLevelByName(name);
    GenerateOptions options;
    options.seed = 11;
    const Scenario s = GenerateScenario(level, options);
    std::vector<size_t> counts(level.groups.size(), 0);
    for (const ObstacleSpec& o : s.obstacles) {
      const ObstacleGroup& g = level.groups[GroupOf(level, o)];
      ++counts[GroupOf(level, o)];
      ASSERT_EQ(o.shape.type(), Shape::Type::kSphere);
      const double d = 2.0 * o.shape.radius();
      EXPECT_GE(d, g.scale[0]) << o.id;
      EXPECT_LE(d, g.scale[1]) << o.id;
      if (g.kind != ObstacleGroup::Kind::kDodgeDrone) continue;
      const std::string& code = g.traj_type;
      EXPECT_EQ(o.motion->IsStatic(), code.substr(2) == "0000") << o.id;
      for (const PoseSample& r : o.motion_spec.rows) {  // cut at the group box
        const Box6& b = g.pos_bb;
        ASSERT_TRUE(r.p_WO.x() >= b[0] && r.p_WO.x() <= b[1] && r.p_WO.y() >= b[2] &&
                    r.p_WO.y() <= b[3] && r.p_WO.z() >= b[4] && r.p_WO.z() <= b[5])
            << o.id;
      }
      if (code == "ccc000" && o.motion_spec.rows.size() > 1) {
        // Constant velocity: every step the same displacement, within vel_bb on each axis.
        const auto& rows = o.motion_spec.rows;
        const Eigen::Vector3d v = (rows[1].p_WO - rows[0].p_WO) / level.dt;
        for (int i = 0; i < 3; ++i) {
          EXPECT_GE(v(i), g.vel_bb[static_cast<size_t>(2 * i)] - 1e-9);
          EXPECT_LE(v(i), g.vel_bb[static_cast<size_t>(2 * i + 1)] + 1e-9);
        }
        const Eigen::Vector3d v_last = (rows.back().p_WO - rows[rows.size() - 2].p_WO) / level.dt;
        EXPECT_NEAR((v_last - v).norm(), 0.0, 1e-9);
      }
      if (code == "ccccr0" && o.motion_spec.rows.size() > 2) {
        // Accelerations redrawn every step, each axis within acc_bb.
        const auto& rows = o.motion_spec.rows;
        for (size_t k = 2; k < rows.size(); ++k) {
          const Eigen::Vector3d a =
              (rows[k].p_WO - 2.0 * rows[k - 1].p_WO + rows[k - 2].p_WO) / (level.dt * level.dt);
          for (int i = 0; i < 3; ++i)
            ASSERT_LE(std::abs(a(i)), g.acc_bb[static_cast<size_t>(2 * i + 1)] + 1e-6);
        }
      }
    }
    for (size_t g = 0; g < level.groups.size(); ++g) {
      const ObstacleGroup& group = level.groups[g];
      const double area = (group.pos_bb[1] - group.pos_bb[0]) * (group.pos_bb[3] - group.pos_bb[2]);
      EXPECT_EQ(counts[g], static_cast<size_t>(std::ceil(area * group.density)))
          << name << " " << group.name;
    }
  }
}

TEST(Generator, HardAndMediumAreDodgeDronesPublishedConfigurations) {
  // Our level files carry the same numbers as DodgeDrone's own files, group for group.
  for (const auto& [ours, theirs] : std::vector<std::pair<std::string, std::string>>{
           {"hard", "obstacle_config.8177c74.yaml"}, {"medium", "obstacle_config.c0a8250.yaml"}}) {
    const LevelConfig a = LoadLevelByName(ours);
    const LevelConfig b = LoadLevel(kConfigs + "/" + theirs);
    EXPECT_EQ(b.placement, Placement::kDodgeDrone);
    EXPECT_EQ(a.exclusion_zones, b.exclusion_zones) << ours;
    ASSERT_EQ(a.groups.size(), b.groups.size());
    for (size_t g = 0; g < a.groups.size(); ++g) {
      const ObstacleGroup &x = a.groups[g], &y = b.groups[g];
      EXPECT_EQ(x.name, y.name);
      EXPECT_EQ(x.traj_type, y.traj_type);
      EXPECT_EQ(x.density, y.density) << x.name;
      EXPECT_EQ(x.scale, y.scale) << x.name;
      EXPECT_EQ(x.pos_bb, y.pos_bb) << x.name;
      EXPECT_EQ(x.vel_bb, y.vel_bb) << x.name;
      EXPECT_EQ(x.acc_bb, y.acc_bb) << x.name;
      EXPECT_EQ(x.Count(), y.Count());
    }
  }
  // The counts of the organisers' pre-release hard scene: 988 static, 88 + 44 moving.
  const LevelConfig hard = LoadLevel(kConfigs + "/obstacle_config.8177c74.yaml");
  size_t statics = 0, moving = 0;
  for (const auto& g : hard.groups) (g.traj_type == "cc0000" ? statics : moving) += g.Count();
  EXPECT_EQ(statics, 988u);
  EXPECT_EQ(moving, 132u);
}

TEST(Generator, NothingTouchesTheExclusionZones) {
  for (const char* name : {"easy", "medium", "hard"}) {
    const LevelConfig level = LoadLevelByName(name);
    GenerateOptions options;
    options.seed = 3;
    const Scenario s = GenerateScenario(level, options);
    for (const ObstacleSpec& o : s.obstacles) {
      for (const Box6& zone : level.exclusion_zones) {
        ASSERT_GT(MinDistanceToBox(o, zone, s.time_limit), 0.0) << name << " " << o.id;
      }
    }
  }
  // DodgeDrone's placement tests start centres only, and drops objects instead of redrawing.
  LevelConfig dd = LoadLevelByName("hard");
  dd.placement = Placement::kDodgeDrone;
  const Scenario s = GenerateScenario(dd, {});
  size_t expected = 0;
  for (const auto& g : dd.groups) expected += g.Count();
  EXPECT_LT(s.obstacles.size(), expected);
  size_t touching = 0;
  for (const ObstacleSpec& o : s.obstacles) {
    for (const Box6& zone : dd.exclusion_zones) {
      EXPECT_GT(BoxDistance(o.motion->At(0.0).p_WO, zone), 0.0);
      touching += MinDistanceToBox(o, zone, s.time_limit) <= 0.0;
    }
  }
  EXPECT_GT(touching, 0u);  // what DodgeDrone's rule lets through
}

// A mesh box as 12 triangles.
void AddBox(TriangleMesh* m, const Box6& b) {
  const int base = static_cast<int>(m->vertices.size());
  for (int k = 0; k < 8; ++k)
    m->vertices.emplace_back(b[(k & 1) ? 1 : 0], b[(k & 2) ? 3 : 2], b[(k & 4) ? 5 : 4]);
  const int faces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                           {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  for (const auto& f : faces) {
    m->triangles.push_back({base + f[0], base + f[1], base + f[2]});
    m->triangles.push_back({base + f[0], base + f[2], base + f[3]});
  }
}

TEST(Generator, NothingTouchesTheEnvironment) {
  testing::TempDir dir;
  // Boxes, so that the oracle is exact: a floor slab, a wide building, a bridge over the course.
  const std::vector<Box6> boxes = {
      {-5, 65, -10, 10, -0.5, 0.3}, {20, 35, -10, 2, 0.3, 8}, {45, 47, -10, 10, 6, 7}};
  std::vector<MeshNode> nodes;
  for (size_t i = 0; i < boxes.size(); ++i) {
    auto m = std::make_shared<TriangleMesh>();
    AddBox(m.get(), boxes[i]);
    nodes.push_back({"part" + std::to_string(i), m});
  }
  WriteGlb(dir.File("env.glb"), nodes);
  GenerateOptions options;
  options.seed = 5;
  options.environment = dir.File("env.glb");
  const LevelConfig level = LoadLevelByName("medium");
  const Scenario s = GenerateScenario(level, options);
  size_t total = 0;
  for (const auto& g : level.groups) total += g.Count();
  EXPECT_EQ(s.obstacles.size(), total);
  for (const ObstacleSpec& o : s.obstacles) {
    for (const Box6& b : boxes) ASSERT_GT(MinDistanceToBox(o, b, s.time_limit), 0.0) << o.id;
  }
  EXPECT_EQ(WorldObjects(s).size(), total + 3);
}

TEST(Generator, SameSeedSameBytesOtherSeedOtherScenario) {
  testing::TempDir dir;
  const LevelConfig level = LoadLevelByName("hard");
  GenerateOptions options;
  options.seed = 42;
  SaveScenario(GenerateScenario(level, options), dir.File("a.yaml"));
  SaveScenario(GenerateScenario(level, options), dir.File("b.yaml"));
  options.seed = 43;
  SaveScenario(GenerateScenario(level, options), dir.File("c.yaml"));
  auto read = [](const std::string& f) {
    std::ifstream in(f);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  std::string a = read(dir.File("a.yaml")), b = read(dir.File("b.yaml"));
  const size_t at = b.find("b.samples");
  ASSERT_NE(at, std::string::npos);
  while (b.find("b.samples") != std::string::npos) b.replace(b.find("b.samples"), 9, "a.samples");
  EXPECT_EQ(a, b);
  EXPECT_EQ(read(dir.File("a.samples/box_randaccel_region3_7.csv")),
            read(dir.File("b.samples/box_randaccel_region3_7.csv")));
  EXPECT_NE(read(dir.File("a.samples/box_randaccel_region3_7.csv")),
            read(dir.File("c.samples/box_randaccel_region3_7.csv")));
}

TEST(Generator, StaticGapMatchesGeometry) {
  // A 4 m x 4 m tunnel with a 1 m ball in its middle: the widest ball that gets past goes
  // through a corner, clearance 3 / (1 + sqrt 2) * ... = 0.757 m (diameter 1.515 m).
  Scenario s;
  s.bounds = AxisBox{Eigen::Vector3d(-5, -2, 0), Eigen::Vector3d(65, 2, 4)};
  s.start.position_min = s.start.position_max = Eigen::Vector3d(0, 0, 2);
  s.goal_x = 60;
  s.time_limit = 30;
  ObstacleSpec ball{"ball", Shape::Sphere(1.0), "", {}, {}, nullptr};
  ball.motion_spec.position = Eigen::Vector3d(30, 0, 2);
  ball.motion = MakeMotion(ball.motion_spec, "ball");
  s.obstacles.push_back(ball);
  const double d = 3.0 / (1.0 + std::sqrt(2.0));
  const double exact = 2.0 * (2.0 - d);
  // The clearance is sampled at cell centres 0.25 m apart: within half a cell diagonal.
  const double tolerance = 2.0 * 0.25 * std::sqrt(3.0) / 2.0;
  const DifficultySummary summary = Summarize(s);
  EXPECT_NEAR(summary.static_gap, exact, tolerance);
  EXPECT_EQ(summary.static_obstacles, 1u);
  // Without the ball the tunnel itself is the limit (2 m clearance, capped at 2 m).
  s.obstacles.clear();
  EXPECT_NEAR(Summarize(s).static_gap, 4.0, tolerance);
}

TEST(Generator, BadLevelsAreNamed) {
  testing::TempDir dir;
  auto error = [&](const std::string& text) {
    try {
      LoadLevel(dir.Write("l.yaml", text));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  const std::string head = "format: dodgebench-level/1\nname: x\n";
  EXPECT_THAT(error(head + "groups:\n  - {name: a, traj_type: cc00x0, density: 0.1}\n"),
              HasSubstr("field 'groups[0].traj_type': expected 6 characters from '0', 'c', 'r'"));
  EXPECT_THAT(error(head + "groups:\n  - {name: a, traj_type: cc0000, density: -1}\n"),
              HasSubstr("field 'groups[0].density': expected a density in [0, 10] (objects "
                        "per m^2), found -1"));
  // Physical ranges: nothing absurd reaches the generator.
  EXPECT_THAT(error(head + "groups:\n  - {name: a, traj_type: ccr000, density: 0.1, "
                           "vel_bb: [0, 0, 0, 1e300, 0, 0]}\n"),
              HasSubstr("field 'groups[0].vel_bb': expected numbers in [-1000, 1000] (m/s), "
                        "found 1e+300"));
  EXPECT_THAT(error(head + "groups:\n  - {name: a, traj_type: cc0000, density: 5, "
                           "pos_bb: [0, 1e5, -1e4, 1e4, 0, 10]}\n"),
              HasSubstr("field 'groups[0].density': expected at most 100000 obstacles in the "
                        "group's pos_bb"));
  EXPECT_THAT(error(head + "max_time: 1e9\ngroups:\n  - {name: a, traj_type: cc0000}\n"),
              HasSubstr("field 'max_time': expected a time in [dt, 3600] (s), found 1e+09"));
  EXPECT_THAT(error(head + "groups:\n  - {name: a, count: 1e12, motion: ballistic}\n"),
              HasSubstr("field 'groups[0].count': expected a whole number in [0, 100000]"));
  EXPECT_THAT(
      error(head + "groups:\n  - {name: a, traj_type: cc0000, pos_bb: [0, 60, 10, -10, 0, 10]}\n"),
      HasSubstr("field 'groups[0].pos_bb': expected [min_x, max_x, min_y, max_y, min_z, max_z] "
                "with min <= max"));
  EXPECT_THAT(error(head + "groups:\n  - {name: a, motion: teleport}\n"),
              HasSubstr("expected dodgedrone, ballistic or periodic"));
  EXPECT_THAT(error(head + "groups: []\ncolour: red\n"), HasSubstr("unknown field 'colour'"));
  // Too dense to place: the message names the group.
  const std::string crowded =
      dir.Write("crowded.yaml", head +
                                    "exclusion_zone: [[-1, 61, -11, 11, -1, 11]]\ngroups:\n  - "
                                    "{name: a, traj_type: cc0000, density: 0.01}\n");
  GenerateOptions options;
  options.max_attempts = 20;
  try {
    GenerateScenario(LoadLevel(crowded), options);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("group 'a': object 1 could not be placed"));
  }
}

}  // namespace
}  // namespace dodge
