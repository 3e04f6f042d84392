#include "dodge/policies/load.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "builtin.h"
#include "dodge/evaluation/csv.h"
#include "dodge/physics/errors.h"

namespace dodge {

namespace {
// The metadata's ranges: a delay in control steps, an observation's values.
constexpr double kMaxActionDelaySteps = 50;
constexpr double kMaxObservationSize = 1 << 20;
}  // namespace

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
  // Every number has a range: a value outside it is refused here, before anything sizes a buffer
  // or a loop by it.
  auto number = [&](const YAML::Node& node, const std::string& field, double low, double high,
                    bool whole, bool low_open = false) -> double {
    const std::string found = node.IsScalar() ? node.Scalar() : YAML::Dump(node);
    char* rest = nullptr;
    const double v = node.IsScalar() ? std::strtod(found.c_str(), &rest) : std::nan("");
    const std::string range = std::string(low_open ? "(" : "") + FormatDouble(low) +
                              (low_open ? ", " : "..") + FormatDouble(high) +
                              (low_open ? "]" : "") + (whole ? ", a whole number" : "");
    if (!node.IsScalar() || found.empty() || *rest != '\0' || !std::isfinite(v) ||
        (low_open ? !(v > low) : !(v >= low)) || !(v <= high) || (whole && v != std::floor(v)))
      throw InputError(source + ": metadata: " + field + " is '" + found + "'; allowed: " + range);
    return v;
  };
  if (m["control_hz"])
    spec.control_hz = number(m["control_hz"], "control_hz", 0, 1000, false, true);
  if (m["recurrent"]) {
    const std::string v = m["recurrent"].IsScalar() ? m["recurrent"].Scalar() : "";
    if (v != "true" && v != "false")
      throw InputError(source + ": metadata: recurrent must be true or false, found '" +
                       (m["recurrent"].IsScalar() ? v : YAML::Dump(m["recurrent"])) + "'");
    spec.recurrent = v == "true";
  }
  if (m["action_delay_steps"])
    spec.action_delay_steps = static_cast<int>(
        number(m["action_delay_steps"], "action_delay_steps", 0, kMaxActionDelaySteps, true));
  if (m["vehicle_assumed"] && !m["vehicle_assumed"].IsMap())
    throw InputError(source + ": metadata: vehicle_assumed must be an object");
  if (m["vehicle_assumed"] && m["vehicle_assumed"]["mass_kg"])
    spec.vehicle_mass =
        number(m["vehicle_assumed"]["mass_kg"], "vehicle_assumed.mass_kg", 0, 1000, false, true);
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
    const double declared = number(m["obs_dim"], "obs_dim", 1, kMaxObservationSize, true);
    if (declared != static_cast<double>(spec.observation.Size())) {
      throw InputError(source + ": metadata: the policy declares obs_dim " +
                       FormatDouble(declared) + "; its observation layout gives " +
                       std::to_string(spec.observation.Size()) + " values:\n" +
                       spec.observation.Describe());
    }
  }
  return spec;
}

void CheckControlRate(const PolicySpec& spec, const std::string& label, double run_hz) {
  if (!(run_hz > 0 && run_hz <= 1000))
    throw InputError("--control-hz: expected a rate in (0, 1000] Hz, found " +
                     FormatDouble(run_hz));
  if (spec.control_hz == run_hz) return;
  throw InputError(label + ": the policy runs at " + FormatDouble(spec.control_hz) +
                   " Hz (its control_hz); this run flies at " + FormatDouble(run_hz) +
                   " Hz: run it with --control-hz " + FormatDouble(spec.control_hz) +
                   " to fly it at its own rate, or give it control_hz: " + FormatDouble(run_hz));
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
