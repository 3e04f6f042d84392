#include "dodge/evaluation/trajectory_files.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dodge/evaluation/csv.h"
#include "dodge/physics/errors.h"
#include "dodge/physics/simulation.h"
#include "test_files.h"

namespace dodge {
namespace {

using ::testing::HasSubstr;

const VehicleParams& Drone() {
  static const VehicleParams v = VehicleParams::Preset("dodgedrone");
  return v;
}

template <typename F>
std::string ErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(InitialState, DefaultsAndAllKeys) {
  const QuadState<double> d = ParseInitialState("", "empty.yaml", Drone());
  EXPECT_EQ(d.p_WB, Eigen::Vector3d::Zero());
  EXPECT_EQ(d.motor_speeds, Eigen::Vector4d::Zero());
  const QuadState<double> s = ParseInitialState(
      "position: [1, 2, 3]\norientation_wxyz: [0.7071068, 0, 0, 0.7071068]\nvelocity: [4, 5, 6]\n"
      "body_rates: [0.1, 0.2, 0.3]\nmotor_speeds: [100, 200, 300, 400]\n",
      "init.yaml", Drone());
  EXPECT_EQ(s.p_WB, Eigen::Vector3d(1, 2, 3));
  EXPECT_NEAR(s.q_WB.norm(), 1.0, 1e-15);
  EXPECT_NEAR((s.q_WB * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-6);
  EXPECT_EQ(s.v_WB, Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(s.w_WB_B, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_EQ(s.motor_speeds, Eigen::Vector4d(100, 200, 300, 400));
  EXPECT_EQ(ParseInitialState("motor_speeds: hover", "h.yaml", Drone()).motor_speeds,
            Drone().HoverMotorSpeeds());
}

TEST(InitialState, ErrorsNameTheField) {
  auto parse = [](const std::string& yaml) {
    return ErrorOf([&] { ParseInitialState(yaml, "init.yaml", Drone()); });
  };
  EXPECT_THAT(parse("position: [1, 2]"),
              HasSubstr("init.yaml:1: field 'position': expected a list of 3 numbers"));
  EXPECT_THAT(parse("velocity: [1, .nan, 2]"),
              HasSubstr("field 'velocity[1]': expected a finite number"));
  EXPECT_THAT(parse("orientation_wxyz: [1, 1, 0, 0]"),
              HasSubstr("field 'orientation_wxyz': expected a unit quaternion"));
  EXPECT_THAT(parse("motor_speeds: fast"),
              HasSubstr("expected 4 speeds in rad/s or the word 'hover'"));
  EXPECT_THAT(parse("motor_speeds: [1, 2, -3, 4]"), HasSubstr("expected non-negative speeds"));
  EXPECT_THAT(parse("\nposition: [0, 0, 1]\nspeed: 3"),
              HasSubstr("init.yaml:3: unknown field 'speed'"));
}

TEST(Commands, ReadsBothForms) {
  testing::TempDir dir;
  const auto ctbr = ReadCommands(dir.Write("c.csv", "thrust,wx,wy,wz\n9.8,0,0,0.5\n10,1,2,3\n"));
  ASSERT_EQ(ctbr.size(), 2u);
  EXPECT_EQ(ctbr[1].kind, Command<double>::Kind::kCollectiveThrustBodyRates);
  EXPECT_EQ(ctbr[1].collective_thrust, 10.0);
  EXPECT_EQ(ctbr[1].w_cmd_B, Eigen::Vector3d(1, 2, 3));
  const auto rotor = ReadCommands(
      dir.Write("r.csv", "rotor_thrust_0,rotor_thrust_1,rotor_thrust_2,rotor_thrust_3\n1,2,3,4\n"));
  ASSERT_EQ(rotor.size(), 1u);
  EXPECT_EQ(rotor[0].kind, Command<double>::Kind::kRotorThrusts);
  EXPECT_EQ(rotor[0].rotor_thrusts, Eigen::Vector4d(1, 2, 3, 4));
  EXPECT_THAT(ErrorOf([&] { ReadCommands(dir.Write("b.csv", "thrust,wx,wy\n1,2,3\n")); }),
              HasSubstr("expected header 'thrust,wx,wy,wz' or"));
}

TEST(Trajectory, RoundTripsAt17Digits) {
  testing::TempDir dir;
  QuadState<double> initial;
  initial.motor_speeds = Drone().HoverMotorSpeeds();
  std::vector<Command<double>> commands(
      30, Command<double>::Ctbr(12.3456789, Eigen::Vector3d(0.3, -0.2, 0.1)));
  const auto states = SimulateOpenLoop(Drone(), initial, commands, SimulationOptions{});
  const std::string file = dir.File("traj.csv");
  WriteTrajectory(file, states, 0.02, Drone());
  const NumericTable t = ReadNumericCsv(file, TrajectoryHeader());
  ASSERT_EQ(t.rows.size(), 31u);
  for (size_t k = 0; k < states.size(); ++k) {
    const auto& r = t.rows[k];
    EXPECT_EQ(r[0], static_cast<double>(k) * 0.02);
    EXPECT_EQ(r[1], states[k].p_WB.x());
    EXPECT_EQ(r[3], states[k].p_WB.z());
    EXPECT_EQ(r[4], states[k].q_WB.w());
    EXPECT_EQ(r[7], states[k].q_WB.z());
    EXPECT_EQ(r[10], states[k].v_WB.z());
    EXPECT_EQ(r[13], states[k].w_WB_B.z());
    EXPECT_EQ(r[17], states[k].motor_speeds(3));
    EXPECT_EQ(r[18], MotorThrusts(Drone().dynamics(), states[k])(0));
  }
}

}  // namespace
}  // namespace dodge
