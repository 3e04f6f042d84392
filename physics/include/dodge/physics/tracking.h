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

// A reduced model of flying TrackAcceleration toward a wanted velocity c, the way the built-in
// planners and the velocity actions fly it: every control step of `dt` the command for
// a = gain (c - v) (heading 0), held over the step and applied one step late (the evaluator's
// default action delay). The rate controller and the motors are taken as linear: per body axis
// w' = u, u' = (K (w_cmd - w) - u) / tau, and the collective thrust T' = (T_cmd - T) / tau (K the
// rate gain, tau the motor time constant); both are integrated exactly over each step, the
// attitude by the rotation vector of the step's body rates and the thrust direction at its
// middle. Left out: drag, the rotors' limits and the motors' nonlinearity (the rate controller's
// gyroscopic feed-forward cancels the gyroscopic term).
class TrackingPredictor {
 public:
  struct State {
    Eigen::Vector3d p, v;                             // m, m/s, world frame
    Eigen::Matrix3d R;                                // R_WB
    Eigen::Vector3d w;                                // rad/s, body rates
    Eigen::Vector3d w_dot = Eigen::Vector3d::Zero();  // rad/s^2
    double thrust = 0.0;                              // m/s^2, the collective thrust now
    Command<double> pending;                          // applied over the next step
  };

  TrackingPredictor(const DynamicsParams<double>& d, double gain, double dt);
  double dt() const { return dt_; }
  // From the drone's state x (its motor speeds give the thrust and the body rates' rate) and the
  // command applied over the next step; without one, the command that holds the velocity.
  State Start(const QuadState<double>& x, const Command<double>* pending) const;
  // One control step toward the wanted velocity c.
  void Step(State& s, const Eigen::Vector3d& c) const;

 private:
  DynamicsParams<double> d_;
  double gain_, dt_;
  // Per axis, the step's exact transition of (w - w_cmd, u) and the row giving its integral.
  struct Axis {
    double phi[2][2];
    double integral[2];
  };
  Axis axis_[3];
  double thrust_decay_, thrust_integral_, thrust_double_integral_;
};

}  // namespace dodge
