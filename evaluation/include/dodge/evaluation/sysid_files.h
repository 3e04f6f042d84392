// Input files of system identification: thrust-stand tables (CSV, documented in the README).
#pragma once

#include <string>
#include <vector>

#include "dodge/physics/thrust_stand.h"

namespace dodge {

// Header `speed_rad_s,thrust_n[,torque_nm]`, one row per measurement of one rotor. Throws
// InputError naming the file, line and column on bad values (negative speeds, speeds above
// 20000 rad/s, which are rpm far more often than real). Small negative thrusts are kept: a
// load cell's tare drift gives them near zero speed.
std::vector<ThrustStandSample> ReadThrustStandTable(const std::string& file);

}  // namespace dodge
