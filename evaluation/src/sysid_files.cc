#include "dodge/evaluation/sysid_files.h"

#include "dodge/evaluation/csv.h"
#include "dodge/physics/errors.h"

namespace dodge {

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
  std::vector<ThrustStandSample> out;
  for (size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    const std::string where = file + ":" + std::to_string(table.row_lines[r]) + ": column ";
    if (row[0] < 0.0) throw InputError(where + "'speed_rad_s': expected a speed >= 0");
    if (row[0] > 20000.0) {
      throw InputError(where + "'speed_rad_s': " + FormatDouble(row[0]) +
                       " rad/s is implausible for a rotor (rpm? divide by 9.549)");
    }
    ThrustStandSample s;
    s.speed = row[0];
    s.thrust = row[1];
    if (torque) s.torque = row[2];
    s.line = table.row_lines[r];
    out.push_back(s);
  }
  return out;
}

}  // namespace dodge
