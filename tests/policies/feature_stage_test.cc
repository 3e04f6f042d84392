// The feature stage (policies/planning/feature_stage.h): candidate_clearance computed by the
// policy from what the evaluator senses, against oracles that sample the paths densely; the
// estimate of the obstacles' velocities from their sensed centres; and the stage inside the
// policy's timed decision.
#include "dodge/policies/planning/feature_stage.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "../evaluation/spheres.h"
#include "dodge/evaluation/episode.h"
#include "dodge/evaluation/observation.h"
#include "dodge/physics/errors.h"
#include "dodge/policies/load.h"
#include "dodge/policies/planning/candidate_fan.h"

namespace dodge {
namespace {

using ::testing::HasSubstr;

using testing::Spheres;

// The network input of `layout` for a drone in state q at time t: what the evaluator senses for
// its feature stage, then the stage.
std::vector<double> Features(const ObservationLayout& layout, const Scenario& scenario,
                             const CollisionWorld& world, const QuadState<double>& q, double t) {
  const FeatureStage stage(layout, VehicleParams::Preset("dodgedrone"));
  ObservationBuilder b(stage.sensing(), scenario, world);
  std::vector<double> sensed(b.size()), out(layout.Size());
  b.Build(q, t, sensed.data());
  const auto scratch = stage.NewScratch();
  stage.Compute(sensed.data(), out.data(), scratch.get());
  return out;
}

// The oracle for candidate_clearance: the drone's two legs (its velocity for FanClearance::kLag,
// then the candidate's for kHorizon) and every obstacle's centre, sampled every 0.1 ms (end
// points included) from the scenario itself; a sphere's clearance is the least centre distance less
// its radius and the drone's reach; a wall's is the least distance of the centre to its face less
// the reach.
TEST(FeatureStage, CandidateClearanceIsTheClosestApproachAlongEachCandidate) {
  const double lag = FanClearance::kLag, horizon = FanClearance::kHorizon;
  const double reach = FanClearance::kBody;
  auto path = [&](const QuadState<double>& q, const Eigen::Vector3d& v, double t) {
    return Eigen::Vector3d(q.p_WB + q.v_WB * std::min(t, lag) + v * std::max(0.0, t - lag));
  };
  auto bound_gap = [&](const Scenario& s, const QuadState<double>& q, const Eigen::Vector3d& v) {
    const Eigen::Vector3d end = path(q, v, lag + horizon);
    return std::min({end.y() - s.bounds.min.y(), s.bounds.max.y() - end.y(),
                     end.z() - s.bounds.min.z() - FanClearance::kFloorMargin,
                     s.bounds.max.z() - end.z()}) -
           FanClearance::kBoundMargin;
  };
  const VehicleParams vehicle = VehicleParams::Preset("dodgedrone");
  QuadState<double> q;
  q.p_WB = Eigen::Vector3d(0, 0, 3);
  q.v_WB = Eigen::Vector3d(3, 0.5, 0);
  const std::string node = std::string("[{component: candidate_clearance, count: 8, clip: 100, speeds: [6, 2]}]");
  const ObservationLayout layout = ParseObservationLayout(node, "t");
  ASSERT_EQ(layout.Size(), 90u);
  EXPECT_TRUE(layout.Privileged());
  const std::vector<Eigen::Vector3d> fan = CandidateFan({6, 2}, 9, 15, 5, 15);
  ASSERT_EQ(fan.size(), 90u);

  // Three spheres, one moving across the path and one beside the first leg, under a ceiling at
  // 5.5 m.
  Scenario spheres =
      Spheres({{{6, 1.5, 3.5}, 0.8}, {{0.4, 0.75, 3}, 0.3}}, {{{4, -2, 3}, {0, 2, 0}}});
  spheres.bounds.max.z() = 5.5;
  const CollisionWorld sphere_world(WorldObjects(spheres), vehicle);
  std::vector<double> o = Features(layout, spheres, sphere_world, q, 0.0);
  double least = 1e9, most = -1e9;
  int ceiling = 0;
  for (size_t k = 0; k < fan.size(); ++k) {
    double oracle = bound_gap(spheres, q, fan[k]);
    for (int i = 0; i <= 14500; ++i) {
      const double t = (lag + horizon) * i / 14500;
      oracle = std::min(
          {oracle, (Eigen::Vector3d(6, 1.5, 3.5) - path(q, fan[k], t)).norm() - 0.8 - reach,
           (Eigen::Vector3d(0.4, 0.75, 3) - path(q, fan[k], t)).norm() - 0.3 - reach,
           (Eigen::Vector3d(4, -2 + 2 * t, 3) - path(q, fan[k], t)).norm() - 0.5 - reach});
    }
    EXPECT_NEAR(o[k], oracle, 1e-6) << "candidate " << k << " " << fan[k].transpose();
    least = std::min(least, oracle);
    most = std::max(most, oracle);
    ceiling += oracle == bound_gap(spheres, q, fan[k]);
  }
  EXPECT_GT(ceiling, 0);  // some candidates come closest to the ceiling
  EXPECT_LT(least, 0.0);  // some candidates hit a sphere, others pass well clear
  EXPECT_GT(most, 0.1);

  // A wall across the path (10 m wide and high: a plane, not its bounding sphere), face at
  // x = 8.5.
  Scenario wall;
  wall.bounds = spheres.bounds;
  wall.goal_x = 60;
  wall.time_limit = 30;
  ObstacleSpec w{"wall", Shape::Box(Eigen::Vector3d(1, 16, 10)), "", {}, {}, nullptr};
  w.motion_spec.position = Eigen::Vector3d(9, 0, 5);
  w.motion = MakeMotion(w.motion_spec, w.id);
  wall.obstacles.push_back(w);
  const CollisionWorld wall_world(WorldObjects(wall), vehicle);
  o = Features(layout, wall, wall_world, q, 0.0);
  for (size_t k = 0; k < fan.size(); ++k) {
    double oracle = bound_gap(wall, q, fan[k]);
    for (int i = 0; i <= 11500; ++i)
      oracle = std::min(
          oracle,
          8.5 - path(q, fan[k], (lag + FanClearance::kPlaneHorizon) * i / 11500).x() - reach);
    // The model's plane is the one through the world's nearest point to the drone's body, normal
    // to the direction from the drone's centre to it. The body meets the wall face to face, so
    // that point may lie up to the body's half width off the axis, and the plane tilts by as much
    // as that over 8.5 m: a few centimetres on the candidates that turn most.
    EXPECT_NEAR(o[k], oracle, 0.05) << "candidate " << k << " " << fan[k].transpose();
  }

  // The clip.
  const ObservationLayout clipped = ParseObservationLayout(std::string("[{component: candidate_clearance, count: 8, clip: 0.5, speeds: [6, 2]}]"), "t");
  std::vector<double> c = Features(clipped, spheres, sphere_world, q, 0.0);
  o = Features(layout, spheres, sphere_world, q, 0.0);
  for (size_t k = 0; k < fan.size(); ++k) EXPECT_EQ(c[k], std::min(o[k], 0.5));

  // Without the obstacles' velocities (not privileged): the moving sphere as if it stood still.
  const ObservationLayout still = ParseObservationLayout(std::string("[{component: candidate_clearance, count: 8, clip: 100, speeds: [6, 2], "
                 "obstacle_velocities: false}]"),
      "t");
  EXPECT_FALSE(still.Privileged());
  c = Features(still, spheres, sphere_world, q, 0.0);
  EXPECT_FALSE(FeatureStage(still, vehicle).sensing().Privileged());
  EXPECT_TRUE(FeatureStage(layout, vehicle).sensing().Privileged());
  int differ = 0;
  for (size_t k = 0; k < fan.size(); ++k) {
    double oracle = bound_gap(spheres, q, fan[k]);
    for (int i = 0; i <= 14500; ++i) {
      const Eigen::Vector3d d = path(q, fan[k], (lag + horizon) * i / 14500);
      oracle = std::min({oracle, (Eigen::Vector3d(6, 1.5, 3.5) - d).norm() - 0.8 - reach,
                         (Eigen::Vector3d(0.4, 0.75, 3) - d).norm() - 0.3 - reach,
                         (Eigen::Vector3d(4, -2, 3) - d).norm() - 0.5 - reach});
    }
    EXPECT_NEAR(c[k], oracle, 1e-6) << "candidate " << k;
    differ += std::abs(c[k] - o[k]) > 0.05;
  }
  EXPECT_GE(differ, 3);  // the moving sphere is nearest to a few candidates only
}

// With estimated obstacle velocities the policy reads positions only: the clearances are those of
// the obstacles standing still before the first interval, and those with the true velocities once
// a constant velocity has been seen.
TEST(FeatureStage, EstimatedVelocitiesComeFromSensedPositions) {
  QuadState<double> q;
  q.p_WB = Eigen::Vector3d(0, 0, 3);
  // The clearances with estimated velocities: those of the obstacles standing still before the
  // first interval, those with the true velocities once a constant velocity has been seen.
  Scenario straight = Spheres({{{6, 1.5, 3.5}, 0.8}}, {{{4, -2, 3}, {0, 2, 0}}});
  const CollisionWorld straight_world(WorldObjects(straight), VehicleParams::Preset("dodgedrone"));
  auto clearances = [&](const std::string& velocities, double t) {
    const ObservationLayout l =
        ParseObservationLayout(std::string("[{component: candidate_clearance, count: 8, clip: 100, "
                                          "obstacle_velocities: " +
                                          velocities + "}]"),
                               "t");
    return Features(l, straight, straight_world, q, t);
  };
  EXPECT_EQ(clearances("estimated", 0.0), clearances("false", 0.0));
  EXPECT_NE(clearances("true", 0.0), clearances("false", 0.0));
  const auto estimated = clearances("estimated", 0.4), truth = clearances("true", 0.4);
  for (size_t k = 0; k < truth.size(); ++k) EXPECT_NEAR(estimated[k], truth[k], 1e-9) << k;
  const ObservationLayout l = ParseObservationLayout(std::string("[{component: candidate_clearance, count: 8, obstacle_velocities: estimated}]"),
      "t");
  EXPECT_FALSE(l.Privileged());
  EXPECT_THAT(l.Describe(), HasSubstr("estimated from their centres 0.02 s apart"));
  const VehicleParams vehicle = VehicleParams::Preset("dodgedrone");
  const FeatureStage stage(l, vehicle);
  EXPECT_FALSE(stage.sensing().Privileged());
  EXPECT_THAT(stage.Describe(), HasSubstr("estimates from their centres 0.02 s apart"));
}

// The stage's sensed components pass through to the network input unchanged, in the network's
// order, with the features where the network reads them.
TEST(FeatureStage, SensedComponentsPassThroughInOrder) {
  const ObservationLayout l = ParseObservationLayout(std::string("[{component: position}, {component: candidate_clearance, count: 4, "
                 "speeds: [3]}, {component: body_rates}]"),
      "t");
  const Scenario sc = Spheres({{{6, 1.5, 3.5}, 0.8}}, {});
  const CollisionWorld world(WorldObjects(sc), VehicleParams::Preset("dodgedrone"));
  QuadState<double> q;
  q.p_WB = Eigen::Vector3d(1, 2, 3);
  q.w_WB_B = Eigen::Vector3d(0.1, 0.2, 0.3);
  const std::vector<double> o = Features(l, sc, world, q, 0.0);
  ASSERT_EQ(o.size(), 3u + 45u + 3u);
  EXPECT_EQ(Eigen::Vector3d(o[0], o[1], o[2]), q.p_WB);
  EXPECT_EQ(Eigen::Vector3d(o[48], o[49], o[50]), q.w_WB_B);
  for (size_t k = 3; k < 48; ++k) EXPECT_LE(o[k], 3.0);  // the default clip
}

// A policy that reads a feature component senses what its stage needs and computes the stage in
// Act: every decision's measured share of the stage lies inside its measured latency.
class Echo : public Policy {
 public:
  explicit Echo(ObservationLayout layout) { spec_.observation = std::move(layout); }
  const PolicySpec& spec() const override { return spec_; }
  Command<double> Act(const double*, PolicyState*) const override {
    Command<double> c;
    c.collective_thrust = 9.8066;  // hover, whatever the features say
    return c;
  }

 private:
  PolicySpec spec_;
};

TEST(FeatureStage, RunsInsideThePolicysTimedDecision) {
  const VehicleParams vehicle = VehicleParams::Preset("dodgedrone");
  const ObservationLayout l = ParseObservationLayout(std::string("[{component: velocity}, {component: candidate_clearance, count: 16, "
                 "model: lookahead}]"),
      "t");
  const auto policy = WithFeatureStage(std::make_shared<Echo>(l), vehicle);
  EXPECT_FALSE(policy->spec().observation.HasFeatures());  // the evaluator senses only
  EXPECT_EQ(policy->spec().observation.Size(), FeatureStage(l, vehicle).sensing().Size());
  EXPECT_THAT(DescribeFeatureStage(*policy), HasSubstr("two-segment model over 16"));
  Scenario sc = Spheres({{{6, 1.5, 1}, 0.8}}, {{{4, -2, 1}, {0, 2, 0}}});
  sc.start.position_min = sc.start.position_max = Eigen::Vector3d(0, 0, 1);
  sc.time_limit = 0.5;
  const CollisionWorld world(WorldObjects(sc), vehicle);
  const EpisodeResult r = RunEpisode(sc, world, vehicle, *policy, EpisodeConfig{}, 1);
  ASSERT_EQ(r.feature_us.size(), r.latencies_us.size());
  ASSERT_GT(r.latencies_us.size(), 10u);
  for (size_t i = 0; i < r.latencies_us.size(); ++i) {
    EXPECT_GT(r.feature_us[i], 0.0) << i;
    EXPECT_LE(r.feature_us[i], r.latencies_us[i]) << i;
  }
}

}  // namespace
}  // namespace dodge
