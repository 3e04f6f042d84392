#include "dodge/physics/vehicle.h"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "dodge/physics/errors.h"
#include "dodge/physics/quadrotor.h"
#include "dodge/yaml/yaml_reader.h"
#include "vehicle_presets.h"

namespace dodge {

namespace {

constexpr const char* kFormat = "dodgebench-vehicle/1";

std::string Num(double x) {
  std::ostringstream out;
  out << std::setprecision(17) << x;
  return out.str();
}

}  // namespace

VehicleParams VehicleParams::Load(const std::string& name_or_file) {
  for (size_t i = 0; i < detail::kNumVehiclePresets; ++i) {
    if (name_or_file == detail::kVehiclePresets[i].name) return Preset(name_or_file);
  }
  if (std::filesystem::exists(name_or_file)) return FromFile(name_or_file);
  std::string names;
  for (const auto& n : PresetNames()) names += (names.empty() ? "" : ", ") + n;
  throw InputError("vehicle '" + name_or_file + "': neither a preset (" + names +
                   ") nor an existing file");
}

VehicleParams VehicleParams::FromFile(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open vehicle file");
  std::stringstream text;
  text << in.rdbuf();
  VehicleParams v = FromYaml(text.str(), file);
  v.source_ = file;
  return v;
}

VehicleParams VehicleParams::Preset(const std::string& name) {
  for (size_t i = 0; i < detail::kNumVehiclePresets; ++i) {
    if (name == detail::kVehiclePresets[i].name) {
      VehicleParams v = FromYaml(detail::kVehiclePresets[i].yaml, "preset '" + name + "'");
      v.source_ = "preset " + name;
      return v;
    }
  }
  throw InputError("unknown vehicle preset '" + name + "'");
}

std::vector<std::string> VehicleParams::PresetNames() {
  std::vector<std::string> names;
  for (size_t i = 0; i < detail::kNumVehiclePresets; ++i) {
    names.emplace_back(detail::kVehiclePresets[i].name);
  }
  return names;
}

VehicleParams VehicleParams::FromYaml(const std::string& text, const std::string& source) {
  YamlFields f(YamlFields::ParseDocument(text, source), source);
  f.RequireFormat(kFormat);

  VehicleParams v;
  v.source_ = source;
  v.name_ = f.String("name");
  v.description_ = f.String("description", "");
  if (f.Has("provenance")) {
    const YAML::Node prov = f.Raw("provenance");
    if (!prov.IsMap()) f.Fail("provenance", "a mapping of keys to text", DescribeYaml(prov));
    for (const auto& entry : prov) {
      if (!entry.second.IsScalar()) {
        f.Fail("provenance", "text values", DescribeYaml(entry.second));
      }
      v.provenance_.emplace_back(entry.first.Scalar(), entry.second.Scalar());
    }
  } else {
    f.String("provenance", "");  // a known key
  }
  DynamicsParams<double>& d = v.dynamics_;

  d.mass = f.Number("mass");
  const std::vector<double> inertia = f.Numbers("inertia");
  if (inertia.size() == 3) {
    d.inertia = Eigen::Vector3d(inertia[0], inertia[1], inertia[2]).asDiagonal();
  } else if (inertia.size() == 9) {
    d.inertia = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(inertia.data());
  } else {
    f.Fail("inertia", "3 numbers (diagonal Jxx, Jyy, Jzz) or 9 (3x3 row-major), kg m^2",
           "a list of " + std::to_string(inertia.size()));
  }

  std::vector<YamlFields> rotors = f.MapList("rotors");
  if (rotors.size() != kNumRotors) {
    f.Fail("rotors", "a list of 4 rotors", "a list of " + std::to_string(rotors.size()));
  }
  for (int i = 0; i < kNumRotors; ++i) {
    YamlFields& r = rotors[static_cast<size_t>(i)];
    v.rotor_names_[static_cast<size_t>(i)] = r.String("name", "");
    d.rotor_xy_B.col(i) = r.Vector<2>("position");
    const double sign = r.Number("yaw_torque_sign");
    if (sign != 1.0 && sign != -1.0) {
      r.Fail("yaw_torque_sign", "+1 or -1 (sense of the rotor's drag torque about z_B)", Num(sign));
    }
    d.yaw_torque_sign(i) = sign;
    r.Finish();
  }

  d.yaw_torque_coefficient = f.Number("yaw_torque_coefficient");
  d.thrust_map = f.Vector<3>("thrust_map");
  const Eigen::Vector2d speed_range = f.Vector<2>("motor_speed_range");
  d.motor_speed_min = speed_range(0);
  d.motor_speed_max = speed_range(1);
  d.motor_time_constant = f.Number("motor_time_constant");
  v.rotor_thrust_capped_ = f.Has("rotor_thrust_max");
  d.rotor_thrust_cap = f.Number("rotor_thrust_max", 0.0);
  d.body_rate_limit = f.Vector<3>("body_rate_limit");
  d.rate_gain = f.Vector<3>("rate_controller_gain");
  d.drag_linear = f.Vector<3>("drag_linear", Eigen::Vector3d::Zero());
  d.drag_cubic = f.Vector<3>("drag_cubic", Eigen::Vector3d::Zero());
  d.gravity = f.Number("gravity");
  {
    YamlFields c = f.Map("collision_body");
    CollisionBodyParams& b = v.collision_body_;
    b.body_size = c.Vector<3>("body_size");
    b.propeller_radius = c.Number("propeller_radius");
    b.propeller_thickness = c.Number("propeller_thickness");
    b.propeller_z = c.Number("propeller_z", 0.0);
    c.Finish();
    for (int i = 0; i < 3; ++i) {
      if (!(b.body_size(i) > 0.0 && b.body_size(i) <= 10.0)) {
        c.Fail("body_size", "three extents in (0, 10] (m)", Num(b.body_size(i)));
      }
    }
    if (!(b.propeller_radius > 0.0 && b.propeller_radius <= 10.0)) {
      c.Fail("propeller_radius", "a radius in (0, 10] (m)", Num(b.propeller_radius));
    }
    if (!(b.propeller_thickness > 0.0 && b.propeller_thickness <= 10.0)) {
      c.Fail("propeller_thickness", "a thickness in (0, 10] (m)", Num(b.propeller_thickness));
    }
  }
  f.Finish();

  // Field-level checks that need the YAML location come first, then the whole-vehicle checks.
  // Physical ranges, generous for any multirotor from a 20 g toy to a 1 t lifter.
  auto positive = [&](const std::string& key, double value, const std::string& unit, double max) {
    if (!(value > 0.0)) f.Fail(key, "a positive number (" + unit + ")", Num(value));
    if (!(value <= max))
      f.Fail(key, "a number in (0, " + Num(max) + "] (" + unit + ")", Num(value));
  };
  positive("mass", d.mass, "kg", 1000);
  positive("yaw_torque_coefficient", d.yaw_torque_coefficient, "m", 1);
  positive("motor_time_constant", d.motor_time_constant, "s", 10);
  positive("gravity", d.gravity, "m/s^2", 100);
  for (int i = 0; i < 3; ++i) {
    positive("body_rate_limit", d.body_rate_limit(i), "rad/s, each axis", 1e3);
    positive("rate_controller_gain", d.rate_gain(i), "1/s, each axis", 1e4);
    if (d.drag_linear(i) < 0.0 || d.drag_linear(i) > 1e3)
      f.Fail("drag_linear", "numbers in [0, 1000]", Num(d.drag_linear(i)));
    if (d.drag_cubic(i) < 0.0 || d.drag_cubic(i) > 1e3)
      f.Fail("drag_cubic", "numbers in [0, 1000]", Num(d.drag_cubic(i)));
  }
  for (int i = 0; i < 4; ++i)
    if (!(d.rotor_xy_B.col(i).cwiseAbs().maxCoeff() <= 10.0))
      f.Fail("rotors", "rotor positions within 10 m of the centre",
             "[" + Num(d.rotor_xy_B(0, i)) + ", " + Num(d.rotor_xy_B(1, i)) + "]");
  if (!(d.inertia.cwiseAbs().maxCoeff() <= 1e4))
    f.Fail("inertia", "moments of inertia up to 1e4 kg m^2", Num(d.inertia.cwiseAbs().maxCoeff()));
  if (!d.inertia.isApprox(d.inertia.transpose(), 1e-12) ||
      d.inertia.llt().info() != Eigen::Success) {
    f.Fail("inertia", "a symmetric positive-definite inertia (kg m^2)",
           "diagonal (" + Num(d.inertia(0, 0)) + ", " + Num(d.inertia(1, 1)) + ", " +
               Num(d.inertia(2, 2)) + ")" +
               (d.inertia.isDiagonal() ? "" : " with off-diagonal terms"));
  }
  if (!(d.motor_speed_min >= 0.0 && d.motor_speed_max > d.motor_speed_min &&
        d.motor_speed_max <= 1e5)) {
    f.Fail("motor_speed_range", "[min, max] rad/s with 0 <= min < max <= 100000",
           "[" + Num(d.motor_speed_min) + ", " + Num(d.motor_speed_max) + "]");
  }
  const auto& c = d.thrust_map;
  if (c(0) < 0.0 || 2.0 * c(0) * d.motor_speed_min + c(1) < 0.0 ||
      2.0 * c(0) * d.motor_speed_max + c(1) <= 0.0) {
    f.Fail("thrust_map", "c0 >= 0 and thrust increasing with speed over motor_speed_range",
           "[" + Num(c(0)) + ", " + Num(c(1)) + ", " + Num(c(2)) + "]");
  }
  const double map_max =
      c(0) * d.motor_speed_max * d.motor_speed_max + c(1) * d.motor_speed_max + c(2);
  if (!(map_max > 0.0)) {
    f.Fail("thrust_map", "a positive thrust at the maximum motor speed", Num(map_max) + " N");
  }
  if (v.rotor_thrust_capped_ && !(d.rotor_thrust_cap > 0.0 && d.rotor_thrust_cap <= map_max)) {
    f.Fail("rotor_thrust_max",
           "a positive thrust (N) no larger than the thrust map gives at the maximum motor "
           "speed (" +
               Num(map_max) + " N)",
           Num(d.rotor_thrust_cap));
  }

  v.Validate();
  return v;
}

void VehicleParams::Validate() {
  DynamicsParams<double>& d = dynamics_;
  d.UpdateDerived();  // a singular allocation gives a meaningless inverse, rejected just below
  const Eigen::JacobiSVD<Matrix4<double>> svd(d.allocation);
  const double condition = svd.singularValues()(0) / svd.singularValues()(3);
  if (!(condition < 1e8)) {
    throw InputError(source_ +
                     ": fields 'rotors' and 'yaw_torque_coefficient': the allocation matrix "
                     "(thrust and torques from the four rotor thrusts) is singular (condition "
                     "number " +
                     Num(condition) +
                     "): check rotor positions and yaw_torque_sign (a quadrotor needs two "
                     "rotors of each sign, on opposite corners)");
  }

  const Vector4<double> hover = HoverRotorThrusts();
  const double thrust_at_min = model::RotorThrust(d, d.motor_speed_min);
  for (int i = 0; i < kNumRotors; ++i) {
    if (!(hover(i) >= thrust_at_min && hover(i) < d.rotor_thrust_max)) {
      throw InputError(source_ + ": the vehicle cannot hover: rotor " + std::to_string(i) +
                       " needs " + Num(hover(i)) + " N but its motor range gives [" +
                       Num(thrust_at_min) + ", " + Num(d.rotor_thrust_max) +
                       "] N (check mass, gravity, thrust_map, motor_speed_range, "
                       "rotor_thrust_max)");
    }
  }
}

Vector4<double> VehicleParams::HoverRotorThrusts() const {
  const DynamicsParams<double>& d = dynamics_;
  return d.allocation_inv * Vector4<double>(d.mass * d.gravity, 0.0, 0.0, 0.0);
}

Vector4<double> VehicleParams::HoverMotorSpeeds() const {
  const Vector4<double> thrust = HoverRotorThrusts();
  Vector4<double> speed;
  for (int i = 0; i < kNumRotors; ++i) speed(i) = model::MotorSpeedForThrust(dynamics_, thrust(i));
  return speed;
}

std::string VehicleParams::ToYaml() const {
  const DynamicsParams<double>& d = dynamics_;
  auto list = [](auto&& vec) {
    std::string s = "[";
    for (int i = 0; i < vec.size(); ++i) s += (i ? ", " : "") + Num(vec(i));
    return s + "]";
  };
  std::ostringstream out;
  out << "format: " << kFormat << "\n";
  out << "name: " << name_ << "\n";
  if (!description_.empty()) out << "description: " << YAML::Node(description_) << "\n";
  out << "mass: " << Num(d.mass) << "\n";
  if (d.inertia.isDiagonal()) {
    out << "inertia: " << list(d.inertia.diagonal()) << "\n";
  } else {
    out << "inertia: "
        << list(Eigen::Matrix<double, 9, 1>(Eigen::Map<const Eigen::Matrix<double, 9, 1>>(
               Eigen::Matrix3d(d.inertia.transpose()).data())))
        << "\n";
  }
  out << "rotors:\n";
  for (int i = 0; i < kNumRotors; ++i) {
    const std::string& rotor_name = rotor_names_[static_cast<size_t>(i)];
    out << "  - {" << (rotor_name.empty() ? "" : "name: " + rotor_name + ", ")
        << "position: " << list(d.rotor_xy_B.col(i))
        << ", yaw_torque_sign: " << Num(d.yaw_torque_sign(i)) << "}\n";
  }
  out << "yaw_torque_coefficient: " << Num(d.yaw_torque_coefficient) << "\n";
  out << "thrust_map: " << list(d.thrust_map) << "\n";
  out << "motor_speed_range: [" << Num(d.motor_speed_min) << ", " << Num(d.motor_speed_max)
      << "]\n";
  out << "motor_time_constant: " << Num(d.motor_time_constant) << "\n";
  if (rotor_thrust_capped_) out << "rotor_thrust_max: " << Num(d.rotor_thrust_max) << "\n";
  out << "body_rate_limit: " << list(d.body_rate_limit) << "\n";
  out << "rate_controller_gain: " << list(d.rate_gain) << "\n";
  out << "drag_linear: " << list(d.drag_linear) << "\n";
  out << "drag_cubic: " << list(d.drag_cubic) << "\n";
  out << "gravity: " << Num(d.gravity) << "\n";
  const CollisionBodyParams& b = collision_body_;
  if (!provenance_.empty()) {
    out << "provenance:\n";
    for (const auto& [key, text] : provenance_) {
      out << "  " << key << ": " << YAML::Node(text) << "\n";
    }
  }
  out << "collision_body: {body_size: " << list(b.body_size)
      << ", propeller_radius: " << Num(b.propeller_radius)
      << ", propeller_thickness: " << Num(b.propeller_thickness)
      << ", propeller_z: " << Num(b.propeller_z) << "}\n";
  return out.str();
}

}  // namespace dodge
