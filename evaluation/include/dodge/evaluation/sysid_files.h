// Input files of system identification: thrust-stand tables (CSV, documented in
// docs/reference/fit.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dodge/physics/sysid.h"
#include "dodge/physics/thrust_stand.h"
#include "dodge/physics/vehicle.h"

namespace dodge {

// Header `speed_rad_s,thrust_n[,torque_nm]`, one row per measurement of one rotor. Throws
// InputError naming the file when it has no rows, and the file, line and column on bad values
// (negative speeds, speeds above 20000 rad/s, which are rpm far more often than real). Small
// negative thrusts are kept: a load cell's tare drift gives them near zero speed.
std::vector<ThrustStandSample> ReadThrustStandTable(const std::string& file);

// Flight logs: CSV with `t` (s, strictly increasing, no gaps over 5x the median step), any of
// the signal groups position `px,py,pz`, attitude `qw,qx,qy,qz`, velocity `vx,vy,vz` (world),
// body rates `wx,wy,wz` (gyroscope), motor speeds `motor_speed_0..3` (rad/s) and accelerometer
// `ax,ay,az` (specific force, body axes, m/s^2), each whole or absent, and the command applied
// from each row to the next, either `cmd_thrust,cmd_wx,cmd_wy,cmd_wz` or `cmd_rotor_thrust_0..3`.
// Extra columns are ignored. `signals` receives which groups the log has. Throws InputError
// naming the file, row and column (no rows, an incomplete group, position or velocity without
// attitude, rpm for rad/s, an accelerometer in g). Motor speeds above 20000 rad/s are refused as
// rpm; with the `vehicle` that flew, so are those above 1.5x its motor_speed_max.
std::vector<LogSample> ReadFlightLog(const std::string& file, LogSignals* signals = nullptr,
                                     const VehicleParams* vehicle = nullptr);

// Writes a log of a simulated flight (states[k] with commands[k] applied after it; the last
// state has no command and repeats the previous one), with Gaussian sensor noise of the given
// standard deviations drawn from `seed`, and the signal groups `signals` (the accelerometer
// needs the model that flew: `dynamics`).
struct LogNoise {
  double position = 0.0, velocity = 0.0, body_rate = 0.0, motor_speed = 0.0;
  double accelerometer = 0.0;
};
void WriteFlightLog(const std::string& file, const std::vector<QuadState<double>>& states,
                    const std::vector<Command<double>>& commands, double dt, const LogNoise& noise,
                    uint64_t seed, const LogSignals& signals = {},
                    const DynamicsParams<double>* dynamics = nullptr);

}  // namespace dodge
