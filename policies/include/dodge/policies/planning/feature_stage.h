// The feature stage of a policy whose network reads feature components (candidate_clearance):
// what the policy asks the evaluator to sense for them, and the network's input computed from
// that inside the policy's decision (so its cost is the policy's, timed with it).
//
// The network's layout lists sensed components and feature components. The sensing layout the
// evaluator builds is the network's sensed components, in order, then one block of the drone's
// state (position, attitude quaternion, world velocity, body rates, motor speeds, the pending
// command with its presence, the six bound distances), then for each feature component the
// obstacle slots it reads (FanObstacles' fields; with `obstacle_velocities: estimated` the
// centres now and one interval before in place of the velocity, with `false` no velocity).
// Compute() copies the sensed components and computes each feature component from those inputs
// exactly as the planners' models do, so the values are the ones the planners weigh.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "dodge/evaluation/policy.h"
#include "dodge/physics/vehicle.h"

namespace dodge {

class FeatureStage {
 public:
  // Per-episode scratch (the models' buffers); one per episode and thread.
  class Scratch {
   public:
    virtual ~Scratch() = default;
  };

  // `network` must hold a feature component (ObservationLayout::HasFeatures).
  FeatureStage(const ObservationLayout& network, const VehicleParams& vehicle);
  ~FeatureStage();
  FeatureStage(const FeatureStage&) = delete;
  FeatureStage& operator=(const FeatureStage&) = delete;

  const ObservationLayout& network() const { return network_; }
  const ObservationLayout& sensing() const { return sensing_; }
  std::unique_ptr<Scratch> NewScratch() const;
  // network().Size() values from sensing().Size() values.
  void Compute(const double* sensing, double* network, Scratch* scratch) const;
  // What the stage computes, one line per feature component, for policy-info.
  std::string Describe() const;

 private:
  struct Feature;
  ObservationLayout network_, sensing_;
  std::vector<size_t> sensed_at_;  // per network component: its offset in the sensing vector
  size_t state_at_ = 0;            // the state block's offset
  std::vector<Feature> features_;  // per feature component, in network order
  DynamicsParams<double> dynamics_;
};

}  // namespace dodge
