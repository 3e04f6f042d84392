// `dodgebench simulate`: runs the quadrotor model open loop on a command file.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "commands.h"
#include "dodge/evaluation/trajectory_files.h"
#include "dodge/physics/errors.h"
#include "dodge/physics/simulation.h"

namespace dodge::cli {

namespace {

struct SimulateArgs {
  std::string vehicle = "dodgedrone";
  std::string initial;
  std::string commands;
  std::string out;
  double dt = 0.02;
  int delay_steps = 0;
  double max_substep = 0.0025;
};

void RunSimulate(const SimulateArgs& args) {
  if (!(std::isfinite(args.dt) && args.dt > 0.0)) {
    throw InputError("--dt: expected a positive step in seconds, found " + std::to_string(args.dt));
  }
  if (!(std::isfinite(args.max_substep) && args.max_substep > 0.0)) {
    throw InputError("--substep: expected a positive time in seconds, found " +
                     std::to_string(args.max_substep));
  }
  if (args.delay_steps < 0) {
    throw InputError("--delay-steps: expected 0 or more, found " +
                     std::to_string(args.delay_steps));
  }
  // Read and check every input before anything is written.
  const VehicleParams vehicle = VehicleParams::Load(args.vehicle);
  const QuadState<double> initial =
      args.initial.empty() ? QuadState<double>{} : ReadInitialState(args.initial, vehicle);
  const std::vector<Command<double>> commands = ReadCommands(args.commands);

  SimulationOptions options;
  options.dt = args.dt;
  options.delay_steps = args.delay_steps;
  options.dynamics.max_substep = args.max_substep;
  const std::vector<QuadState<double>> states =
      SimulateOpenLoop(vehicle, initial, commands, options);
  for (size_t k = 0; k < states.size(); ++k) {
    const QuadState<double>& s = states[k];
    if (!(s.p_WB.allFinite() && s.v_WB.allFinite() && s.w_WB_B.allFinite() &&
          s.q_WB.coeffs().allFinite())) {
      throw InputError("the simulation diverged (non-finite state) at step " + std::to_string(k) +
                       "; nothing written");
    }
  }
  WriteTrajectory(args.out, states, args.dt, vehicle);

  double max_speed = 0.0;
  double min_z = states.front().p_WB.z(), max_z = min_z;
  for (const auto& s : states) {
    max_speed = std::max(max_speed, s.v_WB.norm());
    min_z = std::min(min_z, s.p_WB.z());
    max_z = std::max(max_z, s.p_WB.z());
  }
  const QuadState<double>& last = states.back();
  // Z-Y-X (yaw, pitch, roll) angles of the final attitude, for reading only.
  const Eigen::Quaterniond& q = last.q_WB;
  const double roll =
      std::atan2(2 * (q.w() * q.x() + q.y() * q.z()), 1 - 2 * (q.x() * q.x() + q.y() * q.y()));
  const double pitch = std::asin(std::clamp(2 * (q.w() * q.y() - q.z() * q.x()), -1.0, 1.0));
  const double yaw =
      std::atan2(2 * (q.w() * q.z() + q.x() * q.y()), 1 - 2 * (q.y() * q.y() + q.z() * q.z()));
  const double deg = 180.0 / M_PI;
  std::printf("vehicle   %s (%s)\n", vehicle.name().c_str(), vehicle.source().c_str());
  std::printf("simulated %zu steps of %.4g s = %.4g s (action delay %d steps, sub-step %.4g s)\n",
              commands.size(), args.dt, static_cast<double>(commands.size()) * args.dt,
              args.delay_steps, args.max_substep);
  std::printf("start     position (%.3f, %.3f, %.3f) m\n", initial.p_WB.x(), initial.p_WB.y(),
              initial.p_WB.z());
  std::printf("end       position (%.3f, %.3f, %.3f) m, velocity (%.3f, %.3f, %.3f) m/s\n",
              last.p_WB.x(), last.p_WB.y(), last.p_WB.z(), last.v_WB.x(), last.v_WB.y(),
              last.v_WB.z());
  std::printf(
      "          yaw %.1f deg, pitch %.1f deg, roll %.1f deg; body rates (%.3f, %.3f, %.3f) "
      "rad/s\n",
      yaw * deg, pitch * deg, roll * deg, last.w_WB_B.x(), last.w_WB_B.y(), last.w_WB_B.z());
  std::printf("extremes  max speed %.3f m/s, height %.3f .. %.3f m\n", max_speed, min_z, max_z);
  std::printf("wrote     %s (%zu rows)\n", args.out.c_str(), states.size());
}

}  // namespace

void AddSimulate(CLI::App* app) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* sub = app->add_subcommand(
      "simulate", "Fly the quadrotor model open loop through a command file; write the trajectory");
  sub->add_option("--vehicle", args->vehicle,
                  "Vehicle preset (dodgedrone, kingfisher) or YAML file")
      ->capture_default_str();
  sub->add_option("--initial", args->initial,
                  "Initial-state YAML (position, orientation_wxyz, velocity, body_rates, "
                  "motor_speeds); default: at rest at the origin, motors at 0");
  sub->add_option("--commands", args->commands,
                  "Command CSV: thrust,wx,wy,wz (m/s^2, rad/s) or rotor_thrust_0..3 (N), "
                  "one row per step")
      ->required();
  sub->add_option("--out", args->out, "Trajectory CSV to write")->required();
  sub->add_option("--dt", args->dt, "Control step in seconds (each command row is held this long)")
      ->capture_default_str();
  sub->add_option("--delay-steps", args->delay_steps,
                  "Apply each command this many steps late (DodgeDrone's environment: 1)")
      ->capture_default_str();
  sub->add_option("--substep", args->max_substep, "Longest integration sub-step in seconds")
      ->capture_default_str();
  sub->callback([args] { RunSimulate(*args); });
}

}  // namespace dodge::cli
