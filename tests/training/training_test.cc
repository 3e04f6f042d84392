// Training: the action map, the reward against an independent geometric oracle, the vectorised
// environments (determinism for any thread count, episode boundaries, the curriculum), GAE
// against a hand computation, and short PPO and DAgger runs whose archives the evaluator loads.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <sstream>

#include "../evaluation/test_files.h"
#include "../physics/collision_oracle.h"
#include "dodge/evaluation/generator.h"
#include "dodge/physics/errors.h"
#include "dodge/policies/expert.h"
#include "dodge/policies/load.h"
#include "dodge/training/archive_metadata.h"
#include "dodge/training/env.h"
#include "dodge/training/train.h"

namespace dodge {
namespace {

using ::testing::HasSubstr;

const VehicleParams& Drone() {
  static const VehicleParams v = VehicleParams::Preset("dodgedrone");
  return v;
}

// An archive loaded on the TorchScript interpreter (DODGEBENCH_TORCHSCRIPT_ONLY=1), to compare
// with the Eigen fast path LoadPolicy picks.
std::shared_ptr<const Policy> LoadInterpreted(const std::string& file) {
  setenv("DODGEBENCH_TORCHSCRIPT_ONLY", "1", 1);
  auto policy = LoadNetworkPolicy(file);
  unsetenv("DODGEBENCH_TORCHSCRIPT_ONLY");
  return policy;
}

TEST(ActionMap, HoverAtZeroAndRoundTrip) {
  const ActionMap m = ActionMap::ForVehicle(Drone());
  const float zero[4] = {0, 0, 0, 0};
  const Command<double> hover = m.ToCommand(zero);
  EXPECT_DOUBLE_EQ(hover.collective_thrust, Drone().dynamics().gravity);
  const float full[4] = {1, -1, 0.5f, 2.0f};  // the last one is clipped
  const Command<double> c = m.ToCommand(full);
  EXPECT_NEAR(c.collective_thrust, Drone().dynamics().collective_thrust_max, 1e-9);
  EXPECT_DOUBLE_EQ(c.w_cmd_B.x(), -Drone().dynamics().body_rate_limit.x());
  EXPECT_DOUBLE_EQ(c.w_cmd_B.z(), Drone().dynamics().body_rate_limit.z());
  for (float a0 : {-0.1f, 0.0f, 0.3f, 0.9f}) {
    const float a[4] = {a0, 0.25f, -0.75f, 0.1f};
    const auto back = m.FromCommand(m.ToCommand(a));
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(back[static_cast<size_t>(k)], a[k], 1e-6) << k;
  }
}

Scenario OneSphere(const Eigen::Vector3d& centre, const Eigen::Vector3d& velocity, double r) {
  Scenario s;
  s.name = "one sphere";
  s.bounds = AxisBox{Eigen::Vector3d(-5, -10, 0), Eigen::Vector3d(65, 10, 10)};
  s.start.position_min = s.start.position_max = Eigen::Vector3d(0, 0, 1);
  s.goal_x = 60;
  s.time_limit = 30;
  ObstacleSpec o{"ball", Shape::Sphere(r), "", {}, {}, nullptr};
  o.motion_spec.type = MotionSpec::Type::kConstantVelocity;
  o.motion_spec.position = centre;
  o.motion_spec.velocity = velocity;
  o.motion = MakeMotion(o.motion_spec, "test");
  s.obstacles.push_back(o);
  return s;
}

// The velocity action against the physics: the commanded velocity is what the drone reaches.
TEST(ActionMap, VelocityActionFliesTheWantedVelocity) {
  ActionConfig ac;
  ac.mode = ActionConfig::Mode::kVelocity;
  ac.velocity_centre = Eigen::Vector3d(6, 0, 0);
  ac.velocity_scale = Eigen::Vector3d(6, 6, 3);
  const ActionMap m = ActionMap::ForVehicle(Drone(), ac);
  EXPECT_EQ(m.size(), 3);
  QuadState<double> rest;
  const double g = Drone().dynamics().gravity;
  // v* = 0 at rest, upright: hover thrust, no rates.
  const float stop[3] = {-1, 0, 0};
  const Command<double> hover = m.ToCommand(stop, rest);
  EXPECT_NEAR(hover.collective_thrust, g, 1e-12);
  EXPECT_NEAR(hover.w_cmd_B.norm(), 0.0, 1e-12);
  // v* = (6, 0, 0): nose down (positive pitch rate tilts body z toward +x), no roll.
  const float ahead[3] = {0, 0, 0};
  const Command<double> go = m.ToCommand(ahead, rest);
  EXPECT_GT(go.w_cmd_B.y(), 0.5);
  EXPECT_NEAR(go.w_cmd_B.x(), 0.0, 1e-12);
  EXPECT_GT(go.collective_thrust, 0.0);
  EXPECT_LE(go.collective_thrust, g + 1e-12);
  // Closed loop through the evaluator's episode (1-step delay): the velocity settles at v*.
  Scenario s = OneSphere(Eigen::Vector3d(50, 8, 8), Eigen::Vector3d::Zero(), 0.1);
  s.start.position_min = s.start.position_max = Eigen::Vector3d(0, 0, 3);
  const CollisionWorld world(WorldObjects(s), Drone());
  EpisodeConfig ec;
  ec.action_delay_steps = 1;
  EpisodeStepper ep(s, world, Drone(), ObservationPreset("teacher-v1"), 50.0, ec, 0);
  const Eigen::Vector3d v_want(3.0, 1.5, 0.6);  // a = (v* - centre) / scale
  const float a[3] = {-0.5f, 0.25f, 0.2f};
  const std::array<float, 3> back = m.FromWantedVelocity(v_want);
  for (size_t k = 0; k < 3; ++k) EXPECT_FLOAT_EQ(back[k], a[k]) << k;
  EXPECT_EQ(m.FromWantedVelocity(Eigen::Vector3d(30, -30, 0))[0], 1.0f);  // clipped
  EXPECT_EQ(m.FromWantedVelocity(Eigen::Vector3d(30, -30, 0))[1], -1.0f);
  for (int k = 0; k < 150 && !ep.done(); ++k) ep.Step(m.ToCommand(a, ep.state()));
  ASSERT_FALSE(ep.done());
  EXPECT_LT((ep.state().v_WB - v_want).norm(), 0.1) << ep.state().v_WB.transpose();
  const double yaw = std::atan2(ep.state().q_WB.toRotationMatrix()(1, 0),
                                ep.state().q_WB.toRotationMatrix()(0, 0));
  EXPECT_NEAR(yaw, 0.0, 0.01);
}

// The candidates action: the fan's order and values, the nearest-candidate inverse, and an index
// flown through the evaluator's episode settles at its candidate.
TEST(ActionMap, CandidatesActionFliesItsCandidate) {
  ActionConfig ac;
  ac.mode = ActionConfig::Mode::kCandidates;
  const ActionMap m = ActionMap::ForVehicle(Drone(), ac);
  EXPECT_EQ(m.size(), 1);
  ASSERT_EQ(m.network_outputs(), 135);
  const double deg = M_PI / 180;
  auto dir = [&](double yaw, double climb) {
    return Eigen::Vector3d(std::cos(climb * deg) * std::cos(yaw * deg),
                           std::cos(climb * deg) * std::sin(yaw * deg), std::sin(climb * deg));
  };
  // Speeds outermost, then headings -60..60, then climbs -30..30 (15 degree steps).
  EXPECT_LT((m.candidates[0] - 6.0 * dir(-60, -30)).norm(), 1e-12);
  EXPECT_LT((m.candidates[22] - Eigen::Vector3d(6, 0, 0)).norm(), 1e-12);
  EXPECT_LT((m.candidates[45 + 5 * 5 + 3] - 3.6 * dir(15, 15)).norm(), 1e-12);
  EXPECT_LT((m.candidates[134] - 1.8 * dir(60, 30)).norm(), 1e-12);
  for (int k = 0; k < 135; ++k)
    EXPECT_EQ(m.NearestCandidate(m.candidates[static_cast<size_t>(k)] +
                                 Eigen::Vector3d(0.01, -0.01, 0.01)),
              k);
  EXPECT_EQ(m.NearestCandidate(Eigen::Vector3d(40, 0, 0)), 22);
  // Closed loop (1-step delay): the drone settles at candidate 73 = 3.6 m/s, 15 deg left, 15 up.
  Scenario s = OneSphere(Eigen::Vector3d(50, 8, 8), Eigen::Vector3d::Zero(), 0.1);
  s.start.position_min = s.start.position_max = Eigen::Vector3d(0, 0, 3);
  const CollisionWorld world(WorldObjects(s), Drone());
  EpisodeConfig ec;
  ec.action_delay_steps = 1;
  EpisodeStepper ep(s, world, Drone(), ObservationPreset("teacher-v1"), 50.0, ec, 0);
  const float a[1] = {73.0f};
  for (int k = 0; k < 150 && !ep.done(); ++k) ep.Step(m.ToCommand(a, ep.state()));
  ASSERT_FALSE(ep.done());
  EXPECT_LT((ep.state().v_WB - m.candidates[73]).norm(), 0.1) << ep.state().v_WB.transpose();
}

// One hover step toward (or away from) a sphere; the proximity term against the analytic
// body-to-sphere distance of the test oracle (no Bullet or FCL).
double ProximityAfterHoverStep(const Eigen::Vector3d& ball_velocity, double* oracle_term) {
  const Eigen::Vector3d centre(2.0, 0.3, 1.2);
  const double r = 0.5;
  const Scenario s = OneSphere(centre, ball_velocity, r);
  const CollisionWorld world(WorldObjects(s), Drone());
  EpisodeConfig ec;
  ec.action_delay_steps = 0;
  EpisodeStepper ep(s, world, Drone(), ObservationPreset("teacher-v1"), 50.0, ec, 0);
  RewardConfig rc;
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();
  const double x0 = ep.state().p_WB.x();
  ep.Step(Command<double>::Ctbr(Drone().dynamics().gravity, Eigen::Vector3d::Zero()));
  const RewardTerms terms = StepReward(rc, ep, x0, &accel);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = ep.state().p_WB;
  X.linear() = ep.state().q_WB.toRotationMatrix();
  const Eigen::Vector3d c_now = centre + ball_velocity * ep.time();
  const double d = oracle::DroneSphereDistance(oracle::DroneSolids(Drone(), X), c_now, r);
  *oracle_term = rc.proximity * std::exp(-(d - rc.proximity_margin) / rc.proximity_scale);
  // The other terms, from the state alone.
  const Eigen::Vector3d v = ep.state().v_WB;
  EXPECT_NEAR(terms.progress, rc.progress * (ep.state().p_WB.x() - x0), 1e-15);
  const Eigen::Vector3d vr(std::log1p(std::max(v.x(), 0.0)), std::log1p(std::abs(v.y())),
                           std::log1p(std::abs(v.z())));
  EXPECT_NEAR(terms.velocity, rc.velocity * vr.cwiseProduct(rc.velocity_mask).norm(), 1e-15);
  EXPECT_NEAR(terms.body_rate, rc.body_rate * ep.state().w_WB_B.norm(), 1e-15);
  EXPECT_DOUBLE_EQ(terms.terminal, 0.0);
  EXPECT_NEAR(terms.total,
              terms.progress + terms.velocity + terms.body_rate + terms.proximity + terms.survive,
              1e-12);
  return terms.proximity;
}

TEST(Reward, ProximityCountsObstaclesClosingInOnly) {
  double oracle_term = 0;
  // Coming at the drone: penalised, by the oracle's distance.
  const double closing = ProximityAfterHoverStep(Eigen::Vector3d(-3, 0, 0), &oracle_term);
  EXPECT_LT(closing, 0.0);
  EXPECT_NEAR(closing, oracle_term, 1e-3 * std::abs(oracle_term));
  // Moving away: not penalised (the thesis' "only obstacles on the direction of motion").
  EXPECT_EQ(ProximityAfterHoverStep(Eigen::Vector3d(3, 0, 0), &oracle_term), 0.0);
}

// The course term: a sphere coming at the hovering drone at 3 m/s, dead ahead or offset to the
// side. Oracle: the sphere's surface passes the drone's centre at max(0, |y| - r); the term's
// nearest points lie on the drone's body, within its bounding radius of that centre.
TEST(Reward, CourseTellsACollisionCourseFromANearPass) {
  RewardConfig rc;
  rc.proximity = 0.0;
  rc.course = -1.0;
  rc.course_scale = 0.5;
  rc.course_horizon = 1.0;
  std::vector<double> terms;
  for (double y : {0.0, 1.0, 2.0}) {
    const double r = 0.5;
    const Scenario s = OneSphere(Eigen::Vector3d(2.5, y, 1.0), Eigen::Vector3d(-3, 0, 0), r);
    const CollisionWorld world(WorldObjects(s), Drone());
    EpisodeConfig ec;
    ec.action_delay_steps = 0;
    EpisodeStepper ep(s, world, Drone(), ObservationPreset("teacher-v1"), 50.0, ec, 0);
    Eigen::Vector3d accel = Eigen::Vector3d::Zero();
    const double x0 = ep.state().p_WB.x();
    ep.Step(Command<double>::Ctbr(Drone().dynamics().gravity, Eigen::Vector3d::Zero()));
    const RewardTerms t = StepReward(rc, ep, x0, &accel);
    const double miss = std::max(0.0, std::abs(y) - r), reach = world.drone_bounding_radius();
    EXPECT_LE(-t.course, std::exp(-std::max(0.0, miss - reach) / rc.course_scale) + 1e-9) << y;
    EXPECT_GE(-t.course, std::exp(-(miss + reach) / rc.course_scale) - 1e-9) << y;
    EXPECT_DOUBLE_EQ(t.proximity, 0.0);
    terms.push_back(t.course);
  }
  EXPECT_LT(terms[0], terms[1]);  // head-on is penalised most
  EXPECT_LT(terms[1], terms[2]);
  // Receding (the sphere flies away faster than the drone follows): no term at all.
  const Scenario away = OneSphere(Eigen::Vector3d(2.5, 0, 1.0), Eigen::Vector3d(3, 0, 0), 0.5);
  const CollisionWorld world(WorldObjects(away), Drone());
  EpisodeConfig ec;
  ec.action_delay_steps = 0;
  EpisodeStepper ep(away, world, Drone(), ObservationPreset("teacher-v1"), 50.0, ec, 0);
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();
  ep.Step(Command<double>::Ctbr(Drone().dynamics().gravity, Eigen::Vector3d::Zero()));
  EXPECT_EQ(StepReward(rc, ep, 0.0, &accel).course, 0.0);
}

TEST(Reward, GoalErrorVelocityForm) {
  const Scenario s = OneSphere(Eigen::Vector3d(30, 5, 5), Eigen::Vector3d::Zero(), 0.5);
  const CollisionWorld world(WorldObjects(s), Drone());
  EpisodeConfig ec;
  ec.action_delay_steps = 0;
  EpisodeStepper ep(s, world, Drone(), ObservationPreset("student-v1"), 50.0, ec, 0);
  RewardConfig rc = RewardConfig::FromYaml(
      std::string("{velocity: -0.05, velocity_form: goal_error, goal_velocity: [5, 1, 0]}"), "r");
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();
  for (int k = 0; k < 10; ++k) {  // pitch forward to get some velocity
    const double x0 = ep.state().p_WB.x();
    ep.Step(Command<double>::Ctbr(12.0, Eigen::Vector3d(0, 1.0, 0)));
    const RewardTerms t = StepReward(rc, ep, x0, &accel);
    const Eigen::Vector3d e = (ep.state().v_WB - Eigen::Vector3d(5, 1, 0)).cwiseAbs();
    const Eigen::Vector3d lr(std::log1p(std::min(10.0, e.x())), std::log1p(std::min(10.0, e.y())),
                             std::log1p(std::min(10.0, e.z())));
    EXPECT_NEAR(t.velocity, -0.05 * lr.cwiseProduct(rc.velocity_mask).norm(), 1e-15);
    EXPECT_LT(t.velocity, 0.0);
  }
  EXPECT_GT(ep.state().v_WB.x(), 0.1);
}

TEST(Reward, TerminalTermsAndStrictConfig) {
  // Fly into a sphere right ahead: the step that touches it ends the episode with `crash`.
  const Scenario s = OneSphere(Eigen::Vector3d(0.9, 0, 1), Eigen::Vector3d(-20, 0, 0), 0.5);
  const CollisionWorld world(WorldObjects(s), Drone());
  EpisodeConfig ec;
  EpisodeStepper ep(s, world, Drone(), ObservationPreset("student-v1"), 50.0, ec, 0);
  RewardConfig rc;
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();
  RewardTerms t;
  while (!ep.done()) {
    const double x0 = ep.state().p_WB.x();
    ep.Step(Command<double>::Ctbr(9.81, Eigen::Vector3d::Zero()));
    t = StepReward(rc, ep, x0, &accel);
  }
  EXPECT_EQ(ep.result().end, EpisodeEnd::kContact);
  EXPECT_DOUBLE_EQ(t.terminal, rc.crash);
  EXPECT_THAT(
      [] {
        try {
          RewardConfig::FromYaml("{progress: 1, speeed: 2}", "r.yaml");
        } catch (const InputError& e) {
          return std::string(e.what());
        }
        return std::string();
      }(),
      HasSubstr("speeed"));
}

EnvConfig SmallEnv(int threads) {
  EnvConfig c;
  c.num_envs = 5;
  c.threads = threads;
  c.seed = 3;
  c.observation = ObservationPreset("teacher-v1");
  c.scenarios_per_level = 2;
  c.start.position_min = Eigen::Vector3d(-1, -1, 1);
  c.start.position_max = Eigen::Vector3d(0, 1, 2);
  CurriculumStage first{150, {{"easy", "none", 1.0}}};
  CurriculumStage then{0, {{"hard", "none", 1.0}}};
  c.curriculum = {first, then};
  return c;
}

// Steps with a fixed, deterministic action pattern; returns everything observable.
std::vector<float> Rollout(VecEnv& env, int steps, std::vector<EpisodeStats>* stats) {
  std::vector<float> trace;
  std::vector<float> a(static_cast<size_t>(4 * env.num_envs()));
  for (int t = 0; t < steps; ++t) {
    for (size_t k = 0; k < a.size(); ++k)
      a[k] = 0.6f * std::sin(0.05f * static_cast<float>(t) + static_cast<float>(k));
    env.Step(a.data(), static_cast<double>(t * env.num_envs()));
    trace.insert(trace.end(), env.observations().begin(), env.observations().end());
    trace.insert(trace.end(), env.rewards().begin(), env.rewards().end());
    for (int i = 0; i < env.num_envs(); ++i) {
      trace.push_back(env.terminated()[static_cast<size_t>(i)]);
      trace.push_back(env.truncated()[static_cast<size_t>(i)]);
    }
    const auto f = env.TakeFinished();
    stats->insert(stats->end(), f.begin(), f.end());
  }
  return trace;
}

TEST(VecEnv, SameForAnyThreadCountEpisodesRestartAndCurriculumAdvances) {
  VecEnv one(SmallEnv(1), Drone());
  VecEnv two(SmallEnv(2), Drone());
  EXPECT_EQ(one.obs_size(), 105u);
  std::vector<EpisodeStats> s1, s2;
  const std::vector<float> a = Rollout(one, 120, &s1);
  const std::vector<float> b = Rollout(two, 120, &s2);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_TRUE(a == b) << "the rollout depends on the thread count";
  ASSERT_EQ(s1.size(), s2.size());
  ASSERT_GT(s1.size(), 5u) << "the wild actions should end episodes quickly";
  bool saw_easy = false, saw_hard = false;
  for (const auto& s : s1) {
    saw_easy = saw_easy || s.level == "easy";
    saw_hard = saw_hard || s.level == "hard";
    EXPECT_NE(s.end, EpisodeEnd::kTimeout);
  }
  EXPECT_TRUE(saw_easy);
  EXPECT_TRUE(saw_hard) << "episodes started after 150 steps come from the second stage";
  // After an episode ends, the observation is the new episode's start: position (indices
  // 12..14 of teacher-v1) inside the start box, velocity (15..17) zero.
  std::vector<float> act(static_cast<size_t>(4 * one.num_envs()), 1.0f);  // full thrust, spin
  for (int t = 0; t < 200; ++t) {
    one.Step(act.data(), 1e9);
    for (int i = 0; i < one.num_envs(); ++i) {
      if (!one.terminated()[static_cast<size_t>(i)]) continue;
      const float* o = one.observations().data() + static_cast<size_t>(i) * one.obs_size();
      EXPECT_GE(o[12], -1.0f);
      EXPECT_LE(o[12], 0.0f);
      EXPECT_GE(o[14], 1.0f);
      EXPECT_LE(o[14], 2.0f);
      EXPECT_EQ(o[15], 0.0f);
      EXPECT_EQ(o[17], 0.0f);
    }
  }
}

TEST(Ppo, GaeMatchesHandComputation) {
  // Two environments, three steps; environment 1's episode ends after step 1.
  const std::vector<float> r = {1, 2, 0.5f, -1, 0, 3};  // [t][i]
  const std::vector<float> v = {0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f};
  const std::vector<float> done = {0, 0, 0, 1, 0, 0};
  const std::vector<float> last = {0.7f, 0.8f};
  const double g = 0.9, l = 0.8;
  const std::vector<float> adv = Gae(r, v, done, last, 2, g, l);
  // Environment 0: no ends.
  const double d2 = 0 + g * 0.7 - 0.5, d1 = 0.5 + g * 0.5 - 0.3, d0 = 1 + g * 0.3 - 0.1;
  EXPECT_NEAR(adv[4], d2, 1e-6);
  EXPECT_NEAR(adv[2], d1 + g * l * d2, 1e-6);
  EXPECT_NEAR(adv[0], d0 + g * l * (d1 + g * l * d2), 1e-6);
  // Environment 1: the end after step 1 cuts both the bootstrap and the trace.
  const double e2 = 3 + g * 0.8 - 0.6, e1 = -1 - 0.4, e0 = 2 + g * 0.4 - 0.2;
  EXPECT_NEAR(adv[5], e2, 1e-6);
  EXPECT_NEAR(adv[3], e1, 1e-6);
  EXPECT_NEAR(adv[1], e0 + g * l * e1, 1e-6);
  EXPECT_THROW(Gae(r, v, done, {0.7f}, 2, g, l), std::invalid_argument);
}

// The InputError message of loading `text` as a training configuration ("" when accepted).
std::string ConfigError(const testing::TempDir& dir, const std::string& name,
                        const std::string& text) {
  std::ofstream(dir.File(name)) << text;
  try {
    LoadTrainConfig(dir.File(name));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string TinyConfig(const testing::TempDir& dir, const std::string& kind) {
  const std::string text = "format: dodgebench-train/1\nkind: " + kind +
                           "\n"
                           "environment:\n"
                           "  num_envs: 4\n  threads: 2\n  seed: 5\n"
                           "  observation: " +
                           (kind == "teacher" ? "teacher-v1" : "student-v1") +
                           "\n  scenarios_per_level: 2\n"
                           "  curriculum: [{levels: [{level: easy}]}]\n"
                           "ppo: {total_steps: 256, n_steps: 32, epochs: 2, minibatch: 64, "
                           "hidden: [16, 16], warm_start: {expert: 'builtin:straight', "
                           "iterations: 2, episodes: 4, epochs: 2, critic_iterations: 1}}\n"
                           "dagger: {iterations: 2, episodes_per_iteration: 4, chunk: 8, batch: 2, "
                           "hidden: [16], lstm: 8}\n"
                           "validation: {level: easy, episodes: 2, every: 1}\n";
  const std::string file = dir.File(kind + ".yaml");
  std::ofstream(file) << text;
  return file;
}

TEST(Train, TeacherAndStudentArchivesLoadAndRepeat) {
  testing::TempDir dir;
  TrainRun run;
  run.git_commit = "test";
  run.out = dir.File("teacher.pt");
  run.curve_csv = dir.File("teacher.csv");
  const TrainConfig tc = LoadTrainConfig(TinyConfig(dir, "teacher"));
  TrainTeacher(tc, Drone(), run);
  TrainRun again = run;
  again.out = dir.File("teacher2.pt");
  again.curve_csv = "";
  TrainTeacher(tc, Drone(), again);
  const auto a = LoadPolicy(run.out, Drone());
  const auto b = LoadPolicy(again.out, Drone());
  EXPECT_EQ(a->spec().observation.Size(), 105u);
  EXPECT_FALSE(a->spec().recurrent);
  // Same configuration and seed: the same network (compared on a few observations).
  std::vector<double> obs(105);
  for (int k = 0; k < 5; ++k) {
    for (size_t i = 0; i < obs.size(); ++i) obs[i] = std::sin(static_cast<double>(i * 7) + k);
    auto sa = a->NewEpisode(), sb = b->NewEpisode();
    const Command<double> ca = a->Act(obs.data(), sa.get()), cb = b->Act(obs.data(), sb.get());
    EXPECT_EQ(ca.collective_thrust, cb.collective_thrust);
    EXPECT_EQ(ca.w_cmd_B, cb.w_cmd_B);
    EXPECT_GE(ca.collective_thrust, 0.0);
    EXPECT_LE(std::abs(ca.w_cmd_B.x()), Drone().dynamics().body_rate_limit.x() + 1e-6);
  }
  // The evaluator runs these archives on its Eigen fast path; it computes what the TorchScript
  // interpreter computes (DODGEBENCH_TORCHSCRIPT_ONLY=1 turns the fast path off).
  EXPECT_EQ(a->spec().runtime, "eigen fast path");
  const auto a_slow = LoadInterpreted(run.out);
  EXPECT_EQ(a_slow->spec().runtime, "");
  for (int k = 0; k < 20; ++k) {
    for (size_t i = 0; i < obs.size(); ++i) obs[i] = 4 * std::cos(static_cast<double>(i) * 0.3 + k);
    auto s1 = a->NewEpisode(), s2 = a_slow->NewEpisode();
    const Command<double> fast = a->Act(obs.data(), s1.get());
    const Command<double> slow = a_slow->Act(obs.data(), s2.get());
    EXPECT_NEAR(fast.collective_thrust, slow.collective_thrust, 1e-5);
    EXPECT_NEAR((fast.w_cmd_B - slow.w_cmd_B).norm(), 0.0, 1e-5);
  }
  std::ifstream curve(run.curve_csv);
  std::string header, row;
  std::getline(curve, header);
  EXPECT_THAT(header, HasSubstr("steps_per_s"));
  int rows = 0;
  while (std::getline(curve, row)) ++rows;
  EXPECT_EQ(rows, 2);  // 256 steps / (32 x 4) per iteration

  TrainRun srun;
  srun.git_commit = "test";
  srun.teacher = run.out;
  srun.out = dir.File("student.pt");
  TrainStudent(LoadTrainConfig(TinyConfig(dir, "student")), Drone(), srun);
  const auto s = LoadPolicy(srun.out, Drone());
  EXPECT_TRUE(s->spec().recurrent);
  EXPECT_EQ(s->spec().observation.Size(), 75u);
  // The memory matters: the same observation twice gives different commands.
  auto state = s->NewEpisode();
  std::vector<double> sobs(75, 0.5);
  const Command<double> first = s->Act(sobs.data(), state.get());
  const Command<double> second = s->Act(sobs.data(), state.get());
  EXPECT_NE(first.w_cmd_B, second.w_cmd_B);
  auto fresh = s->NewEpisode();
  EXPECT_EQ(s->Act(sobs.data(), fresh.get()).w_cmd_B, first.w_cmd_B);
  EXPECT_EQ(s->spec().runtime, "eigen fast path");
  const auto s_slow = LoadInterpreted(srun.out);
  auto fast_state = s->NewEpisode(), slow_state = s_slow->NewEpisode();
  for (int k = 0; k < 30; ++k) {  // a sequence: the memory must agree too
    for (size_t i = 0; i < sobs.size(); ++i)
      sobs[i] = 2 * std::sin(static_cast<double>(i) + 0.4 * k);
    const Command<double> fast = s->Act(sobs.data(), fast_state.get());
    const Command<double> slow = s_slow->Act(sobs.data(), slow_state.get());
    EXPECT_NEAR(fast.collective_thrust, slow.collective_thrust, 1e-4) << k;
    EXPECT_NEAR((fast.w_cmd_B - slow.w_cmd_B).norm(), 0.0, 1e-4) << k;
  }
  // A teacher that cannot be loaded stops the run before anything is written.
  TrainRun bad = srun;
  bad.teacher = dir.File("missing.pt");
  bad.out = dir.File("x.pt");
  EXPECT_THROW(TrainStudent(LoadTrainConfig(TinyConfig(dir, "student")), Drone(), bad), InputError);
  EXPECT_FALSE(std::filesystem::exists(bad.out));
}

// Streams (episodes end to end in each row, the memory reset at each start) with as many rows as
// episodes are one episode a row: the same student as the padded batches. With fewer rows, and
// with max_train_steps, training differs, and the log says on how many steps it trained.
TEST(Train, StudentStreamsAndTrainingCap) {
  testing::TempDir dir;
  TrainRun run;
  run.git_commit = "test";
  run.out = dir.File("teacher.pt");
  TrainTeacher(LoadTrainConfig(TinyConfig(dir, "teacher")), Drone(), run);
  auto student = [&](const std::string& name, const std::string& dagger) {
    std::string text;
    {
      std::ifstream in(TinyConfig(dir, "student"));
      text.assign(std::istreambuf_iterator<char>(in), {});
    }
    const std::string old =
        "dagger: {iterations: 2, episodes_per_iteration: 4, chunk: 8, batch: 2, ";
    const size_t at = text.find(old);
    EXPECT_NE(at, std::string::npos);
    text.replace(at, old.size(), "dagger: {" + dagger + ", chunk: 8, ");
    std::ofstream(dir.File(name + ".yaml")) << text;
    std::ostringstream log;
    TrainRun s;
    s.git_commit = "test";
    s.teacher = run.out;
    s.out = dir.File(name + ".pt");
    s.progress = &log;
    TrainStudent(LoadTrainConfig(dir.File(name + ".yaml")), Drone(), s);
    return std::make_pair(LoadPolicy(s.out, Drone()), log.str());
  };
  auto commands = [](const std::shared_ptr<const Policy>& p) {
    auto state = p->NewEpisode();
    std::vector<double> obs(p->spec().observation.Size());
    std::vector<double> out;
    for (int k = 0; k < 10; ++k) {
      for (size_t i = 0; i < obs.size(); ++i) obs[i] = std::sin(static_cast<double>(i) + 0.7 * k);
      const Command<double> c = p->Act(obs.data(), state.get());
      out.insert(out.end(), {c.collective_thrust, c.w_cmd_B.x(), c.w_cmd_B.y(), c.w_cmd_B.z()});
    }
    return out;
  };
  // (batch 8: the rows outnumber the episodes, however many end in the last step)
  const auto padded = student("padded", "iterations: 1, episodes_per_iteration: 4, batch: 8");
  const auto one_each =
      student("streams8", "iterations: 1, episodes_per_iteration: 4, batch: 8, packing: streams");
  EXPECT_EQ(commands(padded.first), commands(one_each.first));
  const auto two_rows =
      student("streams2", "iterations: 1, episodes_per_iteration: 4, batch: 2, packing: streams");
  EXPECT_NE(commands(padded.first), commands(two_rows.first));
  // Iteration 1 trains on its 4 new episodes and on none of the 4 older ones: each of those
  // would pass the cap of 1 step.
  const auto capped =
      student("capped",
              "iterations: 2, episodes_per_iteration: 4, batch: 2, packing: streams, "
              "max_train_steps: 1");
  std::smatch m;
  const std::regex line("dagger it +1 .*episodes / ([0-9]+) steps.*train [0-9]+ on ([0-9]+) steps");
  ASSERT_TRUE(std::regex_search(capped.second, m, line)) << capped.second;
  EXPECT_LT(std::stoul(m[2].str()), std::stoul(m[1].str()));
  EXPECT_GT(std::stoul(m[2].str()), 0u);
}

// A teacher with the velocity action: its archive runs the tracker after the network, on the
// fast path (the C++ tracker) and in TorchScript (the same steps written in nets.h) alike.
TEST(Train, VelocityActionArchiveRunsTheSameTrackerFastAndSlow) {
  testing::TempDir dir;
  std::ofstream(dir.File("v.yaml"))
      << "format: dodgebench-train/1\nkind: teacher\nenvironment:\n"
         "  num_envs: 4\n  threads: 2\n  seed: 5\n  observation: teacher-v1\n"
         "  scenarios_per_level: 2\n  curriculum: [{levels: [{level: easy}]}]\n"
         "  action: {mode: velocity, velocity_centre: [5, 0, 0], velocity_scale: [5, 4, 2]}\n"
         "ppo: {total_steps: 128, n_steps: 32, epochs: 1, minibatch: 64, hidden: [16, 16]}\n"
         "validation: {level: easy, episodes: 2, every: 1}\n";
  TrainRun run;
  run.git_commit = "test";
  run.out = dir.File("v.pt");
  TrainTeacher(LoadTrainConfig(dir.File("v.yaml")), Drone(), run);
  const auto fast = LoadPolicy(run.out, Drone());
  EXPECT_EQ(fast->spec().runtime, "eigen fast path");
  const auto slow = LoadInterpreted(run.out);
  // teacher-v1: goal velocity (0-2), R_WB column-major (3-11), position, velocity (15-17), ...
  std::vector<double> obs(105);
  for (int k = 0; k < 20; ++k) {
    for (size_t i = 0; i < obs.size(); ++i) obs[i] = 3 * std::cos(static_cast<double>(i) * 0.3 + k);
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(0.3 * k, Eigen::Vector3d(std::sin(k), 1.0, 0.5 * k).normalized())
            .toRotationMatrix();
    for (int c = 0; c < 9; ++c) obs[3 + static_cast<size_t>(c)] = R(c % 3, c / 3);
    auto s1 = fast->NewEpisode(), s2 = slow->NewEpisode();
    const Command<double> f = fast->Act(obs.data(), s1.get());
    const Command<double> w = slow->Act(obs.data(), s2.get());
    EXPECT_NEAR(f.collective_thrust, w.collective_thrust, 1e-4) << k;
    EXPECT_NEAR((f.w_cmd_B - w.w_cmd_B).norm(), 0.0, 1e-4) << k;
    EXPECT_LE(f.collective_thrust, Drone().dynamics().collective_thrust_max + 1e-6);
  }
  // A warm start labels the velocity action with the expert's wanted velocity: builtin:reactive
  // says it, builtin:straight does not (refused before any training).
  std::ofstream(dir.File("r.yaml"))
      << "format: dodgebench-train/1\nkind: teacher\nenvironment:\n"
         "  num_envs: 4\n  threads: 2\n  seed: 5\n  observation: teacher-v1\n"
         "  scenarios_per_level: 2\n  curriculum: [{levels: [{level: easy}]}]\n"
         "  action: {mode: velocity}\n"
         "ppo: {total_steps: 64, n_steps: 16, epochs: 1, minibatch: 64, hidden: [16, 16], "
         "warm_start: {expert: 'builtin:reactive', iterations: 2, episodes: 2, epochs: 1}}\n"
         "validation: {level: easy, episodes: 1, every: 1}\n";
  std::ostringstream log;
  TrainRun warm = run;
  warm.out = dir.File("r.pt");
  warm.progress = &log;
  TrainTeacher(LoadTrainConfig(dir.File("r.yaml")), Drone(), warm);
  EXPECT_THAT(log.str(), HasSubstr("warm start it 1: actor flew"));
  EXPECT_EQ(LoadPolicy(warm.out, Drone())->spec().runtime, "eigen fast path");
  std::string text;
  {
    std::ifstream in(dir.File("r.yaml"));
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  text.replace(text.find("builtin:reactive"), 16, "builtin:straight");
  std::ofstream(dir.File("t.yaml")) << text;
  warm.out = dir.File("t.pt");
  try {
    TrainTeacher(LoadTrainConfig(dir.File("t.yaml")), Drone(), warm);
    ADD_FAILURE() << "builtin:straight labelled a velocity action";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("does not say which velocity it steers toward"));
  }
  EXPECT_FALSE(std::filesystem::exists(warm.out));
  // The student imitates CTBR commands: a velocity-action student is refused.
  EXPECT_THAT(ConfigError(dir, "s.yaml",
                          "format: dodgebench-train/1\nkind: student\nenvironment:\n"
                          "  observation: student-v1\n  curriculum: [{levels: [{level: easy}]}]\n"
                          "  action: {mode: velocity}\n"),
              HasSubstr("environment.action: the student learns ctbr or candidates actions"));
  EXPECT_THAT(ConfigError(dir, "m.yaml",
                          "format: dodgebench-train/1\nkind: teacher\nenvironment:\n"
                          "  curriculum: [{levels: [{level: easy}]}]\n  action: {mode: rpm}\n"),
              HasSubstr("ctbr, velocity or candidates"));
  EXPECT_THAT(ConfigError(dir, "n.yaml",
                          "format: dodgebench-train/1\nkind: teacher\nenvironment:\n"
                          "  curriculum: [{levels: [{level: easy}]}]\n"
                          "  action: {velocity_gain: 5}\n"),
              HasSubstr("environment.action.velocity_gain': expected a setting of mode "
                        "velocity or candidates"));
  EXPECT_THAT(ConfigError(dir, "o.yaml",
                          "format: dodgebench-train/1\nkind: teacher\nenvironment:\n"
                          "  curriculum: [{levels: [{level: easy}]}]\n"
                          "  action: {mode: velocity, candidate_speeds: [4]}\n"),
              HasSubstr("candidate_speeds': expected a setting of mode candidates"));
  EXPECT_THAT(ConfigError(dir, "p.yaml",
                          "format: dodgebench-train/1\nkind: teacher\nenvironment:\n"
                          "  curriculum: [{levels: [{level: easy}]}]\n"
                          "  action: {mode: candidates, velocity_centre: [4, 0, 0]}\n"),
              HasSubstr("velocity_centre': expected a setting of mode velocity"));
  EXPECT_THAT(ConfigError(dir, "q.yaml",
                          "format: dodgebench-train/1\nkind: teacher\nenvironment:\n"
                          "  curriculum: [{levels: [{level: easy}]}]\n"
                          "  action: {mode: candidates, candidate_headings: 2.5}\n"),
              HasSubstr("candidate_headings': expected a whole number from 1 to 99"));
}

// A teacher configuration with an 18-candidate fan and a two-round warm start of
// builtin:reactive, small enough for a test (`action`, `ppo`, `warm`: more settings of each).
std::string TinyCandidatesTeacher(const std::string& action, const std::string& ppo,
                                  const std::string& warm) {
  return "format: dodgebench-train/1\nkind: teacher\nenvironment:\n"
         "  num_envs: 4\n  threads: 2\n  seed: 5\n  observation: teacher-v1\n"
         "  scenarios_per_level: 2\n  curriculum: [{levels: [{level: easy}]}]\n"
         "  action: {mode: candidates, candidate_speeds: [5, 2], candidate_headings: 3,\n"
         "           candidate_climbs: 3" +
         action +
         "}\n"
         "ppo: {total_steps: 128, n_steps: 32, epochs: 1, minibatch: 64, hidden: [16, 16], " +
         ppo +
         "warm_start: {expert: 'builtin:reactive', iterations: 2, episodes: 2, "
         "epochs: 1, critic_iterations: 1" +
         warm +
         "}}\n"
         "validation: {level: easy, episodes: 2, every: 1}\n";
}
TrainRun TinyRun(const testing::TempDir& dir, std::ostream* log) {
  TrainRun run;
  run.git_commit = "test";
  run.out = dir.File("c.pt");
  run.progress = log;
  return run;
}

// Soft labels: per state, softmax(preference / T) of the planner's own preferences, its choice
// the most likely; a candidate that keeps the margin is preferred to every one that does not, so
// where one does, those that do not get no weight.
TEST(Train, SoftLabelsAreThePlannersPreferences) {
  const auto expert = LoadPolicy("builtin:reactive", Drone());
  EnvConfig ec = SmallEnv(2);
  ec.action.mode = ActionConfig::Mode::kCandidates;
  ec.label_layout = expert->spec().observation;
  VecEnv env(ec, Drone());
  const double T = 0.5;
  ExpertLabeler hard(expert, env), soft(expert, env, T);
  const size_t K = env.action_map().candidates.size();
  std::vector<double> obs(env.label_obs_size());
  int with_unsafe = 0, spread = 0;
  for (int t = 0; t < 200; ++t) {
    const std::vector<float> labels = hard.Label(env);
    ASSERT_EQ(soft.Label(env), labels);
    const std::vector<float>& targets = soft.Targets();
    ASSERT_EQ(targets.size(), K * static_cast<size_t>(env.num_envs()));
    for (size_t i = 0; i < static_cast<size_t>(env.num_envs()); ++i) {
      const float* o = env.label_observations().data() + i * obs.size();
      std::copy(o, o + obs.size(), obs.begin());
      const auto options = AsExpert(*expert)->VelocityPreferences(obs.data(), nullptr);
      ASSERT_EQ(options.size(), K);  // the default fan is the planner's
      const float* p = targets.data() + K * i;
      const size_t label = static_cast<size_t>(labels[i]);
      double sum = 0, top = -1e300;
      for (const auto& option : options) top = std::max(top, option.preference);
      for (size_t k = 0; k < K; ++k) {
        sum += static_cast<double>(p[k]);
        EXPECT_LE(p[k], p[label]);
        // Candidate k is option k: the ratio to the label's weight is exp(difference / T).
        EXPECT_LT((env.action_map().candidates[k] - options[k].velocity).norm(), 1e-9);
        EXPECT_NEAR(static_cast<double>(p[k]),
                    static_cast<double>(p[label]) * std::exp((options[k].preference - top) / T),
                    1e-6);
        // Safe: 1000 plus a score of a few m/s; unsafe: a clearance below the margin (0.4 m).
        if (top > 500 && options[k].preference < 500) {
          EXPECT_EQ(p[k], 0.0f) << "an unsafe candidate weighed while a safe one exists";
          ++with_unsafe;
        }
      }
      EXPECT_NEAR(sum, 1.0, 1e-5);
      if (p[label] < 0.9f) ++spread;
    }
    env.Step(labels.data(), 0);
    for (size_t i = 0; i < static_cast<size_t>(env.num_envs()); ++i)
      if (env.terminated()[i] || env.truncated()[i]) {
        hard.EpisodeEnded(i);
        soft.EpisodeEnded(i);
      }
  }
  EXPECT_GT(with_unsafe, 0) << "the obstacles should block some candidates";
  EXPECT_GT(spread, 0) << "some states should have near ties";

  testing::TempDir dir;
  EXPECT_THAT(
      ConfigError(dir, "a.yaml",
                  "format: dodgebench-train/1\nkind: teacher\nenvironment:\n"
                  "  curriculum: [{levels: [{level: easy}]}]\n"
                  "ppo: {warm_start: {expert: 'builtin:reactive', label_temperature: 1}}\n"),
      HasSubstr("label_temperature': expected 0 unless environment.action is candidates"));
  EXPECT_THAT(
      ConfigError(dir, "b.yaml",
                  "format: dodgebench-train/1\nkind: teacher\nenvironment:\n"
                  "  curriculum: [{levels: [{level: easy}]}]\n  action: {mode: candidates}\n"
                  "ppo: {warm_start: {expert: 'builtin:reactive', label_temperature: -1}}\n"),
      HasSubstr("label_temperature': expected a temperature >= 0"));
  EnvConfig straight_env = ec;
  const auto straight = LoadPolicy("builtin:straight", Drone());
  straight_env.label_layout = straight->spec().observation;
  VecEnv env2(straight_env, Drone());
  ExpertLabeler no_preferences(straight, env2, T);
  try {
    no_preferences.Label(env2);
    ADD_FAILURE() << "builtin:straight gives no preferences";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("gives no preferences over velocities"));
  }

  // A warm start on soft labels, into a coarser fan than the planner's (each of its 135
  // velocities counts for its nearest of 18).
  std::ofstream(dir.File("c.yaml")) << TinyCandidatesTeacher("", "", ", label_temperature: 0.5");
  std::ostringstream log;
  const TrainRun run = TinyRun(dir, &log);
  TrainTeacher(LoadTrainConfig(dir.File("c.yaml")), Drone(), run);
  EXPECT_THAT(log.str(), HasSubstr("18 candidates, imitation by classification (cross-entropy to "
                                   "soft labels, temperature 0.5)"));
  EXPECT_THAT(log.str(), HasSubstr("warm start it 1: actor flew"));
  EXPECT_NE(LoadPolicy(run.out, Drone()), nullptr);
}

// The candidates action end to end: the expert's labels are the candidates its wanted velocity
// names (builtin:reactive's fan is the default, so exactly), and the archive PPO writes flies one
// of the candidates through the tracker, the same on the fast path and in TorchScript.
TEST(Train, CandidatesActionLabelsThePlannersChoiceAndExportsIt) {
  const auto expert = LoadPolicy("builtin:reactive", Drone());
  EnvConfig ec = SmallEnv(2);
  ec.action.mode = ActionConfig::Mode::kCandidates;
  ec.label_layout = expert->spec().observation;
  VecEnv env(ec, Drone());
  ExpertLabeler labeler(expert, env);
  std::vector<std::unique_ptr<PolicyState>> states;
  for (int i = 0; i < env.num_envs(); ++i) states.push_back(expert->NewEpisode());
  std::vector<double> obs(env.label_obs_size());
  std::set<int> chosen;
  for (int t = 0; t < 200; ++t) {
    const std::vector<float> labels = labeler.Label(env);
    for (size_t i = 0; i < states.size(); ++i) {
      const float* o = env.label_observations().data() + i * obs.size();
      std::copy(o, o + obs.size(), obs.begin());
      const Eigen::Vector3d v = *AsExpert(*expert)->WantedVelocity(obs.data(), states[i].get());
      const int k = static_cast<int>(labels[i]);
      ASSERT_EQ(static_cast<float>(k), labels[i]);
      EXPECT_LT((env.action_map().candidates[static_cast<size_t>(k)] - v).norm(), 1e-9)
          << "the planner's wanted velocity is not candidate " << k << ": " << v.transpose();
      chosen.insert(k);
    }
    env.Step(labels.data(), 0);
    for (size_t i = 0; i < states.size(); ++i)
      if (env.terminated()[i] || env.truncated()[i]) {
        labeler.EpisodeEnded(i);
        states[i] = expert->NewEpisode();
      }
  }
  EXPECT_GE(chosen.size(), 3u) << "the obstacles should make the planner choose";

  testing::TempDir dir;
  std::ofstream(dir.File("c.yaml"))
      << TinyCandidatesTeacher(", velocity_gain: 2.5", "ent_coef: 0.01, ", "");
  std::ostringstream log;
  const TrainRun run = TinyRun(dir, &log);
  const TrainConfig config = LoadTrainConfig(dir.File("c.yaml"));
  TrainTeacher(config, Drone(), run);
  EXPECT_THAT(log.str(), HasSubstr("18 candidates, imitation by classification"));
  EXPECT_THAT(log.str(), HasSubstr("entropy"));
  const auto fast = LoadPolicy(run.out, Drone());
  EXPECT_EQ(fast->spec().runtime, "eigen fast path");
  const auto slow = LoadInterpreted(run.out);
  const ActionMap map = ActionMap::ForVehicle(Drone(), config.env.action);
  ASSERT_EQ(map.candidates.size(), 18u);
  std::set<int> flown;
  for (int k = 0; k < 20; ++k) {
    // teacher-v1: goal velocity (0-2), R_WB column-major (3-11), position, velocity (15-17), ...
    std::vector<double> o(105);
    for (size_t i = 0; i < o.size(); ++i) o[i] = 3 * std::cos(static_cast<double>(i) * 0.3 + k);
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(0.3 * k, Eigen::Vector3d(std::sin(k), 1.0, 0.5 * k).normalized())
            .toRotationMatrix();
    for (int c = 0; c < 9; ++c) o[3 + static_cast<size_t>(c)] = R(c % 3, c / 3);
    auto s1 = fast->NewEpisode(), s2 = slow->NewEpisode();
    const Command<double> f = fast->Act(o.data(), s1.get());
    const Command<double> w = slow->Act(o.data(), s2.get());
    EXPECT_NEAR(f.collective_thrust, w.collective_thrust, 1e-4) << k;
    EXPECT_NEAR((f.w_cmd_B - w.w_cmd_B).norm(), 0.0, 1e-4) << k;
    // The command is the tracker's toward one of the candidates (ActionMap, double precision).
    QuadState<double> state;
    state.q_WB = Eigen::Quaterniond(R);
    state.v_WB = Eigen::Vector3d(o[15], o[16], o[17]);
    int match = -1;
    for (int c = 0; c < 18 && match < 0; ++c) {
      const float a[1] = {static_cast<float>(c)};
      const Command<double> want = map.ToCommand(a, state);
      if (std::abs(want.collective_thrust - w.collective_thrust) < 1e-3 &&
          (want.w_cmd_B - w.w_cmd_B).norm() < 1e-3)
        match = c;
    }
    EXPECT_GE(match, 0) << "step " << k << ": the command flies none of the candidates";
    flown.insert(match);
  }
  EXPECT_GE(flown.size(), 2u) << "the random observations should pick different candidates";
  // The archive says which candidate it flies toward on the fast path (so it can label a
  // candidates student); the interpreter does not.
  {
    std::vector<double> o(105, 0.3);
    auto s1 = fast->NewEpisode(), s2 = slow->NewEpisode();
    const std::optional<Eigen::Vector3d> v = AsExpert(*fast)->WantedVelocity(o.data(), s1.get());
    ASSERT_TRUE(v.has_value());
    EXPECT_LT((map.candidates[static_cast<size_t>(map.NearestCandidate(*v))] - *v).norm(), 1e-6);
    EXPECT_FALSE(AsExpert(*slow)->WantedVelocity(o.data(), s2.get()).has_value());
  }

  // A candidates student with a slot encoder, labelled by that archive: DAgger by classification,
  // exported with its LSTM; the fast path and TorchScript agree step after step.
  std::ofstream(dir.File("s.yaml"))
      << "format: dodgebench-train/1\nkind: student\nenvironment:\n"
         "  num_envs: 4\n  threads: 2\n  seed: 6\n  observation: student-v1\n"
         "  scenarios_per_level: 2\n  curriculum: [{levels: [{level: easy}]}]\n"
         "  action: {mode: candidates, candidate_speeds: [5, 2], candidate_headings: 3,\n"
         "           candidate_climbs: 3, velocity_gain: 2.5}\n"
         "dagger: {iterations: 2, episodes_per_iteration: 4, epochs: 1, chunk: 10, batch: 4, "
         "hidden: [8], lstm: 8, slot_encoder: [6, 4]}\n"
         "validation: {level: easy, episodes: 1}\n";
  TrainRun srun;
  srun.git_commit = "test";
  srun.teacher = run.out;
  srun.out = dir.File("s.pt");
  TrainStudent(LoadTrainConfig(dir.File("s.yaml")), Drone(), srun);
  const auto student = LoadPolicy(srun.out, Drone());
  EXPECT_TRUE(student->spec().recurrent);
  EXPECT_EQ(student->spec().runtime, "eigen fast path");
  const auto student_slow = LoadInterpreted(srun.out);
  auto f_state = student->NewEpisode(), w_state = student_slow->NewEpisode();
  for (int k = 0; k < 6; ++k) {
    // student-v1: as teacher-v1 without the obstacle velocities (75 values).
    std::vector<double> o(75);
    for (size_t i = 0; i < o.size(); ++i) o[i] = 2 * std::sin(static_cast<double>(i) * 0.4 + k);
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(0.2 * k, Eigen::Vector3d(1.0, 0.5, std::cos(k)).normalized())
            .toRotationMatrix();
    for (int c = 0; c < 9; ++c) o[3 + static_cast<size_t>(c)] = R(c % 3, c / 3);
    const Command<double> f = student->Act(o.data(), f_state.get());
    const Command<double> w = student_slow->Act(o.data(), w_state.get());
    EXPECT_NEAR(f.collective_thrust, w.collective_thrust, 1e-4) << k;
    EXPECT_NEAR((f.w_cmd_B - w.w_cmd_B).norm(), 0.0, 1e-4) << k;
  }
}

// The candidate head scores every candidate with one function of its own clearance, its velocity
// and the state. A fan that lists each velocity twice (speeds [5, 5]) shows it: swapping the
// clearances of the two copies of every velocity swaps their logits, and the command stays the
// same, on the fast path and in TorchScript alike. An MLP over all clearances has one weight per
// index and would change the command.
TEST(Train, CandidateHeadScoresEveryCandidateByOneRule) {
  const std::string observation =
      "  observation:\n"
      "    - {component: goal_velocity, value: [3, 0, 0]}\n"
      "    - {component: rotation_matrix, order: column_major}\n"
      "    - {component: position}\n"
      "    - {component: velocity, frame: world}\n"
      "    - {component: body_rates}\n"
      "    - {component: world_box_distance, faces: [x_min, x_max, y_min, y_max, z_min, z_max]}\n"
      "    - {component: candidate_clearance, count: 8, speeds: [5, 5], headings: 3, climbs: "
      "HEADINGS}\n";
  auto config = [&](const std::string& climbs, const std::string& mode) {
    std::string obs = observation;
    obs.replace(obs.find("HEADINGS"), 8, climbs);
    return "format: dodgebench-train/1\nkind: teacher\nenvironment:\n"
           "  num_envs: 4\n  threads: 2\n  seed: 5\n" +
           obs +
           "  scenarios_per_level: 2\n  curriculum: [{levels: [{level: easy}]}]\n"
           "  action: {mode: " +
           mode +
           "}\n"
           "ppo: {total_steps: 128, n_steps: 32, epochs: 1, minibatch: 64, hidden: [16, 16], "
           "candidate_head: [8, 6], warm_start: {expert: 'builtin:reactive', iterations: 2, "
           "episodes: 2, epochs: 2, critic_iterations: 1}}\n"
           "validation: {level: easy, episodes: 2, every: 1}\n";
  };
  const std::string fan =
      "candidates, candidate_speeds: [5, 5], candidate_headings: 3, "
      "candidate_climbs: 3";
  testing::TempDir dir;
  std::ofstream(dir.File("h.yaml")) << config("3", fan);
  TrainRun run;
  run.git_commit = "test";
  run.out = dir.File("h.pt");
  TrainTeacher(LoadTrainConfig(dir.File("h.yaml")), Drone(), run);
  const auto fast = LoadNetworkPolicy(run.out);  // fed network inputs below
  EXPECT_EQ(fast->spec().runtime, "eigen fast path");
  EXPECT_TRUE(LoadPolicy(run.out, Drone())->spec().observation.Size() > 45u);  // what it senses
  const auto slow = LoadInterpreted(run.out);
  // goal velocity 3, R_WB 9 (3-11), position 3, velocity 3 (15-17), body rates 3, box 6, then
  // the 18 clearances from 27: candidate k and k + 9 fly the same velocity.
  ASSERT_EQ(fast->spec().observation.Size(), 45u);
  double moved = 0;
  for (int k = 0; k < 12; ++k) {
    std::vector<double> o(45);
    for (size_t i = 0; i < o.size(); ++i) o[i] = 3 * std::cos(static_cast<double>(i) * 0.9 + k);
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(0.2 * k, Eigen::Vector3d(1.0, std::sin(k), 0.5).normalized())
            .toRotationMatrix();
    for (int c = 0; c < 9; ++c) o[3 + static_cast<size_t>(c)] = R(c % 3, c / 3);
    std::vector<double> swapped = o, other = o;
    for (size_t j = 0; j < 9; ++j) {
      std::swap(swapped[27 + j], swapped[36 + j]);
      other[27 + j] = 1.5 + 1.5 * std::sin(3.0 * static_cast<double>(j) + k);
      other[36 + j] = 1.5 + 1.5 * std::cos(2.0 * static_cast<double>(j) - k);
    }
    for (const auto& p : {fast, slow}) {
      auto s1 = p->NewEpisode(), s2 = p->NewEpisode(), s3 = p->NewEpisode();
      const Command<double> a = p->Act(o.data(), s1.get());
      const Command<double> b = p->Act(swapped.data(), s2.get());
      const Command<double> c = p->Act(other.data(), s3.get());
      EXPECT_NEAR(a.collective_thrust, b.collective_thrust, 1e-6) << k;
      EXPECT_NEAR((a.w_cmd_B - b.w_cmd_B).norm(), 0.0, 1e-6) << k;
      moved += std::abs(a.collective_thrust - c.collective_thrust) + (a.w_cmd_B - c.w_cmd_B).norm();
    }
    auto s1 = fast->NewEpisode(), s2 = slow->NewEpisode();
    const Command<double> f = fast->Act(o.data(), s1.get());
    const Command<double> w = slow->Act(o.data(), s2.get());
    EXPECT_NEAR(f.collective_thrust, w.collective_thrust, 1e-4) << k;
    EXPECT_NEAR((f.w_cmd_B - w.w_cmd_B).norm(), 0.0, 1e-4) << k;
  }
  EXPECT_GT(moved, 1e-3) << "the clearances do not reach the command";
  // A student's configuration on the fan with `velocities` (candidate_clearance's
  // obstacle_velocities) and `dagger` (the flow map's contents).
  auto student_config = [&](const std::string& velocities, const std::string& dagger) {
    std::string obs = observation;
    obs.replace(obs.find("HEADINGS}"), 9, "3, obstacle_velocities: " + velocities + "}");
    return "format: dodgebench-train/1\nkind: student\nenvironment:\n"
           "  num_envs: 4\n  threads: 2\n  seed: 6\n" +
           obs +
           "  scenarios_per_level: 2\n  curriculum: [{levels: [{level: easy}]}]\n"
           "  action: {mode: " +
           fan + "}\ndagger: {" + dagger + "}\nvalidation: {level: easy, episodes: 1}\n";
  };
  // The student's candidate head reads the LSTM's output: the same over a whole sequence.
  {
    std::ofstream(dir.File("s.yaml")) << student_config(
        "false",
        "iterations: 2, episodes_per_iteration: 4, epochs: 4, chunk: 10, batch: 4, "
        "learning_rate: 0.01, hidden: [8], lstm: 8, candidate_head: [6]");
    TrainRun srun;
    srun.git_commit = "test";
    srun.teacher = run.out;
    srun.out = dir.File("s.pt");
    TrainStudent(LoadTrainConfig(dir.File("s.yaml")), Drone(), srun);
    const auto student = LoadNetworkPolicy(srun.out);
    EXPECT_TRUE(student->spec().recurrent);
    EXPECT_EQ(student->spec().runtime, "eigen fast path");
    const auto student_slow = LoadInterpreted(srun.out);
    double student_moved = 0;
    for (const auto& p : {student, student_slow}) {
      auto plain = p->NewEpisode(), swapped = p->NewEpisode(), changed = p->NewEpisode(),
           reference = student_slow->NewEpisode();
      for (int k = 0; k < 6; ++k) {
        std::vector<double> o(45);
        for (size_t i = 0; i < o.size(); ++i) o[i] = 2 * std::sin(static_cast<double>(i) * 0.4 + k);
        const Eigen::Matrix3d R =
            Eigen::AngleAxisd(0.2 * k, Eigen::Vector3d(1.0, 0.5, std::cos(k)).normalized())
                .toRotationMatrix();
        for (int c = 0; c < 9; ++c) o[3 + static_cast<size_t>(c)] = R(c % 3, c / 3);
        std::vector<double> w = o, other = o;
        for (size_t j = 0; j < 9; ++j) {
          std::swap(w[27 + j], w[36 + j]);
          other[27 + j] = 1.5 + 1.5 * std::sin(3.0 * static_cast<double>(j) + k);
          other[36 + j] = 1.5 + 1.5 * std::cos(2.0 * static_cast<double>(j) - k);
        }
        const Command<double> a = p->Act(o.data(), plain.get());
        const Command<double> b = p->Act(w.data(), swapped.get());
        const Command<double> d = p->Act(other.data(), changed.get());
        student_moved +=
            std::abs(a.collective_thrust - d.collective_thrust) + (a.w_cmd_B - d.w_cmd_B).norm();
        EXPECT_NEAR(a.collective_thrust, b.collective_thrust, 1e-6) << k;
        EXPECT_NEAR((a.w_cmd_B - b.w_cmd_B).norm(), 0.0, 1e-6) << k;
        const Command<double> t = student_slow->Act(o.data(), reference.get());
        EXPECT_NEAR(a.collective_thrust, t.collective_thrust, 1e-4) << k;
        EXPECT_NEAR((a.w_cmd_B - t.w_cmd_B).norm(), 0.0, 1e-4) << k;
      }
    }
    EXPECT_GT(student_moved, 1e-3) << "the clearances do not reach the student's command";
  }
  // A student warm-started from the teacher, its head reading the MLP's output beside the
  // LSTM's (skip): untrained (learning rate 0) it commands what the teacher does, step after step;
  // trained, the fast path still equals TorchScript, and its memory reaches the command.
  {
    auto warm = [&](const std::string& name, const std::string& rate) {
      std::ofstream(dir.File(name + ".yaml")) << student_config(
          "estimated",
          "iterations: 2, episodes_per_iteration: 4, epochs: 6, chunk: 10, batch: 4, "
          "learning_rate: " +
              rate +
              ", hidden: [16, 16], lstm: 8, candidate_head: [8, 6], skip: true, "
              "warm_start: teacher");
      TrainRun wrun;
      wrun.git_commit = "test";
      wrun.teacher = run.out;
      wrun.out = dir.File(name + ".pt");
      TrainStudent(LoadTrainConfig(dir.File(name + ".yaml")), Drone(), wrun);
      return wrun.out;
    };
    auto observation_k = [](int k) {
      std::vector<double> o(45);
      for (size_t i = 0; i < o.size(); ++i) o[i] = 2.5 * std::sin(static_cast<double>(i) * 0.7 + k);
      const Eigen::Matrix3d R =
          Eigen::AngleAxisd(0.3 * k, Eigen::Vector3d(0.5, 1.0, std::sin(k)).normalized())
              .toRotationMatrix();
      for (int c = 0; c < 9; ++c) o[3 + static_cast<size_t>(c)] = R(c % 3, c / 3);
      for (size_t j = 0; j < 18; ++j)
        o[27 + j] = 1.5 + 1.5 * std::sin(1.3 * static_cast<double>(j) + 0.7 * k);
      return o;
    };
    const std::string untrained = warm("w0", "0");
    for (const auto& p : {LoadNetworkPolicy(untrained), LoadInterpreted(untrained)}) {
      auto s = p->NewEpisode();
      for (int k = 0; k < 16; ++k) {
        const std::vector<double> o = observation_k(k);
        auto ts = fast->NewEpisode();
        const Command<double> a = p->Act(o.data(), s.get());
        const Command<double> t = fast->Act(o.data(), ts.get());
        EXPECT_NEAR(a.collective_thrust, t.collective_thrust, 1e-5) << k;
        EXPECT_NEAR((a.w_cmd_B - t.w_cmd_B).norm(), 0.0, 1e-5) << k;
      }
    }
    // The command is the best-scored candidate's, so the memory shows only where it changes the
    // choice: 32 observations, and a rate at which some choices change on every BLAS kernel tried
    // (SkylakeX/Cooperlake on two threads, Haswell on one).
    const std::string trained = warm("w1", "0.02");
    const auto wfast = LoadNetworkPolicy(trained), wslow = LoadInterpreted(trained);
    EXPECT_EQ(wfast->spec().runtime, "eigen fast path");
    double memory = 0;
    for (int history = 0; history < 2; ++history) {
      auto f = wfast->NewEpisode(), w = wslow->NewEpisode(), again = wfast->NewEpisode();
      for (int k = 0; k < 32; ++k) {
        const std::vector<double> o = observation_k(history == 0 ? k : 31 - k);
        const Command<double> a = wfast->Act(o.data(), f.get());
        const Command<double> b = wslow->Act(o.data(), w.get());
        EXPECT_NEAR(a.collective_thrust, b.collective_thrust, 1e-4) << k;
        EXPECT_NEAR((a.w_cmd_B - b.w_cmd_B).norm(), 0.0, 1e-4) << k;
        // The same observation on the first step of an episode: only the memory differs.
        const Command<double> c = wfast->Act(o.data(), again.get());
        again = wfast->NewEpisode();
        memory +=
            std::abs(a.collective_thrust - c.collective_thrust) + (a.w_cmd_B - c.w_cmd_B).norm();
      }
    }
    EXPECT_GT(memory, 1e-3) << "the trained student's memory does not reach its command";
  }
  // Warm starts need an archive of the same shapes: named, and nothing written.
  {
    auto refused = [&](const std::string& teacher, const std::string& widths) {
      std::ofstream(dir.File("r.yaml"))
          << student_config("estimated", "iterations: 1, episodes_per_iteration: 4, lstm: 8, " +
                                             widths + ", skip: true, warm_start: teacher");
      TrainRun r;
      r.git_commit = "test";
      r.teacher = teacher;
      r.out = dir.File("r.pt");
      try {
        TrainStudent(LoadTrainConfig(dir.File("r.yaml")), Drone(), r);
        ADD_FAILURE() << "warm-started from " << teacher << " with " << widths;
      } catch (const InputError& e) {
        EXPECT_FALSE(std::filesystem::exists(r.out));
        return std::string(e.what());
      }
      return std::string();
    };
    EXPECT_THAT(refused(run.out, "hidden: [16, 12], candidate_head: [8, 6]"),
                HasSubstr("dagger.warm_start: teacher needs pi1_w of the student's shape"));
    EXPECT_THAT(refused(run.out, "hidden: [16, 16], candidate_head: [8]"),
                HasSubstr("ch1_w of the student's shape [1, 8] (found [6, 8])"));
    EXPECT_THAT(refused("builtin:reactive", "hidden: [16, 16], candidate_head: [8, 6]"),
                HasSubstr("builtin:reactive: dagger.warm_start: teacher needs the teacher to be "
                          "a dodgebench archive"));
  }
  // The head needs the clearances of the action's own fan, and the candidates action.
  std::ofstream(dir.File("m.yaml")) << config("5", fan);
  TrainRun bad = run;
  bad.out = dir.File("m.pt");
  try {
    TrainTeacher(LoadTrainConfig(dir.File("m.yaml")), Drone(), bad);
    ADD_FAILURE() << "a candidate head over another fan's clearances";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("the candidate head needs a candidate_clearance component "
                                    "with the action's own fan"));
  }
  EXPECT_FALSE(std::filesystem::exists(bad.out));
  EXPECT_THAT(ConfigError(dir, "v.yaml", config("3", "velocity")), HasSubstr("candidate_head"));
}

// The slot encoder: it finds teacher-v1's slots, and the archive gives the same command for any
// order of the slots (shared weights, max-pooled, one normalisation per field), on the fast path
// and in TorchScript alike.
TEST(Train, SlotEncoderGivesTheSameCommandForAnyOrderOfTheSlots) {
  // teacher-v1: goal velocity 3, R_WB 9, position 3, velocity 3 (at 15), body rates 3, box 4,
  // then 10 slots of 8 values from 25.
  const SlotBlock b = FindSlotBlock(ObservationPreset("teacher-v1"));
  EXPECT_EQ(b.offset, 25u);
  EXPECT_EQ(b.count, 10u);
  EXPECT_EQ(b.size, 8u);
  EXPECT_EQ(b.velocity, 15u);
  testing::TempDir dir;
  std::ofstream(dir.File("s.yaml"))
      << "format: dodgebench-train/1\nkind: teacher\nenvironment:\n"
         "  num_envs: 4\n  threads: 2\n  seed: 5\n  observation: teacher-v1\n"
         "  scenarios_per_level: 2\n  curriculum: [{levels: [{level: easy}]}]\n"
         "ppo: {total_steps: 128, n_steps: 32, epochs: 1, minibatch: 64, hidden: [16, 16], "
         "slot_encoder: [12, 6]}\n"
         "validation: {level: easy, episodes: 2, every: 1}\n";
  TrainRun run;
  run.git_commit = "test";
  run.out = dir.File("s.pt");
  TrainTeacher(LoadTrainConfig(dir.File("s.yaml")), Drone(), run);
  const auto fast = LoadPolicy(run.out, Drone());
  EXPECT_EQ(fast->spec().runtime, "eigen fast path");
  const auto slow = LoadInterpreted(run.out);
  for (int k = 0; k < 10; ++k) {
    std::vector<double> o(105);
    for (size_t i = 0; i < o.size(); ++i) o[i] = 3 * std::cos(static_cast<double>(i) * 0.7 + k);
    std::vector<double> swapped = o;  // slots 0 and 2 trade places, slot 5 takes slot 9's values
    for (size_t f = 0; f < 8; ++f) {
      std::swap(swapped[25 + f], swapped[25 + 16 + f]);
      swapped[25 + 40 + f] = o[25 + 72 + f];
      swapped[25 + 72 + f] = o[25 + 40 + f];
    }
    std::vector<double> changed = o;  // every slot moved: the command should move
    for (size_t j = 0; j < 10; ++j) changed[25 + 8 * j] += 2.0;
    for (const auto& p : {fast, slow}) {
      auto s1 = p->NewEpisode(), s2 = p->NewEpisode(), s3 = p->NewEpisode();
      const Command<double> a = p->Act(o.data(), s1.get());
      const Command<double> c = p->Act(swapped.data(), s2.get());
      const Command<double> d = p->Act(changed.data(), s3.get());
      EXPECT_NEAR(a.collective_thrust, c.collective_thrust, 1e-5) << k;
      EXPECT_NEAR((a.w_cmd_B - c.w_cmd_B).norm(), 0.0, 1e-5) << k;
      EXPECT_GT(
          std::abs(a.collective_thrust - d.collective_thrust) + (a.w_cmd_B - d.w_cmd_B).norm(),
          1e-7)
          << k << ": the slots do not reach the command";
    }
    auto s1 = fast->NewEpisode(), s2 = slow->NewEpisode();
    const Command<double> f = fast->Act(o.data(), s1.get());
    const Command<double> w = slow->Act(o.data(), s2.get());
    EXPECT_NEAR(f.collective_thrust, w.collective_thrust, 1e-4) << k;
    EXPECT_NEAR((f.w_cmd_B - w.w_cmd_B).norm(), 0.0, 1e-4) << k;
  }
  // An observation without obstacle slots is refused before any training.
  std::ofstream(dir.File("n.yaml"))
      << "format: dodgebench-train/1\nkind: teacher\nenvironment:\n"
         "  observation: [{component: velocity}]\n  curriculum: [{levels: [{level: easy}]}]\n"
         "ppo: {slot_encoder: [8]}\n";
  try {
    TrainTeacher(LoadTrainConfig(dir.File("n.yaml")), Drone(), run);
    ADD_FAILURE() << "a slot encoder without slots";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("the slot encoder needs an obstacles component"));
  }
}

TEST(Train, ConfigErrorsNameTheField) {
  testing::TempDir dir;
  EXPECT_THAT(ConfigError(dir, "a.yaml",
                          "format: dodgebench-train/1\nkind: teacher\n"
                          "environment: {curriculum: [{levels: [{level: easy}]}]}\n"
                          "ppo: {n_steps: 0}\n"),
              HasSubstr("n_steps"));
  EXPECT_THAT(ConfigError(dir, "b.yaml", "format: dodgebench-train/1\nkind: tutor\n"),
              HasSubstr("kind"));
  EXPECT_THAT(ConfigError(dir, "p.yaml",
                          "format: dodgebench-train/1\nkind: student\n"
                          "environment: {curriculum: [{levels: [{level: easy}]}]}\n"
                          "dagger: {packing: rows}\n"),
              HasSubstr("packing"));
  EXPECT_THAT(ConfigError(dir, "q.yaml",
                          "format: dodgebench-train/1\nkind: student\n"
                          "environment: {curriculum: [{levels: [{level: easy}]}]}\n"
                          "dagger: {max_train_steps: -5}\n"),
              HasSubstr("max_train_steps"));
  EXPECT_THAT(ConfigError(dir, "c.yaml",
                          "format: dodgebench-train/1\nkind: teacher\n"
                          "environment: {curriculum: [{levels: [{level: easy}]}]}\n"
                          "validation: {first_seed: 1000000}\n"),
              HasSubstr("training-split seeds"));
  // Validation suites: one form or the other, each suite's level and environment known.
  const std::string teacher =
      "format: dodgebench-train/1\nkind: teacher\n"
      "environment: {curriculum: [{levels: [{level: easy}]}]}\n";
  EXPECT_THAT(ConfigError(dir, "s1.yaml",
                          teacher + "validation: {level: easy, suites: "
                                    "[{level: medium}]}\n"),
              HasSubstr("either suites or level/environment/episodes"));
  EXPECT_THAT(ConfigError(dir, "s2.yaml",
                          teacher + "validation: {suites: [{level: medium, "
                                    "environment: jungle}]}\n"),
              HasSubstr("'jungle'"));
  EXPECT_THAT(ConfigError(dir, "s3.yaml", teacher + "validation: {suites: [{level: medum}]}\n"),
              HasSubstr("medum"));
  EXPECT_THAT(ConfigError(dir, "s4.yaml", teacher + "validation: {suites: []}\n"),
              HasSubstr("at least one suite"));
  EXPECT_THAT(
      ConfigError(dir, "s5.yaml", teacher + "validation: {suites: [{level: easy, episodes: 0}]}\n"),
      HasSubstr("episodes"));
  EXPECT_THAT(ConfigError(dir, "s6.yaml", teacher + "validation: {environment: forrest}\n"),
              HasSubstr("'forrest'"));
  // A custom observation is read with the layout vocabulary, errors named by field.
  EXPECT_THAT(ConfigError(dir, "d.yaml",
                          "format: dodgebench-train/1\nkind: teacher\n"
                          "environment: {observation: [{component: lidar}], "
                          "curriculum: [{levels: [{level: easy}]}]}\n"),
              HasSubstr("environment.observation[0].component: unknown component 'lidar'"));
  // An unknown key of a component is refused: ignoring it could change what the policy reads.
  EXPECT_THAT(ConfigError(dir, "u.yaml",
                          "format: dodgebench-train/1\nkind: student\n"
                          "environment: {observation: [{component: candidate_clearance, count: 4, "
                          "obstacle_velocity: false}], curriculum: [{levels: [{level: easy}]}]}\n"),
              HasSubstr("environment.observation[0].obstacle_velocity: unknown key for component "
                        "'candidate_clearance'"));
  // A student reads no obstacle velocities unless the configuration says it is an ablation.
  const std::string student =
      "format: dodgebench-train/1\nkind: student\nenvironment: "
      "{observation: OBS, curriculum: [{levels: [{level: easy}]}]}\n";
  auto with = [&](const std::string& obs, const std::string& rest) {
    std::string t = student;
    t.replace(t.find("OBS"), 3, obs);
    return t + rest;
  };
  EXPECT_THAT(ConfigError(dir, "v.yaml", with("teacher-v1", "")),
              HasSubstr("environment.observation: a student reads no obstacle velocities, and "
                        "this layout ('teacher-v1') does"));
  EXPECT_THAT(ConfigError(dir, "w.yaml", with("[{component: candidate_clearance, count: 4}]", "")),
              HasSubstr("this layout ('custom') does"));
  EXPECT_EQ(ConfigError(dir, "x.yaml",
                        with("[{component: candidate_clearance, count: 4, "
                             "obstacle_velocities: false}]",
                             "")),
            "");
  EXPECT_EQ(ConfigError(dir, "y.yaml", with("teacher-v1", "dagger: {privileged: true}\n")), "");
  EXPECT_THAT(ConfigError(dir, "z.yaml", with("teacher-v1", "dagger: {privileged: maybe}\n")),
              HasSubstr("privileged"));
  // A skip connection needs the candidate head; the warm start needs the skip connection.
  EXPECT_THAT(ConfigError(dir, "k1.yaml", with("student-v1", "dagger: {skip: true}\n")),
              HasSubstr("dagger.skip"));
  EXPECT_THAT(ConfigError(dir, "k2.yaml", with("student-v1", "dagger: {warm_start: teacher}\n")),
              HasSubstr("a setting of a student with skip: true"));
  EXPECT_THAT(ConfigError(dir, "k3.yaml", with("student-v1", "dagger: {warm_start: planner}\n")),
              HasSubstr("none or teacher"));
  // The velocity action needs the rotation and world velocity in the observation.
  std::ofstream(dir.File("e.yaml"))
      << "format: dodgebench-train/1\nkind: teacher\nenvironment: {num_envs: 1, "
         "scenarios_per_level: 1, observation: [{component: position}], action: {mode: velocity}, "
         "curriculum: [{levels: [{level: easy}]}]}\n";
  try {
    VecEnv env(LoadTrainConfig(dir.File("e.yaml")).env, Drone());
    ADD_FAILURE() << "a velocity action without the rotation in the observation";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("needs rotation_matrix (column-major) and velocity"));
  }
}

// A student's configuration, easy open field, with the given `validation` (YAML flow text).
TrainConfig ConfigWithValidation(const testing::TempDir& dir, const std::string& validation) {
  std::ofstream(dir.File("v.yaml"))
      << "format: dodgebench-train/1\nkind: student\n"
         "environment: {observation: student-v1, curriculum: [{levels: [{level: easy}]}]}\n"
         "validation: "
      << validation << "\n";
  return LoadTrainConfig(dir.File("v.yaml"));
}

// Several validation suites: each flies its own episodes, exactly as that suite alone would.
TEST(Train, ValidationSuitesAddUpTheirOwnEpisodes) {
  testing::TempDir dir;
  auto config = [&](const std::string& validation) {
    return ConfigWithValidation(dir, validation).validation;
  };
  const ValidationConfig both = config(
      "{first_seed: 900010, suites: [{level: hard, episodes: 3}, "
      "{level: easy, environment: street, episodes: 2}]}");
  ASSERT_EQ(both.suites.size(), 2u);
  EXPECT_EQ(both.Name(), "hard+street-easy");
  const ValidationConfig hard = config("{first_seed: 900010, level: hard, episodes: 3}");
  const ValidationConfig street =
      config("{first_seed: 900010, level: easy, environment: street, episodes: 2}");
  EXPECT_EQ(street.Name(), "street-easy");
  const std::string policy = "builtin:reactive";
  const ValidationResult vb = Validate(policy, both, Drone(), 2);
  const ValidationResult vh = Validate(policy, hard, Drone(), 1);
  const ValidationResult vs = Validate(policy, street, Drone(), 2);
  EXPECT_EQ(vb.episodes, 5);
  ASSERT_EQ(vb.suite_successes.size(), 2u);
  EXPECT_EQ(vb.suite_successes[0], vh.successes);
  EXPECT_EQ(vb.suite_successes[1], vs.successes);
  EXPECT_EQ(vb.successes, vh.successes + vs.successes);
  EXPECT_NEAR(vb.progress, (3 * vh.progress + 2 * vs.progress) / 5, 1e-9);
  EXPECT_EQ(ValidationSummary(both, vb), std::to_string(vb.successes) + "/5 (hard " +
                                             std::to_string(vh.successes) + "/3, street-easy " +
                                             std::to_string(vs.successes) + "/2)");
  EXPECT_EQ(ValidationSummary(hard, vh), std::to_string(vh.successes) + "/3");
}

// The archive's metadata gives the validation it was kept by: one suite as its level and
// environment; several as the list, each with its episodes and successes, then the totals. It
// stays metadata the policy loader accepts.
TEST(Train, ArchiveMetadataGivesEachValidationSuite) {
  testing::TempDir dir;
  const TrainConfig several = ConfigWithValidation(
      dir,
      "{suites: [{level: hard, episodes: 3}, {level: easy, environment: street, episodes: 2}]}");
  ArchiveInfo info;
  info.name = "a student";
  info.observation = several.env.observation;
  info.obs_dim = static_cast<int64_t>(several.env.observation.Size());
  info.lstm = 8;
  info.training_fields = "\"method\": \"dagger\"";
  info.git_commit = "abc";
  info.iteration = 4;
  ValidationResult v;
  v.episodes = 5;
  v.successes = 4;
  v.suite_successes = {3, 1};
  v.average_speed = 4.25;
  const std::string text = ArchiveMetadata(info, Drone(), several, v);
  const YAML::Node validation = YAML::Load(text)["training"]["validation"];
  ASSERT_TRUE(validation["suites"].IsSequence()) << text;
  ASSERT_EQ(validation["suites"].size(), 2u);
  const YAML::Node first = validation["suites"][0], second = validation["suites"][1];
  EXPECT_EQ(first["level"].as<std::string>(), "hard");
  EXPECT_EQ(first["environment"].as<std::string>(), "none");
  EXPECT_EQ(first["episodes"].as<int>(), 3);
  EXPECT_EQ(first["successes"].as<int>(), 3);
  EXPECT_EQ(second["level"].as<std::string>(), "easy");
  EXPECT_EQ(second["environment"].as<std::string>(), "street");
  EXPECT_EQ(second["episodes"].as<int>(), 2);
  EXPECT_EQ(second["successes"].as<int>(), 1);
  EXPECT_EQ(validation["episodes"].as<int>(), 5);
  EXPECT_EQ(validation["successes"].as<int>(), 4);
  EXPECT_EQ(validation["average_speed"].as<double>(), 4.25);
  EXPECT_FALSE(validation["level"]);
  EXPECT_EQ(YAML::Load(text)["training"]["iteration"].as<int>(), 4);
  const PolicySpec spec = ParsePolicyMetadata(text, "test");
  EXPECT_EQ(spec.name, "a student");
  EXPECT_TRUE(spec.recurrent);

  const TrainConfig one =
      ConfigWithValidation(dir, "{level: medium, environment: forest, episodes: 6}");
  v.suite_successes = {4};
  const YAML::Node single =
      YAML::Load(ArchiveMetadata(info, Drone(), one, v))["training"]["validation"];
  EXPECT_FALSE(single["suites"]);
  EXPECT_EQ(single["level"].as<std::string>(), "medium");
  EXPECT_EQ(single["environment"].as<std::string>(), "forest");
  EXPECT_EQ(single["successes"].as<int>(), 4);
}

}  // namespace
}  // namespace dodge
