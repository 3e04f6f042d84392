// Vehicle presets and the validation of vehicle files: every bad input names its field.
#include "dodge/physics/vehicle.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dodge/physics/errors.h"
#include "test_vehicles.h"

namespace dodge {
namespace {

using ::testing::HasSubstr;
using testing::PresetYamlWith;

std::string ErrorOf(const std::string& yaml) {
  try {
    VehicleParams::FromYaml(yaml, "bad.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(VehiclePresets, DodgedroneIsTheThesisTable) {
  const VehicleParams v = VehicleParams::Load("dodgedrone");
  const DynamicsParams<double>& d = v.dynamics();
  EXPECT_EQ(d.mass, 0.752);
  EXPECT_EQ(d.inertia.diagonal(), Eigen::Vector3d(0.0025, 0.0021, 0.0043));
  EXPECT_EQ(d.yaw_torque_coefficient, 0.022);
  EXPECT_EQ(d.motor_time_constant, 0.033);
  EXPECT_EQ(d.thrust_map, Eigen::Vector3d(1.562522e-6, 0, 0));
  EXPECT_EQ(d.gravity, 9.8066);
  EXPECT_EQ(d.body_rate_limit, Eigen::Vector3d(6, 6, 2));
  // Derived figures of the reference model.
  EXPECT_NEAR(d.rotor_thrust_max, 12.2502, 5e-5);
  EXPECT_NEAR(d.collective_thrust_max, 65.1605, 5e-5);
  EXPECT_FALSE(v.rotor_thrust_capped());
  // Allocation rows: ones; rotor y; minus rotor x; kappa * (-1, -1, 1, 1).
  Eigen::Matrix4d B;
  B << 1, 1, 1, 1, -0.10, 0.10, -0.10, 0.10, -0.075, 0.075, 0.075, -0.075, -0.022, -0.022, 0.022,
      0.022;
  EXPECT_EQ(d.allocation, B);
  EXPECT_LT((d.allocation * d.allocation_inv - Eigen::Matrix4d::Identity()).norm(), 1e-14);
  EXPECT_EQ(v.rotor_name(0), "front_right");
  EXPECT_EQ(v.collision_body().propeller_radius, 0.0648);
}

TEST(VehiclePresets, KingfisherIsTheEvaluationVehicle) {
  const VehicleParams v = VehicleParams::Load("kingfisher");
  const DynamicsParams<double>& d = v.dynamics();
  EXPECT_EQ(d.mass, 0.75);
  EXPECT_EQ(d.rotor_thrust_max, 8.5);
  EXPECT_TRUE(v.rotor_thrust_capped());
  EXPECT_NEAR(d.collective_thrust_max, 4 * 8.5 / 0.75, 1e-12);
  EXPECT_EQ(d.body_rate_limit, Eigen::Vector3d(10, 10, 4));
}

TEST(VehiclePresets, ListsPresetsAndRejectsUnknownNames) {
  EXPECT_THAT(VehicleParams::PresetNames(), ::testing::ElementsAre("dodgedrone", "kingfisher"));
  try {
    VehicleParams::Load("crazyflie");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("neither a preset (dodgedrone, kingfisher) nor an existing file"));
  }
}

TEST(VehicleFile, RoundTripsThroughYaml) {
  for (const auto& name : VehicleParams::PresetNames()) {
    const VehicleParams a = VehicleParams::Preset(name);
    const VehicleParams b = VehicleParams::FromYaml(a.ToYaml(), "round trip");
    EXPECT_EQ(a.ToYaml(), b.ToYaml());
    EXPECT_EQ(a.dynamics().allocation, b.dynamics().allocation);
    EXPECT_EQ(a.dynamics().rotor_thrust_max, b.dynamics().rotor_thrust_max);
  }
}

TEST(VehicleFile, FullInertiaMatrixIsAccepted) {
  const VehicleParams v = testing::PresetWith(
      "dodgedrone", "inertia", "[0.0025, 0.0001, 0, 0.0001, 0.0021, 0, 0, 0, 0.0043]");
  EXPECT_EQ(v.dynamics().inertia(0, 1), 0.0001);
  EXPECT_LT((v.dynamics().inertia * v.dynamics().inertia_inv - Eigen::Matrix3d::Identity()).norm(),
            1e-12);
}

TEST(VehicleFile, ErrorsNameTheFieldAndWhatWasFound) {
  EXPECT_THAT(ErrorOf(PresetYamlWith("dodgedrone", "mass", "-1")),
              HasSubstr("field 'mass': expected a positive number (kg), found -1"));
  EXPECT_THAT(ErrorOf(PresetYamlWith("dodgedrone", "mass", ".nan")),
              HasSubstr("field 'mass': expected a finite number, found '.nan'"));
  EXPECT_THAT(ErrorOf(PresetYamlWith("dodgedrone", "mass", "heavy")),
              HasSubstr("field 'mass': expected a number, found 'heavy'"));
  EXPECT_THAT(ErrorOf(PresetYamlWith("dodgedrone", "mass", "")),
              HasSubstr("field 'mass': required field is missing"));
  EXPECT_THAT(ErrorOf(PresetYamlWith("dodgedrone", "inertia", "[0.0025, 0, 0.0043]")),
              HasSubstr("field 'inertia': expected a symmetric positive-definite inertia"));
  EXPECT_THAT(ErrorOf(PresetYamlWith("dodgedrone", "inertia", "[1, 2]")),
              HasSubstr("field 'inertia': expected 3 numbers"));
  EXPECT_THAT(ErrorOf(PresetYamlWith("dodgedrone", "motor_time_constant", "0")),
              HasSubstr("field 'motor_time_constant': expected a positive number (s), found 0"));
  EXPECT_THAT(ErrorOf(PresetYamlWith("dodgedrone", "motor_speed_range", "[2800, 150]")),
              HasSubstr("field 'motor_speed_range': expected [min, max] rad/s"));
  EXPECT_THAT(ErrorOf(PresetYamlWith("dodgedrone", "thrust_map", "[1e-6, 0]")),
              HasSubstr("field 'thrust_map': expected a list of 3 numbers, found a list of 2"));
  EXPECT_THAT(ErrorOf(PresetYamlWith("dodgedrone", "thrust_map", "[-1e-6, 0, 0]")),
              HasSubstr("field 'thrust_map': expected c0 >= 0"));
  EXPECT_THAT(ErrorOf(PresetYamlWith("dodgedrone", "rotor_thrust_max", "20")),
              HasSubstr("field 'rotor_thrust_max': expected a positive thrust (N) no larger"));
  EXPECT_THAT(ErrorOf(PresetYamlWith("dodgedrone", "format", "dodgebench-vehicle/2")),
              HasSubstr("field 'format': expected 'dodgebench-vehicle/1', found "
                        "'dodgebench-vehicle/2'"));
  EXPECT_THAT(ErrorOf(PresetYamlWith("dodgedrone", "colour", "red")),
              HasSubstr("unknown field 'colour'"));
  EXPECT_THAT(ErrorOf("mass: [1"), HasSubstr("bad.yaml:1: not valid YAML"));
  EXPECT_THAT(ErrorOf(PresetYamlWith("dodgedrone", "collision_body",
                                     "{body_size: [0.1, 0.1, 0], propeller_radius: 0.06, "
                                     "propeller_thickness: 0.01}")),
              HasSubstr("field 'collision_body.body_size': expected three extents in (0, 10] "
                        "(m), found 0"));
  EXPECT_THAT(ErrorOf(PresetYamlWith("dodgedrone", "collision_body",
                                     "{body_size: [0.1, 0.1, 0.1], propeller_radius: -1, "
                                     "propeller_thickness: 0.01}")),
              HasSubstr("field 'collision_body.propeller_radius': expected a radius in (0, 10]"));
  // Physical ranges.
  EXPECT_THAT(ErrorOf(PresetYamlWith("dodgedrone", "mass", "1e9")),
              HasSubstr("field 'mass': expected a number in (0, 1000] (kg), found 1000000000"));
  EXPECT_THAT(ErrorOf(PresetYamlWith("dodgedrone", "motor_speed_range", "[150, 1e9]")),
              HasSubstr("field 'motor_speed_range': expected [min, max] rad/s with 0 <= min < "
                        "max <= 100000"));
  EXPECT_THAT(ErrorOf(PresetYamlWith("dodgedrone", "body_rate_limit", "[1e6, 1, 1]")),
              HasSubstr("field 'body_rate_limit': expected a number in (0, 1000]"));
  EXPECT_THAT(ErrorOf(PresetYamlWith("dodgedrone", "collision_body", "")),
              HasSubstr("field 'collision_body': required field is missing"));
}

TEST(VehicleFile, ErrorsCarryTheLineNumber) {
  const std::string yaml = VehicleParams::Preset("dodgedrone").ToYaml();
  const size_t at = yaml.find("mass: ");
  std::string bad = yaml;
  bad.replace(at, yaml.find('\n', at) - at, "mass: 0");
  const int line =
      1 + static_cast<int>(std::count(yaml.begin(), yaml.begin() + static_cast<long>(at), '\n'));
  EXPECT_THAT(ErrorOf(bad), HasSubstr("bad.yaml:" + std::to_string(line) + ": field 'mass'"));
}

TEST(VehicleFile, RotorErrorsNameTheRotor) {
  const std::string bad_sign = PresetYamlWith(
      "dodgedrone", "rotors",
      "[{position: [0.075, -0.1], yaw_torque_sign: -1}, {position: [-0.075, 0.1], yaw_torque_sign: "
      "-1}, {position: [-0.075, -0.1], yaw_torque_sign: 2}, {position: [0.075, 0.1], "
      "yaw_torque_sign: 1}]");
  EXPECT_THAT(ErrorOf(bad_sign), HasSubstr("field 'rotors[2].yaw_torque_sign': expected +1 or -1"));
  EXPECT_THAT(
      ErrorOf(PresetYamlWith("dodgedrone", "rotors", "[{position: [1, 1], yaw_torque_sign: 1}]")),
      HasSubstr("field 'rotors': expected a list of 4 rotors, found a list of 1"));
}

TEST(VehicleFile, SingularAllocationIsRejected) {
  // All rotors turning the same way: no yaw authority.
  const std::string yaml = PresetYamlWith(
      "dodgedrone", "rotors",
      "[{position: [0.075, -0.1], yaw_torque_sign: 1}, {position: [-0.075, 0.1], yaw_torque_sign: "
      "1}, {position: [-0.075, -0.1], yaw_torque_sign: 1}, {position: [0.075, 0.1], "
      "yaw_torque_sign: 1}]");
  EXPECT_THAT(ErrorOf(yaml), HasSubstr("allocation matrix"));
  EXPECT_THAT(ErrorOf(yaml), HasSubstr("is singular"));
}

TEST(VehicleFile, AVehicleThatCannotHoverIsRejected) {
  EXPECT_THAT(ErrorOf(PresetYamlWith("dodgedrone", "mass", "6")),
              HasSubstr("the vehicle cannot hover: rotor 0 needs"));
  EXPECT_THAT(ErrorOf(PresetYamlWith("dodgedrone", "motor_speed_range", "[1500, 2800]")),
              HasSubstr("the vehicle cannot hover"));
}

}  // namespace
}  // namespace dodge
