// The policy contract the evaluator calls, and the observation layouts policies declare.
//
// A policy states a spec (name, observation layout, action, control rate, recurrent or not),
// creates a per-episode state and maps an observation to a command. A loaded policy is const and
// shared by every thread; everything that changes during an episode lives in its PolicyState.
//
// Observation layouts are ordered lists of named components (docs/guide/observations.md documents
// the vocabulary and the presets index by index). Frames: world x toward the goal, y left, z up;
// R_WB maps body to world; SI units; built from the state after the step, obstacles at the same
// instant.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dodge/physics/quadrotor.h"

namespace dodge {

class StaticMap;

enum class ObstacleField {
  kRelativePositionWorld,  // centre minus drone, world axes (3)
  kRelativePositionBody,   // the same in body axes (3)
  kClosestPointWorld,      // nearest surface point minus drone position, world axes (3)
  kClosestPointBody,       // the same in body axes (3)
  kSurfaceDistance,        // signed distance, drone body to obstacle surface (1)
  kRadius,                 // bounding radius (the radius for spheres) (1)
  kDiameter,               // twice that (DodgeDrone's "scale") (1)
  kVelocityWorld,          // obstacle velocity, world axes (3) [privileged]
  kRelativeVelocityBody,   // obstacle minus drone velocity, body axes (3) [privileged]
  kVelocityDirection,      // unit obstacle velocity, world axes, 0 when still (3) [privileged]
  // (centre now - centre `velocity_interval` before) / velocity_interval, world axes (3): the
  // velocity a tracker estimates from the positions it saw one step apart; 0 before the first
  // interval has passed and while the obstacle was absent then. Not privileged.
  kEstimatedVelocityWorld,
  kCentreWorld,  // the bounding centre, world coordinates (3)
  // The bounding centre `velocity_interval` before, world coordinates (3): what a tracker that
  // saw the obstacle one step before reports; the centre now before the first interval has
  // passed and while the obstacle was absent then. Not privileged.
  kPreviousCentreWorld,
};

// Feature components (candidate_clearance) read at most this many obstacle slots.
constexpr int kMaxFeatureSlots = 256;

struct ObservationComponent {
  enum class Kind {
    kGoalVelocity,
    kRotationMatrix,
    kPosition,
    kVelocity,
    kBodyRates,
    kQuaternion,      // q_WB as w, x, y, z
    kMotorSpeeds,     // the four rotors' speeds (rad/s)
    kPendingCommand,  // the command the episode applies over the next step (its action delay)
    kWorldBoxDistance,
    kObstacles,
    // A feature component: computed by the policy's feature stage from what it senses
    // (policies/include/dodge/policies/planning/feature_stage.h), never by the evaluator.
    kCandidateClearance
  };
  Kind kind = Kind::kPosition;
  Eigen::Vector3d value = Eigen::Vector3d::Zero();  // goal_velocity
  bool column_major = true;                         // rotation_matrix
  bool body_frame = false;                          // velocity
  bool pending_presence = false;  // pending_command: a first value, 1 when a command is pending
  std::vector<int> faces;  // world_box_distance: 0..5 = x_min, x_max, y_min, y_max, z_min, z_max
  // obstacles
  int count = 0;
  std::vector<ObstacleField> fields;
  bool clamp_velocity_direction = false;  // velocity_direction {clamp: true}: negatives -> 0
  enum class Sort { kClippedCentreDistance, kSurfaceDistance } sort = Sort::kSurfaceDistance;
  double clip_range = 1e9;  // m
  // surface_distance only: obstacles whose nearest surface point lies more than `behind` m behind
  // the drone along world x (the flight direction) are not observed; the slots hold the nearest
  // of the rest (off when infinite)
  double behind = std::numeric_limits<double>::infinity();
  enum class TieOrder { kSceneList, kDynamicFirst } tie_order = TieOrder::kDynamicFirst;
  double velocity_interval = 0.02;  // s, for estimated velocities (one control step at 50 Hz)
  bool pad_beyond_range = true;     // false: DodgeDrone's "true_value"
  std::vector<double> padding;      // one slot's values when there is no obstacle (or beyond range)
  // candidate_clearance (a feature component: what it means is the feature stage's, in
  // policies/planning/): for each velocity of a candidate fan, the planner model's clearance from
  // the nearest `count` obstacles and the bounds, at most `clearance_clip` (m); the obstacles
  // move at their velocities [privileged], at the velocities the policy estimates from their
  // centres `velocity_interval` apart, or stand still
  std::vector<double> fan_speeds{6.0, 3.6, 1.8};  // m/s
  int fan_headings = 9, fan_climbs = 5;
  double fan_heading_step_deg = 15.0, fan_climb_step_deg = 15.0;
  double clearance_clip = 3.0;
  enum class FanVelocities { kTrue, kStill, kEstimated } fan_velocities = FanVelocities::kTrue;
  // reactive: builtin:reactive's one-segment model; lookahead: builtin:lookahead's two-segment
  // model. The obstacles are read as `behind` says (above).
  enum class FanModel { kReactive, kLookahead } fan_model = FanModel::kReactive;

  size_t Size() const;
  size_t SlotSize() const;  // obstacles: values per slot
};

struct ObservationLayout {
  std::string name;  // the preset's name, or "custom"
  std::vector<ObservationComponent> components;
  size_t Size() const;
  bool Privileged() const;       // any velocity-bearing obstacle field: a teacher layout
  bool HasFeatures() const;      // any feature component (the policy computes those)
  std::string Describe() const;  // one line per value index, for policy-info and errors
};

// "dodgedrone-v1", "teacher-v1", "student-v1"; throws InputError for other names.
ObservationLayout ObservationPreset(const std::string& name);
std::vector<std::string> ObservationPresetNames();
// A preset name (scalar) or a component list, as in a policy's metadata. Sizes stated in the
// metadata (`size` per component) are checked. A key a component does not know is an error.
ObservationLayout ParseObservationLayout(const YAML::Node& node, const std::string& where);
// The layout as ParseObservationLayout reads it, in JSON: a preset's name, or the component
// list (with each component's `size`) for any other layout.
std::string ObservationLayoutJson(const ObservationLayout& layout);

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
