#include "dodge/policies/load.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>

#include "builtin.h"
#include "dodge/evaluation/csv.h"
#include "dodge/physics/errors.h"

namespace dodge {

PolicySpec ParsePolicyMetadata(const std::string& text, const std::string& source) {
  YAML::Node m;
  try {
    m = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(source + ": metadata is not valid JSON/YAML: " + e.what());
  }
  if (!m.IsMap()) throw InputError(source + ": metadata: expected a JSON object");
  auto text_of = [&](const char* key, bool required) -> std::string {
    if (!m[key]) {
      if (required) throw InputError(source + ": metadata: missing '" + key + "'");
      return "";
    }
    if (!m[key].IsScalar()) throw InputError(source + ": metadata: '" + key + "' must be text");
    return m[key].Scalar();
  };
  if (text_of("format", true) != "dodgebench-policy/1")
    throw InputError(source + ": metadata: expected format 'dodgebench-policy/1', found '" +
                     text_of("format", true) + "'");
  PolicySpec spec;
  spec.source = source;
  spec.name = text_of("name", true);
  const std::string action = text_of("action", true);
  if (action != "ctbr")
    throw InputError(source + ": metadata: the policy declares action '" + action +
                     "'; the benchmark offers 'ctbr' (collective thrust m/s^2 + body rates rad/s)");
  try {
    if (m["control_hz"]) spec.control_hz = m["control_hz"].as<double>();
    if (m["recurrent"]) spec.recurrent = m["recurrent"].as<bool>();
    if (m["action_delay_steps"]) spec.action_delay_steps = m["action_delay_steps"].as<int>();
    if (m["vehicle_assumed"] && m["vehicle_assumed"].IsMap() && m["vehicle_assumed"]["mass_kg"])
      spec.vehicle_mass = m["vehicle_assumed"]["mass_kg"].as<double>();
  } catch (const YAML::Exception& e) {
    throw InputError(source +
                     ": metadata: control_hz, recurrent, action_delay_steps or "
                     "vehicle_assumed.mass_kg has the wrong type");
  }
  if (!(spec.control_hz > 0 && spec.control_hz <= 1000))
    throw InputError(source + ": metadata: control_hz must be in (0, 1000], found " +
                     FormatDouble(spec.control_hz));
  if (spec.action_delay_steps && *spec.action_delay_steps < 0)
    throw InputError(source + ": metadata: action_delay_steps must be >= 0");
  if (m["vehicle_assumed"]) spec.vehicle_assumed = YAML::Dump(m["vehicle_assumed"]);
  if (!m["observation"])
    throw InputError(source +
                     ": metadata: missing 'observation' (a preset name or a component list)");
  spec.observation =
      ParseObservationLayout(YAML::Dump(m["observation"]), source + ": metadata: observation");
  if (m["static_map"]) {
    const std::string v = m["static_map"].IsScalar() ? m["static_map"].Scalar() : "";
    if (v != "true" && v != "false")
      throw InputError(source + ": metadata: static_map must be true or false");
    spec.static_map = v == "true";
  }
  if (m["obs_dim"]) {
    const double declared = m["obs_dim"].as<double>();
    if (declared != static_cast<double>(spec.observation.Size())) {
      throw InputError(source + ": metadata: the policy declares obs_dim " +
                       FormatDouble(declared) + "; its observation layout gives " +
                       std::to_string(spec.observation.Size()) + " values:\n" +
                       spec.observation.Describe());
    }
  }
  return spec;
}

std::shared_ptr<const Policy> LoadPolicy(const std::string& spec, const VehicleParams& vehicle,
                                         const PolicyLoadOptions& options) {
  if (spec.rfind("builtin:", 0) == 0) {
    const std::string rest = spec.substr(8);
    const size_t colon = rest.find(':');
    return MakeBuiltinPolicy(rest.substr(0, colon),
                             colon == std::string::npos ? "" : rest.substr(colon + 1), spec,
                             vehicle);
  }
  if (spec.rfind("replay:", 0) == 0) return MakeReplayPolicy(spec.substr(7));
  if (spec.rfind("plugin:", 0) == 0)
    return WithFeatureStage(LoadPluginPolicy(spec.substr(7), options), vehicle);
  if (!std::filesystem::exists(spec)) {
    throw InputError("policy '" + spec +
                     "': no such file (expected a TorchScript .pt, plugin:LIB.so, replay:CMDS.csv, "
                     "builtin:hover, builtin:straight[:speed=S], builtin:reactive[:speed=S] or "
                     "builtin:lookahead[:speed=S])");
  }
  return WithFeatureStage(LoadTorchScriptPolicy(spec), vehicle);
}

std::shared_ptr<const Policy> LoadNetworkPolicy(const std::string& file) {
  return LoadTorchScriptPolicy(file);
}

}  // namespace dodge
