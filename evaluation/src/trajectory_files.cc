#include "dodge/evaluation/trajectory_files.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "dodge/evaluation/csv.h"
#include "dodge/physics/errors.h"
#include "dodge/yaml/yaml_reader.h"

namespace dodge {

namespace {

const std::vector<std::string> kCtbrHeader = {"thrust", "wx", "wy", "wz"};
const std::vector<std::string> kRotorHeader = {"rotor_thrust_0", "rotor_thrust_1", "rotor_thrust_2",
                                               "rotor_thrust_3"};

}  // namespace

QuadState<double> ParseInitialState(const std::string& yaml, const std::string& source,
                                    const VehicleParams& vehicle) {
  const YAML::Node doc = YamlFields::ParseDocument(yaml, source);
  QuadState<double> s;
  if (!doc.IsDefined() || doc.IsNull()) return s;  // an empty file means all defaults
  YamlFields f(doc, source);
  s.p_WB = f.Vector<3>("position", Eigen::Vector3d::Zero());
  const Eigen::Vector4d q = f.Vector<4>("orientation_wxyz", Eigen::Vector4d(1, 0, 0, 0));
  if (std::abs(q.norm() - 1.0) > 1e-3) {
    std::ostringstream found;
    found << "length " << q.norm();
    f.Fail("orientation_wxyz", "a unit quaternion [w, x, y, z]", found.str());
  }
  s.q_WB = Eigen::Quaterniond(q(0), q(1), q(2), q(3)).normalized();
  s.v_WB = f.Vector<3>("velocity", Eigen::Vector3d::Zero());
  s.w_WB_B = f.Vector<3>("body_rates", Eigen::Vector3d::Zero());
  if (f.Has("motor_speeds") && f.Raw("motor_speeds").IsScalar()) {
    const std::string word = f.String("motor_speeds");
    if (word != "hover")
      f.Fail("motor_speeds", "4 speeds in rad/s or the word 'hover'", "'" + word + "'");
    s.motor_speeds = vehicle.HoverMotorSpeeds();
  } else {
    s.motor_speeds = f.Vector<4>("motor_speeds", Eigen::Vector4d::Zero());
    for (int i = 0; i < 4; ++i) {
      if (s.motor_speeds(i) < 0.0) {
        f.Fail("motor_speeds", "non-negative speeds in rad/s", FormatDouble(s.motor_speeds(i)));
      }
    }
  }
  f.Finish();
  return s;
}

QuadState<double> ReadInitialState(const std::string& file, const VehicleParams& vehicle) {
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open initial-state file");
  std::stringstream text;
  text << in.rdbuf();
  return ParseInitialState(text.str(), file, vehicle);
}

std::vector<Command<double>> ReadCommands(const std::string& file, std::vector<int>* lines) {
  const NumericTable table = ReadNumericCsv(file);
  const bool ctbr = table.header == kCtbrHeader;
  if (!ctbr && table.header != kRotorHeader) {
    std::string found;
    for (const auto& h : table.header) found += (found.empty() ? "" : ",") + h;
    throw InputError(file +
                     ": expected header 'thrust,wx,wy,wz' or "
                     "'rotor_thrust_0,rotor_thrust_1,rotor_thrust_2,rotor_thrust_3', found '" +
                     found + "'");
  }
  if (lines) *lines = table.row_lines;
  std::vector<Command<double>> commands;
  commands.reserve(table.rows.size());
  for (const auto& r : table.rows) {
    commands.push_back(
        ctbr ? Command<double>::Ctbr(r[0], Vector3<double>(r[1], r[2], r[3]))
             : Command<double>::RotorThrusts(Vector4<double>(r[0], r[1], r[2], r[3])));
  }
  return commands;
}

const std::vector<std::string>& TrajectoryHeader() {
  static const std::vector<std::string> header = {"t",
                                                  "px",
                                                  "py",
                                                  "pz",
                                                  "qw",
                                                  "qx",
                                                  "qy",
                                                  "qz",
                                                  "vx",
                                                  "vy",
                                                  "vz",
                                                  "wx",
                                                  "wy",
                                                  "wz",
                                                  "motor_speed_0",
                                                  "motor_speed_1",
                                                  "motor_speed_2",
                                                  "motor_speed_3",
                                                  "motor_thrust_0",
                                                  "motor_thrust_1",
                                                  "motor_thrust_2",
                                                  "motor_thrust_3"};
  return header;
}

void WriteTrajectory(const std::string& file, const std::vector<QuadState<double>>& states,
                     double dt, const VehicleParams& vehicle) {
  AtomicFileWriter writer(file);
  std::ofstream& out = writer.stream();
  const auto& header = TrajectoryHeader();
  for (size_t i = 0; i < header.size(); ++i) out << (i ? "," : "") << header[i];
  out << '\n';
  std::string line;
  for (size_t k = 0; k < states.size(); ++k) {
    const QuadState<double>& s = states[k];
    const Vector4<double> thrust = MotorThrusts(vehicle.dynamics(), s);
    const double values[] = {static_cast<double>(k) * dt,
                             s.p_WB.x(),
                             s.p_WB.y(),
                             s.p_WB.z(),
                             s.q_WB.w(),
                             s.q_WB.x(),
                             s.q_WB.y(),
                             s.q_WB.z(),
                             s.v_WB.x(),
                             s.v_WB.y(),
                             s.v_WB.z(),
                             s.w_WB_B.x(),
                             s.w_WB_B.y(),
                             s.w_WB_B.z(),
                             s.motor_speeds(0),
                             s.motor_speeds(1),
                             s.motor_speeds(2),
                             s.motor_speeds(3),
                             thrust(0),
                             thrust(1),
                             thrust(2),
                             thrust(3)};
    line.clear();
    for (size_t i = 0; i < std::size(values); ++i) {
      if (i) line += ',';
      line += FormatDouble(values[i]);
    }
    out << line << '\n';
  }
  writer.Commit();
}

}  // namespace dodge
