// Loading the policies a user names on the command line:
//   builtin:hover, builtin:straight[:speed=S], builtin:reactive[:speed=S], replay:CMDS.csv,
//   plugin:LIB.so (the C ABI in dodgebench_policy_abi.h), or a TorchScript archive (*.pt) in the
//   dodgebench-policy/1 format. A policy whose metadata does not fit (format, action, sizes,
//   layout) fails here, with what it declared and what the benchmark offers.
#pragma once

#include <memory>
#include <string>

#include "dodge/evaluation/policy.h"
#include "dodge/physics/vehicle.h"

namespace dodge {

std::shared_ptr<const Policy> LoadPolicy(const std::string& spec, const VehicleParams& vehicle);

// The metadata shared by TorchScript archives and C-ABI plugins (JSON or YAML text).
PolicySpec ParsePolicyMetadata(const std::string& text, const std::string& source);

}  // namespace dodge
