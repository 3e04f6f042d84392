// The observation vocabulary: one type per component a policy's layout may list, and the layout
// (an ordered list of them). A component type holds only its own settings; parsing, size,
// description, JSON and building are written per type, side by side (observation.cc), and a
// new component is a new type in the ObservationComponent variant with those five functions.
// docs/guide/observations.md documents the vocabulary and the presets index by index.
//
// Frames: world x toward the goal, y left, z up; R_WB maps body to world; SI units; built from
// the state after the step, obstacles at the same instant.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <variant>
#include <vector>

namespace dodge {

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
const char* ToString(ObstacleField field);
size_t FieldSize(ObstacleField field);
bool IsPrivileged(ObstacleField field);  // the obstacle's true velocity in any form

// Feature components (candidate_clearance) read at most this many obstacle slots.
constexpr int kMaxFeatureSlots = 256;

namespace component {

// A constant goal velocity (m/s, world axes): 3 values.
struct GoalVelocity {
  static constexpr const char* kName = "goal_velocity";
  Eigen::Vector3d value = Eigen::Vector3d::Zero();
  size_t Size() const { return 3; }
};

// R_WB: 9 values, column-major (the body axes in W) or row-major.
struct RotationMatrix {
  static constexpr const char* kName = "rotation_matrix";
  bool column_major = true;
  size_t Size() const { return 9; }
};

// p_WB (m): 3 values.
struct Position {
  static constexpr const char* kName = "position";
  size_t Size() const { return 3; }
};

// v_WB (m/s), world or body axes: 3 values.
struct Velocity {
  static constexpr const char* kName = "velocity";
  bool body_frame = false;
  size_t Size() const { return 3; }
};

// w_WB_B (rad/s): 3 values.
struct BodyRates {
  static constexpr const char* kName = "body_rates";
  size_t Size() const { return 3; }
};

// q_WB as w, x, y, z: 4 values.
struct Quaternion {
  static constexpr const char* kName = "quaternion";
  size_t Size() const { return 4; }
};

// The four rotors' speeds (rad/s): 4 values.
struct MotorSpeeds {
  static constexpr const char* kName = "motor_speeds";
  size_t Size() const { return 4; }
};

// The command the episode applies over the next step (its action delay): thrust and rates, after
// a first value that is 1 when a command is pending if `presence`.
struct PendingCommand {
  static constexpr const char* kName = "pending_command";
  bool presence = false;
  size_t Size() const { return presence ? 5 : 4; }
};

// Bound minus position for each listed face (0..5 = x_min, x_max, y_min, y_max, z_min, z_max).
struct WorldBoxDistance {
  static constexpr const char* kName = "world_box_distance";
  std::vector<int> faces;
  size_t Size() const { return faces.size(); }
};

// `count` obstacle slots, nearest first, each holding `fields`.
struct Obstacles {
  static constexpr const char* kName = "obstacles";
  enum class Sort { kClippedCentreDistance, kSurfaceDistance };
  enum class TieOrder { kSceneList, kDynamicFirst };
  int count = 0;
  std::vector<ObstacleField> fields;
  bool clamp_velocity_direction = false;  // velocity_direction {clamp: true}: negatives -> 0
  Sort sort = Sort::kSurfaceDistance;
  double clip_range = 1e9;  // m
  // surface_distance only: obstacles whose nearest surface point lies more than `behind` m
  // behind the drone along world x (the flight direction) are not observed; the slots hold the
  // nearest of the rest (off when infinite)
  double behind = std::numeric_limits<double>::infinity();
  TieOrder tie_order = TieOrder::kDynamicFirst;
  double velocity_interval = 0.02;  // s, for estimated velocities (one control step at 50 Hz)
  bool pad_beyond_range = true;     // false: DodgeDrone's "true_value"
  std::vector<double> padding;      // one slot's values when there is no obstacle (or beyond range)
  size_t SlotSize() const;          // values per slot
  size_t Size() const { return static_cast<size_t>(count) * SlotSize(); }
  bool Has(ObstacleField field) const;
};

// A feature component, computed by the policy's feature stage from what it senses
// (policies/include/dodge/policies/planning/feature_stage.h), never by the evaluator: for each
// velocity of a candidate fan, the planner model's clearance from the nearest `count` obstacles
// and the bounds, at most `clip` (m); the obstacles move at their velocities [privileged], at
// the velocities the policy estimates from their centres `velocity_interval` apart, or stand
// still.
struct CandidateClearance {
  static constexpr const char* kName = "candidate_clearance";
  enum class Velocities { kTrue, kStill, kEstimated };
  // reactive: builtin:reactive's one-segment model; lookahead: builtin:lookahead's two-segment
  // model.
  enum class Model { kReactive, kLookahead };
  int count = 0;
  std::vector<double> speeds{6.0, 3.6, 1.8};  // m/s
  int headings = 9, climbs = 5;
  double heading_step_deg = 15.0, climb_step_deg = 15.0;
  double clip = 3.0;  // m
  Velocities velocities = Velocities::kTrue;
  double velocity_interval = 0.02;  // s, with Velocities::kEstimated
  Model model = Model::kReactive;
  // The obstacles are read as Obstacles::behind says.
  double behind = std::numeric_limits<double>::infinity();
  size_t Size() const { return speeds.size() * static_cast<size_t>(headings * climbs); }
};

}  // namespace component

using ObservationComponent =
    std::variant<component::GoalVelocity, component::RotationMatrix, component::Position,
                 component::Velocity, component::BodyRates, component::Quaternion,
                 component::MotorSpeeds, component::PendingCommand, component::WorldBoxDistance,
                 component::Obstacles, component::CandidateClearance>;

size_t Size(const ObservationComponent& c);
const char* Name(const ObservationComponent& c);  // as layouts spell it ("obstacles")
// Whether the evaluator senses it (false: a feature component, the policy's to compute).
bool IsSensed(const ObservationComponent& c);
// Whether it carries the obstacles' true velocities in any form.
bool IsPrivileged(const ObservationComponent& c);

struct ObservationLayout {
  std::string name;  // the preset's name, or "custom"
  std::vector<ObservationComponent> components;
  size_t Size() const;
  bool Privileged() const;       // any velocity-bearing component: a teacher layout
  bool HasFeatures() const;      // any feature component (the policy computes those)
  std::string Describe() const;  // one line per value index, for policy-info and errors
};

// "dodgedrone-v1", "teacher-v1", "student-v1"; throws InputError for other names.
ObservationLayout ObservationPreset(const std::string& name);
std::vector<std::string> ObservationPresetNames();
// A preset name or a component list, in YAML or JSON text, as in a policy's metadata. Sizes
// stated in the metadata (`size` per component) are checked. A key a component does not know is
// an error; errors name `where` and the component's index.
ObservationLayout ParseObservationLayout(const std::string& text, const std::string& where);
// The layout as ParseObservationLayout reads it, in JSON: a preset's name, or the component
// list (with each component's `size`) for any other layout.
std::string ObservationLayoutJson(const ObservationLayout& layout);

}  // namespace dodge
