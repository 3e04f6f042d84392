// The reference quadrotor model (DodgeDrone's Flightmare environment, see
// physics/MODEL.md): command clamps, body-rate controller, allocation, first-order motor
// lag and RK4 rigid-body integration in sub-steps. Written once, templated on the scalar type,
// so the simulator (double) and the system-identification fit (ceres::Jet) run the same code.
// Only comparisons, + - * /, sqrt and exp are applied to T.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "dodge/physics/dynamics_params.h"

namespace dodge {

template <typename T>
struct QuadState {
  Vector3<T> p_WB = Vector3<T>::Zero();  // m
  Eigen::Quaternion<T> q_WB = Eigen::Quaternion<T>::Identity();
  Vector3<T> v_WB = Vector3<T>::Zero();          // m/s, world frame
  Vector3<T> w_WB_B = Vector3<T>::Zero();        // rad/s, body frame
  Vector4<T> motor_speeds = Vector4<T>::Zero();  // rad/s
};

// Either collective thrust + body rates ("CTBR", what the policies emit) or one thrust per rotor.
template <typename T>
struct Command {
  enum class Kind { kCollectiveThrustBodyRates, kRotorThrusts };
  Kind kind = Kind::kCollectiveThrustBodyRates;
  T collective_thrust{};                          // m/s^2, mass-normalised
  Vector3<T> w_cmd_B = Vector3<T>::Zero();        // rad/s
  Vector4<T> rotor_thrusts = Vector4<T>::Zero();  // N

  static Command Ctbr(T thrust, const Vector3<T>& w_cmd) {
    Command c;
    c.collective_thrust = thrust;
    c.w_cmd_B = w_cmd;
    return c;
  }
  static Command RotorThrusts(const Vector4<T>& thrusts) {
    Command c;
    c.kind = Kind::kRotorThrusts;
    c.rotor_thrusts = thrusts;
    return c;
  }
};

struct DynamicsOptions {
  // Longest integration sub-step; a control step dt is split into sub-steps
  // h = min(remaining, max_substep). Part of the model: 2.5 ms is what DodgeDrone ran.
  double max_substep = 0.0025;  // s
};

namespace model {

template <typename T>
T Clamp(const T& x, const T& lo, const T& hi) {
  if (x < lo) return lo;
  if (hi < x) return hi;
  return x;
}

// Rotor thrust (N) produced at motor speed w (rad/s): the thrust map, clamped to [0, T_max].
template <typename T>
inline T RotorThrust(const DynamicsParams<T>& p, const T& w) {
  const T thrust = p.thrust_map(0) * w * w + p.thrust_map(1) * w + p.thrust_map(2);
  return Clamp(thrust, T(0), p.rotor_thrust_max);
}

// Motor speed (rad/s) at which the thrust map gives `thrust`: the positive root of
// c0 w^2 + c1 w + c2 = thrust (or the linear solution when c0 = 0).
template <typename T>
inline T MotorSpeedForThrust(const DynamicsParams<T>& p, const T& thrust) {
  using std::sqrt;
  const T& c0 = p.thrust_map(0);
  const T& c1 = p.thrust_map(1);
  const T& c2 = p.thrust_map(2);
  if (!(T(0) < c0)) return (thrust - c2) / c1;
  const T discriminant = c1 * c1 - T(4) * c0 * (c2 - thrust);
  const T& scale = p.half_inverse_c0;  // 1 / (2 c0)
  // sqrt(0) has an infinite derivative: at (or below) the vertex return the vertex itself.
  if (!(T(0) < discriminant)) return -c1 * scale;
  return -c1 * scale + scale * sqrt(discriminant);
}

// Body-rate P controller with gyroscopic feed-forward: tau = J K (w_cmd - w) + w x (J w).
// J v, with the diagonal case spelled out (the presets' inertia is diagonal).
template <typename T>
inline Vector3<T> InertiaTimes(const DynamicsParams<T>& p, const Vector3<T>& v) {
  if (p.inertia_diagonal) {
    return Vector3<T>(p.inertia(0, 0) * v(0), p.inertia(1, 1) * v(1), p.inertia(2, 2) * v(2));
  }
  return p.inertia * v;
}

template <typename T>
inline Vector3<T> InverseInertiaTimes(const DynamicsParams<T>& p, const Vector3<T>& v) {
  if (p.inertia_diagonal) {
    return Vector3<T>(p.inertia_inv(0, 0) * v(0), p.inertia_inv(1, 1) * v(1),
                      p.inertia_inv(2, 2) * v(2));
  }
  return p.inertia_inv * v;
}

template <typename T>
inline Vector3<T> RateControllerTorque(const DynamicsParams<T>& p, const Vector3<T>& w_cmd_B,
                                       const Vector3<T>& w_B) {
  const Vector3<T> rate_error = p.rate_gain.cwiseProduct(w_cmd_B - w_B);
  return InertiaTimes(p, rate_error) + w_B.cross(InertiaTimes(p, w_B));
}

// Steps 1-3 of a sub-step: clamp the command, run the controller and allocate; each rotor
// thrust is then clamped to [0, T_max] on its own (no priority logic, as in DodgeDrone).
template <typename T>
inline Vector4<T> DesiredRotorThrusts(const DynamicsParams<T>& p, const Command<T>& cmd,
                                      const Vector3<T>& w_B) {
  Vector4<T> thrusts;
  if (cmd.kind == Command<T>::Kind::kRotorThrusts) {
    thrusts = cmd.rotor_thrusts;
  } else {
    const T collective = Clamp(cmd.collective_thrust, T(0), p.collective_thrust_max);
    Vector3<T> w_cmd;
    for (int i = 0; i < 3; ++i) {
      w_cmd(i) = Clamp(cmd.w_cmd_B(i), T(-p.body_rate_limit(i)), p.body_rate_limit(i));
    }
    Vector4<T> wrench;
    wrench(0) = p.mass * collective;
    wrench.template tail<3>() = RateControllerTorque(p, w_cmd, w_B);
    thrusts = p.allocation_inv * wrench;
  }
  for (int i = 0; i < kNumRotors; ++i) thrusts(i) = Clamp(thrusts(i), T(0), p.rotor_thrust_max);
  return thrusts;
}

// The force on the body in body axes (N): the rotors' collective thrust along z_B and the
// linear and cubic drag of the body-frame velocity v_B.
template <typename T>
inline Vector3<T> BodyForce(const DynamicsParams<T>& p, const T& collective_thrust,
                            const Vector3<T>& v_B) {
  Vector3<T> force_B = -(p.drag_linear.cwiseProduct(v_B) +
                         p.drag_cubic.cwiseProduct(v_B.cwiseProduct(v_B.cwiseProduct(v_B))));
  force_B(2) += collective_thrust;
  return force_B;
}

// Attitude and body rates as one vector for RK4: q as w, x, y, z (0..3), then w_B (4..6).
template <typename T>
using AttitudeVector = Eigen::Matrix<T, 7, 1>;

template <typename T>
inline AttitudeVector<T> AttitudeDerivative(const DynamicsParams<T>& p, const AttitudeVector<T>& x,
                                            const Vector3<T>& tau_B) {
  const T qw = x(0), qx = x(1), qy = x(2), qz = x(3);
  const Vector3<T> w = x.template tail<3>();
  AttitudeVector<T> dx;
  // q' = 1/2 q (x) (0, w)
  dx(0) = T(0.5) * (-qx * w(0) - qy * w(1) - qz * w(2));
  dx(1) = T(0.5) * (qw * w(0) + qy * w(2) - qz * w(1));
  dx(2) = T(0.5) * (qw * w(1) + qz * w(0) - qx * w(2));
  dx(3) = T(0.5) * (qw * w(2) + qx * w(1) - qy * w(0));
  // w' = J^-1 (tau - w x J w)
  dx.template tail<3>() = InverseInertiaTimes(p, Vector3<T>(tau_B - w.cross(InertiaTimes(p, w))));
  return dx;
}

// One sub-step of length h; motor_alpha = exp(-h / tau) (passed in so a step computes it once).
template <typename T>
inline void SubStep(const DynamicsParams<T>& p, const Command<T>& cmd, const T& h,
                    const T& motor_alpha, QuadState<T>* s) {
  const Vector4<T> thrust_des = DesiredRotorThrusts(p, cmd, s->w_WB_B);
  Vector4<T> thrust;
  for (int i = 0; i < kNumRotors; ++i) {
    const T w_des =
        Clamp(MotorSpeedForThrust(p, thrust_des(i)), p.motor_speed_min, p.motor_speed_max);
    s->motor_speeds(i) = motor_alpha * s->motor_speeds(i) + (T(1) - motor_alpha) * w_des;
    thrust(i) = RotorThrust(p, s->motor_speeds(i));
  }
  const Vector4<T> wrench = p.allocation * thrust;
  Vector3<T> a_W;
  if (p.has_drag) {
    const Matrix3<T> R_WB = s->q_WB.toRotationMatrix();
    a_W = R_WB * BodyForce(p, wrench(0), Vector3<T>(R_WB.transpose() * s->v_WB)) / p.mass;
  } else {
    // Without drag only z_B, the third column of R(q), is needed.
    const T qw = s->q_WB.w(), qx = s->q_WB.x(), qy = s->q_WB.y(), qz = s->q_WB.z();
    const Vector3<T> z_B(T(2) * (qx * qz + qw * qy), T(2) * (qy * qz - qw * qx),
                         T(1) - T(2) * (qx * qx + qy * qy));
    a_W = z_B * (wrench(0) / p.mass);
  }
  a_W(2) -= p.gravity;
  const Vector3<T> tau_B = wrench.template tail<3>();

  // Classical RK4 on (p, q, v, w) with a and tau held. Because a is constant over the
  // sub-step, RK4's stages for p and v collapse exactly to p + h v + h^2/2 a and v + h a
  // (RK4 is exact for quadratics), so only the attitude and rates need the four stages.
  s->p_WB += h * s->v_WB + (T(0.5) * h * h) * a_W;
  s->v_WB += h * a_W;
  AttitudeVector<T> x;
  x << s->q_WB.w(), s->q_WB.x(), s->q_WB.y(), s->q_WB.z(), s->w_WB_B;
  const T half = T(0.5) * h;
  const AttitudeVector<T> k1 = AttitudeDerivative(p, x, tau_B);
  const AttitudeVector<T> k2 = AttitudeDerivative<T>(p, x + half * k1, tau_B);
  const AttitudeVector<T> k3 = AttitudeDerivative<T>(p, x + half * k2, tau_B);
  const AttitudeVector<T> k4 = AttitudeDerivative<T>(p, x + h * k3, tau_B);
  x += (h / T(6)) * (k1 + T(2) * k2 + T(2) * k3 + k4);
  s->q_WB = Eigen::Quaternion<T>(x(0), x(1), x(2), x(3));
  s->w_WB_B = x.template tail<3>();
}

}  // namespace model

// Number of sub-steps a control step of dt splits into, and the length of the last one
// (h = min(remaining, max_substep), with a remainder below 1e-9 max_substep treated as zero
// so that 0.02 s is exactly 8 sub-steps of 2.5 ms despite rounding).
struct SubStepPlan {
  int full_substeps = 0;
  double remainder = 0.0;
};
SubStepPlan PlanSubSteps(double dt, const DynamicsOptions& options);

// One control step: hold `cmd` for dt, integrate in sub-steps, then normalise the quaternion.
// `on_substep(elapsed, state)` is called after every sub-step (elapsed time within the step);
// the collision checker uses it to follow the drone's path between control steps.
template <typename T, typename OnSubStep>
void Step(const DynamicsParams<T>& p, const Command<T>& cmd, double dt,
          const DynamicsOptions& options, QuadState<T>* s, OnSubStep&& on_substep) {
  using std::exp;
  const SubStepPlan plan = PlanSubSteps(dt, options);
  if (plan.full_substeps > 0) {
    const T h = T(options.max_substep);
    const T alpha = exp(-h / p.motor_time_constant);
    for (int i = 0; i < plan.full_substeps; ++i) {
      model::SubStep(p, cmd, h, alpha, s);
      on_substep(
          plan.remainder > 0.0 || i + 1 < plan.full_substeps ? (i + 1) * options.max_substep : dt,
          *s);
    }
  }
  if (plan.remainder > 0.0) {
    const T h = T(plan.remainder);
    model::SubStep(p, cmd, h, T(exp(-h / p.motor_time_constant)), s);
    on_substep(dt, *s);
  }
  s->q_WB.normalize();
}

template <typename T>
void Step(const DynamicsParams<T>& p, const Command<T>& cmd, double dt,
          const DynamicsOptions& options, QuadState<T>* s) {
  Step(p, cmd, dt, options, s, [](double, const QuadState<T>&) {});
}

// Rotor thrusts (N) that the state's motor speeds produce.
template <typename T>
Vector4<T> MotorThrusts(const DynamicsParams<T>& p, const QuadState<T>& s) {
  Vector4<T> out;
  for (int i = 0; i < kNumRotors; ++i) out(i) = model::RotorThrust(p, s.motor_speeds(i));
  return out;
}

// What an ideal accelerometer at the centre of mass reads in state `s` (m/s^2, body axes): the
// specific force, thrust and drag over mass (gravity is not felt). The thrust comes from the
// state's motor speeds, as in the dynamics.
template <typename T>
Vector3<T> SpecificForce_B(const DynamicsParams<T>& p, const QuadState<T>& s) {
  T collective(0);
  for (int i = 0; i < kNumRotors; ++i) collective += model::RotorThrust(p, s.motor_speeds(i));
  const Vector3<T> v_B = s.q_WB.conjugate() * s.v_WB;
  return model::BodyForce(p, collective, v_B) / p.mass;
}

extern template void Step<double>(const DynamicsParams<double>&, const Command<double>&, double,
                                  const DynamicsOptions&, QuadState<double>*);

}  // namespace dodge
