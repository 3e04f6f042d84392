// The quadrotor model against independent oracles: closed-form solutions (motor lag, free fall,
// constant acceleration, constant-rate rotation), conservation laws of the torque-free rigid
// body, and the sign conventions of the rate controller and allocation.
#include "dodge/physics/quadrotor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "dodge/physics/simulation.h"
#include "dodge/physics/tracking.h"
#include "test_vehicles.h"

namespace dodge {
namespace {

constexpr double kDt = 0.02;

QuadState<double> HoverState(const VehicleParams& v) {
  QuadState<double> s;
  s.p_WB = Eigen::Vector3d(0, 0, 1);
  s.motor_speeds = v.HoverMotorSpeeds();
  return s;
}

void Fly(const VehicleParams& v, const Command<double>& cmd, int steps, QuadState<double>* s) {
  const DynamicsOptions options;
  for (int k = 0; k < steps; ++k) Step(v.dynamics(), cmd, kDt, options, s);
}

Command<double> EqualRotorThrusts(double thrust) {
  return Command<double>::RotorThrusts(Eigen::Vector4d::Constant(thrust));
}

TEST(SubStepPlan, SplitsControlStepIntoModelSubSteps) {
  const DynamicsOptions options;  // 2.5 ms
  EXPECT_EQ(PlanSubSteps(0.02, options).full_substeps, 8);
  EXPECT_EQ(PlanSubSteps(0.02, options).remainder, 0.0);
  EXPECT_EQ(PlanSubSteps(0.03, options).full_substeps, 12);
  EXPECT_EQ(PlanSubSteps(0.03, options).remainder, 0.0);
  EXPECT_EQ(PlanSubSteps(0.021, options).full_substeps, 8);
  EXPECT_NEAR(PlanSubSteps(0.021, options).remainder, 0.001, 1e-15);
  EXPECT_EQ(PlanSubSteps(0.001, options).full_substeps, 0);
  EXPECT_NEAR(PlanSubSteps(0.001, options).remainder, 0.001, 1e-15);
}

TEST(Quadrotor, HoverIsAnEquilibrium) {
  for (const char* preset : {"dodgedrone", "kingfisher"}) {
    const VehicleParams v = VehicleParams::Preset(preset);
    QuadState<double> s = HoverState(v);
    const Eigen::Vector4d hover_speeds = s.motor_speeds;
    Fly(v, Command<double>::Ctbr(v.dynamics().gravity, Eigen::Vector3d::Zero()), 500, &s);  // 10 s
    EXPECT_LT((s.p_WB - Eigen::Vector3d(0, 0, 1)).norm(), 1e-9) << preset;
    EXPECT_LT(s.v_WB.norm(), 1e-10) << preset;
    EXPECT_LT(s.w_WB_B.norm(), 1e-12) << preset;
    EXPECT_LT(s.q_WB.angularDistance(Eigen::Quaterniond::Identity()), 1e-12) << preset;
    EXPECT_LT((s.motor_speeds - hover_speeds).norm(), 1e-9) << preset;
  }
}

TEST(Quadrotor, HoverSpeedMatchesTheTable) {
  // quadrotor-model table: hover rotor speed 1086.24 rad/s (1.8436 N per rotor).
  const VehicleParams v = VehicleParams::Preset("dodgedrone");
  const double expected_thrust = 0.752 * 9.8066 / 4.0;
  const double expected_speed = std::sqrt(expected_thrust / 1.562522e-6);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(v.HoverRotorThrusts()(i), expected_thrust, 1e-14);
    EXPECT_NEAR(v.HoverMotorSpeeds()(i), expected_speed, 1e-9);
  }
  EXPECT_NEAR(expected_speed, 1086.24, 0.005);
}

TEST(Quadrotor, MotorStepResponseIsTheExactFirstOrderLag) {
  const VehicleParams v = VehicleParams::Preset("dodgedrone");
  const double tau = v.dynamics().motor_time_constant;
  for (const double thrust : {0.5, 3.0, 9.0}) {
    const double w_des = std::sqrt(thrust / v.dynamics().thrust_map(0));
    QuadState<double> s;  // motors at 0 rad/s, as DodgeDrone started
    for (int k = 1; k <= 50; ++k) {
      Fly(v, EqualRotorThrusts(thrust), 1, &s);
      const double expected = w_des * (1.0 - std::exp(-k * kDt / tau));
      for (int i = 0; i < 4; ++i) {
        ASSERT_NEAR(s.motor_speeds(i), expected, 1e-12 * w_des)
            << "thrust " << thrust << " step " << k;
      }
    }
  }
}

TEST(Quadrotor, MotorTargetIsClampedToTheSpeedRange) {
  const VehicleParams v = VehicleParams::Preset("dodgedrone");
  const double tau = v.dynamics().motor_time_constant;
  QuadState<double> s;
  s.motor_speeds = Eigen::Vector4d::Constant(1000.0);
  Fly(v, EqualRotorThrusts(0.0), 5, &s);  // asks for 0 N -> target is the 150 rad/s minimum
  const double expected_low = 150.0 + (1000.0 - 150.0) * std::exp(-5 * kDt / tau);
  EXPECT_NEAR(s.motor_speeds(0), expected_low, 1e-9);
  s.motor_speeds = Eigen::Vector4d::Constant(1000.0);
  Fly(v, EqualRotorThrusts(1e6), 5, &s);  // far above T_max -> target is 2800 rad/s
  const double expected_high = 2800.0 + (1000.0 - 2800.0) * std::exp(-5 * kDt / tau);
  EXPECT_NEAR(s.motor_speeds(0), expected_high, 1e-9);
}

TEST(Quadrotor, FreeFallFollowsTheParabola) {
  // Motors that can stop (minimum speed 0) and a zero-thrust command: only gravity acts.
  const VehicleParams v = testing::PresetWith("dodgedrone", "motor_speed_range", "[0, 2800]");
  QuadState<double> s;
  s.p_WB = Eigen::Vector3d(1, 2, 30);
  s.v_WB = Eigen::Vector3d(3, -1, 4);
  s.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()));
  Fly(v, EqualRotorThrusts(0.0), 100, &s);  // 2 s
  const double t = 100 * kDt;
  const Eigen::Vector3d expected = Eigen::Vector3d(1, 2, 30) + Eigen::Vector3d(3, -1, 4) * t -
                                   0.5 * 9.8066 * t * t * Eigen::Vector3d::UnitZ();
  EXPECT_LT((s.p_WB - expected).norm(), 1e-11);
  EXPECT_LT((s.v_WB - (Eigen::Vector3d(3, -1, 4) - 9.8066 * t * Eigen::Vector3d::UnitZ())).norm(),
            1e-12);
}

TEST(Quadrotor, ConstantTiltedThrustGivesConstantAcceleration) {
  // Equal rotor thrusts give zero torque: the attitude stays, a = R (0, 0, 4T) / m + g.
  const VehicleParams v = VehicleParams::Preset("dodgedrone");
  const double thrust = 2.5;
  QuadState<double> s;
  s.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()) *
                              Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()));
  s.v_WB = Eigen::Vector3d(5, 0, 1);
  s.motor_speeds = Eigen::Vector4d::Constant(std::sqrt(thrust / v.dynamics().thrust_map(0)));
  const Eigen::Vector3d a =
      s.q_WB * Eigen::Vector3d(0, 0, 4 * thrust / 0.752) - Eigen::Vector3d(0, 0, 9.8066);
  const Eigen::Quaterniond q0 = s.q_WB;
  Fly(v, EqualRotorThrusts(thrust), 50, &s);
  const double t = 50 * kDt;
  EXPECT_LT((s.p_WB - (Eigen::Vector3d(5, 0, 1) * t + 0.5 * a * t * t)).norm(), 1e-11);
  EXPECT_LT((s.v_WB - (Eigen::Vector3d(5, 0, 1) + a * t)).norm(), 1e-11);
  EXPECT_LT(s.q_WB.angularDistance(q0), 1e-13);
}

TEST(Quadrotor, ConstantBodyRateRotatesByTheQuaternionExponential) {
  // A spherical inertia has no gyroscopic torque about any axis, so w stays constant and
  // q(t) = q0 (x) exp(w t / 2) exactly; RK4's error over 2.5 ms sub-steps is ~1e-13.
  const VehicleParams v = testing::PresetWith("dodgedrone", "inertia", "[0.003, 0.003, 0.003]");
  const Eigen::Vector3d w(1.2, -0.7, 2.5);
  QuadState<double> s;
  s.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY()));
  s.w_WB_B = w;
  s.motor_speeds = Eigen::Vector4d::Constant(1000.0);
  const Eigen::Quaterniond q0 = s.q_WB;
  const double thrust = v.dynamics().thrust_map(0) * 1000.0 * 1000.0;
  for (int k = 1; k <= 100; ++k) {
    Fly(v, EqualRotorThrusts(thrust), 1, &s);
    const double t = k * kDt;
    const Eigen::Quaterniond expected =
        q0 * Eigen::Quaterniond(Eigen::AngleAxisd(w.norm() * t, w.normalized()));
    ASSERT_LT(s.q_WB.angularDistance(expected), 1e-10) << "step " << k;
    ASSERT_LT((s.w_WB_B - w).norm(), 1e-13);
  }
}

TEST(Quadrotor, TorqueFreeTumbleConservesMomentumAndEnergy) {
  // Euler's equations with zero torque: world-frame angular momentum R J w and kinetic energy
  // w.J w / 2 are invariants (an oracle independent of the integrator).
  const VehicleParams v = VehicleParams::Preset("dodgedrone");
  const Eigen::Matrix3d J = v.dynamics().inertia;
  QuadState<double> s;
  s.w_WB_B = Eigen::Vector3d(3.0, -4.0, 1.5);
  s.motor_speeds = Eigen::Vector4d::Constant(1200.0);
  const double thrust = v.dynamics().thrust_map(0) * 1200.0 * 1200.0;
  const Eigen::Vector3d L0 = s.q_WB * (J * s.w_WB_B);
  const double E0 = 0.5 * s.w_WB_B.dot(J * s.w_WB_B);
  Fly(v, EqualRotorThrusts(thrust), 150, &s);  // 3 s of tumbling
  const Eigen::Vector3d L = s.q_WB * (J * s.w_WB_B);
  const double E = 0.5 * s.w_WB_B.dot(J * s.w_WB_B);
  EXPECT_LT((L - L0).norm() / L0.norm(), 1e-9);
  EXPECT_LT(std::abs(E - E0) / E0, 1e-9);
  EXPECT_GT((s.w_WB_B - Eigen::Vector3d(3.0, -4.0, 1.5)).norm(), 0.1);  // it did tumble
}

TEST(Quadrotor, LinearDragIsHeldOverEachSubStep) {
  // Level flight with equal rotor thrusts that cancel gravity: only body-x drag acts, computed
  // from the velocity at the start of each 2.5 ms sub-step and held, so
  // v_x after n sub-steps = v0 (1 - h d / m)^n exactly, and p_x is the matching sum.
  const double d = 0.3;
  const VehicleParams v = testing::PresetWith("dodgedrone", "drag_linear", "[0.3, 0, 0]");
  const double thrust = 0.752 * 9.8066 / 4.0;
  QuadState<double> s;
  s.v_WB = Eigen::Vector3d(8.0, 0, 0);
  s.motor_speeds = Eigen::Vector4d::Constant(std::sqrt(thrust / v.dynamics().thrust_map(0)));
  Fly(v, EqualRotorThrusts(thrust), 50, &s);
  const double h = 0.0025, factor = 1.0 - h * d / 0.752;
  double vx = 8.0, px = 0.0;
  for (int n = 0; n < 400; ++n) {
    px += h * vx - 0.5 * h * h * vx * d / 0.752;
    vx *= factor;
  }
  EXPECT_NEAR(s.v_WB.x(), vx, 1e-12);
  EXPECT_NEAR(s.p_WB.x(), px, 1e-11);
  EXPECT_LT(std::abs(s.v_WB.z()) + std::abs(s.p_WB.z()), 1e-11);
  EXPECT_LT(s.v_WB.x(), 8.0 * 0.75);  // drag did act (e^-0.4 = 0.67)
}

TEST(Quadrotor, QuaternionStaysUnitLength) {
  const VehicleParams v = VehicleParams::Preset("dodgedrone");
  QuadState<double> s = HoverState(v);
  Fly(v, Command<double>::Ctbr(20.0, Eigen::Vector3d(5, -5, 2)), 100, &s);
  EXPECT_NEAR(s.q_WB.norm(), 1.0, 1e-15);
}

TEST(RateController, PositiveYawCommandSpeedsUpThePositiveYawSignRotors) {
  const VehicleParams v = VehicleParams::Preset("dodgedrone");
  QuadState<double> s = HoverState(v);
  Fly(v, Command<double>::Ctbr(v.dynamics().gravity, Eigen::Vector3d(0, 0, 1.0)), 1, &s);
  // Rotors 2 (back-right) and 3 (front-left) have yaw_torque_sign +1.
  EXPECT_GT(s.motor_speeds(2), s.motor_speeds(0));
  EXPECT_GT(s.motor_speeds(3), s.motor_speeds(1));
  EXPECT_GT(s.w_WB_B.z(), 0.0);
  Fly(v, Command<double>::Ctbr(v.dynamics().gravity, Eigen::Vector3d(0, 0, 1.0)), 49, &s);
  EXPECT_NEAR(s.w_WB_B.z(), 1.0, 1e-3);  // the rate loop settles on the command within 1 s
  const double yaw = std::atan2(2 * (s.q_WB.w() * s.q_WB.z() + s.q_WB.x() * s.q_WB.y()),
                                1 - 2 * (s.q_WB.y() * s.q_WB.y() + s.q_WB.z() * s.q_WB.z()));
  EXPECT_GT(yaw, 0.5);
}

TEST(RateController, RollAndPitchStepsTiltTheThrustTheRightWay) {
  const VehicleParams v = VehicleParams::Preset("dodgedrone");
  const double g = v.dynamics().gravity;
  {  // positive roll rate: left rotors (y > 0: 1, 3) push harder, the drone drifts to -y
    QuadState<double> s = HoverState(v);
    Fly(v, Command<double>::Ctbr(g, Eigen::Vector3d(2, 0, 0)), 1, &s);
    EXPECT_GT(s.motor_speeds(1), s.motor_speeds(0));
    EXPECT_GT(s.motor_speeds(3), s.motor_speeds(2));
    Fly(v, Command<double>::Ctbr(g, Eigen::Vector3d(2, 0, 0)), 9, &s);
    Fly(v, Command<double>::Ctbr(g, Eigen::Vector3d::Zero()), 15, &s);
    EXPECT_GT((s.q_WB * Eigen::Vector3d::UnitY()).z(), 0.0);  // rolled: y_B points up
    EXPECT_LT(s.v_WB.y(), -0.1);
  }
  {  // positive pitch rate: back rotors (x < 0: 1, 2) push harder, the drone drifts to +x
    QuadState<double> s = HoverState(v);
    Fly(v, Command<double>::Ctbr(g, Eigen::Vector3d(0, 2, 0)), 1, &s);
    EXPECT_GT(s.motor_speeds(1), s.motor_speeds(3));
    EXPECT_GT(s.motor_speeds(2), s.motor_speeds(0));
    Fly(v, Command<double>::Ctbr(g, Eigen::Vector3d(0, 2, 0)), 9, &s);
    Fly(v, Command<double>::Ctbr(g, Eigen::Vector3d::Zero()), 15, &s);
    EXPECT_GT(s.v_WB.x(), 0.1);
  }
}

// Runs `steps` steps from hover and returns the final state.
QuadState<double> FromHover(const VehicleParams& v, const Command<double>& cmd, int steps) {
  QuadState<double> s = HoverState(v);
  s.w_WB_B = Eigen::Vector3d(0.3, -0.2, 0.1);
  Fly(v, cmd, steps, &s);
  return s;
}

void ExpectSameState(const QuadState<double>& a, const QuadState<double>& b) {
  EXPECT_EQ(a.p_WB, b.p_WB);
  EXPECT_EQ(a.q_WB.coeffs(), b.q_WB.coeffs());
  EXPECT_EQ(a.v_WB, b.v_WB);
  EXPECT_EQ(a.w_WB_B, b.w_WB_B);
  EXPECT_EQ(a.motor_speeds, b.motor_speeds);
}

TEST(Quadrotor, CommandsAreClampedToTheVehicleLimits) {
  for (const char* preset : {"dodgedrone", "kingfisher"}) {
    SCOPED_TRACE(preset);
    const VehicleParams v = VehicleParams::Preset(preset);
    const DynamicsParams<double>& p = v.dynamics();
    const Eigen::Vector3d lim = p.body_rate_limit;
    using C = Command<double>;
    ExpectSameState(FromHover(v, C::Ctbr(1e4, Eigen::Vector3d::Zero()), 10),
                    FromHover(v, C::Ctbr(p.collective_thrust_max, Eigen::Vector3d::Zero()), 10));
    ExpectSameState(FromHover(v, C::Ctbr(-3.0, Eigen::Vector3d::Zero()), 10),
                    FromHover(v, C::Ctbr(0.0, Eigen::Vector3d::Zero()), 10));
    ExpectSameState(FromHover(v, C::Ctbr(10.0, Eigen::Vector3d(100, -100, 100)), 10),
                    FromHover(v, C::Ctbr(10.0, Eigen::Vector3d(lim(0), -lim(1), lim(2))), 10));
    ExpectSameState(
        FromHover(v, C::RotorThrusts(Eigen::Vector4d(100, -1, 100, -1)), 10),
        FromHover(v, C::RotorThrusts(Eigen::Vector4d(p.rotor_thrust_max, 0, p.rotor_thrust_max, 0)),
                  10));
    // Rotor thrusts approach the cap from below and never exceed it.
    const QuadState<double> s = FromHover(v, C::RotorThrusts(Eigen::Vector4d::Constant(1e3)), 50);
    EXPECT_LE(MotorThrusts(p, s).maxCoeff(), p.rotor_thrust_max);
    EXPECT_NEAR(MotorThrusts(p, s).minCoeff(), p.rotor_thrust_max, 1e-9);
  }
}

TEST(Simulation, ActionDelayShiftsTheCommandsAndStartsWithZeros) {
  const VehicleParams v = VehicleParams::Preset("dodgedrone");
  std::vector<Command<double>> commands;
  for (int k = 0; k < 20; ++k) {
    commands.push_back(Command<double>::Ctbr(9.0 + 0.5 * k, Eigen::Vector3d(0.1 * k, -0.2, 0.3)));
  }
  QuadState<double> initial;
  initial.p_WB = Eigen::Vector3d(0, 0, 1);
  SimulationOptions delayed;
  delayed.delay_steps = 1;
  const auto with_delay = SimulateOpenLoop(v, initial, commands, delayed);

  std::vector<Command<double>> shifted = {Command<double>::Ctbr(0.0, Eigen::Vector3d::Zero())};
  shifted.insert(shifted.end(), commands.begin(), commands.end() - 1);
  const auto reference = SimulateOpenLoop(v, initial, shifted, SimulationOptions{});
  ASSERT_EQ(with_delay.size(), 21u);
  ASSERT_EQ(reference.size(), 21u);
  for (size_t k = 0; k < with_delay.size(); ++k) ExpectSameState(with_delay[k], reference[k]);
}

// TrackAcceleration's yaw rate is kYaw times the heading error wrapped to [-pi, pi] by
// std::remainder (it skips the call where the error is already within pi): the same bits as the
// call for headings and wanted headings all round, the edges at +-pi included.
TEST(TrackAcceleration, YawErrorIsTheRemainderOfTheHeadingDifference) {
  const VehicleParams vehicle = VehicleParams::Preset("dodgedrone");
  const DynamicsParams<double>& d = vehicle.dynamics();
  const double edges[] = {-M_PI, std::nextafter(-M_PI, 0.0), 0.0, std::nextafter(M_PI, 0.0), M_PI};
  std::vector<double> yaws(edges, edges + 5);
  for (int k = 0; k < 400; ++k) yaws.push_back(-M_PI + 2 * M_PI * (k + 0.37) / 400);
  int wrapped = 0;
  for (const double yaw : yaws)
    for (const double yaw_des : yaws) {
      const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      const Command<double> c = TrackAcceleration(d, R, Eigen::Vector3d::Zero(), yaw_des);
      const double diff = yaw_des - std::atan2(R(1, 0), R(0, 0));
      const double want = std::clamp(TrackingGains::kYaw * std::remainder(diff, 2.0 * M_PI),
                                     -d.body_rate_limit(2), d.body_rate_limit(2));
      ASSERT_EQ(c.w_cmd_B.z(), want) << yaw << " " << yaw_des;
      wrapped += std::abs(diff) > M_PI && std::abs(want) < d.body_rate_limit(2);
    }
  EXPECT_GT(wrapped, 1000);  // errors beyond pi, wrapped and not clamped, are among them
}

// TrackingPredictor against its own model integrated independently: RK4 every 10 us on
// (p, v, R, w, w', T) with w'' = (K (w_cmd - w) - w') / tau and T' = (T_cmd - T) / tau per step's
// held command, the next command computed by TrackAcceleration at the step's start. Started
// tilted, rolling, with unequal motor speeds (its w' and T come from them: checked against the
// rotor thrusts and a 0.1 us step of the simulator), for 30 steps toward a climbing turn. Over
// the first step (the same command) the rates and the thrust are exact; the attitude, by the
// rotation vector of the step's rates, drifts by millimetres over the 0.6 s.
TEST(TrackingPredictor, StepsItsLinearModel) {
  const VehicleParams vehicle = VehicleParams::Preset("dodgedrone");
  const DynamicsParams<double>& d = vehicle.dynamics();
  QuadState<double> x;
  x.p_WB = Eigen::Vector3d(1, 2, 3);
  x.v_WB = Eigen::Vector3d(9, -1, 0.5);
  x.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 0.5).normalized()));
  x.w_WB_B = Eigen::Vector3d(2.0, -1.0, 0.3);
  x.motor_speeds = Eigen::Vector4d(1500, 1100, 1300, 1250);
  const Command<double> pending = Command<double>::Ctbr(14.0, Eigen::Vector3d(3, 1, 0));
  const TrackingPredictor loop(d, 4.0, kDt);
  TrackingPredictor::State s = loop.Start(x, &pending);
  double thrust = 0;
  for (int i = 0; i < 4; ++i) thrust += d.thrust_map(0) * x.motor_speeds(i) * x.motor_speeds(i);
  EXPECT_NEAR(s.thrust, thrust / d.mass, 1e-9);
  QuadState<double> y = x;
  const double h = 1e-7;
  model::SubStep(d, pending, h, std::exp(-h / d.motor_time_constant), &y);
  EXPECT_LT(((y.w_WB_B - x.w_WB_B) / h - s.w_dot).norm(), 1e-3 * s.w_dot.norm());
  ASSERT_GT(s.w_dot.norm(), 10.0);

  const Eigen::Vector3d c(10, 4, 2);
  Eigen::Vector3d p = x.p_WB, v = x.v_WB, w = x.w_WB_B, u = s.w_dot;
  Eigen::Matrix3d R = x.q_WB.toRotationMatrix();
  double T = s.thrust;
  Command<double> apply = pending;
  double ep = 0, ev = 0, eR = 0, ew = 0, eu = 0, eT = 0;
  for (int k = 0; k < 30; ++k) {
    const Command<double> next = TrackAcceleration(d, R, 4.0 * (c - v), 0.0);
    const int n = 2000;
    const double dt = kDt / n;
    auto rate = [&](const Eigen::Vector3d& pv, const Eigen::Vector3d& vv, const Eigen::Matrix3d& Rv,
                    const Eigen::Vector3d& wv, const Eigen::Vector3d& uv, double Tv,
                    Eigen::Vector3d* dp, Eigen::Vector3d* dv, Eigen::Matrix3d* dR,
                    Eigen::Vector3d* dw, Eigen::Vector3d* du, double* dT) {
      (void)pv;
      *dp = vv;
      *dv = Tv * Rv.col(2) - Eigen::Vector3d(0, 0, d.gravity);
      Eigen::Matrix3d W;
      W << 0, -wv.z(), wv.y(), wv.z(), 0, -wv.x(), -wv.y(), wv.x(), 0;
      *dR = Rv * W;
      *dw = uv;
      *du = (d.rate_gain.cwiseProduct(apply.w_cmd_B - wv) - uv) / d.motor_time_constant;
      *dT = (apply.collective_thrust - Tv) / d.motor_time_constant;
    };
    for (int j = 0; j < n; ++j) {
      Eigen::Vector3d dp[4], dv[4], dw[4], du[4];
      Eigen::Matrix3d dR[4];
      double dT[4];
      rate(p, v, R, w, u, T, &dp[0], &dv[0], &dR[0], &dw[0], &du[0], &dT[0]);
      for (int stage = 1; stage < 4; ++stage) {
        const double f = stage == 3 ? dt : dt / 2;
        rate(p + f * dp[stage - 1], v + f * dv[stage - 1], R + f * dR[stage - 1],
             w + f * dw[stage - 1], u + f * du[stage - 1], T + f * dT[stage - 1], &dp[stage],
             &dv[stage], &dR[stage], &dw[stage], &du[stage], &dT[stage]);
      }
      p += dt / 6 * (dp[0] + 2 * dp[1] + 2 * dp[2] + dp[3]);
      v += dt / 6 * (dv[0] + 2 * dv[1] + 2 * dv[2] + dv[3]);
      R += dt / 6 * (dR[0] + 2 * dR[1] + 2 * dR[2] + dR[3]);
      w += dt / 6 * (dw[0] + 2 * dw[1] + 2 * dw[2] + dw[3]);
      u += dt / 6 * (du[0] + 2 * du[1] + 2 * du[2] + du[3]);
      T += dt / 6 * (dT[0] + 2 * dT[1] + 2 * dT[2] + dT[3]);
    }
    apply = next;
    loop.Step(s, c);
    if (k == 0) {  // the same command over the step: the linear parts are exact
      EXPECT_LT((s.w - w).norm(), 1e-8);
      EXPECT_LT((s.w_dot - u).norm(), 1e-6);
      EXPECT_NEAR(s.thrust, T, 1e-9);
      EXPECT_LT((s.p - p).norm(), 1e-4);  // the attitude by the rotation vector
    }
    ep = std::max(ep, (s.p - p).norm());
    ev = std::max(ev, (s.v - v).norm());
    eR = std::max(eR, (s.R - R).norm());
    ew = std::max(ew, (s.w - w).norm());
    eu = std::max(eu, (s.w_dot - u).norm());
    eT = std::max(eT, std::abs(s.thrust - T));
  }
  // Measured: 2.2 mm, 7.5 mm/s, 2.1e-3 (R), 8e-3 rad/s, 0.11 rad/s^2, 0.022 m/s^2 at most.
  EXPECT_LT(ep, 5e-3);
  EXPECT_LT(ev, 2e-2);
  EXPECT_LT(eR, 5e-3);
  EXPECT_LT(ew, 2e-2);
  EXPECT_LT(eu, 0.3);
  EXPECT_LT(eT, 0.05);
  EXPECT_GT((s.p - x.p_WB - 0.6 * x.v_WB).norm(), 0.3);  // it turned and climbed
}

}  // namespace
}  // namespace dodge
