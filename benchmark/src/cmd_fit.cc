// `dodgebench fit`: fits vehicle parameters either to flight logs (`--log`, multiple shooting
// through the model) or to a static thrust-stand table (`--thrust-stand`), and writes the
// fitted vehicle with its provenance and a report.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>

#include "commands.h"
#include "dodge/evaluation/csv.h"
#include "dodge/evaluation/sysid_files.h"
#include "dodge/physics/errors.h"
#include "dodge/physics/vehicle.h"
#include "git_commit.h"

namespace dodge::cli {

namespace {

struct FitArgs {
  std::vector<std::string> logs;
  std::vector<std::string> fix;
  std::vector<std::string> also;
  double holdout = 0.2;
  int window = 25;
  std::string thrust_stand;
  std::string vehicle;
  std::string out;
  std::string report;
  std::string terms = "full";
  std::string date;                 // default: today (UTC)
  std::string command_delay = "0";  // steps, or "auto"
  int max_delay = 4;
};

// The log as the model must see it when commands act `delay` rows after they were logged:
// row k keeps its state and gets the command of row k - delay (the first rows are dropped).
std::vector<LogSample> DelayCommands(const std::vector<LogSample>& log, int delay) {
  if (delay == 0) return log;
  std::vector<LogSample> out;
  for (size_t k = static_cast<size_t>(delay); k < log.size(); ++k) {
    LogSample s = log[k];
    s.command = log[k - static_cast<size_t>(delay)].command;
    out.push_back(s);
  }
  return out;
}

std::string Today() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buffer[16];
  std::strftime(buffer, sizeof(buffer), "%Y-%m-%d", &utc);
  return buffer;
}

std::string Sci(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.6g", x);
  return buffer;
}

// The initial vehicle's YAML with some fields replaced and a provenance block, re-read so that
// the result passes every check a vehicle file must.
VehicleParams FittedVehicle(const VehicleParams& initial, YAML::Node changes,
                            const std::string& method, const std::string& inputs,
                            const std::string& date) {
  YAML::Node doc = YAML::Load(initial.ToYaml());
  for (const auto& entry : changes) doc[entry.first.Scalar()] = entry.second;
  YAML::Node provenance;
  provenance["method"] = method;
  provenance["inputs"] = inputs;
  provenance["initial_vehicle"] = initial.source();
  provenance["date"] = date.empty() ? Today() : date;
  provenance["dodgebench"] = std::string(DODGE_VERSION) + " " + DODGE_GIT_COMMIT;
  doc["provenance"] = provenance;
  std::ostringstream text;
  text << doc;
  try {
    return VehicleParams::FromYaml(text.str(), "fitted vehicle");
  } catch (const InputError& e) {
    throw InputError(std::string("the fit does not give a valid vehicle (check the initial "
                                 "vehicle's ranges): ") +
                     e.what() + "; nothing written");
  }
}

void WriteText(const std::string& file, const std::string& text) {
  AtomicFileWriter writer(file);
  writer.stream() << text;
  writer.Commit();
}

void RunLogFit(const FitArgs& args) {
  const VehicleParams initial = VehicleParams::Load(args.vehicle);
  if (!(args.holdout >= 0.0 && args.holdout < 1.0)) {
    throw InputError("--holdout: expected a share in [0, 1)");
  }
  std::vector<SysIdParameter> free = AllSysIdParameters();
  for (const std::string& name : args.fix) {
    if (name == "mass") continue;  // always given
    const auto it = std::find_if(free.begin(), free.end(),
                                 [&](SysIdParameter p) { return name == ToString(p); });
    if (it == free.end()) {
      std::string known = "mass";
      for (const SysIdParameter p : AllSysIdParameters()) known += std::string(", ") + ToString(p);
      throw InputError("--fix: unknown parameter '" + name + "' (" + known + ")");
    }
    free.erase(it);
  }
  std::vector<SysIdParameter> requested;  // --also: fitted, or refused, never dropped
  for (const std::string& name : args.also) {
    const std::vector<SysIdParameter> extra = ExtraSysIdParameters();
    const auto it = std::find_if(extra.begin(), extra.end(),
                                 [&](SysIdParameter p) { return name == ToString(p); });
    if (it == extra.end()) {
      std::string known;
      for (const SysIdParameter p : extra)
        known += (known.empty() ? "" : ", ") + std::string(ToString(p));
      throw InputError("--also: unknown parameter '" + name + "' (" + known + ")");
    }
    requested.push_back(*it);
  }
  // Each log: the first (1 - holdout) for the fit, the rest for validation.
  std::vector<std::vector<LogSample>> fit_part, check_part;
  size_t rows = 0;
  LogSignals signals;
  for (size_t i = 0; i < args.logs.size(); ++i) {
    const std::string& file = args.logs[i];
    LogSignals these;
    const std::vector<LogSample> log = ReadFlightLog(file, &these, &initial);
    if (i == 0) signals = these;
    if (!(these == signals))
      throw InputError(file + ": carries " + these.Describe() + ", but " + args.logs[0] +
                       " carries " + signals.Describe() +
                       " (one fit needs logs with the same "
                       "signals)");
    if (!log.empty() && !fit_part.empty() && !fit_part[0].empty() &&
        log.front().command.kind != fit_part[0].front().command.kind)
      throw InputError(file + ": its command columns differ from " + args.logs[0] + "'s");
    rows += log.size();
    const size_t cut =
        static_cast<size_t>(std::lround(static_cast<double>(log.size()) * (1.0 - args.holdout)));
    fit_part.emplace_back(log.begin(), log.begin() + static_cast<long>(cut));
    check_part.emplace_back(log.begin() + static_cast<long>(cut), log.end());
  }
  // What these signals can determine: of the default parameters, those they cannot are kept at
  // their initial values, and said so; those asked for with --also are fitted or refused.
  const Command<double>::Kind kind = fit_part.empty() || fit_part[0].empty()
                                         ? Command<double>::Kind::kCollectiveThrustBodyRates
                                         : fit_part[0].front().command.kind;
  std::string kept_note;
  for (auto it = free.begin(); it != free.end();) {
    const std::string why = SignalsCannotDetermine(*it, signals, kind);
    if (why.empty()) {
      ++it;
      continue;
    }
    kept_note +=
        std::string("- ") + ToString(*it) + ": kept at the initial value; it " + why + "\n";
    it = free.erase(it);
  }
  free.insert(free.end(), requested.begin(), requested.end());
  std::printf("logs carry: %s; %s commands\n", signals.Describe().c_str(),
              kind == Command<double>::Kind::kRotorThrusts ? "rotor-thrust"
                                                           : "collective-thrust + body-rate");
  if (!kept_note.empty()) std::printf("%s", kept_note.c_str());
  SysIdOptions options;
  options.window_steps = args.window;
  options.signals = signals;
  const auto started = std::chrono::steady_clock::now();
  // The command delay: given, or the one whose fit explains the logs best (weighted residuals).
  std::vector<int> delays;
  if (args.command_delay == "auto") {
    if (args.max_delay < 0 || args.max_delay > 50)
      throw InputError("--max-delay: expected 0 to 50 steps");
    for (int d = 0; d <= args.max_delay; ++d) delays.push_back(d);
  } else {
    try {
      size_t used = 0;
      const int d = std::stoi(args.command_delay, &used);
      if (used != args.command_delay.size() || d < 0) throw std::invalid_argument("");
      delays.push_back(d);
    } catch (const std::exception&) {
      throw InputError("--command-delay: expected a number of steps >= 0 or 'auto', found '" +
                       args.command_delay + "'");
    }
  }
  // Logs too short for one window are named here, where their files are known.
  const size_t window_rows = static_cast<size_t>(std::max(args.window, 0)) + 1;
  const size_t dropped = static_cast<size_t>(delays.front());  // DelayCommands drops these
  if (args.window >= 1 && std::none_of(fit_part.begin(), fit_part.end(), [&](const auto& part) {
        return part.size() >= dropped + window_rows;
      })) {
    std::string lengths;
    for (size_t i = 0; i < args.logs.size(); ++i) {
      const size_t n = fit_part[i].size() + check_part[i].size();
      lengths += (i ? ", " : "") + args.logs[i] + " has " + std::to_string(n) +
                 (n == 1 ? " row (" : " rows (") + std::to_string(fit_part[i].size()) +
                 " for the fit)";
    }
    throw InputError(
        "--log: expected a log with at least " + std::to_string(dropped + window_rows) +
        " rows for the fit (one window of " + std::to_string(window_rows) + " rows, --window " +
        std::to_string(args.window) +
        (dropped ? ", after the command delay of " + std::to_string(dropped) : "") +
        "; --holdout " + FormatDouble(args.holdout) + " is kept out), found: " + lengths);
  }
  auto shifted = [](const std::vector<std::vector<LogSample>>& logs, int d) {
    std::vector<std::vector<LogSample>> out;
    for (const auto& l : logs) out.push_back(DelayCommands(l, d));
    return out;
  };
  std::optional<SysIdResult> best;
  int delay = delays.front();
  double best_cost = 1e300;
  std::string delay_table;
  for (int d : delays) {
    double cost = 1e300;
    std::optional<SysIdResult> fit;
    std::string note;
    try {
      fit = FitFlightLogs(shifted(fit_part, d), initial, free, options);
      const auto sq = [](double x) { return x * x; };
      cost = sq(fit->rms_position / options.position_sigma) +
             sq(fit->rms_velocity / options.velocity_sigma) +
             sq(fit->rms_body_rate / options.body_rate_sigma) +
             sq(fit->rms_motor_speed / options.motor_speed_sigma) +
             sq(fit->rms_accelerometer / options.accelerometer_sigma);
    } catch (const InputError& e) {
      if (delays.size() == 1) throw;
      note = std::string(" (no fit: ") + e.what() + ")";
    }
    if (delays.size() > 1) {
      delay_table +=
          "| " + std::to_string(d) + " | " + (fit ? Sci(cost) : std::string("-")) + note + " |\n";
      std::fprintf(stderr, "command delay %d steps: weighted residual %s\n", d,
                   fit ? Sci(cost).c_str() : "-");
    }
    if (fit && cost < best_cost) {
      best_cost = cost;
      best = fit;
      delay = d;
    }
  }
  if (!best)
    throw InputError("--command-delay auto: no delay from 0 to " + std::to_string(args.max_delay) +
                     " gives a fit");
  const SysIdResult r = *best;
  fit_part = shifted(fit_part, delay);
  check_part = shifted(check_part, delay);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  // Every field a log fit can touch, from the fitted model (unchanged ones equal the initial).
  if (!initial.dynamics().inertia.isDiagonal()) {
    throw InputError("--log: fitting a vehicle with off-diagonal inertia is not supported");
  }
  const auto list = [](const auto& v) {
    YAML::Node node(YAML::NodeType::Sequence);
    for (int i = 0; i < v.size(); ++i) node.push_back(FormatDouble(v(i)));
    return node;
  };
  YAML::Node changes;
  changes["thrust_map"] = list(r.dynamics.thrust_map);
  changes["motor_time_constant"] = FormatDouble(r.dynamics.motor_time_constant);
  changes["yaw_torque_coefficient"] = FormatDouble(r.dynamics.yaw_torque_coefficient);
  changes["inertia"] = list(Eigen::Vector3d(r.dynamics.inertia.diagonal()));
  changes["drag_linear"] = list(r.dynamics.drag_linear);
  changes["drag_cubic"] = list(r.dynamics.drag_cubic);
  changes["motor_speed_range"] =
      list(Eigen::Vector2d(r.dynamics.motor_speed_min, r.dynamics.motor_speed_max));
  changes["rate_controller_gain"] = list(r.dynamics.rate_gain);
  std::string inputs;
  for (const auto& f : args.logs) inputs += (inputs.empty() ? "" : ", ") + f;
  const VehicleParams fitted = FittedVehicle(
      initial, changes, "flight-log fit (multiple shooting), dodgebench fit", inputs, args.date);
  WriteText(args.out, "# Fitted by dodgebench fit from " + inputs + "\n" + fitted.ToYaml());

  std::ostringstream report;
  report << "# Flight-log fit\n\n- logs: `" << inputs << "` (" << rows << " rows; the last "
         << 100 * args.holdout << " % of each held out)\n- initial vehicle: `" << initial.source()
         << "`\n- " << r.windows << " windows of " << args.window << " rows, " << r.iterations
         << " iterations, " << Sci(seconds) << " s\n- command delay: " << delay << " steps ("
         << (delays.size() > 1 ? "the best of 0 to " + std::to_string(args.max_delay) +
                                     "; run with --action-delay " + std::to_string(delay)
                               : std::string("given"))
         << ")\n- signals: " << signals.Describe() << "\n\n";
  if (!kept_note.empty()) report << "Not determined by these signals:\n\n" << kept_note << "\n";
  if (delays.size() > 1)
    report << "| command delay (steps) | weighted residual |\n|---|---|\n" << delay_table << "\n";
  report << "| parameter | initial | fitted | standard error |\n|---|---|---|---|\n";
  for (const SysIdEstimate& e : r.estimates) {
    report << "| " << ToString(e.parameter) << " | " << Sci(e.initial) << " | "
           << Sci(e.fitted.value) << " | " << Sci(e.fitted.standard_error) << " |\n";
  }
  std::string rms;
  const auto add_rms = [&](bool on, const char* name, double value, const char* unit) {
    if (on) rms += (rms.empty() ? "" : ", ") + std::string(name) + " " + Sci(value) + " " + unit;
  };
  add_rms(signals.position, "position", r.rms_position, "m");
  add_rms(signals.velocity, "velocity", r.rms_velocity, "m/s");
  add_rms(signals.body_rates, "body rates", r.rms_body_rate, "rad/s");
  add_rms(signals.motor_speeds, "motor speeds", r.rms_motor_speed, "rad/s");
  add_rms(signals.accelerometer, "accelerometer", r.rms_accelerometer, "m/s^2");
  report << "\nResidual RMS (one window step ahead and beyond): " << rms << ".\n\n";
  // The motor speed limits show only where a log reaches them.
  const bool fits_limits = std::any_of(free.begin(), free.end(), [](SysIdParameter p) {
    return p == SysIdParameter::kMotorSpeedMin || p == SysIdParameter::kMotorSpeedMax;
  });
  if (signals.motor_speeds && !fits_limits) {
    double lowest = 1e300, highest = 0;
    for (const auto& part : fit_part)
      for (const LogSample& s : part) {
        highest = std::max(highest, s.state.motor_speeds.maxCoeff());
        lowest = std::min(lowest, s.state.motor_speeds.minCoeff());
      }
    report << "Motor speed limits are kept (fit them with --also motor_speed_min,motor_speed_max "
              "when the log reaches them): logged speeds "
           << Sci(lowest) << " to " << Sci(highest) << " rad/s, the vehicle's range "
           << Sci(initial.dynamics().motor_speed_min) << " to "
           << Sci(initial.dynamics().motor_speed_max) << " rad/s.\n\n";
  }
  if (!signals.position) {
    report << "Validation (open-loop position error on the held-out segments): not possible, the "
              "logs carry no position.\n";
  } else {
    report << "Validation on the held-out segments (mean open-loop position error):\n\n"
           << "| horizon | initial vehicle | fitted vehicle |\n|---|---|---|\n";
  }
  for (const double horizon : {0.5, 2.0}) {
    if (!signals.position) break;
    double before = 0, after = 0;
    int n = 0;
    for (const auto& part : check_part) {
      const double a = MeanOpenLoopError(part, initial.dynamics(), horizon, 0.5, options.dynamics);
      const double b = MeanOpenLoopError(part, r.dynamics, horizon, 0.5, options.dynamics);
      if (a < 0 || b < 0) continue;
      before += a;
      after += b;
      ++n;
    }
    report << "| " << horizon << " s | "
           << (n ? Sci(before / n) + " m" : std::string("(held-out part too short)")) << " | "
           << (n ? Sci(after / n) + " m" : std::string("")) << " |\n";
  }
  std::printf("%s", report.str().c_str());
  if (!args.report.empty()) WriteText(args.report, report.str());
  std::printf("\nwrote %s%s%s\n", args.out.c_str(), args.report.empty() ? "" : " and ",
              args.report.c_str());
}

void RunFit(const FitArgs& args) {
  if (args.logs.empty() == args.thrust_stand.empty()) {
    throw InputError("give either --log (one or more) or --thrust-stand");
  }
  if (!args.logs.empty()) {
    RunLogFit(args);
    return;
  }
  if (args.terms != "full" && args.terms != "quadratic") {
    throw InputError("--thrust-terms: expected 'full' or 'quadratic', found '" + args.terms + "'");
  }
  const VehicleParams initial = VehicleParams::Load(args.vehicle);
  const std::vector<ThrustStandSample> table = ReadThrustStandTable(args.thrust_stand);
  // The fit's own messages do not know the table's file.
  const ThrustStandFit fit = [&] {
    try {
      return FitThrustStand(table,
                            args.terms == "full" ? ThrustTerms::kFull : ThrustTerms::kQuadratic);
    } catch (const InputError& e) {
      throw InputError(args.thrust_stand + ": " + e.what());
    }
  }();

  YAML::Node changes;
  YAML::Node map(YAML::NodeType::Sequence);
  map.push_back(FormatDouble(fit.c0.value));
  map.push_back(FormatDouble(fit.c1.value));
  map.push_back(FormatDouble(fit.c2.value));
  changes["thrust_map"] = map;
  if (fit.yaw_torque_coefficient) {
    changes["yaw_torque_coefficient"] = FormatDouble(fit.yaw_torque_coefficient->value);
  }
  const VehicleParams fitted = FittedVehicle(
      initial, changes, "thrust-stand fit (" + args.terms + " thrust map), dodgebench fit",
      args.thrust_stand, args.date);
  WriteText(args.out,
            "# Fitted by dodgebench fit from " + args.thrust_stand + "\n" + fitted.ToYaml());
  const auto& d0 = initial.dynamics();
  std::ostringstream report;
  report << "# Thrust-stand fit\n\n"
         << "- table: `" << args.thrust_stand << "` (" << fit.samples << " rows)\n"
         << "- initial vehicle: `" << initial.source() << "`\n"
         << "- thrust map: " << args.terms << "\n\n"
         << "| parameter | initial | fitted | standard error |\n|---|---|---|---|\n"
         << "| c0 (N/(rad/s)^2) | " << Sci(d0.thrust_map(0)) << " | " << Sci(fit.c0.value) << " | "
         << Sci(fit.c0.standard_error) << " |\n"
         << "| c1 (N/(rad/s)) | " << Sci(d0.thrust_map(1)) << " | " << Sci(fit.c1.value) << " | "
         << Sci(fit.c1.standard_error) << " |\n"
         << "| c2 (N) | " << Sci(d0.thrust_map(2)) << " | " << Sci(fit.c2.value) << " | "
         << Sci(fit.c2.standard_error) << " |\n";
  if (fit.yaw_torque_coefficient) {
    report << "| yaw torque coefficient (m) | " << Sci(d0.yaw_torque_coefficient) << " | "
           << Sci(fit.yaw_torque_coefficient->value) << " | "
           << Sci(fit.yaw_torque_coefficient->standard_error) << " |\n";
  }
  report << "\nResidual RMS: thrust " << Sci(fit.thrust_rms) << " N";
  if (fit.torque_rms) report << ", torque " << Sci(*fit.torque_rms) << " N m";
  report << ".\n\nNot determined by a static table (kept from the initial vehicle): motor time "
            "constant, inertia, drag, rate-controller gains"
         << (fit.yaw_torque_coefficient ? "" : ", yaw torque coefficient (no torque column)")
         << ".\n";
  std::printf("%s", report.str().c_str());
  if (!args.report.empty()) WriteText(args.report, report.str());
  std::printf("\nwrote %s%s%s\n", args.out.c_str(), args.report.empty() ? "" : " and ",
              args.report.c_str());
}

}  // namespace

void AddFit(CLI::App* app) {
  auto args = std::make_shared<FitArgs>();
  CLI::App* sub = app->add_subcommand(
      "fit", "Fit vehicle parameters to flight logs or to a thrust-stand table");
  sub->add_option("--log", args->logs,
                  "Flight log CSV (repeatable); columns: docs/reference/fit.md");
  sub->add_option("--also", args->also,
                  "Also fit these (comma-separated): c1, c2, drag_cubic_x, drag_cubic_y, "
                  "drag_cubic_z, motor_speed_min, motor_speed_max")
      ->delimiter(',');
  sub->add_option("--fix", args->fix, "Parameters to keep (comma-separated; mass is always kept)")
      ->delimiter(',');
  sub->add_option("--holdout", args->holdout, "Share of each log held out for validation")
      ->capture_default_str();
  sub->add_option("--window", args->window, "Rows per shooting window")->capture_default_str();
  sub->add_option("--thrust-stand", args->thrust_stand,
                  "Thrust-stand CSV: speed_rad_s,thrust_n[,torque_nm], one rotor per row");
  sub->add_option("--vehicle", args->vehicle, "Initial vehicle: preset or YAML file")->required();
  sub->add_option("--out", args->out, "Fitted vehicle YAML to write")->required();
  sub->add_option("--report", args->report, "Markdown report to write");
  sub->add_option("--thrust-terms", args->terms, "full (c0 w^2 + c1 w + c2) or quadratic (c0 w^2)")
      ->capture_default_str();
  sub->add_option("--date", args->date, "Date written into the provenance (default: today, UTC)");
  sub->add_option(
         "--command-delay", args->command_delay,
         "Steps between a logged command and its effect, or 'auto' (the best of 0 .. --max-delay)")
      ->capture_default_str();
  sub->add_option("--max-delay", args->max_delay, "Largest delay tried by --command-delay auto")
      ->capture_default_str();
  sub->callback([args] { RunFit(*args); });
}

}  // namespace dodge::cli
