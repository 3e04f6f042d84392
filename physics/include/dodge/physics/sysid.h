// System identification from flight logs: fits parameters of the SAME templated model the
// simulator runs (quadrotor.h) by multiple shooting over short windows (each window's start
// state is estimated too, tied to its measurement), with Ceres automatic differentiation through
// the motor lag and the rigid-body integration, parameter bounds, and standard errors from Ceres'
// covariance scaled by the residual variance.
#pragma once

#include <string>
#include <vector>

#include "dodge/physics/quadrotor.h"
#include "dodge/physics/thrust_stand.h"
#include "dodge/physics/vehicle.h"

namespace dodge {

// One log row: the measured state at time t and the command applied from t to the next row.
// Only the signals the log carries (LogSignals) are meaningful; the others are zero.
struct LogSample {
  double t = 0.0;
  QuadState<double> state;
  Eigen::Vector3d accel_B = Eigen::Vector3d::Zero();  // accelerometer: specific force, body axes
  Command<double> command;
};

// Which signals a log carries (the same for every row): position and attitude (motion capture),
// world velocity, body rates (gyroscope), motor speeds, and the accelerometer (specific force
// in body axes, m/s^2; gravity is not felt). What a fit can determine follows from these.
struct LogSignals {
  bool position = true, attitude = true, velocity = true, body_rates = true;
  bool motor_speeds = true, accelerometer = false;
  std::string Describe() const;  // "position, attitude, ..."
  bool operator==(const LogSignals&) const = default;
};

// Parameters a log fit can estimate (mass is always given).
enum class SysIdParameter {
  kC0,
  kMotorTimeConstant,
  kYawTorqueCoefficient,
  kJxx,
  kJyy,
  kJzz,
  kDragX,  // linear body drag per axis, N/(m/s)
  kDragY,
  kDragZ,
  kRateGainX,  // body-rate controller gain per axis, 1/s
  kRateGainY,
  kRateGainZ,
  kC1,  // thrust map T = c0 w^2 + c1 w + c2: the linear and constant terms
  kC2,
  kDragCubicX,  // cubic body drag per axis, N/(m/s)^3
  kDragCubicY,
  kDragCubicZ,
  kMotorSpeedMin,  // rad/s: seen only where the log reaches idle
  kMotorSpeedMax,  // rad/s: seen only where the log saturates
};
const char* ToString(SysIdParameter p);
// The parameters a log fit estimates by default, in a fixed order.
std::vector<SysIdParameter> AllSysIdParameters();
// Those fitted only on request (`fit --also`): on a typical log c1 and c2 trade off against c0,
// and cubic drag against linear drag, within the noise; the motor speed limits show only where
// a log reaches them.
std::vector<SysIdParameter> ExtraSysIdParameters();

// Why logs with these signals and this command kind cannot determine `p` (whatever their
// excitation), or "" when they can in principle; the fit then still checks the numbers.
std::string SignalsCannotDetermine(SysIdParameter p, const LogSignals& signals,
                                   Command<double>::Kind commands);

struct SysIdOptions {
  int window_steps = 25;  // rows per shooting window
  // Measurement noise standard deviations that weight the residuals.
  double position_sigma = 0.005;     // m
  double velocity_sigma = 0.02;      // m/s
  double body_rate_sigma = 0.02;     // rad/s
  double motor_speed_sigma = 5.0;    // rad/s
  double accelerometer_sigma = 0.1;  // m/s^2
  double attitude_sigma = 0.005;     // rad, for the window start states
  // A parameter whose standard error exceeds this share of its value is not determined by
  // the logs: the fit refuses it (InputError) instead of returning it.
  double max_relative_error = 0.1;
  DynamicsOptions dynamics;
  LogSignals signals;  // what the logs carry (every log alike)
};

struct SysIdEstimate {
  SysIdParameter parameter;
  double initial = 0.0;
  FittedValue fitted;
};

struct SysIdResult {
  std::vector<SysIdEstimate> estimates;
  DynamicsParams<double> dynamics;  // the initial vehicle's model with the fitted values
  // Residual RMS per signal (0 for the signals the logs do not carry).
  double rms_position = 0.0, rms_velocity = 0.0, rms_body_rate = 0.0, rms_motor_speed = 0.0;
  double rms_accelerometer = 0.0;
  int iterations = 0;
  size_t windows = 0;
};

// Throws InputError when the log is too short for one window or the fit is singular.
SysIdResult FitFlightLog(const std::vector<LogSample>& log, const VehicleParams& initial,
                         const std::vector<SysIdParameter>& free, const SysIdOptions& options);
// Several logs: windows never cross from one log into the next.
SysIdResult FitFlightLogs(const std::vector<std::vector<LogSample>>& logs,
                          const VehicleParams& initial, const std::vector<SysIdParameter>& free,
                          const SysIdOptions& options);

// Validation: from starts every `spacing` seconds, fly the logged commands open loop with
// `dynamics` for `horizon` seconds and average the position error against the log (m).
// Returns -1 when the log is shorter than the horizon.
double MeanOpenLoopError(const std::vector<LogSample>& log, const DynamicsParams<double>& dynamics,
                         double horizon, double spacing, const DynamicsOptions& options);

}  // namespace dodge
