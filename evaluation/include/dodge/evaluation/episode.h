// One episode: a policy flies the vehicle through a scenario's world at its control rate until
// the goal plane, the first contact (in the run's collision mode), leaving the bounds, the time
// limit, or a policy error; the metrics of DodgeDrone-style evaluation and more are gathered on
// the way. Everything that changes lives here, per episode; the scenario, the world, the vehicle
// and the policy are shared, read-only.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dodge/evaluation/policy.h"
#include "dodge/evaluation/scenario.h"
#include "dodge/physics/collision_world.h"
#include "dodge/physics/simulation.h"
#include "dodge/physics/vehicle.h"

namespace dodge {

class ObservationBuilder;
struct NearestMemo;  // observation.h

enum class EpisodeEnd { kGoal, kContact, kOutOfBounds, kTimeout, kPolicyError, kDiverged };
const char* ToString(EpisodeEnd end);

struct EpisodeConfig {
  CollisionMode mode = CollisionMode::kSwept;
  // The command applied during a step was computed this many steps earlier (DodgeDrone's
  // training environment: 1). The first ones are zero-thrust commands with the motors' start.
  int action_delay_steps = 1;
  // An extra delay shorter than one step (s), e.g. the policy's measured compute time: during
  // the first `latency` seconds of a step the previous command still acts, then the new one.
  double latency = 0.0;
  // DodgeDrone's evaluation: contacts do not end the episode; each control step that ends in
  // contact counts one crash; success = goal reached with zero crashes.
  bool dodgedrone_compat = false;
  double near_miss_distance = 0.1;  // m
  bool record = false;              // keep one row per step in EpisodeResult::steps
  // Keep each decision's observation and command in EpisodeResult::decisions (RunEpisode).
  bool record_observations = false;
};

// What one policy call received and returned (EpisodeConfig::record_observations).
struct EpisodeDecision {
  double t = 0.0;                   // the state's time
  std::vector<double> observation;  // as the policy received it
  Command<double> command;          // as it returned it (applied after the action delay)
};

struct EpisodeStep {
  double t = 0.0;
  QuadState<double> state;
  Command<double> command;  // applied during the step that ended at t
  double clearance = 0.0;   // signed, body to the nearest surface
};

struct EpisodeResult {
  bool success = false;
  EpisodeEnd end = EpisodeEnd::kTimeout;
  std::string error;                                     // for kPolicyError / kDiverged
  double duration = 0.0;                                 // s, simulated
  std::optional<double> time_to_finish;                  // s, when x crossed the goal plane
  std::array<std::optional<double>, 6> segment_times{};  // first time x >= 10, 20, ... 60 m
  double max_speed = 0.0, average_speed = 0.0, path_length = 0.0;  // m/s, m
  double min_clearance = 1e9;                                      // m, signed
  std::string min_clearance_object;
  int near_misses = 0;  // separate approaches closer than near_miss_distance without contact
  int crashes = 0;      // DodgeDrone-compatible count (steps ending in contact)
  std::optional<double> contact_time;
  std::string contact_object;
  Eigen::Vector3d contact_point = Eigen::Vector3d::Zero();
  double mean_jerk = 0.0;  // m/s^3, mean |d a / dt| over the flight
  int policy_calls = 0;
  std::vector<double> latencies_us;  // wall time of every policy call (not deterministic)
  std::vector<double> feature_us;    // the feature stage's share of each call (0 without one)
  std::vector<EpisodeStep> steps;    // with EpisodeConfig::record
  std::vector<EpisodeDecision> decisions;  // with EpisodeConfig::record_observations
};

// One episode as a stepper, the single implementation of the episode: RunEpisode drives it
// with a Policy, training drives many of them with a batched network. Observe, then Step with
// the command computed from that observation; after the step that ends the episode, done() is
// true and result() is final.
class EpisodeStepper {
 public:
  // The references must outlive the stepper. `layout` is the observation Observe() builds.
  EpisodeStepper(const Scenario& scenario, const CollisionWorld& world,
                 const VehicleParams& vehicle, const ObservationLayout& layout, double control_hz,
                 const EpisodeConfig& config, uint64_t seed);
  ~EpisodeStepper();
  EpisodeStepper(const EpisodeStepper&) = delete;
  EpisodeStepper& operator=(const EpisodeStepper&) = delete;

  size_t observation_size() const;
  // The observation of the current state at time(), in the constructor's layout.
  void Observe(double* out);
  // Shares its nearest-obstacle queries with other builders of this episode (observation.h).
  void ShareNearest(NearestMemo* memo);
  // Applies the command (computed from the latest observation) for one control step through the
  // delay line; returns done(). A non-finite command ends the episode as a policy error.
  bool Step(const Command<double>& command);
  // Ends the episode as a policy error (the policy threw) before the pending step.
  void FailPolicy(const std::string& error);

  bool done() const { return done_; }
  int steps() const { return steps_; }
  double time() const { return t_; }
  double dt() const { return dt_; }
  const QuadState<double>& state() const { return s_; }
  // The command applied over the next step (sent action_delay_steps ago); nullptr without delay.
  const Command<double>* pending() const { return delay_.Next(); }
  // Velocity at the start of the last step (for acceleration terms).
  const Eigen::Vector3d& previous_velocity() const { return v_prev_; }
  const CollisionWorld& world() const { return world_; }
  // Metrics so far; final once done().
  const EpisodeResult& result() const { return r_; }
  EpisodeResult& mutable_result() { return r_; }

 private:
  void Finish();

  const Scenario& scenario_;
  const CollisionWorld& world_;
  const VehicleParams& vehicle_;
  EpisodeConfig config_;
  std::unique_ptr<ObservationBuilder> builder_;
  EpisodeResult r_;
  QuadState<double> s_;
  CommandDelay delay_;
  Command<double> previous_applied_;
  std::vector<DroneKeyframe> keyframes_, tail_;
  double dt_ = 0.02, t_ = 0.0;
  int steps_ = 0, max_steps_ = 0;
  bool done_ = false, in_near_miss_ = false;
  Eigen::Vector3d prev_accel_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_prev_ = Eigen::Vector3d::Zero();
  double jerk_sum_ = 0.0;
  int jerk_n_ = 0;
};

// `map`: the scenario's static map, required when the policy's spec declares static_map.
EpisodeResult RunEpisode(const Scenario& scenario, const CollisionWorld& world,
                         const VehicleParams& vehicle, const Policy& policy,
                         const EpisodeConfig& config, uint64_t seed,
                         const StaticMap* map = nullptr);

}  // namespace dodge
