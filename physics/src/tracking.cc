#include "dodge/physics/tracking.h"

#include <algorithm>
#include <cmath>

namespace dodge {

Command<double> TrackAcceleration(const DynamicsParams<double>& d, const Eigen::Matrix3d& R_WB,
                                  const Eigen::Vector3d& a_cmd_W, double yaw_des) {
  using G = TrackingGains;
  const double a_max = G::kThrustFraction * d.collective_thrust_max;
  Eigen::Vector3d a_des = a_cmd_W + Eigen::Vector3d(0, 0, d.gravity);
  a_des.z() = std::max(a_des.z(), G::kMinUpward * d.gravity);
  if (a_des.norm() > a_max) a_des *= a_max / a_des.norm();
  const Eigen::Vector3d z_b = R_WB.col(2);
  const Eigen::Vector3d z_des = a_des.normalized();
  const double thrust = std::clamp(a_des.dot(z_b), 0.0, d.collective_thrust_max);
  const Eigen::Vector3d err_B = R_WB.transpose() * z_b.cross(z_des);
  const double yaw = std::atan2(R_WB(1, 0), R_WB(0, 0));
  // remainder(x, 2 pi) is x itself where |x| <= pi (the usual case, yaw_des in [-pi, pi] and
  // yaw from atan2): skip the call there.
  const double yaw_diff = yaw_des - yaw;
  const double yaw_err =
      std::abs(yaw_diff) <= M_PI ? yaw_diff : std::remainder(yaw_diff, 2.0 * M_PI);
  Eigen::Vector3d w(G::kAttitude * err_B.x(), G::kAttitude * err_B.y(), G::kYaw * yaw_err);
  w = w.cwiseMax(-d.body_rate_limit).cwiseMin(d.body_rate_limit);
  return Command<double>::Ctbr(thrust, w);
}

namespace {

// exp(M) of a small matrix, by scaling, a Taylor series and squaring.
Eigen::Matrix4d Exponential(Eigen::Matrix4d m) {
  int squarings = 0;
  while (m.lpNorm<Eigen::Infinity>() > 0.05) {
    m /= 2;
    ++squarings;
  }
  Eigen::Matrix4d e = Eigen::Matrix4d::Identity(), term = Eigen::Matrix4d::Identity();
  for (int k = 1; k <= 12; ++k) {
    term = term * m / k;
    e += term;
  }
  for (int k = 0; k < squarings; ++k) e = e * e;
  return e;
}

// The rotation by the rotation vector th (Rodrigues).
Eigen::Matrix3d Rotation(const Eigen::Vector3d& th) {
  Eigen::Matrix3d k;
  k << 0, -th.z(), th.y(), th.z(), 0, -th.x(), -th.y(), th.x(), 0;
  const double a2 = th.squaredNorm();
  if (a2 < 1e-16) return Eigen::Matrix3d::Identity() + k + 0.5 * k * k;
  const double a = std::sqrt(a2);
  return Eigen::Matrix3d::Identity() + (std::sin(a) / a) * k + ((1.0 - std::cos(a)) / a2) * k * k;
}

}  // namespace

TrackingPredictor::TrackingPredictor(const DynamicsParams<double>& d, double gain, double dt)
    : d_(d), gain_(gain), dt_(dt) {
  const double tau = d.motor_time_constant;
  for (int i = 0; i < 3; ++i) {
    // x = (w - w_cmd, u): x' = A x. exp([A I; 0 0] dt) holds exp(A dt) and its integral.
    Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
    m(0, 1) = 1.0;
    m(1, 0) = -d.rate_gain(i) / tau;
    m(1, 1) = -1.0 / tau;
    m(0, 2) = m(1, 3) = 1.0;
    const Eigen::Matrix4d e = Exponential(m * dt);
    axis_[i] = {{{e(0, 0), e(0, 1)}, {e(1, 0), e(1, 1)}}, {e(0, 2), e(0, 3)}};
  }
  thrust_decay_ = std::exp(-dt / tau);
  thrust_integral_ = tau * (1.0 - thrust_decay_);
  thrust_double_integral_ = tau * (dt - thrust_integral_);
}

TrackingPredictor::State TrackingPredictor::Start(const QuadState<double>& x,
                                                  const Command<double>* pending) const {
  State s;
  s.p = x.p_WB;
  s.v = x.v_WB;
  s.R = x.q_WB.toRotationMatrix();
  s.w = x.w_WB_B;
  Eigen::Vector4d thrusts;
  for (int i = 0; i < kNumRotors; ++i) thrusts(i) = model::RotorThrust(d_, x.motor_speeds(i));
  const Eigen::Vector4d wrench = d_.allocation * thrusts;
  s.thrust = wrench(0) / d_.mass;
  const Eigen::Vector3d torque = wrench.tail<3>();
  s.w_dot = model::InverseInertiaTimes(
      d_, Eigen::Vector3d(torque - s.w.cross(model::InertiaTimes(d_, s.w))));
  s.pending = pending ? *pending : TrackAcceleration(d_, s.R, Eigen::Vector3d::Zero(), 0.0);
  return s;
}

void TrackingPredictor::Step(State& s, const Eigen::Vector3d& c) const {
  const Command<double> apply = s.pending;
  s.pending = TrackAcceleration(d_, s.R, gain_ * (c - s.v), 0.0);
  Eigen::Vector3d turn;  // the step's rotation vector, body frame
  for (int i = 0; i < 3; ++i) {
    const Axis& a = axis_[i];
    const double w_cmd = apply.w_cmd_B(i), e = s.w(i) - w_cmd, u = s.w_dot(i);
    turn(i) = w_cmd * dt_ + a.integral[0] * e + a.integral[1] * u;
    s.w(i) = w_cmd + a.phi[0][0] * e + a.phi[0][1] * u;
    s.w_dot(i) = a.phi[1][0] * e + a.phi[1][1] * u;
  }
  const double t_cmd = apply.collective_thrust, t_off = s.thrust - t_cmd;
  const double impulse = t_cmd * dt_ + t_off * thrust_integral_;
  const double moment = 0.5 * t_cmd * dt_ * dt_ + t_off * thrust_double_integral_;
  s.thrust = t_cmd + t_off * thrust_decay_;
  const Eigen::Matrix3d half = Rotation(0.5 * turn);
  const Eigen::Vector3d z_mid = s.R * half.col(2);
  const double g = d_.gravity;
  s.p += s.v * dt_ + moment * z_mid - Eigen::Vector3d(0, 0, 0.5 * g * dt_ * dt_);
  s.v += impulse * z_mid - Eigen::Vector3d(0, 0, g * dt_);
  s.R = s.R * (half * half);
}

}  // namespace dodge
