// An acceleration tracker on top of the vehicle's rate controller: the collective thrust and
// body rates (CTBR) that turn the drone toward a wanted world acceleration. The built-in
// planners fly with it, and trained policies with a velocity action (training's ActionMap) run
// it inside their exported module (training/src/nets.h writes the same steps in TorchScript).
#pragma once

#include <Eigen/Core>

#include "dodge/physics/dynamics_params.h"
#include "dodge/physics/quadrotor.h"

namespace dodge {

// The tracker's constants (one definition: the C++ and TorchScript versions read them here).
struct TrackingGains {
  static constexpr double kThrustFraction = 0.8;  // of the collective thrust limit, at most
  static constexpr double kMinUpward = 0.3;       // x gravity: the least upward acceleration
  static constexpr double kAttitude = 9.0;        // 1/s, tilt error to roll/pitch rate
  static constexpr double kYaw = 2.0;             // 1/s, heading error to yaw rate
};

// CTBR for the world acceleration `a_cmd_W` (gravity is compensated here) with heading
// `yaw_des`: the wanted thrust direction is a_cmd_W + g z_W, its upward part at least
// kMinUpward g and its length at most kThrustFraction T_max; the thrust is its projection on the
// current body z; the roll and pitch rates turn body z toward it (gain kAttitude, body axes);
// the yaw rate is kYaw times the heading error. Rates are clamped to the vehicle's limits.
Command<double> TrackAcceleration(const DynamicsParams<double>& d, const Eigen::Matrix3d& R_WB,
                                  const Eigen::Vector3d& a_cmd_W, double yaw_des);

}  // namespace dodge
