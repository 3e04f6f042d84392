// The policy contract the evaluator calls.
//
// A policy states a spec (name, observation layout, action, control rate, recurrent or not),
// creates a per-episode state and maps an observation to a command. A loaded policy is const and
// shared by every thread; everything that changes during an episode lives in its PolicyState.
// The observation layouts policies declare are in observation_layout.h.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "dodge/evaluation/observation_layout.h"
#include "dodge/physics/quadrotor.h"

namespace dodge {

class StaticMap;

struct PolicySpec {
  std::string name;
  std::string source;  // where it was loaded from ("builtin:straight", a file)
  ObservationLayout observation;
  double control_hz = 50.0;
  bool recurrent = false;
  std::optional<int> action_delay_steps;  // what it was trained with, when it says
  std::optional<double> vehicle_mass;     // kg, from `vehicle_assumed`, when it says
  std::string vehicle_assumed;            // free text, for warnings
  std::string runtime;  // how it is computed, when that is worth saying ("eigen fast path")
  std::string sha256;   // of the archive it was loaded from (hex), for an archive
  // A recurrent network's state tensors (batch at index 1), as its metadata declares them.
  std::vector<std::vector<int64_t>> state_shapes;
  // Reads the static map view (static_map.h): the evaluator puts it in the policy's per-episode
  // state (PolicyState::map), which NewEpisode must then return.
  bool static_map = false;
};

// What a policy reads beyond sensing of its own state, the bounds and the obstacles' positions,
// shapes and nearest points, from its spec: `state` (no obstacle velocities, no map), `+map`
// (queries of the static map), `+velocities` (the obstacles' true velocities, which a real
// drone does not sense). Results show it; leaderboards rank within a class.
enum class PrivilegeClass { kState, kMap, kVelocities };
PrivilegeClass Privilege(const PolicySpec& spec);
const char* ToString(PrivilegeClass c);

// Thrown by Act for a failure its message describes in full (a plug-in's worker process
// crashed, exited or did not answer in time): the episode's error is the message as it is,
// where that of any other exception is "policy threw: " and its message.
class PolicyFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class PolicyState {
 public:
  virtual ~PolicyState() = default;
  // The feature stage's share of the last Act (microseconds, wall time), set by a policy that has
  // one; the evaluator reports it beside the whole decision's latency.
  double feature_us = 0.0;
  // The scenario's static map, for a policy whose spec declares static_map (else nullptr).
  const StaticMap* map = nullptr;
};

class Policy {
 public:
  virtual ~Policy() = default;
  virtual const PolicySpec& spec() const = 0;
  // A fresh per-episode state (recurrent memory, counters); nullptr when the policy has none.
  virtual std::unique_ptr<PolicyState> NewEpisode() const { return nullptr; }
  // The command for `observation` (spec().observation.Size() values): mass-normalised collective
  // thrust (m/s^2) and body rates (rad/s). May throw; the episode then ends as a policy error.
  virtual Command<double> Act(const double* observation, PolicyState* state) const = 0;
};

}  // namespace dodge
