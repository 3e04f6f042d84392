// Obstacle motion models against independent oracles: closed forms, an event-driven bounce
// simulation, geometric invariants of circles, and two properties every model must have for
// continuous collision checking: the reported velocity is the derivative of the pose, and the
// speed bounds over an interval really bound the speed.
#include "dodge/physics/motion.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dodge/physics/errors.h"

namespace dodge {
namespace {

Spin Spinning(const Eigen::Vector3d& w) {
  Spin s;
  s.q0 = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));
  s.w_W = w;
  return s;
}

std::vector<PoseSample> SquareRows() {
  std::vector<PoseSample> rows;
  const Eigen::Vector3d corners[] = {{0, 0, 1}, {2, 0, 1}, {2, 2, 1}, {0, 2, 1}, {0, 0, 3}};
  for (int k = 0; k < 5; ++k) {
    PoseSample r;
    r.t = 0.5 + 0.4 * k;
    r.p_WO = corners[k];
    r.q_WO = Eigen::Quaterniond(Eigen::AngleAxisd(0.25 * k, Eigen::Vector3d::UnitZ()));
    rows.push_back(r);
  }
  return rows;
}

// Every model, for the generic property tests.
std::vector<std::pair<std::string, MotionPtr>> AllMotions() {
  std::vector<std::pair<std::string, MotionPtr>> out;
  out.emplace_back("static", MakeStaticMotion({1, 2, 3}, Eigen::Quaterniond::Identity()));
  out.emplace_back("constant_velocity",
                   MakeConstantVelocityMotion({1, 2, 3}, {4, -3, 1}, Spinning({0, 0, 2}), nullptr));
  const AxisBox box{{0, -1, 0}, {5, 3, 4}};
  out.emplace_back("constant_velocity reflected",
                   MakeConstantVelocityMotion({1, 2, 3}, {7, -5, 3}, Spinning({1, 0, 0}), &box));
  out.emplace_back("circle",
                   MakePeriodicMotion(CirclePath({10, 0, 2}, {0.3, 0.2, 1}, 1.5, 2.0, 0.4),
                                      Spinning({0, 1, 1})));
  out.emplace_back(
      "lissajous",
      MakePeriodicMotion(Sinusoids{{0, 0, 3}, {2, 1, 0.5}, {1.0, 2.0, 3.0}, {0, 1, 2}}, Spin{}));
  BallisticParams b;
  b.p0 = {0, 0, 2};
  b.v0 = {6, 1, 5};
  b.launch_time = 0.3;
  b.bounce = true;
  b.bounce_z = 0.2;
  b.restitution = 0.6;
  out.emplace_back("ballistic", MakeBallisticMotion(b, Spinning({3, 0, 0})));
  for (const auto ends : {SampleEnds::kHold, SampleEnds::kLoop, SampleEnds::kPingPong}) {
    out.emplace_back("samples " + std::to_string(static_cast<int>(ends)),
                     MakeSampledMotion(SquareRows(), ends, "test"));
  }
  return out;
}

TEST(Motion, ReportedVelocityIsTheDerivativeOfThePose) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> time(0.0, 6.0);
  const double h = 1e-6;
  for (const auto& [name, motion] : AllMotions()) {
    int checked = 0;
    for (int i = 0; i < 400; ++i) {
      const double t = time(rng);
      // Skip instants next to kinks (reflections, bounces, sample rows, turns).
      const ObstacleState a = motion->At(t - h), b = motion->At(t + h), s = motion->At(t);
      if (!a.present || !b.present || (b.v_WO - a.v_WO).norm() > 1e-3) continue;
      if ((b.w_WO_W - a.w_WO_W).norm() > 1e-3) continue;
      const Eigen::Vector3d fd_v = (b.p_WO - a.p_WO) / (2 * h);
      EXPECT_LT((fd_v - s.v_WO).norm(), 1e-6) << name << " t=" << t;
      const Eigen::AngleAxisd dq(b.q_WO * a.q_WO.conjugate());
      const Eigen::Vector3d fd_w = dq.axis() * dq.angle() / (2 * h);
      EXPECT_LT((fd_w - s.w_WO_W).norm(), 1e-5) << name << " t=" << t;
      ++checked;
    }
    EXPECT_GT(checked, 300) << name;
  }
}

TEST(Motion, SpeedBoundsHoldOverEveryInterval) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> time(0.0, 6.0), length(0.0, 0.1);
  for (const auto& [name, motion] : AllMotions()) {
    for (int i = 0; i < 300; ++i) {
      const double t0 = time(rng), t1 = t0 + length(rng);
      const double v_bound = motion->MaxSpeed(t0, t1), w_bound = motion->MaxAngularSpeed(t0, t1);
      for (int j = 0; j <= 50; ++j) {
        const ObstacleState s = motion->At(t0 + (t1 - t0) * j / 50.0);
        if (!s.present) continue;
        ASSERT_LE(s.v_WO.norm(), v_bound * (1 + 1e-12) + 1e-12)
            << name << " [" << t0 << ", " << t1 << "]";
        ASSERT_LE(s.w_WO_W.norm(), w_bound * (1 + 1e-12) + 1e-12) << name;
      }
      // Displacement over the interval is bounded by the speed bound (the path is continuous
      // between jumps).
      if (motion->Jumps(t0, t1).empty() && motion->At(t0).present && motion->At(t1).present) {
        ASSERT_LE((motion->At(t1).p_WO - motion->At(t0).p_WO).norm(),
                  v_bound * (t1 - t0) * (1 + 1e-9) + 1e-12)
            << name;
      }
    }
  }
}

TEST(ConstantVelocity, WithoutABoxIsAStraightLine) {
  const MotionPtr m = MakeConstantVelocityMotion({1, 2, 3}, {4, -3, 1}, Spin{}, nullptr);
  for (const double t : {0.0, 0.7, 12.5}) {
    EXPECT_EQ(m->At(t).p_WO, Eigen::Vector3d(1 + 4 * t, 2 - 3 * t, 3 + t));
    EXPECT_EQ(m->At(t).v_WO, Eigen::Vector3d(4, -3, 1));
  }
}

TEST(ConstantVelocity, ReflectionMatchesAnEventDrivenBounceSimulation) {
  const AxisBox box{{15, -8, 0}, {25, 8, 6}};
  const Eigen::Vector3d p0(20, -5, 3), v(3.3, 4, -2.5);
  const MotionPtr m = MakeConstantVelocityMotion(p0, v, Spin{}, &box);
  // Oracle: per axis, fly to the next wall, flip, repeat.
  for (const double t_end : {0.5, 3.7, 11.2, 40.0}) {
    for (int i = 0; i < 3; ++i) {
      double x = p0(i), vi = v(i), t = 0.0;
      while (true) {
        const double wall = vi > 0 ? box.max(i) : box.min(i);
        const double to_wall = (wall - x) / vi;
        if (t + to_wall >= t_end) {
          x += vi * (t_end - t);
          break;
        }
        t += to_wall;
        x = wall;
        vi = -vi;
      }
      EXPECT_NEAR(m->At(t_end).p_WO(i), x, 1e-9) << "axis " << i << " t " << t_end;
      EXPECT_EQ(m->At(t_end).v_WO(i), vi) << "axis " << i << " t " << t_end;
    }
  }
}

TEST(Periodic, CircleStaysOnItsCircleAndTurnsCounterClockwise) {
  const Eigen::Vector3d c(10, 0, 2), axis = Eigen::Vector3d(0.3, 0.2, 1).normalized();
  const double r = 1.5, period = 2.0;
  const MotionPtr m = MakePeriodicMotion(CirclePath(c, axis, r, period, 0.4), Spin{});
  for (int i = 0; i < 50; ++i) {
    const double t = 0.137 * i;
    const ObstacleState s = m->At(t);
    EXPECT_NEAR((s.p_WO - c).norm(), r, 1e-12);
    EXPECT_NEAR((s.p_WO - c).dot(axis), 0.0, 1e-12);
    EXPECT_NEAR(s.v_WO.norm(), 2 * M_PI * r / period, 1e-12);
    EXPECT_GT((s.p_WO - c).cross(s.v_WO).dot(axis), 0.0);
    EXPECT_LT((m->At(t + period).p_WO - s.p_WO).norm(), 1e-12);
  }
  // Angle 0 is world x projected on the plane; phase 0.4 rad from there at t = 0.
  const MotionPtr flat = MakePeriodicMotion(CirclePath(c, {0, 0, 1}, r, period, 0.0), Spin{});
  EXPECT_LT((flat->At(0).p_WO - (c + Eigen::Vector3d(r, 0, 0))).norm(), 1e-12);
  EXPECT_LT((flat->At(period / 4).p_WO - (c + Eigen::Vector3d(0, r, 0))).norm(), 1e-12);
}

TEST(Ballistic, ParabolaThenBouncesWithRestitution) {
  BallisticParams b;
  b.p0 = {0, 0, 2};
  b.v0 = {6, 1, 5};
  b.launch_time = 0.3;
  b.bounce = true;
  b.bounce_z = 0.2;
  b.restitution = 0.6;
  const double g = b.gravity;
  const MotionPtr m = MakeBallisticMotion(b, Spin{});
  EXPECT_EQ(m->At(0.1).p_WO, b.p0);
  EXPECT_EQ(m->At(0.1).v_WO, Eigen::Vector3d::Zero());
  const double s = 0.4;
  EXPECT_LT(
      (m->At(0.3 + s).p_WO - (b.p0 + b.v0 * s - 0.5 * g * s * s * Eigen::Vector3d::UnitZ())).norm(),
      1e-12);
  // First bounce: closed form of the fall to bounce_z.
  const double tb = (5 + std::sqrt(25 + 2 * g * 1.8)) / g;
  const double impact = 5 - g * tb;  // negative
  EXPECT_NEAR(m->At(0.3 + tb).p_WO.z(), 0.2, 1e-12);
  EXPECT_NEAR(m->At(0.3 + tb + 1e-9).v_WO.z(), -0.6 * impact, 1e-7);
  // Next apex at bounce_z + (e v)^2 / (2 g), reached (e v) / g later.
  const double up = -0.6 * impact;
  EXPECT_NEAR(m->At(0.3 + tb + up / g).p_WO.z(), 0.2 + up * up / (2 * g), 1e-12);
  EXPECT_NEAR(m->At(0.3 + tb + up / g).p_WO.x(), 6 * (tb + up / g), 1e-12);
  // Eventually it slides along z = bounce_z at the launch's horizontal velocity.
  EXPECT_NEAR(m->At(60).p_WO.z(), 0.2, 1e-9);
  EXPECT_EQ(m->At(60).v_WO, Eigen::Vector3d(6, 1, 0));
}

TEST(Ballistic, CanBeAbsentUntilLaunched) {
  BallisticParams b;
  b.p0 = {30, -10, 1};
  b.v0 = {0, 12, 6};
  b.launch_time = 2.0;
  b.absent_before_launch = true;
  const MotionPtr m = MakeBallisticMotion(b, Spin{});
  EXPECT_FALSE(m->At(1.99).present);
  EXPECT_TRUE(m->At(2.0).present);
  EXPECT_THAT(m->Jumps(1.98, 2.0), ::testing::ElementsAre(2.0));
  EXPECT_TRUE(m->Jumps(2.0, 2.02).empty());
}

TEST(Samples, InterpolateBetweenRowsAndHoldAtTheEnds) {
  const auto rows = SquareRows();
  const MotionPtr m = MakeSampledMotion(rows, SampleEnds::kHold, "test");
  for (const auto& r : rows) EXPECT_LT((m->At(r.t).p_WO - r.p_WO).norm(), 1e-12);
  EXPECT_LT((m->At(0.7).p_WO - Eigen::Vector3d(1, 0, 1)).norm(), 1e-12);
  EXPECT_LT((m->At(0.7).v_WO - Eigen::Vector3d(5, 0, 0)).norm(), 1e-12);
  EXPECT_LT(m->At(0.7).q_WO.angularDistance(
                Eigen::Quaterniond(Eigen::AngleAxisd(0.125, Eigen::Vector3d::UnitZ()))),
            1e-12);
  EXPECT_LT((m->At(0.7).w_WO_W - Eigen::Vector3d(0, 0, 0.25 / 0.4)).norm(), 1e-9);
  EXPECT_EQ(m->At(0.0).p_WO, rows.front().p_WO);
  EXPECT_EQ(m->At(0.0).v_WO, Eigen::Vector3d::Zero());
  EXPECT_EQ(m->At(9.0).p_WO, rows.back().p_WO);
  EXPECT_EQ(m->At(9.0).v_WO, Eigen::Vector3d::Zero());
}

TEST(Samples, LoopRepeatsAndPingPongRunsBackwards) {
  const auto rows = SquareRows();
  const double span = rows.back().t - rows.front().t;  // 1.6 s
  const MotionPtr loop = MakeSampledMotion(rows, SampleEnds::kLoop, "test");
  const MotionPtr pong = MakeSampledMotion(rows, SampleEnds::kPingPong, "test");
  for (const double tau : {0.05, 0.3, 0.9, 1.5}) {
    const double t = rows.front().t + tau;
    EXPECT_LT((loop->At(t + span).p_WO - loop->At(t).p_WO).norm(), 1e-12);
    EXPECT_LT((loop->At(t + 3 * span).p_WO - loop->At(t).p_WO).norm(), 1e-9);
    EXPECT_LT(
        (pong->At(rows.front().t + span + tau).p_WO - pong->At(rows.back().t - tau).p_WO).norm(),
        1e-12);
    EXPECT_LT(
        (pong->At(rows.front().t + span + tau).v_WO + pong->At(rows.back().t - tau).v_WO).norm(),
        1e-9);
    EXPECT_LT((pong->At(t + 2 * span).p_WO - pong->At(t).p_WO).norm(), 1e-9);
  }
  // The loop's wrap (last row back to the first) is a jump; ping-pong turns are not.
  EXPECT_THAT(loop->Jumps(2.0, 2.2), ::testing::ElementsAre(::testing::DoubleNear(2.1, 1e-12)));
  EXPECT_TRUE(pong->Jumps(0.0, 10.0).empty());
}

TEST(Samples, AbsentRowsRemoveTheObstacleAndAreListedAsJumps) {
  auto rows = SquareRows();  // rows at 0.5, 0.9, 1.3, 1.7, 2.1
  rows[2].present = false;   // absent on [0.9, 1.7]
  const MotionPtr hold = MakeSampledMotion(rows, SampleEnds::kHold, "test");
  EXPECT_TRUE(hold->At(0.85).present);
  EXPECT_FALSE(hold->At(0.95).present);
  EXPECT_FALSE(hold->At(1.65).present);
  EXPECT_TRUE(hold->At(1.75).present);
  EXPECT_THAT(hold->Jumps(0.0, 3.0), ::testing::ElementsAre(::testing::DoubleNear(0.9, 1e-12),
                                                            ::testing::DoubleNear(1.7, 1e-12)));
  const MotionPtr pong = MakeSampledMotion(rows, SampleEnds::kPingPong, "test");
  // Way back: episode 2.1 + (2.1 - 1.7) = 2.5 and 2.1 + (2.1 - 0.9) = 3.3.
  EXPECT_THAT(pong->Jumps(2.0, 3.5), ::testing::ElementsAre(::testing::DoubleNear(2.5, 1e-12),
                                                            ::testing::DoubleNear(3.3, 1e-12)));
  EXPECT_FALSE(pong->At(2.9).present);
  EXPECT_TRUE(pong->At(3.4).present);
}

TEST(Samples, BadRowsAreInputErrors) {
  auto rows = SquareRows();
  rows[3].t = rows[2].t;
  EXPECT_THROW(MakeSampledMotion(rows, SampleEnds::kHold, "obstacles[2].motion"), InputError);
  try {
    MakeSampledMotion(rows, SampleEnds::kHold, "obstacles[2].motion");
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(),
                ::testing::HasSubstr("obstacles[2].motion: sample times must increase; row 4"));
  }
  EXPECT_THROW(MakeSampledMotion({}, SampleEnds::kHold, "x"), InputError);
  // One row: the obstacle holds that pose, with any ends.
  const MotionPtr one = MakeSampledMotion({rows[1]}, SampleEnds::kPingPong, "x");
  EXPECT_EQ(one->At(0.0).p_WO, rows[1].p_WO);
  EXPECT_EQ(one->At(7.3).p_WO, rows[1].p_WO);
  EXPECT_EQ(one->MaxSpeed(0.0, 10.0), 0.0);
}

}  // namespace
}  // namespace dodge
