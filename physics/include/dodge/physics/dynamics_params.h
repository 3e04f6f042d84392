// The numbers the quadrotor model runs on, templated on the scalar type so that the same
// struct feeds the simulator (double) and the system-identification fit (ceres::Jet).
// VehicleParams (vehicle.h) is the validated, immutable source of the double instance.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>

namespace dodge {

template <typename T>
using Vector2 = Eigen::Matrix<T, 2, 1>;
template <typename T>
using Vector3 = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Vector4 = Eigen::Matrix<T, 4, 1>;
template <typename T>
using Matrix3 = Eigen::Matrix<T, 3, 3>;
template <typename T>
using Matrix4 = Eigen::Matrix<T, 4, 4>;

inline constexpr int kNumRotors = 4;

template <typename T>
struct DynamicsParams {
  // Primary parameters (SI units; rotor order 0..3 = front-right, back-left, back-right,
  // front-left for the presets, but nothing below assumes that order).
  T mass{};                                 // kg
  Matrix3<T> inertia = Matrix3<T>::Zero();  // J, kg m^2, body frame
  Eigen::Matrix<T, 2, kNumRotors> rotor_xy_B = Eigen::Matrix<T, 2, kNumRotors>::Zero();  // m
  Vector4<T> yaw_torque_sign = Vector4<T>::Zero();  // +1 or -1 per rotor
  T yaw_torque_coefficient{};                       // kappa, m: yaw torque = kappa * thrust
  Vector3<T> thrust_map = Vector3<T>::Zero();       // thrust = c0 w^2 + c1 w + c2, N (w rad/s)
  T motor_speed_min{};                              // rad/s
  T motor_speed_max{};                              // rad/s
  T motor_time_constant{};                          // tau, s
  T rotor_thrust_cap{};                             // N per rotor; 0 = the thrust map's maximum
  Vector3<T> body_rate_limit = Vector3<T>::Zero();  // rad/s, command clamp per axis
  Vector3<T> rate_gain = Vector3<T>::Zero();        // K, 1/s, body-rate P controller
  Vector3<T> drag_linear = Vector3<T>::Zero();      // N/(m/s), body frame, per axis
  Vector3<T> drag_cubic = Vector3<T>::Zero();       // N/(m/s)^3, body frame, per axis
  T gravity{};                                      // m/s^2, acts along -z_W
  // Take the drag path even when every coefficient is zero: a fit differentiating with
  // respect to drag that starts at zero needs it (the fast path has no drag derivative).
  bool always_drag = false;

  // Derived by UpdateDerived(); never set by hand.
  Matrix3<T> inertia_inv = Matrix3<T>::Zero();
  Matrix4<T> allocation = Matrix4<T>::Zero();  // [F; tau_B] = allocation * rotor thrusts
  Matrix4<T> allocation_inv = Matrix4<T>::Zero();
  bool inertia_diagonal = false;  // lets the hot loop skip the off-diagonal products
  bool has_drag = false;
  T half_inverse_c0{};        // 1 / (2 c0) for the inverse thrust map (0 when c0 = 0)
  T rotor_thrust_max{};       // N: the cap, or the thrust map at motor_speed_max
  T collective_thrust_max{};  // 4 * rotor_thrust_max / mass, m/s^2

  void UpdateDerived() {
    inertia_inv = inertia.inverse();
    inertia_diagonal = inertia(0, 1) == T(0) && inertia(0, 2) == T(0) && inertia(1, 0) == T(0) &&
                       inertia(1, 2) == T(0) && inertia(2, 0) == T(0) && inertia(2, 1) == T(0);
    half_inverse_c0 = T(0) < thrust_map(0) ? T(1) / (T(2) * thrust_map(0)) : T(0);
    has_drag = always_drag;
    for (int i = 0; i < 3; ++i) {
      has_drag = has_drag || !(drag_linear(i) == T(0)) || !(drag_cubic(i) == T(0));
    }
    for (int i = 0; i < kNumRotors; ++i) {
      allocation(0, i) = T(1);
      allocation(1, i) = rotor_xy_B(1, i);
      allocation(2, i) = -rotor_xy_B(0, i);
      allocation(3, i) = yaw_torque_coefficient * yaw_torque_sign(i);
    }
    allocation_inv = allocation.inverse();
    if (T(0) < rotor_thrust_cap) {
      rotor_thrust_max = rotor_thrust_cap;
    } else {
      rotor_thrust_max = thrust_map(0) * motor_speed_max * motor_speed_max +
                         thrust_map(1) * motor_speed_max + thrust_map(2);
    }
    collective_thrust_max = T(kNumRotors) * rotor_thrust_max / mass;
  }

  template <typename U>
  DynamicsParams<U> Cast() const {
    DynamicsParams<U> out;
    out.mass = U(mass);
    out.inertia = inertia.template cast<U>();
    out.rotor_xy_B = rotor_xy_B.template cast<U>();
    out.yaw_torque_sign = yaw_torque_sign.template cast<U>();
    out.yaw_torque_coefficient = U(yaw_torque_coefficient);
    out.thrust_map = thrust_map.template cast<U>();
    out.motor_speed_min = U(motor_speed_min);
    out.motor_speed_max = U(motor_speed_max);
    out.motor_time_constant = U(motor_time_constant);
    out.rotor_thrust_cap = U(rotor_thrust_cap);
    out.body_rate_limit = body_rate_limit.template cast<U>();
    out.rate_gain = rate_gain.template cast<U>();
    out.drag_linear = drag_linear.template cast<U>();
    out.drag_cubic = drag_cubic.template cast<U>();
    out.gravity = U(gravity);
    out.always_drag = always_drag;
    out.UpdateDerived();
    return out;
  }
};

}  // namespace dodge
