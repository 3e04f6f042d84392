// What training asks of an expert beyond its command: the planners' interface (built-in planners,
// and trained archives that fly toward a velocity), not part of the evaluator's policy contract.
//
// Both calls take the policy's observation and per-episode state as Act does and advance the
// state as Act would; they are called instead of Act.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "dodge/evaluation/policy.h"

namespace dodge {

class Expert {
 public:
  virtual ~Expert() = default;
  // For a policy that flies by steering toward a world velocity: that velocity (m/s), which
  // training uses to label states for a network with the velocity action; nullopt otherwise.
  virtual std::optional<Eigen::Vector3d> WantedVelocity(const double* observation,
                                                        PolicyState* state) const = 0;
  // For a policy that chooses among wanted velocities: each one it weighed, with its preference
  // (larger is better; WantedVelocity returns the first of the largest). Training turns them into
  // soft labels for the candidates action. Empty for other policies.
  struct VelocityOption {
    Eigen::Vector3d velocity;
    double preference = 0.0;
  };
  virtual std::vector<VelocityOption> VelocityPreferences(const double* /*observation*/,
                                                          PolicyState* /*state*/) const {
    return {};
  }
};

// The policy's expert interface, or nullptr when it has none.
inline const Expert* AsExpert(const Policy& policy) { return dynamic_cast<const Expert*>(&policy); }

}  // namespace dodge
