// `dodgebench simulate`: runs the quadrotor model open loop on a command file.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include "commands.h"
#include "dodge/evaluation/csv.h"
#include "dodge/evaluation/scenario.h"
#include "dodge/evaluation/sysid_files.h"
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
  std::string scenario;
  std::string collision = "swept";
  std::string summary;
  bool continue_after_contact = false;
  std::string log_out;
  std::vector<double> log_noise = {0.0, 0.0, 0.0, 0.0};
  std::vector<std::string> log_columns = {"position", "attitude", "velocity", "body_rates",
                                          "motor_speeds"};
  uint64_t seed = 1;
};

std::string JsonVector(const Eigen::Vector3d& v) {
  return "[" + FormatDouble(v.x()) + ", " + FormatDouble(v.y()) + ", " + FormatDouble(v.z()) + "]";
}

struct FlightResult {
  std::vector<QuadState<double>> states;
  std::optional<Contact> contact;
  std::optional<ObjectDistance> min_clearance;  // over every sub-step keyframe
  double min_clearance_time = 0.0;
};

// Flies the applied (already delayed) commands through the scenario's world, checking contact
// on every control step.
FlightResult FlyThroughWorld(const VehicleParams& vehicle, const QuadState<double>& initial,
                             const std::vector<Command<double>>& applied,
                             const SimulationOptions& options, const CollisionWorld& world,
                             CollisionMode mode, bool stop_at_contact) {
  FlightResult result;
  result.states.push_back(initial);
  QuadState<double> state = initial;
  std::vector<DroneKeyframe> keyframes;
  for (size_t k = 0; k < applied.size(); ++k) {
    const double t0 = static_cast<double>(k) * options.dt;
    StepWithKeyframes(vehicle, applied[k], t0, options, &state, &keyframes);
    result.states.push_back(state);
    std::optional<Contact> contact;
    if (!result.contact) contact = world.FirstContact(keyframes, mode);
    // Clearance at every sub-step keyframe, up to the contact if the flight stops there.
    const bool stop_now = contact && stop_at_contact;
    for (size_t i = (k == 0 ? 0 : 1); i < keyframes.size(); ++i) {
      if (stop_now && keyframes[i].t > contact->t) break;
      const auto nearest = world.Nearest(keyframes[i].p_WB, keyframes[i].q_WB, keyframes[i].t, 1);
      if (!nearest.empty() &&
          (!result.min_clearance || nearest[0].distance < result.min_clearance->distance)) {
        result.min_clearance = nearest[0];
        result.min_clearance_time = keyframes[i].t;
      }
    }
    if (contact) {
      if (!result.min_clearance || contact->distance < result.min_clearance->distance) {
        result.min_clearance = ObjectDistance{};
        result.min_clearance->object = contact->object;
        result.min_clearance->distance = contact->distance;
        result.min_clearance_time = contact->t;
      }
      result.contact = contact;
      if (stop_at_contact) break;
    }
  }
  return result;
}

void WriteSummary(const std::string& file, const Scenario& scenario, const VehicleParams& vehicle,
                  const CollisionWorld& world, CollisionMode mode, const FlightResult& r) {
  AtomicFileWriter writer(file);
  std::ofstream& out = writer.stream();
  const auto id = [&](size_t i) { return JsonString(world.object(i).id); };
  out << "{\n";
  out << "  \"scenario\": " << JsonString(scenario.name) << ",\n";
  out << "  \"vehicle\": " << JsonString(vehicle.name()) << ",\n";
  out << "  \"collision_mode\": " << JsonString(ToString(mode)) << ",\n";
  out << "  \"contact_tolerance_m\": " << FormatDouble(world.options().contact_tolerance) << ",\n";
  out << "  \"collision_backends\": " << JsonString(CollisionBackendDescription()) << ",\n";
  out << "  \"steps_simulated\": " << r.states.size() - 1 << ",\n";
  out << "  \"collided\": " << (r.contact ? "true" : "false") << ",\n";
  if (r.contact) {
    out << "  \"first_contact_time_s\": " << FormatDouble(r.contact->t) << ",\n";
    out << "  \"first_contact_obstacle\": " << id(r.contact->object) << ",\n";
    out << "  \"first_contact_point_m\": " << JsonVector(r.contact->point_W) << ",\n";
    out << "  \"first_contact_normal\": " << JsonVector(r.contact->normal_W) << ",\n";
  } else {
    out << "  \"first_contact_time_s\": null,\n  \"first_contact_obstacle\": null,\n";
    out << "  \"first_contact_point_m\": null,\n  \"first_contact_normal\": null,\n";
  }
  if (r.min_clearance) {
    out << "  \"min_clearance_m\": " << FormatDouble(r.min_clearance->distance) << ",\n";
    out << "  \"min_clearance_time_s\": " << FormatDouble(r.min_clearance_time) << ",\n";
    out << "  \"min_clearance_obstacle\": " << id(r.min_clearance->object) << "\n";
  } else {
    out << "  \"min_clearance_m\": null,\n  \"min_clearance_time_s\": null,\n";
    out << "  \"min_clearance_obstacle\": null\n";
  }
  out << "}\n";
  writer.Commit();
}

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
  std::vector<int> command_lines;
  const std::vector<Command<double>> commands = ReadCommands(args.commands, &command_lines);

  SimulationOptions options;
  options.dt = args.dt;
  options.delay_steps = args.delay_steps;
  options.dynamics.max_substep = args.max_substep;
  if (args.scenario.empty() && (!args.summary.empty() || args.collision != "swept")) {
    throw InputError("--summary and --collision need --scenario");
  }
  const CollisionMode mode = ParseCollisionMode(args.collision);
  std::optional<Scenario> scenario;
  std::unique_ptr<CollisionWorld> world;
  FlightResult flight;
  // The commands as the delay applies them: flown, and written into the log with their states.
  const std::vector<Command<double>> applied = ApplyDelay(commands, options.delay_steps);
  if (!args.scenario.empty()) {
    scenario = LoadScenario(args.scenario);
    world = std::make_unique<CollisionWorld>(WorldObjects(*scenario), vehicle);
    flight = FlyThroughWorld(vehicle, initial, applied, options, *world, mode,
                             !args.continue_after_contact);
  } else {
    SimulationOptions undelayed = options;
    undelayed.delay_steps = 0;
    flight.states = SimulateOpenLoop(vehicle, initial, applied, undelayed);
  }
  const std::vector<QuadState<double>>& states = flight.states;
  for (size_t k = 0; k < states.size(); ++k) {
    const QuadState<double>& s = states[k];
    if (!(s.p_WB.allFinite() && s.v_WB.allFinite() && s.w_WB_B.allFinite() &&
          s.q_WB.coeffs().allFinite())) {
      // State k follows the command applied over step k - 1: name it, and every other input.
      std::string flying;
      const long logged = static_cast<long>(k) - 1 - args.delay_steps;
      if (k == 0)
        flying = "before any command";
      else if (logged < 0)
        flying = "before the first command acts (--delay-steps " +
                 std::to_string(args.delay_steps) + ")";
      else
        flying =
            "flying its line " + std::to_string(command_lines[static_cast<size_t>(logged)]) +
            (args.delay_steps ? " (--delay-steps " + std::to_string(args.delay_steps) + ")" : "");
      throw InputError(
          args.commands + ": the simulation diverged (non-finite state) at step " +
          std::to_string(k) + ", t = " + FormatDouble(static_cast<double>(k) * args.dt) + " s, " +
          flying + ", with vehicle " + vehicle.source() + " from initial state " +
          (args.initial.empty() ? "at rest (default)" : args.initial) + "; nothing written");
    }
  }
  WriteTrajectory(args.out, states, args.dt, vehicle);
  if (!args.log_out.empty()) {
    // A log records the commands as sent: with --delay-steps they act later, as on a real drone
    // (dodgebench fit --command-delay identifies that delay).
    LogSignals columns{false, false, false, false, false, false};
    for (const std::string& c : args.log_columns) {
      bool* flag = c == "position"        ? &columns.position
                   : c == "attitude"      ? &columns.attitude
                   : c == "velocity"      ? &columns.velocity
                   : c == "body_rates"    ? &columns.body_rates
                   : c == "motor_speeds"  ? &columns.motor_speeds
                   : c == "accelerometer" ? &columns.accelerometer
                                          : nullptr;
      if (flag == nullptr)
        throw InputError("--log-columns: unknown group '" + c +
                         "' (position, attitude, velocity, body_rates, motor_speeds, "
                         "accelerometer)");
      *flag = true;
    }
    WriteFlightLog(args.log_out, states, commands, args.dt,
                   LogNoise{args.log_noise[0], args.log_noise[1], args.log_noise[2],
                            args.log_noise[3], args.log_noise.size() > 4 ? args.log_noise[4] : 0.0},
                   args.seed, columns, &vehicle.dynamics());
  }
  if (!args.summary.empty()) WriteSummary(args.summary, *scenario, vehicle, *world, mode, flight);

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
  const size_t steps = states.size() - 1;
  std::printf("simulated %zu steps of %.4g s = %.4g s (action delay %d steps, sub-step %.4g s)\n",
              steps, args.dt, static_cast<double>(steps) * args.dt, args.delay_steps,
              args.max_substep);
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
  if (scenario) {
    std::printf("world     %s: %zu objects, collision mode %s\n", scenario->name.c_str(),
                world->num_objects(), ToString(mode));
    if (flight.contact) {
      const Contact& c = *flight.contact;
      std::printf("contact   with '%s' at t = %.4f s, point (%.3f, %.3f, %.3f) m%s\n",
                  world->object(c.object).id.c_str(), c.t, c.point_W.x(), c.point_W.y(),
                  c.point_W.z(), args.continue_after_contact ? "" : " (stopped there)");
    } else {
      std::printf("contact   none\n");
    }
    if (flight.min_clearance) {
      std::printf("clearance min %.4f m to '%s' at t = %.4f s\n", flight.min_clearance->distance,
                  world->object(flight.min_clearance->object).id.c_str(),
                  flight.min_clearance_time);
    }
  }
  std::printf("wrote     %s (%zu rows)%s%s\n", args.out.c_str(), states.size(),
              args.summary.empty() ? "" : " and ", args.summary.c_str());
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
  sub->add_option("--scenario", args->scenario,
                  "Scenario YAML: fly through its world and check contact on every step");
  sub->add_option("--collision", args->collision, "Collision mode: swept, body or point")
      ->capture_default_str();
  sub->add_option("--summary", args->summary,
                  "JSON file for the flight's verdict (contact, clearance); needs --scenario");
  sub->add_option(
      "--log-out", args->log_out,
      "Also write a flight log (state + the command sent at each row) for dodgebench fit");
  sub->add_option("--log-noise", args->log_noise,
                  "Sensor noise std devs in the log: position,velocity,body_rates,motor_speeds"
                  "[,accelerometer]")
      ->delimiter(',')
      ->expected(4, 5);
  sub->add_option("--log-columns", args->log_columns,
                  "Signal groups in the log (default position,attitude,velocity,body_rates,"
                  "motor_speeds; also accelerometer)")
      ->delimiter(',');
  sub->add_option("--seed", args->seed, "Seed of the log noise")->capture_default_str();
  sub->add_flag("--continue-after-contact", args->continue_after_contact,
                "Fly every command even after the first contact (default: stop there)");
  sub->callback([args] { RunSimulate(*args); });
}

}  // namespace dodge::cli
