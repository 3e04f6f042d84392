// Episodes and runs with test-local policies (the evaluator does not need LibTorch).
#include "dodge/evaluation/episode.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <stdexcept>

#include "dodge/evaluation/run.h"
#include "dodge/physics/errors.h"
#include "test_files.h"

namespace dodge {
namespace {

// Flies along +x at `speed` from a standing start, holding height: a small PD controller on
// position, velocity and attitude, reading [position, velocity, R_WB column-major].
class Forward final : public Policy {
 public:
  explicit Forward(double speed, std::string mode = "") : speed_(speed), mode_(std::move(mode)) {
    spec_.name = "forward";
    spec_.observation.components = {component::Position{}, component::Velocity{},
                                     component::RotationMatrix{}};
  }
  const PolicySpec& spec() const override { return spec_; }
  Command<double> Act(const double* o, PolicyState*) const override {
    if (mode_ == "throw" && o[0] > 2.0) throw std::runtime_error("boom");
    if (mode_ == "nan" && o[0] > 2.0)
      return Command<double>::Ctbr(std::nan(""), Eigen::Vector3d::Zero());
    if (mode_ == "climb") return Command<double>::Ctbr(14.0, Eigen::Vector3d::Zero());
    const Eigen::Vector3d p(o[0], o[1], o[2]), v(o[3], o[4], o[5]);
    Eigen::Matrix3d R;
    for (int k = 0; k < 9; ++k) R(k % 3, k / 3) = o[6 + k];
    Eigen::Vector3d a(std::clamp(2.0 * (speed_ - v.x()), -5.0, 5.0), -2.0 * p.y() - 2.0 * v.y(),
                      4.0 * (1.0 - p.z()) - 3.0 * v.z() + 9.8066);
    const Eigen::Vector3d z = R.col(2), zd = a.normalized();
    const Eigen::Vector3d e = R.transpose() * z.cross(zd);
    return Command<double>::Ctbr(a.dot(z), Eigen::Vector3d(9 * e.x(), 9 * e.y(), 0));
  }

 private:
  double speed_;
  std::string mode_;
  PolicySpec spec_;
};

Scenario Course(const std::vector<std::pair<Eigen::Vector3d, double>>& spheres,
                double time_limit = 30) {
  Scenario s;
  s.name = "course";
  s.bounds = AxisBox{Eigen::Vector3d(-5, -10, 0), Eigen::Vector3d(65, 10, 10)};
  s.start.position_min = s.start.position_max = Eigen::Vector3d(0, 0, 1);
  s.goal_x = 60;
  s.time_limit = time_limit;
  int k = 0;
  for (const auto& [p, r] : spheres) {
    ObstacleSpec o{"ball" + std::to_string(k++), Shape::Sphere(r), "", {}, {}, nullptr};
    o.motion_spec.position = p;
    o.motion = MakeMotion(o.motion_spec, o.id);
    s.obstacles.push_back(o);
  }
  return s;
}

// Independent of the collision world: the body sampled densely (box corners and edges, 128
// points on each rotor disc's rim) against the analytic sphere, along the recorded poses
// interpolated between steps.
double BodyToSphere(const VehicleParams& vehicle, const Eigen::Vector3d& p,
                    const Eigen::Quaterniond& q, const Eigen::Vector3d& c, double r) {
  const auto& body = vehicle.collision_body();
  double best = 1e9;
  auto test = [&](const Eigen::Vector3d& p_B) {
    best = std::min(best, (p + q * p_B - c).norm() - r);
  };
  const Eigen::Vector3d h = body.body_size / 2;
  for (int k = 0; k < 8; ++k)
    test(Eigen::Vector3d(k & 1 ? h.x() : -h.x(), k & 2 ? h.y() : -h.y(), k & 4 ? h.z() : -h.z()));
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d centre(vehicle.dynamics().rotor_xy_B(0, i),
                                 vehicle.dynamics().rotor_xy_B(1, i), body.propeller_z);
    for (int k = 0; k < 128; ++k) {
      const double a = 2 * M_PI * k / 128;
      for (double dz : {-body.propeller_thickness / 2, body.propeller_thickness / 2})
        test(centre + Eigen::Vector3d(body.propeller_radius * std::cos(a),
                                      body.propeller_radius * std::sin(a), dz));
    }
  }
  return best;
}

TEST(Episode, StraightHitsTheBallWhenTheOracleSaysAndPassesTheGap) {
  const VehicleParams vehicle = VehicleParams::Preset("dodgedrone");
  const Forward policy(5.0);
  EpisodeConfig config;
  config.record = true;
  // Free flight: the reference path.
  const Scenario free = Course({});
  const CollisionWorld free_world(WorldObjects(free), vehicle);
  const EpisodeResult ref = RunEpisode(free, free_world, vehicle, policy, config, 1);
  ASSERT_EQ(ref.end, EpisodeEnd::kGoal);
  ASSERT_TRUE(ref.success);
  // A 0.5 m ball on the line at x = 20: the oracle's first contact along the free path.
  const Eigen::Vector3d c(20, 0, 1);
  double t_oracle = -1;
  for (size_t k = 1; k < ref.steps.size() && t_oracle < 0; ++k) {
    const auto& a = ref.steps[k - 1];
    const auto& b = ref.steps[k];
    for (int j = 1; j <= 200; ++j) {
      const double u = j / 200.0;
      const Eigen::Vector3d p = a.state.p_WB + u * (b.state.p_WB - a.state.p_WB);
      const Eigen::Quaterniond q = a.state.q_WB.slerp(u, b.state.q_WB);
      if (BodyToSphere(vehicle, p, q, c, 0.5) <= 0) {
        t_oracle = a.t + u * (b.t - a.t);
        break;
      }
    }
  }
  ASSERT_GT(t_oracle, 0);
  const Scenario hit = Course({{c, 0.5}});
  const CollisionWorld hit_world(WorldObjects(hit), vehicle);
  const EpisodeResult r = RunEpisode(hit, hit_world, vehicle, policy, config, 1);
  EXPECT_EQ(r.end, EpisodeEnd::kContact);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.contact_object, "ball0");
  ASSERT_TRUE(r.contact_time.has_value());
  EXPECT_NEAR(*r.contact_time, t_oracle, 2e-4);  // 200 samples per 20 ms step: 0.1 ms
  // A gap: two 0.5 m balls 0.8 m apart between surfaces; the drone (0.38 m across) passes.
  const Scenario gap = Course({{{20, 0.9, 1}, 0.5}, {{20, -0.9, 1}, 0.5}});
  const CollisionWorld gap_world(WorldObjects(gap), vehicle);
  const EpisodeResult g = RunEpisode(gap, gap_world, vehicle, policy, config, 1);
  EXPECT_EQ(g.end, EpisodeEnd::kGoal);
  EXPECT_TRUE(g.success);
  EXPECT_GT(g.min_clearance, 0.0);
  EXPECT_LT(g.min_clearance, 0.4 - 0.12);
  EXPECT_EQ(g.near_misses, 0);
  // Metrics of the free flight.
  EXPECT_NEAR(*ref.time_to_finish, *ref.segment_times[5], 1e-12);
  for (size_t k = 1; k < 6; ++k) EXPECT_GT(*ref.segment_times[k], *ref.segment_times[k - 1]);
  EXPECT_NEAR(ref.max_speed, 5.0, 0.3);
  EXPECT_GT(ref.path_length, 59.9);
}

TEST(Episode, EveryEndIsReachable) {
  const VehicleParams vehicle = VehicleParams::Preset("dodgedrone");
  const Scenario s = Course({{{30, 0, 1}, 0.5}}, 4.0);
  const CollisionWorld world(WorldObjects(s), vehicle);
  EpisodeConfig config;
  EXPECT_EQ(RunEpisode(s, world, vehicle, Forward(5.0), config, 0).end, EpisodeEnd::kTimeout);
  EXPECT_EQ(RunEpisode(s, world, vehicle, Forward(5.0, "climb"), config, 0).end,
            EpisodeEnd::kOutOfBounds);
  const EpisodeResult thrown = RunEpisode(s, world, vehicle, Forward(5.0, "throw"), config, 0);
  EXPECT_EQ(thrown.end, EpisodeEnd::kPolicyError);
  EXPECT_THAT(thrown.error, ::testing::HasSubstr("boom"));
  const EpisodeResult nan = RunEpisode(s, world, vehicle, Forward(5.0, "nan"), config, 0);
  EXPECT_EQ(nan.end, EpisodeEnd::kPolicyError);
  EXPECT_THAT(nan.error, ::testing::HasSubstr("non-finite command"));
  const Scenario long_run = Course({{{30, 0, 1}, 0.5}});
  const CollisionWorld long_world(WorldObjects(long_run), vehicle);
  EXPECT_EQ(RunEpisode(long_run, long_world, vehicle, Forward(5.0), config, 0).end,
            EpisodeEnd::kContact);
  // DodgeDrone's counting: the contact does not end the episode, each step in contact is a crash.
  config.dodgedrone_compat = true;
  const EpisodeResult compat = RunEpisode(long_run, long_world, vehicle, Forward(5.0), config, 0);
  EXPECT_GT(compat.crashes, 1);
  EXPECT_FALSE(compat.success);
  EXPECT_NE(compat.end, EpisodeEnd::kContact);
}

TEST(Episode, ALatencyWithinTheStepLiesBetweenNoDelayAndOneStep) {
  const VehicleParams vehicle = VehicleParams::Preset("dodgedrone");
  const Scenario s = Course({});
  const CollisionWorld world(WorldObjects(s), vehicle);
  EpisodeConfig config;
  auto finish = [&](int steps, double latency) {
    config.action_delay_steps = steps;
    config.latency = latency;
    const EpisodeResult r = RunEpisode(s, world, vehicle, Forward(8.0), config, 0);
    EXPECT_TRUE(r.success);
    return *r.segment_times[0];
  };
  const double none = finish(0, 0.0), half = finish(0, 0.01), one = finish(1, 0.0);
  EXPECT_LT(none, half);
  EXPECT_LT(half, one);
  // Ten microseconds change almost nothing.
  EXPECT_NEAR(finish(0, 1e-5), none, 1e-3);
}

// motor_speeds is the state's; pending_command the command the delay line applies next: with a
// delay of 2 steps, the one stepped two steps ago (the line starts with zero commands); without
// a delay, zeros.
TEST(Episode, PendingCommandIsTheOneTheDelayAppliesNext) {
  const VehicleParams vehicle = VehicleParams::Preset("dodgedrone");
  const Scenario s = Course({});
  const CollisionWorld world(WorldObjects(s), vehicle);
  ObservationLayout layout;
  layout.components = {component::MotorSpeeds{}, component::PendingCommand{}};
  ASSERT_EQ(layout.Size(), 8u);
  for (int delay : {0, 2}) {
    EpisodeConfig config;
    config.action_delay_steps = delay;
    EpisodeStepper ep(s, world, vehicle, layout, 50.0, config, 0);
    std::vector<Command<double>> sent;
    double o[8];
    for (int k = 0; k < 5; ++k) {
      ep.Observe(o);
      for (int i = 0; i < 4; ++i) EXPECT_EQ(o[i], ep.state().motor_speeds(i));
      const Command<double> expected = delay == 0 || k < delay
                                           ? Command<double>::Ctbr(0.0, Eigen::Vector3d::Zero())
                                           : sent[static_cast<size_t>(k - delay)];
      EXPECT_EQ(o[4], expected.collective_thrust) << delay << " " << k;
      for (int i = 0; i < 3; ++i) EXPECT_EQ(o[5 + i], expected.w_cmd_B(i)) << delay << " " << k;
      sent.push_back(Command<double>::Ctbr(9.0 + k, Eigen::Vector3d(0.1 * k, -0.2, 0.3 * k)));
      ep.Step(sent.back());
    }
    EXPECT_EQ(ep.pending() == nullptr, delay == 0);
  }
}

TEST(Run, WilsonInterval) {
  // Reference values of the Wilson score interval (95 %).
  auto [lo, hi] = WilsonInterval(25, 100);
  EXPECT_NEAR(lo, 0.17546, 1e-4);
  EXPECT_NEAR(hi, 0.34309, 1e-4);
  std::tie(lo, hi) = WilsonInterval(0, 100);
  EXPECT_NEAR(lo, 0.0, 1e-12);
  EXPECT_NEAR(hi, 0.03699, 1e-4);
  std::tie(lo, hi) = WilsonInterval(10, 10);
  EXPECT_NEAR(lo, 0.72246, 1e-4);
  EXPECT_NEAR(hi, 1.0, 1e-12);
}

std::string Read(const std::string& f) {
  std::ifstream in(f);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(Run, SameFilesForAnyThreadCountAndAfterAResume) {
  testing::TempDir dir;
  const VehicleParams vehicle = VehicleParams::Preset("dodgedrone");
  const std::string suite_file = dir.Write("s.yaml", R"(format: dodgebench-suite/1
name: tiny
version: 1
split: any
scenarios:
  - generate: {level: easy, first_seed: 5, count: 4}
)");
  RunConfig config;
  config.suites = {LoadSuite(suite_file)};
  config.episodes_per_scenario = 2;
  config.progress = false;
  config.header_comment = "# test\n";
  std::vector<NamedPolicy> policies = {{"fast", std::make_shared<Forward>(8.0), 1},
                                       {"slow", std::make_shared<Forward>(3.0), 0}};
  config.threads = 1;
  config.out_dir = dir.File("one");
  const auto rows = RunBenchmark(config, policies, vehicle);
  config.threads = 2;
  config.out_dir = dir.File("two");
  RunBenchmark(config, policies, vehicle);
  EXPECT_EQ(Read(dir.File("one/episodes.csv")), Read(dir.File("two/episodes.csv")));
  EXPECT_EQ(Read(dir.File("one/summary.csv")), Read(dir.File("two/summary.csv")));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].episodes, 8);
  // A run killed after 5 episodes, mid-line: resume finishes it, same files.
  const std::string full = Read(dir.File("one/episodes.csv"));
  size_t cut = 0;
  for (int lines = 0; lines < 6 + 5; ++lines)
    cut = full.find('\n', cut) + 1;  // header block + 5 rows
  std::filesystem::create_directories(dir.File("killed"));
  std::ofstream(dir.File("killed/episodes.csv")) << full.substr(0, cut + 20);  // and part of a row
  config.out_dir = dir.File("killed");
  config.resume = true;
  RunBenchmark(config, policies, vehicle);
  EXPECT_EQ(Read(dir.File("one/episodes.csv")), Read(dir.File("killed/episodes.csv")));
  EXPECT_EQ(Read(dir.File("one/summary.csv")), Read(dir.File("killed/summary.csv")));
  // Without --resume an existing run is not overwritten.
  config.resume = false;
  EXPECT_THROW(RunBenchmark(config, policies, vehicle), InputError);
}

}  // namespace
}  // namespace dodge
