// Helpers for physics tests: presets with one field changed.
#pragma once

#include <yaml-cpp/yaml.h>

#include <sstream>
#include <string>

#include "dodge/physics/vehicle.h"

namespace dodge::testing {

// The YAML text of `preset` with `key` set to `value` (a YAML snippet), or removed if value
// is empty.
inline std::string PresetYamlWith(const std::string& preset, const std::string& key,
                                  const std::string& value) {
  YAML::Node doc = YAML::Load(VehicleParams::Preset(preset).ToYaml());
  if (value.empty()) {
    doc.remove(key);
  } else {
    doc[key] = YAML::Load(value);
  }
  std::ostringstream out;
  out << doc;
  return out.str();
}

inline VehicleParams PresetWith(const std::string& preset, const std::string& key,
                                const std::string& value) {
  return VehicleParams::FromYaml(PresetYamlWith(preset, key, value), "test vehicle");
}

}  // namespace dodge::testing
