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

// A policy whose metadata lists feature components (candidate_clearance) comes with its feature
// stage (planning/feature_stage.h): its spec's observation is what it senses, and its Act
// computes the features and then runs the network, so the evaluator times both.
std::shared_ptr<const Policy> LoadPolicy(const std::string& spec, const VehicleParams& vehicle);

// `inner` (whose observation is its network's input) with its feature stage in front; `inner`
// itself when its observation has no feature component.
std::shared_ptr<const Policy> WithFeatureStage(std::shared_ptr<const Policy> inner,
                                               const VehicleParams& vehicle);
// A TorchScript archive's network alone, without its feature stage: its observation is the
// network's input. For tests and tools that feed network inputs; runs use LoadPolicy.
std::shared_ptr<const Policy> LoadNetworkPolicy(const std::string& file);
// What a policy's feature stage computes, one line per feature component ("" without one).
std::string DescribeFeatureStage(const Policy& policy);

// The metadata shared by TorchScript archives and C-ABI plugins (JSON or YAML text).
PolicySpec ParsePolicyMetadata(const std::string& text, const std::string& source);

}  // namespace dodge
