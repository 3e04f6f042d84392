// Fitting the rotor thrust map (c0, c1, c2) and the yaw torque coefficient to a static
// thrust-stand table with Ceres, with standard errors from Ceres' covariance scaled by the
// residual variance. Part of system identification; the dynamic fit to flight logs is separate.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace dodge {

struct ThrustStandSample {
  double speed = 0.0;            // rad/s
  double thrust = 0.0;           // N, one rotor
  std::optional<double> torque;  // N m, one rotor (reaction torque about its axis)
  int line = 0;                  // where it came from, for messages
};

enum class ThrustTerms { kQuadratic, kFull };  // c0 w^2 only, or c0 w^2 + c1 w + c2

struct FittedValue {
  double value = 0.0;
  double standard_error = 0.0;
};

struct ThrustStandFit {
  FittedValue c0, c1, c2;                             // c1 = c2 = 0 (error 0) for kQuadratic
  std::optional<FittedValue> yaw_torque_coefficient;  // when torques were measured
  double thrust_rms = 0.0;                            // N, residual RMS
  std::optional<double> torque_rms;                   // N m
  size_t samples = 0;
};

ThrustStandFit FitThrustStand(const std::vector<ThrustStandSample>& samples, ThrustTerms terms);

}  // namespace dodge
