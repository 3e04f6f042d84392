// Scenario files, `dodgebench-scenario/1`: one world (environment mesh, course bounds, start
// distribution, goal, time limit) and its obstacles with their shapes and scripted motions.
// Parsed strictly: unknown keys, missing fields, bad shapes and NaN are InputErrors naming the
// file, line and field. A Scenario is plain data plus the motions built from it; it is
// immutable and shared by every episode. SaveScenario writes it back so that loading the
// written file gives an equal Scenario (every number round-trips exactly).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dodge/physics/collision_world.h"
#include "dodge/physics/mesh_loading.h"
#include "dodge/physics/motion.h"
#include "dodge/physics/shapes.h"

namespace dodge {

// The built-in environments, in the order docs/guide/scenarios.md lists them.
const std::vector<std::string>& BuiltinEnvironments();
// The folder holding assets/ (vehicle-independent data: environments, levels): the
// DODGEBENCH_ASSETS environment variable when set, else the source tree's assets/ folder.
std::string AssetDir();

struct EnvironmentSpec {
  std::string name;  // a built-in environment's name, or "" for a user's mesh file
  std::string file;  // resolved path of the mesh file
  MeshLoadOptions options;
};

// Where episodes start: a box of positions (min == max for a fixed start) and a yaw range, both
// sampled uniformly from the episode's seed; the drone starts at rest (zero velocity and rates,
// level) with its motors either at hover speed or stopped.
enum class StartMotors { kHover, kRest };
struct StartSpec {
  Eigen::Vector3d position_min = Eigen::Vector3d::Zero();
  Eigen::Vector3d position_max = Eigen::Vector3d::Zero();
  double yaw_min = 0.0, yaw_max = 0.0;  // rad
  StartMotors motors = StartMotors::kHover;
};
struct StartState {
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
  double yaw = 0.0;
  StartMotors motors = StartMotors::kHover;
};
StartState SampleStart(const StartSpec& start, uint64_t seed);
class YamlFields;
// The `start` field of `parent` (a mapping or a preset's name), checked against `bounds`.
StartSpec ReadStart(YamlFields* parent, const AxisBox& bounds);
// DodgeDrone's two starts: its evaluation (hover at (0, 0, 1)) and its RL training
// (x in U(-1, 1), y in U(-9, 9), z in U(1, 9), motors at rest).
StartSpec DodgeDroneEvaluationStart();
StartSpec DodgeDroneTrainingStart();

// An obstacle's scripted motion as data (what the file says); MakeMotion builds the model.
struct MotionSpec {
  enum class Type { kStatic, kConstantVelocity, kPeriodic, kBallistic, kSamples };
  Type type = Type::kStatic;
  // Start pose (static, constant velocity, ballistic), the centre (periodic), or the
  // orientation of sample rows that carry none.
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();          // constant velocity; ballistic v0
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // rad/s, world axes (spin)
  std::optional<AxisBox> reflect_in;                           // constant velocity
  // periodic: p_i = position_i + amplitude_i sin(angular_frequency_i t + phase_i)
  Eigen::Vector3d amplitude = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_frequency = Eigen::Vector3d::Zero();  // rad/s
  Eigen::Vector3d phase = Eigen::Vector3d::Zero();              // rad
  // ballistic
  double launch_time = 0.0;
  double gravity = 9.8066;
  bool absent_before_launch = false;
  std::optional<Eigen::Vector2d> bounce;  // (z, restitution)
  // samples
  std::vector<PoseSample> rows;
  SampleEnds ends = SampleEnds::kHold;
  double time_offset = 0.0;  // s: the recording starts this far into its own time
};
MotionPtr MakeMotion(const MotionSpec& spec, const std::string& where);
const char* MotionTypeName(MotionSpec::Type type);

struct ObstacleSpec {
  std::string id;
  Shape shape;
  std::string mesh_file;  // resolved path, for mesh shapes
  MeshLoadOptions mesh_options;
  MotionSpec motion_spec;
  MotionPtr motion;
};

struct Scenario {
  std::string name;
  std::string source;  // the file it was read from
  std::optional<EnvironmentSpec> environment;
  AxisBox bounds{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  StartSpec start;
  double goal_x = 0.0;
  double time_limit = 0.0;  // s
  std::vector<ObstacleSpec> obstacles;
  // Free text about where the scenario came from (generator, level, seed, imported folder).
  std::map<std::string, std::string> provenance;
};

Scenario LoadScenario(const std::string& file);
// Relative file names inside (meshes, sample CSVs) are resolved against `base_dir`.
Scenario ParseScenario(const std::string& yaml, const std::string& source,
                       const std::string& base_dir);

// Writes `scenario` to `file` (atomically). Sample motions longer than a few rows go to CSV
// files in the folder `<file without .yaml>.samples/`, referenced relatively; mesh files are
// referenced relative to the new file's folder. Byte-identical output for equal scenarios.
void SaveScenario(const Scenario& scenario, const std::string& file);
// True when both describe the same world: every field but the name and the provenance, every
// number exactly. `difference` gets the first field that differs.
bool SameScenario(const Scenario& a, const Scenario& b, std::string* difference);

// The world objects of a scenario: the environment's mesh nodes (ids "env/<node>"), then the
// obstacles in file order.
std::vector<WorldObject> WorldObjects(const Scenario& scenario);

}  // namespace dodge
