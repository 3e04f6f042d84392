#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <torch/script.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "../evaluation/spheres.h"
#include "../evaluation/test_files.h"
#include "dodge/evaluation/episode.h"
#include "dodge/evaluation/generator.h"
#include "dodge/evaluation/observation.h"
#include "dodge/evaluation/static_map.h"
#include "dodge/evaluation/suite.h"
#include "dodge/physics/errors.h"
#include "dodge/physics/tracking.h"
#include "dodge/policies/expert.h"
#include "dodge/policies/load.h"
#include "dodge/policies/planning/feature_stage.h"
#include "dodge/policies/planning/lookahead_fan.h"

namespace dodge {
namespace {

// Builds a network layout with feature components as a policy sees it: the evaluator senses what
// the feature stage needs, and the stage computes the rest.
class FeatureBuilder {
 public:
  FeatureBuilder(const ObservationLayout& layout, const Scenario& s, const CollisionWorld& world)
      : stage_(layout, VehicleParams::Preset("dodgedrone")),
        sensing_(stage_.sensing(), s, world),
        sensed_(sensing_.size()),
        scratch_(stage_.NewScratch()) {}
  size_t size() const { return stage_.network().Size(); }
  void Build(const QuadState<double>& x, double t, double* out,
             const Command<double>* pending = nullptr) {
    sensing_.Build(x, t, sensed_.data(), pending);
    stage_.Compute(sensed_.data(), out, scratch_.get());
  }

 private:
  FeatureStage stage_;
  ObservationBuilder sensing_;
  std::vector<double> sensed_;
  std::unique_ptr<FeatureStage::Scratch> scratch_;
};

using ::testing::HasSubstr;

const VehicleParams& Drone() {
  static const VehicleParams v = VehicleParams::Preset("dodgedrone");
  return v;
}

std::string LoadError(const std::string& spec) {
  try {
    LoadPolicy(spec, Drone());
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

Scenario Empty() {
  Scenario s;
  s.name = "empty";
  s.bounds = AxisBox{Eigen::Vector3d(-5, -10, 0), Eigen::Vector3d(65, 10, 10)};
  s.start.position_min = s.start.position_max = Eigen::Vector3d(0, 0, 1);
  s.goal_x = 60;
  s.time_limit = 30;
  return s;
}

std::string Meta(const std::string& name, const std::string& action = "ctbr",
                 bool recurrent = false, int obs_dim = 6, const std::string& extra = "") {
  return "{\"format\": \"dodgebench-policy/1\", \"name\": \"" + name + "\", \"action\": \"" +
         action + "\", \"control_hz\": 50, \"recurrent\": " + (recurrent ? "true" : "false") +
         ", " + extra +
         " \"observation\": [{\"component\": \"position\"}, {\"component\": \"velocity\", "
         "\"frame\": \"world\"}],"
         " \"obs_dim\": " +
         std::to_string(obs_dim) + ", \"future_key\": {\"ignored\": true}}";
}

std::string SaveModule(const testing::TempDir& dir, const std::string& file,
                       const std::string& code, const std::string& meta) {
  torch::jit::Module m("Policy");
  m.define(code);
  torch::jit::ExtraFilesMap extra{{"dodgebench.json", meta}};
  m.save(dir.File(file), extra);
  return dir.File(file);
}

TEST(Builtins, LoadAndFly) {
  for (const char* spec :
       {"builtin:hover", "builtin:straight", "builtin:straight:speed=7", "builtin:reactive"}) {
    EXPECT_NE(LoadPolicy(spec, Drone()), nullptr) << spec;
  }
  EXPECT_THAT(LoadError("builtin:teleport"), HasSubstr("unknown built-in"));
  EXPECT_THAT(LoadError("builtin:straight:speed=-1"),
              HasSubstr("expected a positive number after 'speed='"));
  EXPECT_THAT(LoadError("nothing.pt"), HasSubstr("no such file"));
  const Scenario s = Empty();
  const CollisionWorld world(WorldObjects(s), Drone());
  EpisodeConfig config;
  const EpisodeResult straight =
      RunEpisode(s, world, Drone(), *LoadPolicy("builtin:straight:speed=7", Drone()), config, 0);
  EXPECT_TRUE(straight.success);
  EXPECT_NEAR(straight.max_speed, 7.0, 0.5);
  const EpisodeResult hover =
      RunEpisode(s, world, Drone(), *LoadPolicy("builtin:hover", Drone()), config, 0);
  EXPECT_EQ(hover.end, EpisodeEnd::kTimeout);
  EXPECT_LT(hover.max_speed, 0.5);
  const EpisodeResult reactive =
      RunEpisode(s, world, Drone(), *LoadPolicy("builtin:reactive", Drone()), config, 0);
  EXPECT_TRUE(reactive.success);
}

// builtin:reactive takes a part that is not a sphere by the plane at its nearest surface point:
// a wall across the course, floor to ceiling, with a 3 m gap just beside the straight line
// (y from 1 to 4 m; two boxes, bounding radii 7.5 and 5.8 m, which the planner once ignored as
// too large and flew into), is passed through the gap without contact.
TEST(Builtins, ReactiveFindsTheGapInAWall) {
  Scenario s = Empty();
  const Eigen::Quaterniond level = Eigen::Quaterniond::Identity();
  s.obstacles.push_back({"wall/right",
                         Shape::Box(Eigen::Vector3d(0.6, 11.0, 10.0)),
                         "",
                         {},
                         {},
                         MakeStaticMotion(Eigen::Vector3d(15, -4.5, 5), level)});
  s.obstacles.push_back({"wall/left",
                         Shape::Box(Eigen::Vector3d(0.6, 6.0, 10.0)),
                         "",
                         {},
                         {},
                         MakeStaticMotion(Eigen::Vector3d(15, 7.0, 5), level)});
  const CollisionWorld world(WorldObjects(s), Drone());
  EpisodeConfig config;
  const EpisodeResult r =
      RunEpisode(s, world, Drone(), *LoadPolicy("builtin:reactive", Drone()), config, 0);
  EXPECT_TRUE(r.success) << ToString(r.end) << " at " << r.duration << " s, point "
                         << r.contact_point.transpose();
  const EpisodeResult straight =  // the wall is in the way of the straight line
      RunEpisode(s, world, Drone(), *LoadPolicy("builtin:straight", Drone()), config, 0);
  EXPECT_EQ(straight.end, EpisodeEnd::kContact);
}

// Rows of small spheres beside the path fill the planner's nearest slots (36, all within
// 2.4 m); a sphere on the path 4.5 m ahead is the 37th nearest object: flying on at 6 m/s meets
// it in 0.75 s. With 16 slots the planner keeps flying straight at it; with 37 it turns away.
TEST(Builtins, ReactiveSeesAsManyObstaclesAsItsSlots) {
  Scenario s = Empty();
  const Eigen::Quaterniond level = Eigen::Quaterniond::Identity();
  for (int k = 0; k <= 8; ++k)  // x from 6 to 10 m: 36 decoys
    for (double y : {-1.2, 1.2})
      for (double z : {1.5, 3.5})
        s.obstacles.push_back({"decoy/" + std::to_string(s.obstacles.size()),
                               Shape::Sphere(0.15),
                               "",
                               {},
                               {},
                               MakeStaticMotion(Eigen::Vector3d(6 + 0.5 * k, y, z), level)});
  s.obstacles.push_back({"ahead",
                         Shape::Sphere(1.5),
                         "",
                         {},
                         {},
                         MakeStaticMotion(Eigen::Vector3d(14, 0, 2.5), level)});
  const CollisionWorld world(WorldObjects(s), Drone());
  QuadState<double> x;
  x.p_WB = Eigen::Vector3d(8, 0, 2.5);
  x.v_WB = Eigen::Vector3d(6, 0, 0);
  auto wanted = [&](const std::string& spec) {
    const auto p = LoadPolicy(spec, Drone());
    ObservationBuilder builder(p->spec().observation, s, world);
    std::vector<double> o(builder.size());
    builder.Build(x, 0.0, o.data());
    auto state = p->NewEpisode();
    return *AsExpert(*p)->WantedVelocity(o.data(), state.get());
  };
  // The scene as built: the decoys are the 36 nearest, the sphere the next.
  const std::vector<ObjectDistance> nearest = world.Nearest(x.p_WB, x.q_WB, 0.0, 37);
  ASSERT_EQ(nearest.size(), 37u);
  EXPECT_LT(nearest[35].distance, 2.4);
  EXPECT_EQ(world.object(nearest[36].object).id, "ahead");
  EXPECT_NEAR(nearest[36].distance, 4.5, 0.3);  // less the drone body's extent
  const Eigen::Vector3d few = wanted("builtin:reactive");
  EXPECT_NEAR(few.x(), 6.0, 1e-9) << few.transpose();
  EXPECT_NEAR(few.tail<2>().norm(), 0.0, 1e-9) << few.transpose();
  const Eigen::Vector3d many = wanted("builtin:reactive:slots=37");
  // Away from the sphere: the straight line's closest approach, 0 m, becomes more than its
  // radius plus the drone's reach within the planner's horizon.
  const Eigen::Vector3d dir = many.normalized();
  const Eigen::Vector3d to_centre(6, 0, 0);
  const double miss = (to_centre - to_centre.dot(dir) * dir).norm();
  EXPECT_GT(miss, 1.5) << many.transpose();
}

// The candidate_clearance observation component computes, for builtin:reactive's fan, the
// clearance the planner weighs each candidate by: the same slots, the same model.
TEST(Builtins, CandidateClearanceIsWhatTheReactivePlannerWeighs) {
  Scenario s = Empty();
  const Eigen::Quaterniond level = Eigen::Quaterniond::Identity();
  for (int k = 0; k < 30; ++k)
    s.obstacles.push_back({"sphere/" + std::to_string(k),
                           Shape::Sphere(0.3 + 0.05 * (k % 7)),
                           "",
                           {},
                           {},
                           MakeStaticMotion(Eigen::Vector3d(3 + 0.7 * k, 2.5 * std::sin(k * 1.3),
                                                            2.5 + 1.5 * std::cos(k * 0.7)),
                                            level)});
  ObstacleSpec mover{"mover", Shape::Sphere(0.5), "", {}, {}, nullptr};
  mover.motion_spec.type = MotionSpec::Type::kConstantVelocity;
  mover.motion_spec.position = Eigen::Vector3d(8, -4, 2.5);
  mover.motion_spec.velocity = Eigen::Vector3d(0, 2, 0);
  mover.motion = MakeMotion(mover.motion_spec, mover.id);
  s.obstacles.push_back(mover);
  s.obstacles.push_back({"box",
                         Shape::Box(Eigen::Vector3d(1, 3, 2)),
                         "",
                         {},
                         {},
                         MakeStaticMotion(Eigen::Vector3d(12, 1, 2), level)});
  const CollisionWorld world(WorldObjects(s), Drone());
  const auto planner = LoadPolicy("builtin:reactive:slots=48", Drone());
  const ObservationLayout fan = ParseObservationLayout(
      std::string("[{component: candidate_clearance, count: 48, clip: 1000}]"), "test");
  ObservationBuilder planner_obs(planner->spec().observation, s, world);
  FeatureBuilder fan_obs(fan, s, world);
  std::vector<double> o(planner_obs.size()), c(fan_obs.size());
  ASSERT_EQ(c.size(), 135u);
  int safe = 0, unsafe = 0;
  for (int step = 0; step < 20; ++step) {
    QuadState<double> x;
    x.p_WB = Eigen::Vector3d(0.5 * step, 0.3 * std::sin(step), 2.0 + 0.05 * step);
    x.v_WB = Eigen::Vector3d(4, 0.5 * std::cos(step), -0.2);
    const double t = 0.1 * step;
    planner_obs.Build(x, t, o.data());
    fan_obs.Build(x, t, c.data());
    auto state = planner->NewEpisode();
    const std::vector<Expert::VelocityOption> options =
        AsExpert(*planner)->VelocityPreferences(o.data(), state.get());
    ASSERT_EQ(options.size(), c.size());
    for (size_t k = 0; k < c.size(); ++k) {
      if (options[k].preference > 500) {  // kept the margin: 1000 plus a score of a few m/s
        EXPECT_GE(c[k], 0.4) << "step " << step << " candidate " << k;
        ++safe;
      } else {
        EXPECT_NEAR(c[k], options[k].preference, 1e-9) << "step " << step << " candidate " << k;
        ++unsafe;
      }
    }
  }
  EXPECT_GT(safe, 100);  // both kinds are compared
  EXPECT_GT(unsafe, 100);
}

// A level drone at hover: its motors at the hover speeds; and the command that holds its velocity,
// given to the lookahead tests' observations as the command pending.
QuadState<double> Hovering(const Eigen::Vector3d& p, const Eigen::Vector3d& v) {
  QuadState<double> x;
  x.p_WB = p;
  x.v_WB = v;
  x.motor_speeds = Drone().HoverMotorSpeeds();
  return x;
}
Command<double> Hold(const QuadState<double>& x) {
  return TrackAcceleration(Drone().dynamics(), x.q_WB.toRotationMatrix(), Eigen::Vector3d::Zero(),
                           0.0);
}

// builtin:lookahead's path model as its source states it: TrackingPredictor stepped at 50 Hz
// toward c for `duration` s from the state x, `pending` applied first. Calls `visit` with each
// position.
template <typename Visit>
void LookaheadPath(const QuadState<double>& x, const Command<double>& pending,
                   const Eigen::Vector3d& c, double duration, Visit visit) {
  const TrackingPredictor loop(Drone().dynamics(), 4.0, 0.02);
  TrackingPredictor::State s = loop.Start(x, &pending);
  visit(s.p);
  for (int k = 0; k < static_cast<int>(std::lround(duration / 0.02)); ++k) {
    loop.Step(s, c);
    visit(s.p);
  }
}

// builtin:lookahead's path model against the simulator (the independent oracle): the drone flies
// straight at v0 (8, 12, 16 m/s, 3 s of the planner's own loop) and, in half the cases, then turns
// toward a first velocity for 0.2 s (down to the left: at 0.2 s it rolls at the 6 rad/s limit);
// then it flies the loop toward c for 0.9 s through the evaluator's episode (1-step action delay).
// Where it ends, against where the planner's model says (LookaheadFan's first segment, from the
// drone's state, motor speeds and pending command). Measured over these 48 cases: at most
// 0.14 m from steady flight, exact at cruise; from within the turn 15 of 24 within 0.2 m, but up
// to 1.55 m where c reverses the roll: there the rotors reach their lowest speed (logged in a
// temporary build), a limit the linear model leaves out (docs/guide/policies.md). The velocity
// loop alone, which the planner used before, ended 0.21 to 0.55 m off on 18 of the steady cases
// (this test at commit 998d006).
TEST(Builtins, LookaheadPathModelAgainstTheSimulator) {
  Scenario s = Empty();
  s.bounds = AxisBox{Eigen::Vector3d(-5, -50, -50), Eigen::Vector3d(200, 50, 50)};
  s.goal_x = 190;
  s.start.position_min = s.start.position_max = Eigen::Vector3d(0, 0, 5);
  const CollisionWorld world(WorldObjects(s), Drone());
  const ObservationLayout layout = LoadPolicy("builtin:lookahead", Drone())->spec().observation;
  const double deg = M_PI / 180;
  auto dir = [&](double yaw, double climb) {
    return Eigen::Vector3d(std::cos(climb * deg) * std::cos(yaw * deg),
                           std::cos(climb * deg) * std::sin(yaw * deg), std::sin(climb * deg));
  };
  const double box[6] = {-1e3, 1e3, -1e3, 1e3, -1e3, 1e3};
  double worst_steady = 0, worst_turning = 0, cruise = 1e9;
  int cases = 0, close_turning = 0;
  for (double v0 : {8.0, 12.0, 16.0}) {
    for (bool turning : {false, true}) {
      for (const Eigen::Vector3d& c :
           {Eigen::Vector3d(16 * dir(0, 0)), Eigen::Vector3d(13.6 * dir(45, 0)),
            Eigen::Vector3d(16 * dir(60, 0)), Eigen::Vector3d(4.8 * dir(0, 0)),
            Eigen::Vector3d(11.2 * dir(30, 30)), Eigen::Vector3d(8 * dir(-60, -30)),
            Eigen::Vector3d(16 * dir(-90, 0)), Eigen::Vector3d(8 * dir(0, -30))}) {
        EpisodeConfig ec;
        ec.action_delay_steps = 1;
        EpisodeStepper ep(s, world, Drone(), layout, 50.0, ec, 0);
        auto fly = [&](const Eigen::Vector3d& want, int steps) {
          for (int k = 0; k < steps; ++k)
            ep.Step(TrackAcceleration(Drone().dynamics(), ep.state().q_WB.toRotationMatrix(),
                                      4.0 * (want - ep.state().v_WB), 0.0));
        };
        fly(Eigen::Vector3d(v0, 0, 0), 150);
        ASSERT_LT((ep.state().v_WB - Eigen::Vector3d(v0, 0, 0)).norm(), 0.05);
        if (turning) fly(v0 * dir(-40, 15), 10);
        const QuadState<double> x = ep.state();
        ASSERT_TRUE(ep.pending());
        const Command<double> pending = *ep.pending();
        fly(c, 45);
        ASSERT_FALSE(ep.done());
        LookaheadFan model({c}, Drone().dynamics());
        model.See(box, nullptr, 0, x, &pending);
        const double error = (ep.state().p_WB - (x.p_WB + model.first_end(0))).norm();
        double& worst = turning ? worst_turning : worst_steady;
        worst = std::max(worst, error);
        if (turning) close_turning += error < 0.2;
        if (!turning && (c - Eigen::Vector3d(v0, 0, 0)).norm() < 1e-9) cruise = error;
        ++cases;
      }
    }
  }
  std::printf(
      "path model: worst %.3f m steady; turning: %d of 24 within 0.2 m, worst %.3f m; "
      "cruise %.4f m (%d cases)\n",
      worst_steady, close_turning, worst_turning, cruise, cases);
  EXPECT_LT(worst_steady, 0.2);
  EXPECT_GE(close_turning, 14);
  EXPECT_LT(worst_turning, 2.0);
  EXPECT_GT(worst_turning, 1.0);  // the limit stated above is still there
  EXPECT_LT(cruise, 0.01);
}

// builtin:lookahead's first-segment clearance (0.9 s, sampled every 0.1 s) against that model:
// the sphere's surface less the drone's 0.25 m reach, and the bounds at the segment's end less
// their margins (0.5 m, 0.3 m more from the floor). Compared for the candidates whose first
// segment misses the margin (0.4 m): their preference is that clearance.
TEST(Builtins, LookaheadClearanceFollowsItsPathModel) {
  Scenario s = Empty();
  const Eigen::Vector3d centre(6, 0.5, 2.4);
  const double radius = 0.8;
  s.obstacles.push_back({"ahead",
                         Shape::Sphere(radius),
                         "",
                         {},
                         {},
                         MakeStaticMotion(centre, Eigen::Quaterniond::Identity())});
  const CollisionWorld world(WorldObjects(s), Drone());
  const auto planner = LoadPolicy("builtin:lookahead:speed=10", Drone());
  ObservationBuilder builder(planner->spec().observation, s, world);
  std::vector<double> o(builder.size());
  const QuadState<double> x = Hovering(Eigen::Vector3d(0, 0, 2.5), Eigen::Vector3d(6, 1, 0));
  const Command<double> hold = Hold(x);
  builder.Build(x, 0.0, o.data(), &hold);
  auto state = planner->NewEpisode();
  const std::vector<Expert::VelocityOption> options =
      AsExpert(*planner)->VelocityPreferences(o.data(), state.get());
  ASSERT_EQ(options.size(), 225u);  // 5 speeds x 9 headings x 5 climbs
  int compared = 0, by_sphere = 0, escapes = 0;
  for (const Expert::VelocityOption& option : options) {
    if (option.preference >= 0.4) continue;
    double nearest = 1e9;
    Eigen::Vector3d end;
    LookaheadPath(x, hold, option.velocity, 0.9, [&](const Eigen::Vector3d& p) {
      nearest = std::min(nearest, (p - centre).norm());
      end = p;
    });
    const double sphere = nearest - radius - 0.25;
    const double bounds = std::min({end.y() + 9.5, 9.5 - end.y(), end.z() - 0.8, 9.5 - end.z()});
    const double first = std::min(sphere, bounds);
    if (first >= 0.42) {  // kept the margin, refused for its escape: the preference is lower
      EXPECT_LT(option.preference, first) << option.velocity.transpose();
      ++escapes;
      continue;
    }
    // The fan samples its path every 0.1 s, this one every control step.
    EXPECT_NEAR(option.preference, first, 0.02) << option.velocity.transpose();
    ++compared;
    by_sphere += sphere < bounds;
  }
  EXPECT_GT(by_sphere, 10);  // both limits are compared
  EXPECT_GT(compared - by_sphere, 10);
  std::printf("compared %d (%d by the sphere), %d refused for the escape\n", compared, by_sphere,
              escapes);
}

// LookaheadFan's clearances against every segment of every path, with nothing skipped, in 40
// random scenes: the drone at 4 to 14 m/s, 30 sphere obstacles 2 to 14 m ahead moving at up to 9
// m/s (many toward the drone), the fan's 225 candidates at 12 m/s. The oracle samples each first
// segment with TrackingPredictor (every 5 control steps, 0.1 s) and each escape with the velocity
// loop (8 samples of 0.15 s, 5 substeps each), and takes the least over all segments and
// obstacles, as lookahead_fan.h defines them: the values must be the same (LookaheadFan skips the
// runs of a path that an obstacle cannot reach).
TEST(Builtins, LookaheadClearancesAreTheLeastOverEverySegment) {
  const DynamicsParams<double> d = Drone().dynamics();
  const std::vector<Eigen::Vector3d> fan = CandidateFan({12, 10.2, 8.4, 6, 3.6}, 9, 15.0, 5, 15.0);
  LookaheadFan model(fan, d);
  const TrackingPredictor loop(d, 4.0, 0.02);
  struct Ball {
    Eigen::Vector3d rel, v;
    double r;
  };
  unsigned seed = 7;
  auto uniform = [&](double lo, double hi) {
    seed = seed * 1103515245u + 12345u;
    return lo + (hi - lo) * static_cast<double>((seed >> 8) % 100001) / 100000.0;
  };
  const double box[6] = {-10, 100, -9, 9, -3, 7};                // as world_box_distance gives them
  using Path = std::vector<std::pair<Eigen::Vector3d, double>>;  // (position - p now, time)
  std::vector<Ball> balls;
  auto least = [&](const Path& path) {
    const Eigen::Vector3d end = path.back().first;
    double c = std::min(
        {end.y() - (-9 + 0.5), 9 - 0.5 - end.y(), end.z() - (-3 + 0.8), 7 - 0.5 - end.z()});
    for (const Ball& b : balls)
      for (size_t i = 1; i < path.size(); ++i) {
        const Eigen::Vector3d a = b.rel + b.v * path[i - 1].second - path[i - 1].first;
        const Eigen::Vector3d e = b.rel + b.v * path[i].second - path[i].first;
        const Eigen::Vector3d ab = e - a;
        const double t = std::clamp(-a.dot(ab) / ab.squaredNorm(), 0.0, 1.0);
        c = std::min(c, (a + t * ab).norm() - b.r - 0.25);
      }
    return c;
  };
  int escaping = 0, refused = 0, below = 0, wrong = 0;
  for (int scene = 0; scene < 40; ++scene) {
    const QuadState<double> x = Hovering(
        Eigen::Vector3d(0, 0, 3), Eigen::Vector3d(uniform(4, 14), uniform(-2, 2), uniform(-1, 1)));
    const Command<double> hold = Hold(x);
    balls.clear();
    std::vector<double> slots;
    for (int k = 0; k < 30; ++k) {
      Ball b{Eigen::Vector3d(uniform(2, 14), uniform(-7, 7), uniform(-2, 3)),
             Eigen::Vector3d(uniform(-9, 3), uniform(-4, 4), uniform(-2, 2)), uniform(0.2, 1.2)};
      const double dist = b.rel.norm() - b.r;
      if (dist < 0.5) continue;
      balls.push_back(b);
      const Eigen::Vector3d nearest = b.rel * (1.0 - b.r / b.rel.norm());
      const double slot[kFanSlotSize] = {b.rel.x(),   b.rel.y(),   b.rel.z(),  b.r,
                                         b.v.x(),     b.v.y(),     b.v.z(),    dist,
                                         nearest.x(), nearest.y(), nearest.z()};
      slots.insert(slots.end(), slot, slot + kFanSlotSize);
    }
    model.See(box, slots.data(), static_cast<int>(balls.size()), x, &hold);
    for (size_t k = 0; k < fan.size(); ++k) {
      TrackingPredictor::State s = loop.Start(x, &hold);
      const Eigen::Vector3d p0 = s.p;
      Path first{{Eigen::Vector3d::Zero(), 0.0}};
      for (int i = 1; i <= 9; ++i) {
        for (int j = 0; j < 5; ++j) loop.Step(s, fan[k]);
        first.push_back({s.p - p0, 0.1 * i});
      }
      const double c1 = least(first);
      if (std::abs(model.first_clearance(k) - c1) > 1e-12 && wrong++ == 0)
        ADD_FAILURE() << "scene " << scene << " candidate " << k << ": first clearance "
                      << model.first_clearance(k) << ", every segment " << c1;
      if (c1 < 0.4) {
        ++below;
        continue;
      }
      // The escape: the first candidate, from k on, whose second segment keeps 0.25 m; else the
      // best of them.
      double c2 = -1e9;
      for (size_t m = 0; m < fan.size() && c2 < 0.25; ++m) {
        const Eigen::Vector3d c = fan[(k + m) % fan.size()];
        Path second{first.back()};
        Eigen::Vector3d p = first.back().first, v = s.v;
        const double h = 0.15 / 5;
        for (int i = 1; i <= 8; ++i) {
          for (int j = 0; j < 5; ++j) {
            const Eigen::Vector3d e = c - v;
            if (4.0 * e.norm() > 30.0) {
              const Eigen::Vector3d a = e * (30.0 / e.norm());
              p += v * h + 0.5 * a * h * h;
              v += a * h;
            } else {
              p += c * h - e * ((1.0 - std::exp(-4.0 * h)) / 4.0);
              v = c - e * std::exp(-4.0 * h);
            }
          }
          second.push_back({p, second.back().second + 0.15});
        }
        c2 = std::max(c2, least(second));
      }
      const double value = c2 >= 0.25 ? c1 : std::min(c1, c2 + 0.15);
      if (std::abs(model.Value(k) - value) > 1e-9 && wrong++ == 0)
        ADD_FAILURE() << "scene " << scene << " candidate " << k << ": value " << model.Value(k)
                      << ", every segment " << value;
      (c2 >= 0.25 ? escaping : refused) += 1;
    }
  }
  EXPECT_EQ(wrong, 0);
  // Every kind of candidate is compared.
  EXPECT_GT(below, 500);
  EXPECT_GT(escaping, 500);
  EXPECT_GT(refused, 20);
  std::printf("%d candidates below the margin, %d with an escape, %d refused for it\n", below,
              escaping, refused);
}

// A wall across the whole course, its face 8 m ahead (the planner takes it as the plane at its
// nearest point). Toward it at 4 m/s, the 8 m/s straight candidate keeps the margin over its first
// segment (by the model above), but no second candidate flown from where it leaves the drone
// can: builtin:lookahead refuses it and flies on slower.
Scenario WallAhead() {
  Scenario s = Empty();
  s.obstacles.push_back(
      {"wall",
       Shape::Box(Eigen::Vector3d(0.6, 20.0, 10.0)),
       "",
       {},
       {},
       MakeStaticMotion(Eigen::Vector3d(8.3, 0, 5), Eigen::Quaterniond::Identity())});
  return s;
}

TEST(Builtins, LookaheadRefusesACandidateItCannotLeave) {
  const Scenario s = WallAhead();
  const CollisionWorld world(WorldObjects(s), Drone());
  const QuadState<double> x = Hovering(Eigen::Vector3d(0, 0, 2.5), Eigen::Vector3d(4, 0, 0));
  const Command<double> hold = Hold(x);
  const auto planner = LoadPolicy("builtin:lookahead:speed=8", Drone());
  ObservationBuilder builder(planner->spec().observation, s, world);
  std::vector<double> o(builder.size());
  builder.Build(x, 0.0, o.data(), &hold);
  auto state = planner->NewEpisode();
  const std::vector<Expert::VelocityOption> options =
      AsExpert(*planner)->VelocityPreferences(o.data(), state.get());
  const Eigen::Vector3d wanted = *AsExpert(*planner)->WantedVelocity(o.data(), state.get());
  EXPECT_LT(wanted.x(), 6.5) << wanted.transpose();
  EXPECT_GT(wanted.x(), 1.0) << wanted.transpose();  // it still flies on
  const Eigen::Vector3d straight(8, 0, 0);
  double farthest = 0;
  LookaheadPath(x, hold, straight, 0.9,
                [&](const Eigen::Vector3d& p) { farthest = std::max(farthest, p.x()); });
  EXPECT_GT(8.0 - farthest - 0.25, 0.4);  // the first segment alone keeps the margin
  bool seen = false;
  for (const Expert::VelocityOption& option : options) {
    if ((option.velocity - straight).norm() > 1e-9) continue;
    seen = true;
    // Refused for its second segment: from the first one's end (about 5.8 m on, at 7.8 m/s) even
    // the slowest, widest candidate closes in on the wall by 2.9 m more.
    EXPECT_LT(option.preference, -0.5);
    EXPECT_GT(option.preference, -1.5);
  }
  EXPECT_TRUE(seen);
}

// candidate_clearance with `model: lookahead` at these speeds, from the 160 nearest obstacles not
// more than 1 m behind (as builtin:lookahead:behind=1 sees them), clipped at 50 m.
ObservationLayout LookaheadClearances(const std::vector<double>& speeds) {
  ObservationLayout layout;
  layout.name = "custom";
  component::CandidateClearance fan;
  fan.count = 160;
  fan.speeds = speeds;
  fan.model = component::CandidateClearance::Model::kLookahead;
  fan.behind = 1;
  fan.clip = 50;
  layout.components.push_back(fan);
  return layout;
}

// The observation of `planner` and the values of `layout` in scene s, hovering at p with velocity
// v, 1 s into the episode.
std::pair<std::vector<double>, std::vector<double>> PlannerAndClearances(
    const Policy& planner, const ObservationLayout& layout, const Scenario& s,
    const Eigen::Vector3d& p, const Eigen::Vector3d& v) {
  const CollisionWorld world(WorldObjects(s), Drone());
  ObservationBuilder plan_obs(planner.spec().observation, s, world);
  FeatureBuilder obs(layout, s, world);
  std::vector<double> o(plan_obs.size()), values(obs.size());
  const QuadState<double> x = Hovering(p, v);
  const Command<double> hold = Hold(x);
  plan_obs.Build(x, 1.0, o.data(), &hold);
  obs.Build(x, 1.0, values.data(), &hold);
  return {o, values};
}

// candidate_clearance's `model: lookahead` carries builtin:lookahead's rule: a candidate's value
// keeps 0.4 m exactly when the planner takes it as safe; a candidate the planner refuses has its
// first clearance as value when that breaks the margin (equal to the planner's preference, whose
// first clearances the test above checks), or else its escape (the planner's preference then)
// plus 0.15 m. Checked on states in the wall test's scene and in a generated hard scene.
void ExpectLookaheadClearancesCarryTheRule(const std::string& policy,
                                           const std::vector<double>& speeds) {
  SCOPED_TRACE(policy);
  const Scenario wall = WallAhead();
  GenerateOptions generate;
  generate.seed = 7;
  const Scenario hard = GenerateScenario(LoadLevelByName("hard"), generate);
  const auto planner = LoadPolicy(policy, Drone());
  const ObservationLayout layout = LookaheadClearances(speeds);  // the planner's speeds
  int safe = 0, refused_first = 0, refused_escape = 0;
  auto check = [&](const Scenario& s, const Eigen::Vector3d& p, const Eigen::Vector3d& v) {
    const auto [o, values] = PlannerAndClearances(*planner, layout, s, p, v);
    auto state = planner->NewEpisode();
    const auto options = AsExpert(*planner)->VelocityPreferences(o.data(), state.get());
    ASSERT_EQ(options.size(), values.size());
    for (size_t k = 0; k < options.size(); ++k) {
      const double pref = options[k].preference, value = values[k];
      if (pref >= 500) {  // 1000 + its score (a few m/s either way): the planner deems it safe
        EXPECT_GE(value, 0.4) << k;
        ++safe;
      } else if (std::abs(value - pref) < 1e-12) {
        EXPECT_LT(value, 0.4) << k;
        ++refused_first;
      } else {
        // min(c1, c2 + 0.15) against the planner's min(c1, c2), with c1 >= 0.4 > c2 + 0.15
        EXPECT_NEAR(value, pref + 0.15, 1e-12) << k;
        ++refused_escape;
      }
    }
  };
  check(wall, Eigen::Vector3d(0, 0, 2.5), Eigen::Vector3d(4, 0, 0));
  for (double px : {4.0, 12.0, 20.0, 28.0, 36.0})
    check(hard, Eigen::Vector3d(px, 0.5, 2.5), Eigen::Vector3d(7, 0.5, 0));
  EXPECT_GT(safe, 50);  // every case is met
  EXPECT_GT(refused_first, 50);
  EXPECT_GT(refused_escape, 10);
}

TEST(Builtins, LookaheadClearanceComponentCarriesThePlannersRule) {
  ExpectLookaheadClearancesCarryTheRule("builtin:lookahead:speed=8,behind=1",
                                        {8 * 1.0, 8 * 0.85, 8 * 0.7, 8 * 0.5, 8 * 0.3});
  // With a sixth, slower speed (`slow`), the component given the same six speeds.
  ExpectLookaheadClearancesCarryTheRule("builtin:lookahead:speed=12,behind=1,slow=2",
                                        {12 * 1.0, 12 * 0.85, 12 * 0.7, 12 * 0.5, 12 * 0.3, 2.0});
}

// `slow` adds 45 candidates (the fan's 9 headings x 5 climbs) at that speed after the 225 of the
// plain fan, which keep their order.
TEST(Builtins, LookaheadSlowAddsASixthSpeed) {
  const Scenario s = WallAhead();
  const CollisionWorld world(WorldObjects(s), Drone());
  const QuadState<double> x = Hovering(Eigen::Vector3d(0, 0, 2.5), Eigen::Vector3d(4, 0, 0));
  const Command<double> hold = Hold(x);
  const auto plain = LoadPolicy("builtin:lookahead:speed=8", Drone());
  const auto slow = LoadPolicy("builtin:lookahead:speed=8,slow=1.5", Drone());
  ObservationBuilder builder(plain->spec().observation, s, world);
  std::vector<double> o(builder.size());
  builder.Build(x, 0.0, o.data(), &hold);
  auto a = plain->NewEpisode(), b = slow->NewEpisode();
  const auto p = AsExpert(*plain)->VelocityPreferences(o.data(), a.get());
  const auto q = AsExpert(*slow)->VelocityPreferences(o.data(), b.get());
  ASSERT_EQ(p.size(), 225u);
  ASSERT_EQ(q.size(), 270u);
  for (size_t k = 0; k < p.size(); ++k) EXPECT_EQ(p[k].velocity, q[k].velocity) << k;
  for (size_t k = p.size(); k < q.size(); ++k) EXPECT_NEAR(q[k].velocity.norm(), 1.5, 1e-12) << k;
}

// `gate` holds the slow speed back: the gated planner flies what the plain one flies, except
// where that is a slow candidate while some faster one's candidate_clearance value (the oracle,
// computed by the observation component) reaches the gate; there it flies the plain planner's
// fallback, the refused candidate of the largest clearance. Its preferences rank what it flies
// first. Checked on states in the wall test's scene and in a generated hard scene.
TEST(Builtins, LookaheadGateFliesTheSlowSpeedOnlyBelowIt) {
  const std::string plain_spec = "builtin:lookahead:speed=12,behind=1,slow=2";
  const auto plain = LoadPolicy(plain_spec, Drone());
  // Near the wall the faster candidates' values fall to 0.36-0.38 m where only slow ones are safe.
  const double gate = 0.375;
  const auto gated = LoadPolicy(plain_spec + ",gate=0.375", Drone());
  const ObservationLayout layout =
      LookaheadClearances({12 * 1.0, 12 * 0.85, 12 * 0.7, 12 * 0.5, 12 * 0.3, 2.0});
  const size_t kFast = 225;
  int plain_choice = 0, slow_passed_over = 0, slow_open = 0, slow_shut = 0;
  auto check = [&](const Scenario& s, const Eigen::Vector3d& p, const Eigen::Vector3d& v) {
    const auto [o, values] = PlannerAndClearances(*plain, layout, s, p, v);
    auto a = plain->NewEpisode(), b = gated->NewEpisode();
    const auto u = AsExpert(*plain)->VelocityPreferences(o.data(), a.get());
    const auto g = AsExpert(*gated)->VelocityPreferences(o.data(), b.get());
    const Eigen::Vector3d flown_plain = *AsExpert(*plain)->WantedVelocity(o.data(), a.get());
    const Eigen::Vector3d flown = *AsExpert(*gated)->WantedVelocity(o.data(), b.get());
    ASSERT_EQ(u.size(), values.size());
    ASSERT_EQ(g.size(), values.size());
    auto argmax = [](const std::vector<Expert::VelocityOption>& options, size_t end, double below) {
      size_t best = end;
      for (size_t k = 0; k < end; ++k)
        if (options[k].preference < below &&
            (best == end || options[k].preference > options[best].preference))
          best = k;
      return best;
    };
    const size_t top_plain = argmax(u, u.size(), 1e18), top = argmax(g, g.size(), 1e18);
    EXPECT_EQ(u[top_plain].velocity, flown_plain);
    EXPECT_EQ(g[top].velocity, flown);  // the gated preferences rank what it flies first
    const double best_fast_value = *std::max_element(values.begin(), values.begin() + kFast);
    if (top_plain < kFast || u[top_plain].preference < 500) {
      // a faster candidate, or a refused one: no safe slow candidate is flown, none is held back
      EXPECT_EQ(flown, flown_plain);
      ++plain_choice;
    } else if (u[argmax(u, kFast, 1e18)].preference >= 500) {
      // a safe slow candidate scored above the faster safe ones: the best of those is flown
      EXPECT_EQ(flown, u[argmax(u, kFast, 1e18)].velocity);
      ++slow_passed_over;
    } else if (best_fast_value < gate) {
      EXPECT_EQ(flown, flown_plain);
      ++slow_open;
    } else {
      EXPECT_EQ(flown, u[argmax(u, u.size(), 500)].velocity);
      ++slow_shut;
    }
  };
  const Scenario wall = WallAhead();
  for (double px : {0.0, 2.0, 4.0, 4.5, 5.0, 5.5})
    for (double vx : {1.0, 2.0, 3.0, 4.0, 5.0, 7.0})
      check(wall, Eigen::Vector3d(px, 0, 2.5), Eigen::Vector3d(vx, 0, 0));
  GenerateOptions generate;
  generate.seed = 7;
  const Scenario hard = GenerateScenario(LoadLevelByName("hard"), generate);
  for (double px : {4.0, 12.0, 20.0, 28.0, 36.0})
    for (double vx : {3.0, 7.0})
      check(hard, Eigen::Vector3d(px, 0.5, 2.5), Eigen::Vector3d(vx, 0.5, 0));
  std::printf("the plain choice %d; a safe slow one passed over %d, flown %d, held back %d\n",
              plain_choice, slow_passed_over, slow_open, slow_shut);
  EXPECT_GT(plain_choice, 0);  // every case is met
  EXPECT_GT(slow_passed_over, 0);
  EXPECT_GT(slow_open, 0);
  EXPECT_GT(slow_shut, 0);
}

TEST(Builtins, OptionsAreCheckedByName) {
  EXPECT_EQ(LoadPolicy("builtin:reactive:speed=4,slots=32", Drone())->spec().name,
            "reactive (4 m/s, 32 slots)");
  EXPECT_EQ(LoadPolicy("builtin:reactive:slots=16", Drone())->spec().name, "reactive (6 m/s)");
  EXPECT_THAT(LoadError("builtin:reactive:slots=0"),
              HasSubstr("expected a positive number after 'slots='"));
  EXPECT_THAT(LoadError("builtin:reactive:slots=2.5"), HasSubstr("slots must be a whole number"));
  EXPECT_THAT(LoadError("builtin:reactive:slots=257"), HasSubstr("from 1 to 256"));
  EXPECT_THAT(LoadError("builtin:reactive:speed=4,speed=5"), HasSubstr("'speed' given twice"));
  EXPECT_THAT(LoadError("builtin:reactive:range=3"),
              HasSubstr("expected options 'speed=<number>', 'slots=<number>' (comma-separated), "
                        "found 'range=3'"));
  EXPECT_THAT(LoadError("builtin:straight:slots=3"), HasSubstr("found 'slots=3'"));
  EXPECT_EQ(LoadPolicy("builtin:lookahead", Drone())->spec().name, "lookahead (16 m/s, 160 slots)");
  EXPECT_THAT(LoadError("builtin:lookahead:slots=300"), HasSubstr("from 1 to 256"));
  EXPECT_EQ(LoadPolicy("builtin:lookahead:behind=1.5", Drone())->spec().name,
            "lookahead (16 m/s, 160 slots, none more than 1.5 m behind)");
  EXPECT_THAT(LoadError("builtin:lookahead:behind=-1"),
              HasSubstr("expected a positive number after 'behind='"));
  EXPECT_THAT(LoadError("builtin:reactive:behind=1"), HasSubstr("found 'behind=1'"));
  EXPECT_EQ(LoadPolicy("builtin:lookahead:speed=17,slow=2.5", Drone())->spec().name,
            "lookahead (17 m/s, down to 2.5 m/s, 160 slots)");
  EXPECT_THAT(LoadError("builtin:lookahead:speed=10,slow=3"),
              HasSubstr("slow must be below the fan's slowest speed, 3 m/s (0.3 x speed)"));
  EXPECT_THAT(LoadError("builtin:reactive:slow=1"), HasSubstr("found 'slow=1'"));
  EXPECT_EQ(LoadPolicy("builtin:lookahead:speed=17,slow=2.5,gate=0.15", Drone())->spec().name,
            "lookahead (17 m/s, down to 2.5 m/s below 0.15 m, 160 slots)");
  EXPECT_THAT(LoadError("builtin:lookahead:gate=0.1"), HasSubstr("gate needs slow"));
  EXPECT_THAT(LoadError("builtin:lookahead:speed=17,slow=2.5,gate=0.4"),
              HasSubstr("gate must be below the planner's margin, 0.4 m"));
}

TEST(Builtins, ReplayPlaysTheFileAndHoldsTheLastRow) {
  const auto p = LoadPolicy(
      "replay:" + std::string(DODGE_SOURCE_DIR) + "/assets/examples/pitch_forward.csv", Drone());
  auto state = p->NewEpisode();
  const Command<double> first = p->Act(nullptr, state.get());
  Command<double> last = first;
  for (int k = 0; k < 500; ++k) last = p->Act(nullptr, state.get());
  EXPECT_GT(first.collective_thrust, 0.0);
  const Command<double> again = p->Act(nullptr, state.get());
  EXPECT_EQ(again.collective_thrust, last.collective_thrust);
}

TEST(TorchScript, AModuleMadeHereRunsAnEpisode) {
  testing::TempDir dir;
  const std::string file =
      SaveModule(dir, "hover.pt", R"(
def forward(self, obs):
    z = obs[:, 2:3]
    vz = obs[:, 5:6]
    thrust = 9.8066 + 3.0 * (1.0 - z) - 2.0 * vz
    return torch.cat([thrust, obs[:, 0:3] * 0.0], 1)
)",
                 Meta("torch hover", "ctbr", false, 6,
                      R"("action_delay_steps": 0, "vehicle_assumed": {"mass_kg": 0.752},)"));
  const auto p = LoadPolicy(file, Drone());
  EXPECT_EQ(p->spec().name, "torch hover");
  EXPECT_EQ(p->spec().observation.Size(), 6u);
  EXPECT_EQ(*p->spec().action_delay_steps, 0);
  EXPECT_EQ(*p->spec().vehicle_mass, 0.752);
  const Scenario s = Empty();
  const CollisionWorld world(WorldObjects(s), Drone());
  EpisodeConfig config;
  config.action_delay_steps = 0;
  config.record = true;
  const EpisodeResult r = RunEpisode(s, world, Drone(), *p, config, 0);
  EXPECT_EQ(r.end, EpisodeEnd::kTimeout);
  EXPECT_NEAR(r.steps.back().state.p_WB.z(), 1.0, 0.05);
  EXPECT_EQ(r.policy_calls, 1500);
}

TEST(TorchScript, RecurrentStateIsCarriedAndResetPerEpisode) {
  testing::TempDir dir;
  const std::string file =
      SaveModule(dir, "counter.pt", R"(
def forward(self, obs, state: List[Tensor]):
    count = state[0] + 1.0
    out = torch.cat([obs[:, 0:1] * 0.0 + 9.8066, count[0], obs[:, 0:2] * 0.0], 1)
    return out, [count]
)",
                 Meta("counter", "ctbr", true, 6, R"("state_shapes": [[1, 1, 1]],)"));
  const auto p = LoadPolicy(file, Drone());
  EXPECT_TRUE(p->spec().recurrent);
  const std::vector<double> obs(6, 0.0);
  auto a = p->NewEpisode();
  EXPECT_EQ(p->Act(obs.data(), a.get()).w_cmd_B.x(), 1.0);
  EXPECT_EQ(p->Act(obs.data(), a.get()).w_cmd_B.x(), 2.0);
  EXPECT_EQ(p->Act(obs.data(), a.get()).w_cmd_B.x(), 3.0);
  auto b = p->NewEpisode();  // a new episode starts from a zero state
  EXPECT_EQ(p->Act(obs.data(), b.get()).w_cmd_B.x(), 1.0);
}

TEST(TorchScript, FastPathOnlyWhenItAgreesWithForward) {
  // A module that looks like a trained teacher (its type name and buffers) but whose forward
  // computes something else: the load-time comparison keeps the TorchScript interpreter.
  testing::TempDir dir;
  torch::jit::Module m("DodgebenchTeacher");
  m.register_buffer("obs_mean", torch::zeros({6}));
  m.register_buffer("obs_std", torch::ones({6}));
  m.register_buffer("thrust_hover", torch::tensor({9.8f}));
  m.register_buffer("thrust_scale", torch::tensor({30.0f}));
  m.register_buffer("rate_scale", torch::tensor({6.0f, 6.0f, 2.0f}));
  m.register_buffer("pi0_w", torch::ones({4, 6}));
  m.register_buffer("pi0_b", torch::zeros({4}));
  m.define(
      "\ndef forward(self, obs):\n    return torch.cat([obs[:, 0:1] * 0.0 + 9.0, obs[:, 0:3]], "
      "1)\n");
  torch::jit::ExtraFilesMap extra{{"dodgebench.json", Meta("lookalike")}};
  m.save(dir.File("lookalike.pt"), extra);
  const auto p = LoadPolicy(dir.File("lookalike.pt"), Drone());
  EXPECT_EQ(p->spec().runtime, "");
  const std::vector<double> obs = {1, 2, 3, 4, 5, 6};
  auto state = p->NewEpisode();
  EXPECT_EQ(p->Act(obs.data(), state.get()).collective_thrust, 9.0);
  // Wrong shapes (a 5-input layer for 6 observations) or missing buffers: still loads, on the
  // interpreter, instead of running mismatched products.
  m.register_buffer("pi0_w", torch::ones({4, 5}));
  m.save(dir.File("shapes.pt"), extra);
  EXPECT_EQ(LoadPolicy(dir.File("shapes.pt"), Drone())->spec().runtime, "");
  torch::jit::Module bare("DodgebenchStudent");
  bare.define(
      "\ndef forward(self, obs):\n    return torch.cat([obs[:, 0:1] * 0.0 + 9.0, obs[:, 0:3]], "
      "1)\n");
  bare.save(dir.File("bare.pt"), extra);
  EXPECT_EQ(LoadPolicy(dir.File("bare.pt"), Drone())->spec().runtime, "");
}

TEST(TorchScript, MismatchesFailAtLoadTime) {
  testing::TempDir dir;
  const std::string code = "\ndef forward(self, obs):\n    return obs[:, 0:4]\n";
  EXPECT_THAT(LoadError(SaveModule(dir, "a.pt", code, Meta("a", "rotor_thrusts"))),
              HasSubstr("declares action 'rotor_thrusts'; the benchmark offers 'ctbr'"));
  EXPECT_THAT(LoadError(SaveModule(dir, "b.pt", code, Meta("b", "ctbr", false, 7))),
              HasSubstr("declares obs_dim 7; its observation layout gives 6 values"));
  EXPECT_THAT(LoadError(SaveModule(
                  dir, "c.pt", "\ndef forward(self, obs):\n    return obs[:, 0:3]\n", Meta("c"))),
              HasSubstr("forward returned shape [1, 3]; expected [1, 4]"));
  EXPECT_THAT(LoadError(SaveModule(dir, "d.pt", code, "{\"format\": \"other/2\"}")),
              HasSubstr("expected format 'dodgebench-policy/1'"));
  EXPECT_THAT(LoadError(SaveModule(dir, "e.pt", code, Meta("e", "ctbr", true))),
              HasSubstr("a recurrent policy needs 'state_shapes'"));
  EXPECT_THAT(LoadError(SaveModule(dir, "h.pt", code,
                                   Meta("h", "ctbr", false, 6, "\"static_map\": true,"))),
              HasSubstr("a TorchScript network cannot query the static map"));
  EXPECT_THAT(
      LoadError(SaveModule(dir, "i.pt", code, Meta("i", "ctbr", false, 6, "\"static_map\": 2,"))),
      HasSubstr("static_map must be true or false"));
  torch::jit::Module bare("Bare");
  bare.define(code);
  bare.save(dir.File("f.pt"));
  EXPECT_THAT(LoadError(dir.File("f.pt")), HasSubstr("no dodgebench.json inside"));
  dir.Write("g.pt", "not a zip");
  EXPECT_THAT(LoadError(dir.File("g.pt")),
              HasSubstr("not a TorchScript archive LibTorch can load"));
}

TEST(TorchScript, DodgeDronesOwnBaselineLoadsWithItsDiameterLayout) {
  const std::string file =
      std::string(DODGE_TEST_DATA_DIR) + "/policies/dodgedrone_ppo_iter00800.pt";
  const auto p = LoadPolicy(file, Drone());
  const PolicySpec& spec = p->spec();
  EXPECT_EQ(spec.observation.Size(), 55u);
  ASSERT_EQ(spec.observation.components.size(), 4u);
  const auto& obstacles = std::get<component::Obstacles>(spec.observation.components[3]);
  EXPECT_EQ(obstacles.fields[1], ObstacleField::kDiameter);
  EXPECT_FALSE(obstacles.pad_beyond_range);
  EXPECT_EQ(*spec.action_delay_steps, 1);
  EXPECT_EQ(*spec.vehicle_mass, 0.752);
  // In the pre-release hard scene it was trained in: finite commands within its range.
  const Scenario s = SuiteScenario(LoadSuiteByName("dodgedrone-prerelease"), 0).scenario;
  const CollisionWorld world(WorldObjects(s), Drone());
  EpisodeConfig config;
  config.record = true;
  const EpisodeResult r = RunEpisode(s, world, Drone(), *p, config, 0);
  EXPECT_NE(r.end, EpisodeEnd::kPolicyError) << r.error;
  ASSERT_FALSE(r.steps.empty());
  for (const auto& st : r.steps) {
    ASSERT_GE(st.command.collective_thrust, 0.0);
    ASSERT_LE(st.command.collective_thrust, 65.17);
    ASSERT_LE(st.command.w_cmd_B.cwiseAbs().maxCoeff(), 6.0 + 1e-6);
  }
}

TEST(Plugin, TheExampleCPluginFliesAndAWrongAbiIsRefused) {
  const auto p =
      LoadPolicy(std::string("plugin:") + DODGE_PLUGIN_DIR + "/libexample_policy.so", Drone());
  EXPECT_EQ(p->spec().name, "example C plugin");
  EXPECT_EQ(p->spec().observation.Size(), 15u);
  const Scenario s = Empty();
  const CollisionWorld world(WorldObjects(s), Drone());
  EpisodeConfig config;
  const EpisodeResult r = RunEpisode(s, world, Drone(), *p, config, 0);
  EXPECT_TRUE(r.success) << ToString(r.end);
  EXPECT_NEAR(*r.time_to_finish, 21.0, 2.0);  // 60 m at 3 m/s after a climb
  EXPECT_THAT(LoadError(std::string("plugin:") + DODGE_PLUGIN_DIR + "/libexample_policy_v99.so"),
              HasSubstr("built for ABI version 99; this benchmark offers version 1"));
  EXPECT_THAT(LoadError("plugin:/nonexistent/libx.so"), HasSubstr("cannot load"));
}

// A plug-in that declares the static map gets it through the C ABI, answering as the map does.
TEST(Plugin, AMapPluginQueriesTheStaticMapThroughTheCAbi) {
  const std::string dir = std::string("plugin:") + DODGE_PLUGIN_DIR;
  const auto p = LoadPolicy(dir + "/libmap_policy.so", Drone());
  EXPECT_TRUE(p->spec().static_map);
  EXPECT_EQ(std::string(ToString(Privilege(p->spec()))), "+map");
  // A static sphere ahead, a static one aside, a moving one between the drone and the first.
  Scenario sc = testing::Spheres({{{5, 0, 1}, 0.5}, {{1, 3, 1}, 0.25}}, {{{2, 0, 1}, {0, 1, 0}}});
  const StaticMap map(sc, Drone());
  const Eigen::Vector3d position(0, 0.2, 1);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  const double obs[7] = {position.x(), position.y(), position.z(), q.w(), q.x(), q.y(), q.z()};
  auto state = p->NewEpisode();
  ASSERT_NE(state, nullptr);
  state->map = &map;
  const Command<double> c = p->Act(obs, state.get());
  const std::vector<ObjectDistance> nearest = map.Nearest(position, q, 2);
  ASSERT_EQ(nearest.size(), 2u);
  EXPECT_EQ(c.collective_thrust, nearest[0].distance);
  EXPECT_EQ(c.w_cmd_B.x(), 2.0);
  const auto ray = map.Ray(position, position + Eigen::Vector3d(10, 0, 0));
  ASSERT_TRUE(ray.has_value());
  EXPECT_EQ(c.w_cmd_B.y(), ray->distance);
  EXPECT_EQ(c.w_cmd_B.z(), 2.0);  // the two static spheres, not the moving one
  // In an episode the evaluator gives it the map each step.
  sc.start.position_min = sc.start.position_max = Eigen::Vector3d(0, 0, 5);
  sc.time_limit = 0.1;
  const CollisionWorld world(WorldObjects(sc), Drone());
  const EpisodeResult r = RunEpisode(sc, world, Drone(), *p, EpisodeConfig{}, 0, &map);
  EXPECT_NE(r.end, EpisodeEnd::kPolicyError) << r.error;
  // Metadata and exports must agree.
  EXPECT_THAT(LoadError(dir + "/libmap_policy_unexported.so"),
              HasSubstr("static_map: true, but the plugin does not export "
                        "dodgebench_policy_act_map"));
  EXPECT_THAT(LoadError(dir + "/libmap_policy_undeclared.so"),
              HasSubstr("its metadata does not say static_map: true"));
}

}  // namespace
}  // namespace dodge
