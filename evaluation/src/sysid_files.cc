#include "dodge/evaluation/sysid_files.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <sstream>
#include <tuple>

#include "dodge/evaluation/csv.h"
#include "dodge/evaluation/trajectory_files.h"
#include "dodge/physics/errors.h"

namespace dodge {

namespace {

// rad/s no rotor reaches; above it, speeds are rpm far more often than real.
constexpr double kMaxPlausibleSpeed = 20000.0;

// A measured value within its physical range (as scenario numbers are, docs/formats.md).
void InRange(const std::string& where, const std::string& column, double value, double max_abs,
             const char* unit) {
  if (!(std::abs(value) <= max_abs))
    throw InputError(where + "'" + column + "': expected a number in [" + FormatDouble(-max_abs) +
                     ", " + FormatDouble(max_abs) + "] (" + unit + "), found " +
                     FormatDouble(value));
}

}  // namespace

std::vector<ThrustStandSample> ReadThrustStandTable(const std::string& file) {
  const NumericTable table = ReadNumericCsv(file);
  const std::vector<std::string> base = {"speed_rad_s", "thrust_n"};
  const std::vector<std::string> with_torque = {"speed_rad_s", "thrust_n", "torque_nm"};
  const bool torque = table.header == with_torque;
  if (!torque && table.header != base) {
    throw InputError(file +
                     ": expected header 'speed_rad_s,thrust_n' or "
                     "'speed_rad_s,thrust_n,torque_nm'");
  }
  if (table.rows.empty())
    throw InputError(file + ": no measurements, expected one row per measurement after the header");
  std::vector<ThrustStandSample> out;
  for (size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    const std::string where = file + ":" + std::to_string(table.row_lines[r]) + ": column ";
    if (row[0] < 0.0) throw InputError(where + "'speed_rad_s': expected a speed >= 0");
    if (row[0] > kMaxPlausibleSpeed) {
      throw InputError(where + "'speed_rad_s': " + FormatDouble(row[0]) +
                       " rad/s is implausible for a rotor (rpm? divide by 9.549)");
    }
    InRange(where, "thrust_n", row[1], 1e4, "N");
    if (torque) InRange(where, "torque_nm", row[2], 1e3, "N m");
    ThrustStandSample s;
    s.speed = row[0];
    s.thrust = row[1];
    if (torque) s.torque = row[2];
    s.line = table.row_lines[r];
    out.push_back(s);
  }
  return out;
}

namespace {

// The signal groups of a flight log and their columns.
struct SignalGroup {
  const char* name;
  std::vector<std::string> columns;
  bool LogSignals::*flag;
};
const std::vector<SignalGroup>& SignalGroups() {
  static const std::vector<SignalGroup> groups = {
      {"position", {"px", "py", "pz"}, &LogSignals::position},
      {"attitude", {"qw", "qx", "qy", "qz"}, &LogSignals::attitude},
      {"velocity", {"vx", "vy", "vz"}, &LogSignals::velocity},
      {"body rates", {"wx", "wy", "wz"}, &LogSignals::body_rates},
      {"motor speeds",
       {"motor_speed_0", "motor_speed_1", "motor_speed_2", "motor_speed_3"},
       &LogSignals::motor_speeds},
      {"accelerometer", {"ax", "ay", "az"}, &LogSignals::accelerometer},
  };
  return groups;
}

}  // namespace

std::vector<LogSample> ReadFlightLog(const std::string& file, LogSignals* signals_out,
                                     const VehicleParams* vehicle) {
  const NumericTable table = ReadNumericCsv(file);
  std::map<std::string, size_t> column;
  for (size_t i = 0; i < table.header.size(); ++i) column[table.header[i]] = i;
  // Each signal group is there whole or not at all.
  LogSignals signals;
  std::string missing;
  for (const SignalGroup& g : SignalGroups()) {
    size_t present = 0;
    std::string lacking;
    for (const auto& name : g.columns) {
      if (column.count(name))
        ++present;
      else
        lacking += (lacking.empty() ? "" : ", ") + name;
    }
    signals.*g.flag = present == g.columns.size();
    if (present > 0 && present < g.columns.size())
      missing += (missing.empty() ? "" : "; ") + std::string(g.name) + " is incomplete, missing " +
                 lacking;
  }
  if (column.count("t") == 0) missing += std::string(missing.empty() ? "" : "; ") + "t";
  const std::vector<std::string> ctbr = {"cmd_thrust", "cmd_wx", "cmd_wy", "cmd_wz"};
  const std::vector<std::string> rotor = {"cmd_rotor_thrust_0", "cmd_rotor_thrust_1",
                                          "cmd_rotor_thrust_2", "cmd_rotor_thrust_3"};
  const auto has_all = [&](const std::vector<std::string>& names) {
    return std::all_of(names.begin(), names.end(),
                       [&](const std::string& n) { return column.count(n) > 0; });
  };
  const bool use_ctbr = has_all(ctbr);
  if (!use_ctbr && !has_all(rotor)) {
    missing += std::string(missing.empty() ? "" : "; ") +
               "the commands cmd_thrust,cmd_wx,cmd_wy,cmd_wz (or cmd_rotor_thrust_0..3)";
  }
  if (missing.empty() && signals == LogSignals{false, false, false, false, false, false})
    missing =
        "every signal: position (px,py,pz), attitude (qw..qz), velocity (vx..vz), body "
        "rates (wx..wz), motor speeds (motor_speed_0..3) or the accelerometer (ax,ay,az)";
  if (!missing.empty()) throw InputError(file + ": missing columns: " + missing);
  if ((signals.position || signals.velocity) && !signals.attitude)
    throw InputError(file +
                     ": missing columns: qw,qx,qy,qz (position and velocity are world-frame: "
                     "the fit needs the attitude with them)");
  if (table.rows.empty())
    throw InputError(file + ": no rows, expected one row per logged step after the header");
  const auto at = [&](size_t r, const std::string& name) { return table.rows[r][column[name]]; };
  // A small drone's rpm (10 000 - 20 000 at hover) can lie below any fixed limit in rad/s; its
  // vehicle's top speed tells them apart, with room for an initial guess that is a bit low.
  constexpr double kRpmFactor = 1.5;
  const double speed_limit =
      vehicle ? kRpmFactor * vehicle->dynamics().motor_speed_max : kMaxPlausibleSpeed;
  std::vector<LogSample> log;
  for (size_t r = 0; r < table.rows.size(); ++r) {
    const std::string where = file + ":" + std::to_string(table.row_lines[r]) + ": column ";
    LogSample s;
    s.t = at(r, "t");
    InRange(where, "t", s.t, 1e6, "s");
    // Every other signal within the range of any flight (positions within 100 km, speeds to
    // 1000 m/s, rates to 1000 rad/s, accelerations to 1000 m/s^2, rotor thrusts to 10 kN).
    for (const auto& [columns, limit, unit] :
         {std::tuple{"px py pz", 1e5, "m"}, std::tuple{"vx vy vz", 1e3, "m/s"},
          std::tuple{"wx wy wz cmd_wx cmd_wy cmd_wz", 1e3, "rad/s"},
          std::tuple{"ax ay az cmd_thrust", 1e3, "m/s^2"},
          std::tuple{"cmd_rotor_thrust_0 cmd_rotor_thrust_1 cmd_rotor_thrust_2 cmd_rotor_thrust_3",
                     1e4, "N"}}) {
      std::istringstream names(columns);
      for (std::string name; names >> name;)
        if (column.count(name)) InRange(where, name, at(r, name), limit, unit);
    }
    if (r > 0 && !(s.t > log.back().t)) {
      throw InputError(where + "'t': time must increase, " + FormatDouble(s.t) + " after " +
                       FormatDouble(log.back().t));
    }
    if (signals.position) s.state.p_WB = Eigen::Vector3d(at(r, "px"), at(r, "py"), at(r, "pz"));
    if (signals.attitude) {
      const Eigen::Vector4d q(at(r, "qw"), at(r, "qx"), at(r, "qy"), at(r, "qz"));
      if (std::abs(q.norm() - 1.0) > 1e-3) {
        throw InputError(where + "'qw'..'qz': expected a unit quaternion, length " +
                         FormatDouble(q.norm()));
      }
      s.state.q_WB = Eigen::Quaterniond(q(0), q(1), q(2), q(3)).normalized();
    }
    if (signals.velocity) s.state.v_WB = Eigen::Vector3d(at(r, "vx"), at(r, "vy"), at(r, "vz"));
    if (signals.body_rates) s.state.w_WB_B = Eigen::Vector3d(at(r, "wx"), at(r, "wy"), at(r, "wz"));
    if (signals.accelerometer) s.accel_B = Eigen::Vector3d(at(r, "ax"), at(r, "ay"), at(r, "az"));
    for (int i = 0; i < 4 && signals.motor_speeds; ++i) {
      const std::string name = "motor_speed_" + std::to_string(i);
      s.state.motor_speeds(i) = at(r, name);
      const double w = s.state.motor_speeds(i);
      if (w > kMaxPlausibleSpeed) {
        throw InputError(where + "'" + name + "': " + FormatDouble(w) +
                         " rad/s is implausible (rpm? divide by 9.549)");
      }
      if (w > speed_limit) {
        throw InputError(where + "'" + name + "': " + FormatDouble(w) + " looks like rpm, " +
                         "expected rad/s: above " + FormatDouble(kRpmFactor) + "x the top speed " +
                         FormatDouble(vehicle->dynamics().motor_speed_max) + " rad/s of vehicle " +
                         vehicle->source() +
                         " (rpm? divide by 9.549; or raise the vehicle's motor_speed_range)");
      }
    }
    if (use_ctbr) {
      s.command = Command<double>::Ctbr(
          at(r, "cmd_thrust"), Eigen::Vector3d(at(r, "cmd_wx"), at(r, "cmd_wy"), at(r, "cmd_wz")));
    } else {
      s.command = Command<double>::RotorThrusts(
          Eigen::Vector4d(at(r, rotor[0]), at(r, rotor[1]), at(r, rotor[2]), at(r, rotor[3])));
    }
    log.push_back(s);
  }
  if (signals.accelerometer && !log.empty()) {
    // A flying or resting drone's accelerometer reads about g in magnitude on average; a log in
    // units of g reads about 1.
    std::vector<double> norms;
    for (const LogSample& s : log) norms.push_back(s.accel_B.norm());
    std::nth_element(norms.begin(), norms.begin() + static_cast<long>(norms.size() / 2),
                     norms.end());
    const double median = norms[norms.size() / 2];
    if (median < 3.0)
      throw InputError(file + ": columns 'ax'..'az': median magnitude " + FormatDouble(median) +
                       " m/s^2, far below gravity's 9.81 (in g? multiply by 9.80665)");
  }
  if (log.size() >= 3) {
    std::vector<double> steps;
    for (size_t r = 1; r < log.size(); ++r) steps.push_back(log[r].t - log[r - 1].t);
    std::vector<double> sorted = steps;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2),
                     sorted.end());
    const double median = sorted[sorted.size() / 2];
    for (size_t r = 0; r < steps.size(); ++r) {
      if (steps[r] > 5.0 * median) {
        throw InputError(file + ":" + std::to_string(table.row_lines[r + 1]) +
                         ": column 't': a gap of " + FormatDouble(steps[r]) + " s (median step " +
                         FormatDouble(median) + " s); split the log there");
      }
    }
  }
  if (signals_out) *signals_out = signals;
  return log;
}

void WriteFlightLog(const std::string& file, const std::vector<QuadState<double>>& states,
                    const std::vector<Command<double>>& commands, double dt, const LogNoise& noise,
                    uint64_t seed, const LogSignals& signals,
                    const DynamicsParams<double>* dynamics) {
  if (signals.accelerometer && dynamics == nullptr)
    throw InputError("a log with the accelerometer needs the vehicle's model");
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  const bool ctbr = commands.empty() ||
                    commands.front().kind == Command<double>::Kind::kCollectiveThrustBodyRates;
  AtomicFileWriter writer(file);
  std::ofstream& out = writer.stream();
  out << "t";
  for (const SignalGroup& g : SignalGroups())
    if (signals.*g.flag)
      for (const auto& c : g.columns) out << "," << c;
  out << ","
      << (ctbr ? "cmd_thrust,cmd_wx,cmd_wy,cmd_wz"
               : "cmd_rotor_thrust_0,cmd_rotor_thrust_1,cmd_rotor_thrust_2,cmd_rotor_thrust_3")
      << "\n";
  for (size_t k = 0; k < states.size(); ++k) {
    const QuadState<double>& s = states[k];
    const Command<double>& c =
        commands.empty() ? Command<double>{} : commands[std::min(k, commands.size() - 1)];
    // The noise draws are the same whichever columns are written, so that a log with fewer
    // columns has the same numbers in those it keeps.
    std::vector<double> v = {static_cast<double>(k) * dt};
    Eigen::Vector3d p, vel, w, a;
    Eigen::Vector4d m;
    for (int i = 0; i < 3; ++i) p(i) = s.p_WB(i) + noise.position * n(rng);
    for (int i = 0; i < 3; ++i) vel(i) = s.v_WB(i) + noise.velocity * n(rng);
    for (int i = 0; i < 3; ++i) w(i) = s.w_WB_B(i) + noise.body_rate * n(rng);
    for (int i = 0; i < 4; ++i) m(i) = s.motor_speeds(i) + noise.motor_speed * n(rng);
    if (signals.accelerometer) {
      const Eigen::Vector3d f = SpecificForce_B(*dynamics, s);
      for (int i = 0; i < 3; ++i) a(i) = f(i) + noise.accelerometer * n(rng);
    }
    if (signals.position) v.insert(v.end(), {p.x(), p.y(), p.z()});
    if (signals.attitude) v.insert(v.end(), {s.q_WB.w(), s.q_WB.x(), s.q_WB.y(), s.q_WB.z()});
    if (signals.velocity) v.insert(v.end(), {vel.x(), vel.y(), vel.z()});
    if (signals.body_rates) v.insert(v.end(), {w.x(), w.y(), w.z()});
    if (signals.motor_speeds) v.insert(v.end(), {m(0), m(1), m(2), m(3)});
    if (signals.accelerometer) v.insert(v.end(), {a.x(), a.y(), a.z()});
    if (ctbr) {
      v.insert(v.end(), {c.collective_thrust, c.w_cmd_B.x(), c.w_cmd_B.y(), c.w_cmd_B.z()});
    } else {
      for (int i = 0; i < 4; ++i) v.push_back(c.rotor_thrusts(i));
    }
    for (size_t i = 0; i < v.size(); ++i) out << (i ? "," : "") << FormatDouble(v[i]);
    out << "\n";
  }
  writer.Commit();
}

}  // namespace dodge
