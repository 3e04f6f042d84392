// The file formats of `dodgebench simulate`: an initial state (YAML), a command sequence (CSV)
// and the resulting trajectory (CSV, 17 significant digits). Documented in
// docs/reference/simulate.md.
#pragma once

#include <string>
#include <vector>

#include "dodge/physics/quadrotor.h"
#include "dodge/physics/vehicle.h"

namespace dodge {

// Every key optional: position, orientation_wxyz (normalised; must be within 1e-3 of unit
// length), velocity, body_rates, motor_speeds (4 numbers in rad/s, or the word `hover`).
QuadState<double> ReadInitialState(const std::string& file, const VehicleParams& vehicle);
QuadState<double> ParseInitialState(const std::string& yaml, const std::string& source,
                                    const VehicleParams& vehicle);

// Header `thrust,wx,wy,wz` (collective thrust m/s^2, body rates rad/s) or
// `rotor_thrust_0,rotor_thrust_1,rotor_thrust_2,rotor_thrust_3` (N); one row per control step.
// `lines`, when given, receives each command's line number in the file (1-based).
std::vector<Command<double>> ReadCommands(const std::string& file,
                                          std::vector<int>* lines = nullptr);

const std::vector<std::string>& TrajectoryHeader();

// Row k is states[k] at t = k dt. Written atomically: on failure no file is left behind.
void WriteTrajectory(const std::string& file, const std::vector<QuadState<double>>& states,
                     double dt, const VehicleParams& vehicle);

}  // namespace dodge
