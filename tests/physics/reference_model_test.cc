// A second, deliberately plain implementation of the reference model, written straight from
// the equations (full 13-state RK4, rotation matrices, full inertia products, sub-steps by
// repeated subtraction, no fast paths), run against the library on the trajectories the
// Flightmare comparison uses: hover, spin-up from rest with the action delay, saturating
// commands and aggressive random commands. The two must agree to 1e-9.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "dodge/physics/simulation.h"
#include "test_vehicles.h"

namespace dodge {
namespace {

struct PlainState {
  Eigen::Matrix<double, 13, 1> x;  // p, q (w, x, y, z), v, w
  Eigen::Vector4d motors;
};

Eigen::Matrix3d Rotation(const Eigen::Matrix<double, 13, 1>& x) {
  return Eigen::Quaterniond(x(3), x(4), x(5), x(6)).normalized().toRotationMatrix();
}

PlainState PlainStep(const VehicleParams& vehicle, const Eigen::Vector4d& cmd, PlainState s) {
  const DynamicsParams<double>& P = vehicle.dynamics();
  const double c0 = P.thrust_map(0);
  const double t_max = c0 * P.motor_speed_max * P.motor_speed_max;  // presets: c1 = c2 = 0
  Eigen::Matrix4d B;
  B << 1, 1, 1, 1, -0.10, 0.10, -0.10, 0.10, -0.075, 0.075, 0.075, -0.075, -0.022, -0.022, 0.022,
      0.022;
  const Eigen::Matrix4d B_inv = B.inverse();
  const Eigen::Matrix3d J = P.inertia;
  const Eigen::Vector3d K(20, 20, 40), limit(6, 6, 2);
  double remaining = 0.02;
  while (remaining > 1e-12) {
    const double h = std::min(remaining, 0.0025);
    remaining -= h;
    const double c = std::clamp(cmd(0), 0.0, 4 * t_max / P.mass);
    Eigen::Vector3d w_cmd;
    for (int i = 0; i < 3; ++i) w_cmd(i) = std::clamp(cmd(1 + i), -limit(i), limit(i));
    const Eigen::Vector3d w = s.x.segment<3>(10);
    const Eigen::Vector3d tau_des = J * K.asDiagonal() * (w_cmd - w) + w.cross(J * w);
    Eigen::Vector4d wrench_des;
    wrench_des << P.mass * c, tau_des;
    Eigen::Vector4d thrust = B_inv * wrench_des;
    const double alpha = std::exp(-h / 0.033);
    for (int i = 0; i < 4; ++i) {
      const double t_des = std::clamp(thrust(i), 0.0, t_max);
      const double w_des = std::clamp(std::sqrt(t_des / c0), 150.0, 2800.0);
      s.motors(i) = alpha * s.motors(i) + (1 - alpha) * w_des;
      thrust(i) = std::clamp(c0 * s.motors(i) * s.motors(i), 0.0, t_max);
    }
    const Eigen::Vector4d wrench = B * thrust;
    const Eigen::Vector3d a =
        Rotation(s.x) * Eigen::Vector3d(0, 0, wrench(0)) / P.mass + Eigen::Vector3d(0, 0, -9.8066);
    const Eigen::Vector3d tau = wrench.tail<3>();
    auto f = [&](const Eigen::Matrix<double, 13, 1>& y) {
      Eigen::Matrix<double, 13, 1> dy;
      const Eigen::Quaterniond q(y(3), y(4), y(5), y(6));
      const Eigen::Vector3d wy = y.segment<3>(10);
      const Eigen::Quaterniond dq = q * Eigen::Quaterniond(0, wy.x(), wy.y(), wy.z());
      dy.segment<3>(0) = y.segment<3>(7);
      dy(3) = 0.5 * dq.w();
      dy(4) = 0.5 * dq.x();
      dy(5) = 0.5 * dq.y();
      dy(6) = 0.5 * dq.z();
      dy.segment<3>(7) = a;
      dy.segment<3>(10) = J.inverse() * (tau - wy.cross(J * wy));
      return dy;
    };
    const auto k1 = f(s.x);
    const auto k2 = f(s.x + 0.5 * h * k1);
    const auto k3 = f(s.x + 0.5 * h * k2);
    const auto k4 = f(s.x + h * k3);
    s.x += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  s.x.segment<4>(3).normalize();
  return s;
}

double MaxDifference(const VehicleParams& vehicle, const QuadState<double>& initial,
                     const std::vector<Eigen::Vector4d>& commands, int delay_steps) {
  std::vector<Command<double>> library_commands;
  for (const auto& c : commands)
    library_commands.push_back(Command<double>::Ctbr(c(0), c.tail<3>()));
  SimulationOptions options;
  options.delay_steps = delay_steps;
  const auto states = SimulateOpenLoop(vehicle, initial, library_commands, options);

  PlainState plain;
  plain.x << initial.p_WB, initial.q_WB.w(), initial.q_WB.x(), initial.q_WB.y(), initial.q_WB.z(),
      initial.v_WB, initial.w_WB_B;
  plain.motors = initial.motor_speeds;
  double worst = 0.0;
  for (size_t k = 0; k < commands.size(); ++k) {
    const Eigen::Vector4d applied = static_cast<int>(k) < delay_steps
                                        ? Eigen::Vector4d::Zero()
                                        : commands[k - static_cast<size_t>(delay_steps)];
    plain = PlainStep(vehicle, applied, plain);
    const QuadState<double>& s = states[k + 1];
    Eigen::Matrix<double, 13, 1> lib;
    lib << s.p_WB, s.q_WB.w(), s.q_WB.x(), s.q_WB.y(), s.q_WB.z(), s.v_WB, s.w_WB_B;
    worst = std::max(worst, (lib - plain.x).cwiseAbs().maxCoeff());
    // Motor speeds are ~1e3 rad/s: compare relative.
    worst = std::max(worst, ((s.motor_speeds - plain.motors).cwiseAbs() / 1e3).maxCoeff());
  }
  return worst;
}

void ExpectAgreement(double max_difference) {
  std::printf("max difference to the plain implementation: %.3g\n", max_difference);
  EXPECT_LT(max_difference, 1e-9);
}

class ReferenceModel : public ::testing::Test {
 protected:
  const VehicleParams vehicle_ = VehicleParams::Preset("dodgedrone");
};

TEST_F(ReferenceModel, Hover) {
  QuadState<double> s;
  s.p_WB = Eigen::Vector3d(0, 0, 1);
  s.motor_speeds = vehicle_.HoverMotorSpeeds();
  ExpectAgreement(
      MaxDifference(vehicle_, s, std::vector<Eigen::Vector4d>(250, {9.8066, 0, 0, 0}), 0));
}

TEST_F(ReferenceModel, SpinUpFromRestWithDelay) {
  QuadState<double> s;  // motors at 0 rad/s, first applied command all zeros
  s.p_WB = Eigen::Vector3d(0, 0, 1);
  ExpectAgreement(
      MaxDifference(vehicle_, s, std::vector<Eigen::Vector4d>(150, {12.0, 0.5, -0.5, 0.3}), 1));
}

TEST_F(ReferenceModel, SaturatingCommands) {
  QuadState<double> s;
  s.motor_speeds = vehicle_.HoverMotorSpeeds();
  std::vector<Eigen::Vector4d> commands;
  for (int k = 0; k < 100; ++k) {
    commands.push_back(k % 20 < 10 ? Eigen::Vector4d(200, 30, -30, 10)
                                   : Eigen::Vector4d(-5, -30, 30, -10));
  }
  ExpectAgreement(MaxDifference(vehicle_, s, commands, 1));
}

TEST_F(ReferenceModel, AggressiveRandomCommands) {
  std::mt19937_64 rng(2022);  // fixed seed
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  QuadState<double> s;
  s.p_WB = Eigen::Vector3d(0, 0, 5);
  s.motor_speeds = vehicle_.HoverMotorSpeeds();
  std::vector<Eigen::Vector4d> commands;
  for (int k = 0; k < 250; ++k) {
    // The policy action mapping of DodgeDrone: c = 32.58 (a0 + 1), w = (6 a1, 6 a2, 2 a3).
    commands.emplace_back(32.58025 * (u(rng) + 1), 6 * u(rng), 6 * u(rng), 2 * u(rng));
  }
  ExpectAgreement(MaxDifference(vehicle_, s, commands, 1));
}

}  // namespace
}  // namespace dodge
