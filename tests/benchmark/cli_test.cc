// Smoke tests of the `dodgebench` executable as a user runs it: exit codes, messages, files.
#include "cli.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../evaluation/test_files.h"
#include "dodge/evaluation/csv.h"
#include "dodge/evaluation/scenario.h"
#include "dodge/evaluation/trajectory_files.h"
#include "dodge/physics/vehicle.h"

namespace dodge {
namespace {

using ::testing::HasSubstr;

using cli_test::Dodgebench;
using cli_test::Result;

const std::string kExamples = std::string(DODGE_SOURCE_DIR) + "/assets/examples";

TEST(Cli, SimulateExampleWritesTheTrajectoryAndASummary) {
  testing::TempDir dir;
  const std::string out = dir.File("traj.csv");
  const Result r =
      Dodgebench("simulate --vehicle dodgedrone --initial " + kExamples +
                 "/hover_start.yaml --commands " + kExamples + "/pitch_forward.csv --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("simulated 150 steps"));
  EXPECT_THAT(r.output, HasSubstr("wrote     " + out + " (151 rows)"));
  const NumericTable t = ReadNumericCsv(out, TrajectoryHeader());
  EXPECT_EQ(t.rows.size(), 151u);
  EXPECT_EQ(t.rows.back()[0], 3.0);
  EXPECT_GT(t.rows.back()[1], 2.0);  // it flew forward
}

TEST(Cli, SimulateBadInputNamesFileAndLineAndWritesNothing) {
  testing::TempDir dir;
  const std::string out = dir.File("traj.csv");
  std::ofstream(out) << "previous result\n";
  const std::string nan = dir.Write("nan.csv", "thrust,wx,wy,wz\n9.8,0,0,0\n9.8,nan,0,0\n");
  const std::string cols = dir.Write("cols.csv", "thrust,wx,wy,wz\n9.8,0,0\n");
  const std::string header = dir.Write("header.csv", "thrust,roll,pitch,yaw\n9.8,0,0,0\n");
  const std::string text = dir.Write("text.csv", "thrust,wx,wy,wz\n9.8,0,zero,0\n");
  const std::string bad_init = dir.Write("init.yaml", "position: [0, 0]\n");
  const std::string ok_cmds = dir.Write("ok.csv", "thrust,wx,wy,wz\n9.8,0,0,0\n");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--commands " + nan, nan + ":3: column 'wx' (2): expected a finite number, found 'nan'"},
      {"--commands " + cols, cols + ":2: expected 4 columns, found 3"},
      {"--commands " + header, header + ": expected header 'thrust,wx,wy,wz' or"},
      {"--commands " + text, text + ":2: column 'wy' (3): expected a number, found 'zero'"},
      {"--commands " + dir.File("missing.csv"), "missing.csv: cannot open file"},
      {"--commands " + ok_cmds + " --initial " + bad_init,
       bad_init + ":1: field 'position': expected a list of 3 numbers"},
      {"--commands " + ok_cmds + " --vehicle nosuch", "vehicle 'nosuch': neither a preset"},
      {"--commands " + ok_cmds + " --dt 0", "--dt: expected a positive step"},
      {"--commands " + ok_cmds + " --delay-steps -1", "--delay-steps: expected 0 or more"},
  };
  for (const auto& [args, message] : cases) {
    const Result r = Dodgebench("simulate " + args + " --out " + out);
    EXPECT_NE(r.exit_code, 0) << args;
    EXPECT_THAT(r.output, HasSubstr(message)) << args;
    std::ifstream in(out);
    std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(content, "previous result\n") << args;
    EXPECT_FALSE(std::filesystem::exists(out + ".partial"));
  }
  const Result no_out_dir =
      Dodgebench("simulate --commands " + ok_cmds + " --out " + dir.File("no/such/dir.csv"));
  EXPECT_NE(no_out_dir.exit_code, 0);
  EXPECT_THAT(no_out_dir.output, HasSubstr("cannot write"));
}

using cli_test::ReadFile;

TEST(Cli, SimulateThroughAScenarioWritesTheVerdict) {
  testing::TempDir dir;
  const std::string base = "simulate --scenario " + kExamples + "/gate_and_ball.yaml --initial " +
                           kExamples + "/hover_start.yaml --commands " + kExamples +
                           "/pitch_forward.csv --out " + dir.File("t.csv");
  const Result swept = Dodgebench(base + " --summary " + dir.File("swept.json"));
  ASSERT_EQ(swept.exit_code, 0) << swept.output;
  EXPECT_THAT(swept.output, HasSubstr("contact   with 'ball' at t = 2.47"));
  const std::string json = ReadFile(dir.File("swept.json"));
  EXPECT_THAT(json, HasSubstr("\"collision_mode\": \"swept\""));
  EXPECT_THAT(json, HasSubstr("\"collided\": true"));
  EXPECT_THAT(json, HasSubstr("\"first_contact_obstacle\": \"ball\""));
  EXPECT_THAT(json, HasSubstr("\"first_contact_time_s\": 2.47"));
  EXPECT_THAT(json, HasSubstr("\"min_clearance_m\": "));
  // The flight stops at the contact: 124 steps of the 150.
  EXPECT_EQ(ReadNumericCsv(dir.File("t.csv"), TrajectoryHeader()).rows.size(), 125u);

  // DodgeDrone's point check sees the ball only at a control step, later.
  const Result point = Dodgebench(base + " --collision point --summary " + dir.File("point.json"));
  ASSERT_EQ(point.exit_code, 0) << point.output;
  EXPECT_THAT(ReadFile(dir.File("point.json")), HasSubstr("\"first_contact_time_s\": 2.5"));

  const Result on = Dodgebench(base + " --continue-after-contact");
  ASSERT_EQ(on.exit_code, 0) << on.output;
  EXPECT_THAT(on.output, HasSubstr("simulated 150 steps"));
}

TEST(Cli, SimulateScenarioErrors) {
  testing::TempDir dir;
  const std::string cmds = dir.Write("c.csv", "thrust,wx,wy,wz\n9.8,0,0,0\n");
  const std::string bad = dir.Write("bad.yaml", "format: dodgebench-scenario/1\nname: x\n");
  const Result r = Dodgebench("simulate --commands " + cmds + " --out " + dir.File("t.csv") +
                              " --scenario " + bad);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.output, HasSubstr(bad + ":1: field 'bounds': required field is missing"));
  EXPECT_FALSE(std::filesystem::exists(dir.File("t.csv")));
  const Result no_scenario = Dodgebench("simulate --commands " + cmds + " --out " +
                                        dir.File("t.csv") + " --summary x.json");
  EXPECT_THAT(no_scenario.output, HasSubstr("--summary and --collision need --scenario"));
  const Result mode =
      Dodgebench("simulate --commands " + cmds + " --out " + dir.File("t.csv") + " --scenario " +
                 kExamples + "/gate_and_ball.yaml --collision exact");
  EXPECT_THAT(mode.output, HasSubstr("collision mode: expected 'point', 'body' or 'swept'"));
}

TEST(Cli, CompareModesPrintsTheTableAndSweptMissesNothing) {
  const Result r = Dodgebench("compare-modes --passes 40 --seed 3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::istringstream lines(r.output);
  std::string line;
  int rows = 0;
  while (std::getline(lines, line)) {
    if (line.rfind("| ", 0) != 0 || line.find("speed") != std::string::npos) continue;
    std::vector<std::string> cells;
    std::stringstream cell_stream(line);
    std::string cell;
    while (std::getline(cell_stream, cell, '|')) cells.push_back(cell);
    ASSERT_EQ(cells.size(), 8u) << line;  // leading empty cell
    ++rows;
    if (std::stoi(cells[3]) > 0) {
      EXPECT_EQ(cells[6], " 100.0 % ") << line;
    }
    EXPECT_EQ(cells[7], " 0 ") << line;
  }
  EXPECT_EQ(rows, 16);
}

TEST(Cli, FitThrustStandOnTheCrazyflieTable) {
  testing::TempDir dir;
  const std::string table =
      std::string(DODGE_SOURCE_DIR) + "/assets/thrust-stand/crazyflie21/cf21_stock_prop.csv";
  const std::string base = "fit --thrust-stand " + table + " --vehicle " + kExamples +
                           "/crazyflie21_initial.yaml --date 2026-01-01";
  const Result quadratic =
      Dodgebench(base + " --thrust-terms quadratic --out " + dir.File("q.yaml"));
  ASSERT_EQ(quadratic.exit_code, 0) << quadratic.output;
  // The data's curators report k_T = 2.02e-8 N/(rad/s)^2 for this file (T = k_T w^2).
  const VehicleParams q = VehicleParams::FromFile(dir.File("q.yaml"));
  EXPECT_NEAR(q.dynamics().thrust_map(0), 2.02e-8, 0.01 * 2.02e-8);
  EXPECT_EQ(q.dynamics().thrust_map(1), 0.0);
  ASSERT_FALSE(q.provenance().empty());
  EXPECT_EQ(q.provenance()[0].first, "method");

  const Result full =
      Dodgebench(base + " --out " + dir.File("f.yaml") + " --report " + dir.File("r.md"));
  ASSERT_EQ(full.exit_code, 0) << full.output;
  EXPECT_THAT(ReadFile(dir.File("r.md")), HasSubstr("| c1 (N/(rad/s)) |"));
  // Same inputs and date, same bytes.
  const Result again = Dodgebench(base + " --out " + dir.File("f2.yaml"));
  ASSERT_EQ(again.exit_code, 0);
  EXPECT_EQ(ReadFile(dir.File("f.yaml")), ReadFile(dir.File("f2.yaml")));
  // The fitted vehicle is usable by every command.
  const std::string cmds = dir.Write("c.csv", "thrust,wx,wy,wz\n9.81,0,0,0\n");
  EXPECT_EQ(Dodgebench("simulate --vehicle " + dir.File("f.yaml") + " --commands " + cmds +
                       " --out " + dir.File("t.csv"))
                .exit_code,
            0);
}

TEST(Cli, FitRejectsBadTablesAndUnusableFits) {
  testing::TempDir dir;
  const std::string vehicle = kExamples + "/crazyflie21_initial.yaml";
  const std::string rpm = dir.Write("rpm.csv", "speed_rad_s,thrust_n\n12000,0.01\n23000,0.1\n");
  const Result r1 = Dodgebench("fit --thrust-stand " + rpm + " --vehicle " + vehicle + " --out " +
                               dir.File("o.yaml"));
  EXPECT_NE(r1.exit_code, 0);
  EXPECT_THAT(r1.output, HasSubstr(rpm + ":3: column 'speed_rad_s': 23000 rad/s is implausible"));
  const std::string header = dir.Write("h.csv", "rpm,grams\n1,2\n");
  const Result r2 = Dodgebench("fit --thrust-stand " + header + " --vehicle " + vehicle +
                               " --out " + dir.File("o.yaml"));
  EXPECT_THAT(r2.output, HasSubstr("expected header 'speed_rad_s,thrust_n'"));
  // A table far too weak for the dodgedrone's 0.75 kg: the fit cannot hover it.
  const std::string weak =
      dir.Write("w.csv", "speed_rad_s,thrust_n\n500,0.001\n1000,0.004\n1500,0.009\n2000,0.016\n");
  const Result r3 =
      Dodgebench("fit --thrust-stand " + weak +
                 " --vehicle dodgedrone --thrust-terms quadratic --out " + dir.File("o.yaml"));
  EXPECT_NE(r3.exit_code, 0);
  EXPECT_THAT(r3.output, HasSubstr("does not give a valid vehicle"));
  EXPECT_THAT(r3.output, HasSubstr("cannot hover"));
  EXPECT_FALSE(std::filesystem::exists(dir.File("o.yaml")));
  // A measurement outside any rotor's range is refused with its line and the range.
  const std::string huge =
      dir.Write("huge.csv", "speed_rad_s,thrust_n\n500,0.001\n1000,1e6\n1500,0.009\n");
  const Result r_huge = Dodgebench("fit --thrust-stand " + huge + " --vehicle " + vehicle +
                                   " --out " + dir.File("o.yaml"));
  EXPECT_NE(r_huge.exit_code, 0);
  EXPECT_THAT(r_huge.output, HasSubstr(huge + ":3: column 'thrust_n': expected a number in "
                                              "[-10000, 10000] (N), found 1e+06"));
  // A table with a header only, or too few rows, is named.
  const std::string empty = dir.Write("empty.csv", "speed_rad_s,thrust_n\n");
  const Result r4 = Dodgebench("fit --thrust-stand " + empty + " --vehicle " + vehicle + " --out " +
                               dir.File("o.yaml"));
  EXPECT_EQ(r4.exit_code, 1);
  EXPECT_THAT(r4.output, HasSubstr(empty + ": no measurements, expected one row per measurement"));
  const std::string two = dir.Write("two.csv", "speed_rad_s,thrust_n\n500,0.1\n1000,0.4\n");
  const Result r5 = Dodgebench("fit --thrust-stand " + two + " --vehicle " + vehicle + " --out " +
                               dir.File("o.yaml"));
  EXPECT_EQ(r5.exit_code, 1);
  EXPECT_THAT(r5.output, HasSubstr(two + ": thrust-stand fit: need at least 5 rows, found 2"));
  EXPECT_FALSE(std::filesystem::exists(dir.File("o.yaml")));
}

TEST(Cli, FitNamesAnEmptyOrShortLogAndCatchesRpm) {
  testing::TempDir dir;
  const std::string header =
      "t,motor_speed_0,motor_speed_1,motor_speed_2,motor_speed_3,cmd_thrust,cmd_wx,cmd_wy,cmd_wz\n";
  const auto fit = [&](const std::string& log) {
    return Dodgebench("fit --log " + log + " --vehicle dodgedrone --out " + dir.File("x.yaml"));
  };
  const std::string empty = dir.Write("empty.csv", header);
  const Result r1 = fit(empty);
  EXPECT_EQ(r1.exit_code, 1);
  EXPECT_THAT(r1.output, HasSubstr(empty + ": no rows, expected one row per logged step"));
  // Ten rows at hover speed (rad/s): too few for one window of 26.
  std::string rows;
  for (int k = 0; k < 10; ++k)
    rows += "0." + std::to_string(k) + ",1500,1500,1500,1500,9.81,0,0,0\n";
  const std::string shorter = dir.Write("short.csv", header + rows);
  const Result r2 = fit(shorter);
  EXPECT_EQ(r2.exit_code, 1);
  EXPECT_THAT(r2.output, HasSubstr("--log: expected a log with at least 26 rows for the fit"));
  EXPECT_THAT(r2.output, HasSubstr(shorter + " has 10 rows (8 for the fit)"));
  // The dodgedrone hovers near 1500 rad/s, 14 300 rpm: below any fixed limit for rad/s, far
  // above its top speed of 2800 rad/s.
  const std::string rpm = dir.Write("rpm.csv", header +
                                                   "0,1500,1500,1500,1500,9.81,0,0,0\n"
                                                   "0.02,14300,14300,14300,14300,9.81,0,0,0\n");
  const Result r3 = fit(rpm);
  EXPECT_EQ(r3.exit_code, 1);
  EXPECT_THAT(r3.output, HasSubstr(rpm + ":3: column 'motor_speed_0': 14300 looks like rpm, "
                                         "expected rad/s: above 1.5x the top speed 2800 rad/s of "
                                         "vehicle preset dodgedrone"));
  EXPECT_FALSE(std::filesystem::exists(dir.File("x.yaml")));
}

// Sum-of-sines excitation at 50 Hz (CTBR), as assets/examples/make_excitation.awk makes it.
std::string Excitation(int rows) {
  std::ostringstream cmds;
  cmds << "thrust,wx,wy,wz\n";
  for (int k = 0; k < rows; ++k) {
    const double t = 0.02 * k;
    cmds << 9.8066 * (1.06 + 0.25 * std::sin(2.3 * t) + 0.15 * std::sin(7.1 * t + 1)) << ","
         << 2.5 * std::sin(6.3 * t) + 1.5 * std::sin(15.7 * t + 0.5) << ","
         << 2.5 * std::sin(5.1 * t + 2) + 1.5 * std::sin(13.3 * t) << ","
         << 1.2 * std::sin(3.7 * t + 1) + 0.8 * std::sin(11.9 * t + 2) << "\n";
  }
  return cmds.str();
}

TEST(Cli, FitLogRecoversTheTableFromASimulatedNoisyLog) {
  testing::TempDir dir;
  // 12 s of excitation.
  const std::string commands = dir.Write("excite.csv", Excitation(600));
  const Result sim =
      Dodgebench("simulate --vehicle dodgedrone --initial " + kExamples +
                 "/hover_start.yaml --commands " + commands + " --out " + dir.File("t.csv") +
                 " --log-out " + dir.File("log.csv") + " --log-noise 0.002,0.01,0.01,2 --seed 3");
  ASSERT_EQ(sim.exit_code, 0) << sim.output;
  const Result fit = Dodgebench("fit --log " + dir.File("log.csv") + " --vehicle " + kExamples +
                                "/dodgedrone_guess.yaml --out " + dir.File("fit.yaml") +
                                " --report " + dir.File("report.md"));
  ASSERT_EQ(fit.exit_code, 0) << fit.output;
  EXPECT_THAT(ReadFile(dir.File("report.md")), HasSubstr("| 2 s |"));
  const VehicleParams fitted = VehicleParams::FromFile(dir.File("fit.yaml"));
  const auto& d = fitted.dynamics();
  EXPECT_NEAR(d.thrust_map(0), 1.562522e-6, 0.01 * 1.562522e-6);
  EXPECT_NEAR(d.motor_time_constant, 0.033, 0.01 * 0.033);
  EXPECT_NEAR(d.yaw_torque_coefficient, 0.022, 0.01 * 0.022);
  EXPECT_NEAR(d.inertia(0, 0), 0.0025, 0.01 * 0.0025);
  EXPECT_NEAR(d.inertia(1, 1), 0.0021, 0.01 * 0.0021);
  EXPECT_NEAR(d.inertia(2, 2), 0.0043, 0.01 * 0.0043);
  // --fix keeps a parameter; a bad log names its row.
  const Result fixed =
      Dodgebench("fit --log " + dir.File("log.csv") + " --vehicle " + kExamples +
                 "/dodgedrone_guess.yaml --fix mass,Jzz --out " + dir.File("f2.yaml"));
  ASSERT_EQ(fixed.exit_code, 0) << fixed.output;
  EXPECT_EQ(VehicleParams::FromFile(dir.File("f2.yaml")).dynamics().inertia(2, 2), 0.0049);
  std::istringstream log_lines(ReadFile(dir.File("log.csv")));
  std::string head, line;
  for (int i = 0; i < 6 && std::getline(log_lines, line); ++i) head += line + "\n";
  // Row 7 goes back in time.
  const std::string bad =
      dir.Write("bad.csv", head + "0.01,0,0,1,1,0,0,0,0,0,0,0,0,0,1,1,1,1,9,0,0,0\n");
  const Result r =
      Dodgebench("fit --log " + bad + " --vehicle dodgedrone --out " + dir.File("x.yaml"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.output, HasSubstr("bad.csv:7: column 't': time must increase"));
  const std::string missing = dir.Write("m.csv", "t,px\n0,1\n");
  EXPECT_THAT(
      Dodgebench("fit --log " + missing + " --vehicle dodgedrone --out " + dir.File("x.yaml"))
          .output,
      HasSubstr("missing columns: position is incomplete, missing py, pz; the commands"));
}

TEST(Cli, FitAnImuLogSaysWhatItsColumnsCannotDetermine) {
  testing::TempDir dir;
  const std::string commands = dir.Write("excite.csv", Excitation(600));
  const Result sim = Dodgebench(
      "simulate --vehicle dodgedrone --initial " + kExamples + "/hover_start.yaml --commands " +
      commands + " --out " + dir.File("t.csv") + " --log-out " + dir.File("imu.csv") +
      " --log-noise 0.002,0.01,0.01,2,0.05 --log-columns body_rates,motor_speeds,accelerometer "
      "--seed 3");
  ASSERT_EQ(sim.exit_code, 0) << sim.output;
  EXPECT_THAT(ReadFile(dir.File("imu.csv")),
              HasSubstr("t,wx,wy,wz,motor_speed_0,motor_speed_1,motor_speed_2,motor_speed_3,ax,ay,"
                        "az,cmd_thrust"));
  const Result fit = Dodgebench("fit --log " + dir.File("imu.csv") + " --vehicle " + kExamples +
                                "/dodgedrone_guess.yaml --out " + dir.File("fit.yaml"));
  ASSERT_EQ(fit.exit_code, 0) << fit.output;
  EXPECT_THAT(fit.output, HasSubstr("logs carry: body rates, motor speeds, accelerometer"));
  EXPECT_THAT(fit.output, HasSubstr("drag_linear_x: kept at the initial value; it needs the "
                                    "velocity through the air"));
  EXPECT_THAT(fit.output, HasSubstr("not possible, the logs carry no position"));
  const auto& d = VehicleParams::FromFile(dir.File("fit.yaml")).dynamics();
  EXPECT_NEAR(d.thrust_map(0), 1.562522e-6, 0.01 * 1.562522e-6);
  EXPECT_NEAR(d.inertia(2, 2), 0.0043, 0.01 * 0.0043);
  // Asking for what the columns cannot give is refused; an accelerometer in g is caught.
  const Result refused =
      Dodgebench("fit --log " + dir.File("imu.csv") + " --vehicle " + kExamples +
                 "/dodgedrone_guess.yaml --also drag_cubic_x --out " + dir.File("x.yaml"));
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_THAT(refused.output, HasSubstr("cannot determine drag_cubic_x needs the velocity"));
  const std::string in_g =
      dir.Write("g.csv",
                "t,ax,ay,az,cmd_thrust,cmd_wx,cmd_wy,cmd_wz\n0,0,0,1,9.8,0,0,0\n"
                "0.01,0,0,1.01,9.8,0,0,0\n0.02,0,0,0.99,9.8,0,0,0\n");
  EXPECT_THAT(
      Dodgebench("fit --log " + in_g + " --vehicle dodgedrone --out " + dir.File("x.yaml")).output,
      HasSubstr("g.csv: columns 'ax'..'az': median magnitude 1 m/s^2, far below gravity's 9.81 "
                "(in g? multiply by 9.80665)"));
  const std::string no_attitude =
      dir.Write("na.csv", "t,px,py,pz,cmd_thrust,cmd_wx,cmd_wy,cmd_wz\n0,0,0,1,9.8,0,0,0\n");
  EXPECT_THAT(
      Dodgebench("fit --log " + no_attitude + " --vehicle dodgedrone --out " + dir.File("x.yaml"))
          .output,
      HasSubstr("missing columns: qw,qx,qy,qz (position and velocity are world-frame"));
  EXPECT_FALSE(std::filesystem::exists(dir.File("x.yaml")));
}

TEST(Cli, FitFindsTheCommandDelayOfALog) {
  testing::TempDir dir;
  const std::string commands = dir.Write("excite.csv", Excitation(400));
  // The log holds the commands as sent; the simulated drone applies them 2 steps (40 ms) later.
  const Result sim = Dodgebench("simulate --vehicle dodgedrone --initial " + kExamples +
                                "/hover_start.yaml --commands " + commands +
                                " --delay-steps 2 --out " + dir.File("t.csv") + " --log-out " +
                                dir.File("log.csv") + " --log-noise 0.002,0.01,0.01,2 --seed 4");
  ASSERT_EQ(sim.exit_code, 0) << sim.output;
  const Result fit =
      Dodgebench("fit --log " + dir.File("log.csv") + " --vehicle " + kExamples +
                 "/dodgedrone_guess.yaml --fix drag_linear_x,drag_linear_y,drag_linear_z,"
                 "rate_gain_x,rate_gain_y,rate_gain_z --command-delay auto --max-delay 3 --out " +
                 dir.File("fit.yaml") + " --report " + dir.File("report.md"));
  ASSERT_EQ(fit.exit_code, 0) << fit.output;
  EXPECT_THAT(ReadFile(dir.File("report.md")),
              HasSubstr("command delay: 2 steps (the best of 0 to 3"));
  EXPECT_NEAR(VehicleParams::FromFile(dir.File("fit.yaml")).dynamics().motor_time_constant, 0.033,
              0.01 * 0.033);
  const Result bad =
      Dodgebench("fit --log " + dir.File("log.csv") + " --vehicle " + kExamples +
                 "/dodgedrone_guess.yaml --command-delay soon --out " + dir.File("x.yaml"));
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_THAT(bad.output, HasSubstr("--command-delay: expected a number of steps >= 0 or 'auto'"));
}

TEST(Cli, ADivergedSimulationNamesItsInputsAndStep) {
  testing::TempDir dir;
  // Body rates no drone reaches: the model's state overflows in the first step.
  const std::string initial = dir.Write("spin.yaml", "body_rates: [1e200, 1e200, 0]\n");
  const std::string cmds = dir.Write("c.csv", "thrust,wx,wy,wz\n9.81,0,0,0\n9.81,0,0,0\n");
  const Result r = Dodgebench("simulate --vehicle dodgedrone --initial " + initial +
                              " --commands " + cmds + " --out " + dir.File("t.csv"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.output, HasSubstr(cmds +
                                  ": the simulation diverged (non-finite state) at step 1, "
                                  "t = 0.02 s, flying its line 2, with vehicle preset "
                                  "dodgedrone from initial state " +
                                  initial + "; nothing written"));
  EXPECT_FALSE(std::filesystem::exists(dir.File("t.csv")));
}

TEST(Cli, SimulateRequiresItsArguments) {
  const Result r = Dodgebench("simulate --out x.csv");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.output, HasSubstr("--commands is required"));
}

TEST(Cli, VersionCheckPassesForEveryLibrary) {
  const Result r = Dodgebench("version --check");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* lib : {"bullet", "fcl", "assimp", "ceres", "yaml-cpp"}) {
    EXPECT_THAT(r.output, HasSubstr(std::string("check ") + lib)) << r.output;
  }
  EXPECT_THAT(r.output, ::testing::Not(HasSubstr("FAILED")));
  EXPECT_THAT(r.output, HasSubstr("libtorch  1.13"));
  EXPECT_THAT(r.output, HasSubstr("vehicle presets: dodgedrone kingfisher"));
}

// DODGEBENCH_KERNELS picks the fast path's instruction set; `version` names it, and a name it
// cannot honour stops any command that loads the kernels, with what was asked.
TEST(Cli, KernelsAreChosenByTheEnvironment) {
  unsetenv("DODGEBENCH_KERNELS");
  Result r = Dodgebench("version");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output,
              HasSubstr("(this CPU's best); the same bits with baseline, avx2 or avx512"));
  setenv("DODGEBENCH_KERNELS", "baseline", 1);
  r = Dodgebench("version");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("kernels   baseline (DODGEBENCH_KERNELS)"));
  testing::TempDir dir;
  setenv("DODGEBENCH_KERNELS", "sse9", 1);
  r = Dodgebench("version");
  const Result run =
      Dodgebench("run --policy " + std::string(DODGE_SOURCE_DIR) +
                 "/assets/policies/teacher.pt --suite dodgedrone-easy --out " + dir.File("run"));
  unsetenv("DODGEBENCH_KERNELS");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.output,
              HasSubstr("DODGEBENCH_KERNELS: expected baseline, avx2 or avx512, found 'sse9'"));
  EXPECT_NE(run.exit_code, 0);
  EXPECT_THAT(run.output, HasSubstr("found 'sse9'")) << run.output;
}

// LibTorch is in a module of its own, opened only by the commands that need it: the tool does
// not link LibTorch, flies a built-in policy without the module, and when a TorchScript policy
// needs a module it cannot open, says which files it tried and what dlopen said of each.
TEST(Cli, LibTorchIsOpenedOnlyForWhatNeedsIt) {
  FILE* pipe = popen(("readelf -d " + std::string(DODGEBENCH_BIN) + " 2>&1").c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string dynamic;
  std::array<char, 4096> buffer;
  for (size_t n; (n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0;)
    dynamic.append(buffer.data(), n);
  ASSERT_EQ(pclose(pipe), 0) << dynamic;
  EXPECT_THAT(dynamic, HasSubstr("(NEEDED)"));
  EXPECT_THAT(dynamic, ::testing::Not(HasSubstr("libtorch"))) << dynamic;
  EXPECT_THAT(dynamic, ::testing::Not(HasSubstr("libc10"))) << dynamic;

  testing::TempDir dir;
  const std::string missing = dir.File("missing.so"), broken = dir.File("broken.so");
  std::ofstream(broken) << std::string(256, 'x');
  const std::string teacher = std::string(DODGE_SOURCE_DIR) + "/assets/policies/teacher.pt";
  setenv("DODGEBENCH_TORCH_MODULE", missing.c_str(), 1);
  const Result builtin = Dodgebench(
      "run --policy builtin:straight --suite dodgedrone-easy --quiet --out " + dir.File("builtin"));
  const Result absent = Dodgebench("run --policy " + teacher +
                                   " --suite dodgedrone-easy --quiet --out " + dir.File("absent"));
  setenv("DODGEBENCH_TORCH_MODULE", broken.c_str(), 1);
  const Result bad = Dodgebench("policy-info " + teacher);
  unsetenv("DODGEBENCH_TORCH_MODULE");
  const Result found = Dodgebench("policy-info " + teacher);
  EXPECT_EQ(builtin.exit_code, 0) << builtin.output;
  EXPECT_NE(absent.exit_code, 0);
  EXPECT_THAT(absent.output, HasSubstr("LibTorch's module libdodgebench_torch.so"));
  EXPECT_THAT(absent.output, HasSubstr(missing + ": no such file")) << absent.output;
  EXPECT_FALSE(std::filesystem::exists(dir.File("absent")));
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_THAT(bad.output, HasSubstr(broken + ": " + broken + ": invalid ELF header")) << bad.output;
  EXPECT_EQ(found.exit_code, 0) << found.output;
}

const std::string kDodgeDroneData = std::string(DODGE_SOURCE_DIR) + "/tests/data/dodgedrone";

TEST(Cli, GenerateOneFileOrAFolderDeterministically) {
  testing::TempDir dir;
  const Result one = Dodgebench("generate --level hard --seed 7 --out " + dir.File("a.yaml"));
  ASSERT_EQ(one.exit_code, 0) << one.output;
  EXPECT_THAT(one.output, HasSubstr("988 static + 132 moving obstacles"));
  EXPECT_THAT(one.output, HasSubstr("static gap"));
  const Result again = Dodgebench("generate --level hard --seed 7 --out " + dir.File("b.yaml"));
  ASSERT_EQ(again.exit_code, 0) << again.output;
  std::string b = ReadFile(dir.File("b.yaml"));
  for (size_t at; (at = b.find("b.samples")) != std::string::npos;) b.replace(at, 9, "a.samples");
  EXPECT_EQ(ReadFile(dir.File("a.yaml")), b);
  const Result many =
      Dodgebench("generate --level easy --environment warehouse --seed 3 --count 2 --out " +
                 dir.File("suite"));
  ASSERT_EQ(many.exit_code, 0) << many.output;
  EXPECT_THAT(many.output, HasSubstr("[2/2]"));
  EXPECT_TRUE(std::filesystem::exists(dir.File("suite/easy-warehouse-seed4.yaml")));
  const Scenario s = LoadScenario(dir.File("suite/easy-warehouse-seed3.yaml"));
  ASSERT_TRUE(s.environment.has_value());
  EXPECT_EQ(s.environment->name, "warehouse");
  // A DodgeDrone generator file works as a level.
  const Result dd =
      Dodgebench("generate --level " + kDodgeDroneData +
                 "/generator_configs/obstacle_config.c0a8250.yaml --out " + dir.File("dd.yaml"));
  ASSERT_EQ(dd.exit_code, 0) << dd.output;
  EXPECT_EQ(LoadScenario(dir.File("dd.yaml")).provenance.at("placement"), "dodgedrone");
  const Result bad = Dodgebench("generate --level hard --count 3 --out " + dir.File("x.yaml"));
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_THAT(bad.output, HasSubstr("3 scenarios go to a folder"));
  const Result no_level = Dodgebench("generate --level impossible --out " + dir.File("x.yaml"));
  EXPECT_EQ(no_level.exit_code, 1);
  EXPECT_THAT(no_level.output,
              HasSubstr("level 'impossible': expected easy, medium, hard or a level file"));
}

TEST(Cli, ImportAndExportDodgeDrone) {
  testing::TempDir dir;
  const Result imp = Dodgebench("import-dodgedrone " + kDodgeDroneData +
                                "/fm-median/environment_0 --out " + dir.File("m.yaml"));
  ASSERT_EQ(imp.exit_code, 0) << imp.output;
  EXPECT_THAT(imp.output, HasSubstr("100 obstacles"));
  const Result exp =
      Dodgebench("export-dodgedrone " + dir.File("m.yaml") + " --out " + dir.File("back"));
  ASSERT_EQ(exp.exit_code, 0) << exp.output;
  EXPECT_THAT(exp.output, HasSubstr("50 static + 50 dynamic spheres"));
  const Result again =
      Dodgebench("import-dodgedrone " + dir.File("back") + " --out " + dir.File("m2.yaml"));
  ASSERT_EQ(again.exit_code, 0) << again.output;
  std::string difference;
  EXPECT_TRUE(SameScenario(LoadScenario(dir.File("m.yaml")), LoadScenario(dir.File("m2.yaml")),
                           &difference))
      << difference;
  // A suite folder: every <level>/environment_<N>/ and a suite file listing them.
  const Result suite = Dodgebench("import-dodgedrone " + kDodgeDroneData + "/static-only --out " +
                                  dir.File("so") + " --playback ros");
  ASSERT_EQ(suite.exit_code, 0) << suite.output;
  EXPECT_THAT(suite.output, HasSubstr("imported 3 scenes"));
  const Result stats = Dodgebench("scenario stats " + dir.File("so/suite.yaml"));
  ASSERT_EQ(stats.exit_code, 0) << stats.output;
  EXPECT_THAT(stats.output, HasSubstr("static-only-imported/2"));
  // Exporting a box is refused, and nothing claims success.
  const Result box =
      Dodgebench("export-dodgedrone " + kExamples + "/gate_and_ball.yaml --out " + dir.File("gb"));
  EXPECT_EQ(box.exit_code, 1);
  EXPECT_THAT(
      box.output,
      HasSubstr("obstacle 'column_left' is a cylinder; DodgeDrone's format has spheres only"));
  const Result missing =
      Dodgebench("import-dodgedrone " + dir.File("nowhere") + " --out " + dir.File("n.yaml"));
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_THAT(missing.output, HasSubstr("not a folder"));
  // A folder holding neither a scene nor a suite is named with what it holds and what is missing.
  const std::string empty = dir.File("empty");
  std::filesystem::create_directories(empty);
  const Result none = Dodgebench("import-dodgedrone " + empty + " --out " + dir.File("e.yaml"));
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_THAT(none.output, HasSubstr(empty + ": expected a DodgeDrone scene or a suite of them"));
  EXPECT_THAT(none.output, HasSubstr("no " + empty + "/static_obstacles.csv"));
  EXPECT_THAT(none.output, HasSubstr("(the folder is empty)"));
  const std::string partial = dir.File("partial");
  std::filesystem::create_directories(partial + "/easy/environment_3");
  std::ofstream(partial + "/easy/environment_3/dynamic_obstacles.yaml") << "N: 0\n";
  std::ofstream(partial + "/notes.txt") << "x\n";
  const Result lacking = Dodgebench("import-dodgedrone " + partial + " --out " + dir.File("p"));
  EXPECT_EQ(lacking.exit_code, 1);
  EXPECT_THAT(lacking.output, HasSubstr("found easy/environment_3 without static_obstacles.csv"));
  std::filesystem::remove_all(partial + "/easy");
  const Result other = Dodgebench("import-dodgedrone " + partial + " --out " + dir.File("p"));
  EXPECT_EQ(other.exit_code, 1);
  EXPECT_THAT(other.output, HasSubstr("found no <level>/environment_<N>/ folder among notes.txt"));
}

TEST(Cli, ScenarioStatsValidateAndSuites) {
  testing::TempDir dir;
  const Result suites = Dodgebench("scenario suites");
  ASSERT_EQ(suites.exit_code, 0) << suites.output;
  for (const char* name :
       {"dodgedrone-easy", "dodgedrone-medium", "dodgedrone-hard", "forest-hard", "train"})
    EXPECT_THAT(suites.output, HasSubstr(name));
  const Result stats = Dodgebench("scenario stats dodgedrone-prerelease " + kExamples +
                                  "/gate_and_ball.yaml --csv " + dir.File("s.csv"));
  ASSERT_EQ(stats.exit_code, 0) << stats.output;
  EXPECT_THAT(stats.output, HasSubstr("988 static"));
  EXPECT_THAT(stats.output, HasSubstr("peak speed of the moving obstacles"));
  const std::string csv = ReadFile(dir.File("s.csv"));
  EXPECT_THAT(csv, HasSubstr("scenario,name,seed,static_obstacles"));
  EXPECT_THAT(csv,
              HasSubstr("dodgedrone-prerelease/0,fm-hard-prerelease/environment_0,0,988,132,0,"));
  const Result ok = Dodgebench("scenario validate " + kExamples + "/gate_and_ball.yaml");
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_THAT(ok.output, HasSubstr("1 of 1 scenarios valid"));
  // A start inside an obstacle, and a broken file: both reported, non-zero exit.
  std::string text = ReadFile(kExamples + "/gate_and_ball.yaml");
  text.replace(text.find("position: [5.5, 0.8, 1.5]"), 25, "position: [0.1, 0.0, 1.1]");
  const std::string inside = dir.Write("inside.yaml", text);
  const std::string broken = dir.Write("broken.yaml", "format: dodgebench-scenario/1\nname: x\n");
  const Result bad = Dodgebench("scenario validate " + inside + " " + broken);
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_THAT(bad.output, HasSubstr("the drone starts in contact with 'column_left'"));
  EXPECT_THAT(bad.output, HasSubstr("field 'bounds': required field is missing"));
  EXPECT_THAT(bad.output, HasSubstr("0 of 2 scenarios valid"));
}

// --record-observations: each call's observation, its command and the command applied during
// the step after it, checked against the trajectory recording of the same run.
TEST(Cli, RecordedObservationsPairEachCallWithItsAppliedCommand) {
  testing::TempDir dir;
  const Result r = Dodgebench("run --policy builtin:straight --scenarios " + kExamples +
                              "/gate_and_ball.yaml --threads 1 --quiet --record-observations "
                              "--out " +
                              dir.File("out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto rows = [](const std::string& text) {
    std::vector<std::vector<std::string>> out;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::vector<std::string> cells;
      std::stringstream cs(line);
      std::string cell;
      while (std::getline(cs, cell, ',')) cells.push_back(cell);
      out.push_back(cells);
    }
    return out;
  };
  const std::string base = dir.File("out/recordings/builtin_straight/scenarios/0_0");
  const std::string decisions_text = ReadFile(base + ".observations.csv");
  EXPECT_THAT(decisions_text, HasSubstr("with an action delay of 1 step(s)"));
  const auto states = rows(ReadFile(base + ".csv"));
  const auto calls = rows(decisions_text);
  ASSERT_GT(calls.size(), 10u);
  ASSERT_EQ(calls.size(), states.size());  // header rows included
  // builtin:straight reads position (3), velocity (3), R_WB (9), body rates (3).
  ASSERT_EQ(calls[0].size(), 1u + 18u + 8u);
  EXPECT_EQ(calls[0][1], "obs_0");
  for (size_t k = 1; k < calls.size(); ++k) {
    const auto& call = calls[k];
    const auto& step = states[k];
    // Applied during the step from call k's t: the trajectory row that step ends with.
    for (size_t i = 0; i < 4; ++i) EXPECT_EQ(call[23 + i], step[14 + i]) << k;
    // The delay of one step: what call k - 1 returned.
    if (k >= 2) {
      for (size_t i = 0; i < 4; ++i) EXPECT_EQ(call[23 + i], calls[k - 1][19 + i]) << k;
    }
    // The observed position is the state the previous step ended with.
    if (k >= 2) {
      for (size_t i = 0; i < 3; ++i) EXPECT_EQ(call[1 + i], states[k - 1][1 + i]) << k;
    }
  }
  EXPECT_EQ(calls[1][23], "0");  // the delay's first command: zero thrust
}

TEST(Cli, RunWritesResultsResumesAndRefusesBadPolicies) {
  testing::TempDir dir;
  const std::string suite =
      dir.Write("tiny.yaml",
                "format: dodgebench-suite/1\nname: tiny\nversion: 1\nsplit: any\n"
                "scenarios:\n  - generate: {level: easy, first_seed: 3, count: 2}\n");
  const std::string args = "run --policy builtin:straight --policy builtin:reactive --suite " +
                           suite + " --scenarios " + kExamples +
                           "/gate_and_ball.yaml --threads 2 --quiet --record --out ";
  const Result r = Dodgebench(args + dir.File("out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("success [95% CI]"));
  EXPECT_THAT(r.output, HasSubstr("builtin:reactive"));
  const std::string episodes = ReadFile(dir.File("out/episodes.csv"));
  EXPECT_THAT(episodes, HasSubstr("# collision mode: swept"));
  EXPECT_THAT(episodes,
              HasSubstr("policy,suite,scenario_index,scenario,level,environment,episode,seed"));
  EXPECT_THAT(episodes, HasSubstr("builtin:straight,scenarios,0,gate_and_ball,-,none,0,"));
  EXPECT_THAT(episodes, HasSubstr("builtin:reactive,tiny,1,easy-seed4,easy,none,0,"));
  EXPECT_THAT(ReadFile(dir.File("out/summary.csv")), HasSubstr("success_ci95_low"));
  EXPECT_TRUE(std::filesystem::exists(dir.File("out/recordings/builtin_straight/tiny/1_0.csv")));
  // Recording keeps each scenario for its replay; `report` replays all six recordings.
  EXPECT_TRUE(std::filesystem::exists(dir.File("out/scenarios/tiny/1.yaml")));
  EXPECT_TRUE(std::filesystem::exists(dir.File("out/scenarios/scenarios/0.yaml")));
  const Result report = Dodgebench("report " + dir.File("out") + " --out " + dir.File("report"));
  ASSERT_EQ(report.exit_code, 0) << report.output;
  EXPECT_THAT(report.output, HasSubstr("[report] 6 episodes, 4 leaderboard rows, 6 recordings"));
  EXPECT_THAT(report.output, HasSubstr("index.html"));
  EXPECT_THAT(ReadFile(dir.File("report/index.html")), HasSubstr("dodgebench-report.js"));
  EXPECT_GT(std::filesystem::file_size(dir.File("report/dodgebench-report.js")), 100000u);
  EXPECT_TRUE(std::filesystem::exists(dir.File("report/data/episode-5.js")));
  const Result no_folder = Dodgebench("report " + dir.File("missing"));
  EXPECT_EQ(no_folder.exit_code, 1);
  EXPECT_THAT(no_folder.output, HasSubstr("missing: not a folder"));
  // Resuming a finished run changes nothing; a second run into the same folder is refused.
  const Result again = Dodgebench(args + dir.File("out") + " --resume");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(ReadFile(dir.File("out/episodes.csv")), episodes);
  const Result refused = Dodgebench(args + dir.File("out"));
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_THAT(refused.output, HasSubstr("exists: use --resume"));
  const Result bad =
      Dodgebench("run --policy builtin:teleport --suite " + suite + " --out " + dir.File("bad"));
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_THAT(bad.output, HasSubstr("unknown built-in"));
  EXPECT_FALSE(std::filesystem::exists(dir.File("bad/episodes.csv")));
}

TEST(Cli, RunFliesOneControlRateAndPolicyInfoShowsTheArchive) {
  // The shipped teacher declares 50 Hz: a run at another rate refuses it before writing anything.
  testing::TempDir dir;
  const std::string teacher = std::string(DODGE_SOURCE_DIR) + "/assets/policies/teacher.pt";
  const Result r = Dodgebench("run --policy " + teacher + " --control-hz 100 --out " +
                              dir.File("out") + " --quiet");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("teacher.pt: the policy runs at 50 Hz (its control_hz); this "
                                  "run flies at 100 Hz: run it with --control-hz 50"));
  EXPECT_FALSE(std::filesystem::exists(dir.File("out/episodes.csv")));
  const Result info =
      Dodgebench("policy-info " + std::string(DODGE_SOURCE_DIR) + "/assets/policies/student.pt");
  ASSERT_EQ(info.exit_code, 0) << info.output;
  EXPECT_THAT(info.output, HasSubstr("  state_shapes: [[1, 1, 256], [1, 1, 256]]"));
  EXPECT_THAT(info.output, HasSubstr("  sha256: "));
  // A truncated copy: one line, naming the file, no backtrace.
  const std::string bytes = ReadFile(teacher);
  std::ofstream(dir.File("cut.pt"), std::ios::binary) << bytes.substr(0, bytes.size() / 3);
  const Result cut = Dodgebench("policy-info " + dir.File("cut.pt"));
  EXPECT_EQ(cut.exit_code, 1);
  EXPECT_EQ(cut.output, "dodgebench: error: " + dir.File("cut.pt") +
                            ": not a TorchScript archive LibTorch can load: no zip end record at "
                            "its end (the archive is truncated, or not a zip file)\n");
}

}  // namespace
}  // namespace dodge
