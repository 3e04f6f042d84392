// The log fit recovers the dodgedrone's dynamics table from a noisy simulated log, starting
// 10-20 % off, with standard errors consistent with the actual errors.
#include "dodge/physics/sysid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include "dodge/physics/errors.h"
#include "dodge/physics/simulation.h"
#include "test_vehicles.h"

namespace dodge {
namespace {

std::vector<LogSample> NoisyLog(const VehicleParams& truth, double seconds, uint64_t seed) {
  std::mt19937_64 rng(seed), accel_rng(seed + 1000);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> n(0.0, 1.0);
  const double dt = 0.02;
  QuadState<double> s;
  s.p_WB = Eigen::Vector3d(0, 0, 20);
  s.motor_speeds = truth.HoverMotorSpeeds();
  std::vector<LogSample> log;
  Eigen::Vector3d rates = Eigen::Vector3d::Zero();
  const int steps = static_cast<int>(seconds / dt);
  for (int k = 0; k <= steps; ++k) {
    const double t = k * dt;
    if (k % 10 == 0) rates = Eigen::Vector3d(3 * u(rng), 3 * u(rng), 1.5 * u(rng));  // 5 Hz steps
    // Stay roughly upright: rates also pull the attitude back.
    const Eigen::Vector3d tilt = s.q_WB.conjugate() * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d command = rates + 4.0 * Eigen::Vector3d(tilt.y(), -tilt.x(), 0);
    const double thrust = truth.dynamics().gravity * (1.0 + 0.3 * std::sin(2.3 * t)) + 2 * u(rng);
    LogSample row;
    row.t = t;
    row.state = s;
    row.state.p_WB += 0.002 * Eigen::Vector3d(n(rng), n(rng), n(rng));
    row.state.v_WB += 0.01 * Eigen::Vector3d(n(rng), n(rng), n(rng));
    row.state.w_WB_B += 0.01 * Eigen::Vector3d(n(rng), n(rng), n(rng));
    row.state.motor_speeds += 2.0 * Eigen::Vector4d(n(rng), n(rng), n(rng), n(rng));
    // The accelerometer, with its own noise stream (the other signals stay as they were).
    row.accel_B = SpecificForce_B(truth.dynamics(), s) +
                  0.05 * Eigen::Vector3d(n(accel_rng), n(accel_rng), n(accel_rng));
    row.command = Command<double>::Ctbr(thrust, command);
    log.push_back(row);
    Step(truth.dynamics(), row.command, dt, DynamicsOptions{}, &s);
  }
  return log;
}

// A vehicle from an edited preset document.
VehicleParams FromDoc(const YAML::Node& doc, const std::string& name) {
  std::ostringstream text;
  text << doc;
  return VehicleParams::FromYaml(text.str(), name);
}

// The table's vehicle with the six table parameters 10-20 % off.
VehicleParams TableGuess() {
  YAML::Node doc = YAML::Load(VehicleParams::Preset("dodgedrone").ToYaml());
  doc["thrust_map"] = YAML::Load("[1.72e-6, 0, 0]");
  doc["inertia"] = YAML::Load("[0.0022, 0.0024, 0.0049]");
  doc["motor_time_constant"] = 0.028;
  doc["yaw_torque_coefficient"] = 0.026;
  return FromDoc(doc, "initial");
}

// Residual weights equal to the noise NoisyLog adds.
SysIdOptions MatchingNoise() {
  SysIdOptions options;
  options.position_sigma = 0.002;
  options.velocity_sigma = 0.01;
  options.body_rate_sigma = 0.01;
  options.motor_speed_sigma = 2.0;
  return options;
}

// Prints each estimate and checks it against the truth: within `tolerance` (relative) and
// within 4 of its reported standard errors.
void ExpectRecovered(const SysIdResult& r, const std::vector<double>& truths,
                     const std::vector<double>& tolerance) {
  ASSERT_EQ(r.estimates.size(), truths.size());
  for (size_t i = 0; i < truths.size(); ++i) {
    const SysIdEstimate& e = r.estimates[i];
    const double error = e.fitted.value - truths[i];
    std::printf("%-24s true %.6g fitted %.6g (error %+.3g %%, %.2f standard errors)\n",
                ToString(e.parameter), truths[i], e.fitted.value, 100 * error / truths[i],
                error / e.fitted.standard_error);
    EXPECT_LT(std::abs(error) / truths[i], tolerance[i]) << ToString(e.parameter);
    EXPECT_LT(std::abs(error), 4.0 * e.fitted.standard_error) << ToString(e.parameter);
  }
}

TEST(SysId, RecoversTheDynamicsTableFromANoisyLog) {
  const VehicleParams truth = VehicleParams::Preset("dodgedrone");
  const VehicleParams initial = TableGuess();  // 10-20 % off on every fitted parameter
  const auto log = NoisyLog(truth, 12.0, 5);
  const SysIdOptions options = MatchingNoise();
  const std::vector<SysIdParameter> free = {SysIdParameter::kC0,
                                            SysIdParameter::kMotorTimeConstant,
                                            SysIdParameter::kYawTorqueCoefficient,
                                            SysIdParameter::kJxx,
                                            SysIdParameter::kJyy,
                                            SysIdParameter::kJzz};
  const SysIdResult r = FitFlightLog(log, initial, free, options);
  ExpectRecovered(r, {1.562522e-6, 0.033, 0.022, 0.0025, 0.0021, 0.0043},
                  std::vector<double>(6, 0.01));
  for (const SysIdEstimate& e : r.estimates) {
    EXPECT_LT(e.fitted.standard_error / e.fitted.value, 0.03)
        << ToString(e.parameter);  // informative
  }
  EXPECT_NEAR(r.rms_velocity, 0.01 * std::sqrt(2.0), 0.01);  // measured noise at both ends
}

TEST(SysId, RecoversDragAndRateGainsStartingFromNone) {
  // A vehicle with body drag; the guess has no drag at all and rate gains 10-15 % off.
  YAML::Node doc = YAML::Load(VehicleParams::Preset("dodgedrone").ToYaml());
  doc["drag_linear"] = YAML::Load("[0.05, 0.08, 0.12]");
  const VehicleParams truth = FromDoc(doc, "truth");
  doc["drag_linear"] = YAML::Load("[0, 0, 0]");
  doc["rate_controller_gain"] = YAML::Load("[17, 23, 35]");
  const VehicleParams guess = FromDoc(doc, "guess");
  const auto log = NoisyLog(truth, 12.0, 7);
  const SysIdOptions options = MatchingNoise();
  const SysIdResult r = FitFlightLog(log, guess, AllSysIdParameters(), options);
  // Drag to 5 %, everything else to 1 %.
  ExpectRecovered(r,
                  {1.562522e-6, 0.033, 0.022, 0.0025, 0.0021, 0.0043, 0.05, 0.08, 0.12, 20, 20, 40},
                  {0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.05, 0.05, 0.05, 0.01, 0.01, 0.01});
}

TEST(SysId, AnImuLogWithMotorSpeedsRecoversTheTable) {
  // No motion capture: gyroscope, accelerometer and motor speeds only (mass given).
  const VehicleParams truth = VehicleParams::Preset("dodgedrone");
  const auto log = NoisyLog(truth, 12.0, 5);
  SysIdOptions options = MatchingNoise();
  options.accelerometer_sigma = 0.05;
  options.signals = LogSignals{false, false, false, true, true, true};
  const std::vector<SysIdParameter> free = {SysIdParameter::kC0,
                                            SysIdParameter::kMotorTimeConstant,
                                            SysIdParameter::kYawTorqueCoefficient,
                                            SysIdParameter::kJxx,
                                            SysIdParameter::kJyy,
                                            SysIdParameter::kJzz};
  const SysIdResult r = FitFlightLog(log, TableGuess(), free, options);
  ExpectRecovered(r, {1.562522e-6, 0.033, 0.022, 0.0025, 0.0021, 0.0043},
                  std::vector<double>(6, 0.01));
  EXPECT_NEAR(r.rms_accelerometer, 0.05 * std::sqrt(2.0), 0.03);
  EXPECT_EQ(r.rms_position, 0.0);  // not logged
  // Drag needs the velocity through the air, which an IMU does not give.
  try {
    FitFlightLog(log, TableGuess(), {SysIdParameter::kDragX}, options);
    ADD_FAILURE() << "drag fitted from an IMU log";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("logs with body rates, motor speeds, accelerometer "
                                         "cannot determine drag_linear_x needs the velocity"),
              std::string::npos)
        << e.what();
  }
}

TEST(SysId, WithoutMotorSpeedsTheThrustMapIsRefusedAndTheLagAndGainsAreFound) {
  YAML::Node doc = YAML::Load(VehicleParams::Preset("dodgedrone").ToYaml());
  doc["motor_time_constant"] = 0.028;
  doc["rate_controller_gain"] = YAML::Load("[17, 23, 35]");
  const VehicleParams guess = FromDoc(doc, "guess");
  const auto log = NoisyLog(VehicleParams::Preset("dodgedrone"), 12.0, 7);
  SysIdOptions options = MatchingNoise();
  options.signals = LogSignals{true, true, true, true, false, false};
  for (const SysIdParameter p : {SysIdParameter::kC0, SysIdParameter::kJxx}) {
    EXPECT_NE(SignalsCannotDetermine(p, options.signals,
                                     Command<double>::Kind::kCollectiveThrustBodyRates),
              "");
    EXPECT_THROW(FitFlightLog(log, guess, {p}, options), InputError) << ToString(p);
  }
  // With per-rotor thrust commands the inertia is seen again.
  EXPECT_EQ(SignalsCannotDetermine(SysIdParameter::kJxx, options.signals,
                                   Command<double>::Kind::kRotorThrusts),
            "");
  const SysIdResult r =
      FitFlightLog(log, guess,
                   {SysIdParameter::kMotorTimeConstant, SysIdParameter::kRateGainX,
                    SysIdParameter::kRateGainY, SysIdParameter::kRateGainZ},
                   options);
  ExpectRecovered(r, {0.033, 20, 20, 40}, {0.03, 0.01, 0.01, 0.01});
  EXPECT_EQ(r.rms_motor_speed, 0.0);
}

TEST(SysId, CubicDragAndTheWholeThrustMapOnRequest) {
  // A vehicle with cubic drag and linear and constant thrust terms; the guess has none.
  YAML::Node doc = YAML::Load(VehicleParams::Preset("dodgedrone").ToYaml());
  doc["drag_cubic"] = YAML::Load("[0.004, 0.006, 0.01]");
  doc["thrust_map"] = YAML::Load("[1.4e-6, 1.5e-4, -0.02]");
  const VehicleParams truth = FromDoc(doc, "truth");
  doc["drag_cubic"] = YAML::Load("[0, 0, 0]");
  doc["thrust_map"] = YAML::Load("[1.5e-6, 0, 0]");
  const VehicleParams guess = FromDoc(doc, "guess");
  const std::vector<SysIdParameter> free = {
      SysIdParameter::kC0,         SysIdParameter::kC1,         SysIdParameter::kC2,
      SysIdParameter::kDragCubicX, SysIdParameter::kDragCubicY, SysIdParameter::kDragCubicZ};
  const SysIdResult r = FitFlightLog(NoisyLog(truth, 8.0, 11), guess, free, MatchingNoise());
  ExpectRecovered(r, {1.4e-6, 1.5e-4, -0.02, 0.004, 0.006, 0.01},
                  {0.01, 0.1, 0.2, 0.1, 0.05, 0.01});
  // A truth beyond the search range (cubic drag 0.2 against a range up to 0.075 from zero) is
  // reported as such, not returned as the range's end.
  doc["drag_cubic"] = YAML::Load("[0, 0, 0.2]");
  doc["thrust_map"] = YAML::Load("[1.4e-6, 1.5e-4, -0.02]");
  try {
    FitFlightLog(NoisyLog(FromDoc(doc, "far"), 8.0, 11), guess, {SysIdParameter::kDragCubicZ},
                 MatchingNoise());
    ADD_FAILURE() << "a fit stopped at its range's end was returned";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("drag_cubic_z (0.075"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("reached the upper end"), std::string::npos);
  }
}

TEST(SysId, MotorSpeedLimitsOnlyWhereTheLogReachesThem) {
  // A vehicle whose motors top out at 1250 rad/s (hover: 1085): the log's thrust peaks saturate.
  YAML::Node doc = YAML::Load(VehicleParams::Preset("dodgedrone").ToYaml());
  doc["motor_speed_range"] = YAML::Load("[0, 1250]");
  const auto log = NoisyLog(FromDoc(doc, "truth"), 8.0, 5);
  doc["motor_speed_range"] = YAML::Load("[0, 1500]");
  const VehicleParams guess = FromDoc(doc, "guess");
  const SysIdResult r = FitFlightLog(
      log, guess, {SysIdParameter::kC0, SysIdParameter::kMotorSpeedMax}, MatchingNoise());
  ExpectRecovered(r, {1.562522e-6, 1250}, {0.01, 0.001});
  // The preset's motors (2800 rad/s) never saturate in this flight: nothing to fit.
  try {
    FitFlightLog(NoisyLog(VehicleParams::Preset("dodgedrone"), 8.0, 5),
                 VehicleParams::Preset("dodgedrone"), {SysIdParameter::kMotorSpeedMax},
                 MatchingNoise());
    ADD_FAILURE() << "a limit the log never reaches was fitted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("do not determine motor_speed_max (no effect"),
              std::string::npos)
        << e.what();
  }
}

TEST(SysId, NothingAssumesTheDodgedronesSize) {
  // A Crazyflie-sized vehicle (27 g, 46 mm arms, ~2000 rad/s motors), 10-20 % off.
  const VehicleParams truth = VehicleParams::FromFile(std::string(DODGE_SOURCE_DIR) +
                                                      "/assets/examples/crazyflie21_initial.yaml");
  YAML::Node doc = YAML::Load(truth.ToYaml());
  doc["thrust_map"] = YAML::Load("[2.3e-8, 0, 0]");
  doc["inertia"] = YAML::Load("[14e-6, 19e-6, 34e-6]");
  doc["motor_time_constant"] = 0.025;
  doc["yaw_torque_coefficient"] = 0.007;
  const auto log = NoisyLog(truth, 12.0, 9);
  const SysIdResult r = FitFlightLog(log, FromDoc(doc, "guess"),
                                     {SysIdParameter::kC0, SysIdParameter::kMotorTimeConstant,
                                      SysIdParameter::kYawTorqueCoefficient, SysIdParameter::kJxx,
                                      SysIdParameter::kJyy, SysIdParameter::kJzz},
                                     MatchingNoise());
  ExpectRecovered(r, {2.0e-8, 0.03, 0.006, 16.57e-6, 16.66e-6, 29.26e-6},
                  std::vector<double>(6, 0.02));
}

TEST(SysId, RefusesWhatTheLogDoesNotDetermine) {
  // Hover with no yaw excitation at all: the yaw torque coefficient and Jzz are not observable.
  const VehicleParams v = VehicleParams::Preset("dodgedrone");
  std::vector<LogSample> log;
  QuadState<double> s;
  s.motor_speeds = v.HoverMotorSpeeds();
  for (int k = 0; k <= 300; ++k) {
    const double t = 0.02 * k;
    LogSample row;
    row.t = t;
    row.state = s;
    row.command = Command<double>::Ctbr(9.8066 * (1 + 0.2 * std::sin(3 * t)),
                                        Eigen::Vector3d(1.5 * std::sin(5 * t), 0, 0));
    log.push_back(row);
    Step(v.dynamics(), row.command, 0.02, DynamicsOptions{}, &s);
  }
  try {
    FitFlightLog(log, v,
                 {SysIdParameter::kC0, SysIdParameter::kYawTorqueCoefficient, SysIdParameter::kJzz},
                 SysIdOptions{});
    FAIL() << "fitted an unobservable parameter";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("do not determine"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("Jzz"), std::string::npos) << e.what();
  }
  // The same log determines c0.
  EXPECT_NO_THROW(FitFlightLog(log, v, {SysIdParameter::kC0}, SysIdOptions{}));
}

TEST(SysId, ATooShortLogIsAnInputError) {
  const VehicleParams v = VehicleParams::Preset("dodgedrone");
  const auto log = NoisyLog(v, 0.2, 1);
  EXPECT_THROW(FitFlightLog(log, v, {SysIdParameter::kC0}, SysIdOptions{}), InputError);
}

}  // namespace
}  // namespace dodge
