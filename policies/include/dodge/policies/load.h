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

// How plug-ins (plugin:LIB.so) run; other policies ignore it. By default a plug-in runs out of
// process: every episode being flown borrows a worker process of its own
// (dodgebench-plugin-worker), so that a plug-in that crashes, exits, hangs or answers nonsense
// ends that episode as a policy error (the reason in its `error`) and the run goes on with a
// fresh worker. The worker is found beside the running executable (or the Python module), in
// the build tree, or at $DODGEBENCH_PLUGIN_WORKER.
struct PolicyLoadOptions {
  bool in_process = false;  // dlopen into the evaluator, as a trusted library: no limits
  // s, for each call into a worker: its start (load, metadata, create), episode_begin, every
  // act (the map queries of an act_map included), episode_end. Longer: the worker is killed.
  double timeout_s = 10.0;
  double memory_limit_gib = 16.0;  // a worker's address space (RLIMIT_AS); 0: no limit
  void Validate() const;           // throws InputError naming the flag
};

// A policy whose metadata lists feature components (candidate_clearance) comes with its feature
// stage (planning/feature_stage.h): its spec's observation is what it senses, and its Act
// computes the features and then runs the network, so the evaluator times both.
std::shared_ptr<const Policy> LoadPolicy(const std::string& spec, const VehicleParams& vehicle,
                                         const PolicyLoadOptions& options = {});

// `inner` (whose observation is its network's input) with its feature stage in front; `inner`
// itself when its observation has no feature component.
std::shared_ptr<const Policy> WithFeatureStage(std::shared_ptr<const Policy> inner,
                                               const VehicleParams& vehicle);
// A TorchScript archive's network alone, without its feature stage: its observation is the
// network's input. For tests and tools that feed network inputs; runs use LoadPolicy.
std::shared_ptr<const Policy> LoadNetworkPolicy(const std::string& file);
// What a policy's feature stage computes, one line per feature component ("" without one).
std::string DescribeFeatureStage(const Policy& policy);

// A run flies every policy at one control rate (`run --control-hz`, default 50 Hz): throws
// InputError naming the policy (`label`) when its spec's control_hz is another.
void CheckControlRate(const PolicySpec& spec, const std::string& label, double run_hz);

// The metadata shared by TorchScript archives and C-ABI plugins (JSON or YAML text).
PolicySpec ParsePolicyMetadata(const std::string& text, const std::string& source);

}  // namespace dodge
