// Vehicle parameters: an immutable, validated description of one quadrotor, loaded from a
// `dodgebench-vehicle/1` YAML file or a built-in preset (assets/vehicles/*.yaml, compiled in).
// Shared read-only by every episode and thread.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "dodge/physics/dynamics_params.h"

namespace dodge {

// The drone's collision shape: a central box plus one disc (a thin cylinder about z_B) per rotor,
// centred on the rotor position at height `propeller_z`.
struct CollisionBodyParams {
  Eigen::Vector3d body_size = Eigen::Vector3d::Zero();  // m, full extents of the central box
  double propeller_radius = 0.0;                        // m
  double propeller_thickness = 0.0;                     // m, the disc's height
  double propeller_z = 0.0;                             // m, disc centre height in B
};

class VehicleParams {
 public:
  // A preset name (see PresetNames()) or a path to a YAML file. Throws InputError.
  static VehicleParams Load(const std::string& name_or_file);
  static VehicleParams FromFile(const std::string& file);
  static VehicleParams Preset(const std::string& name);
  // `source` names the text in error messages.
  static VehicleParams FromYaml(const std::string& text, const std::string& source);
  static std::vector<std::string> PresetNames();

  const std::string& name() const { return name_; }
  const std::string& description() const { return description_; }
  // Where it came from: "preset dodgedrone" or the file path.
  const std::string& source() const { return source_; }
  const DynamicsParams<double>& dynamics() const { return dynamics_; }
  const CollisionBodyParams& collision_body() const { return collision_body_; }
  // True when `rotor_thrust_max` was given explicitly (a cap below the thrust map's maximum).
  bool rotor_thrust_capped() const { return rotor_thrust_capped_; }
  const std::string& rotor_name(int i) const { return rotor_names_.at(static_cast<size_t>(i)); }
  // Free-form `provenance` entries (key, text) in file order, e.g. how a fit made the vehicle.
  const std::vector<std::pair<std::string, std::string>>& provenance() const { return provenance_; }

  // Rotor thrusts and motor speeds that hold the vehicle still (zero torque, thrust m g).
  Vector4<double> HoverRotorThrusts() const;
  Vector4<double> HoverMotorSpeeds() const;

  // The parameters as a `dodgebench-vehicle/1` document (17 significant digits).
  std::string ToYaml() const;

 private:
  VehicleParams() = default;
  void Validate();

  std::string name_;
  std::string description_;
  std::string source_;
  DynamicsParams<double> dynamics_;
  CollisionBodyParams collision_body_;
  std::array<std::string, kNumRotors> rotor_names_;
  std::vector<std::pair<std::string, std::string>> provenance_;
  bool rotor_thrust_capped_ = false;
};

}  // namespace dodge
