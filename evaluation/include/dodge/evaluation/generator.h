// The scenario generator: DodgeDrone's group model (envsim/generate_environment) implemented
// faithfully, plus what it lacked. A level is a list of groups; each group fills its box with
// ceil(dx * dy * density) spheres (scale = diameter, uniform in its range) whose motion follows
// a 6-character code for (position, Euler angles, velocity, Euler rates, acceleration, Euler
// accelerations): '0' zero, 'c' one uniform draw held constant, 'r' a fresh draw every step.
// Moving objects are integrated for max_time at dt (omega += alpha dt, v += a dt,
// euler += omega dt, p += v dt), cut at the first sample outside the group box, and played
// back and forth (DodgeDrone's ping-pong). Our additions: groups of ballistic throws and of
// periodic crossers; placement that tests the whole sphere over its whole trajectory against
// the exclusion zones and the environment mesh, redrawing instead of dropping; a difficulty
// summary. Every draw comes from a stream derived from (seed, group, object, attempt), so the
// same seed gives the same scenario, byte for byte, on any machine.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dodge/evaluation/scenario.h"

namespace dodge {

// [min_x, max_x, min_y, max_y, min_z, max_z], DodgeDrone's box layout.
using Box6 = std::array<double, 6>;

struct ObstacleGroup {
  enum class Kind { kDodgeDrone, kBallistic, kPeriodic };
  std::string name;
  Kind kind = Kind::kDodgeDrone;
  std::string traj_type = "cc0000";  // DodgeDrone's motion code
  double density = 1.0;              // objects per m^2 of the box's x-y area
  Box6 pos_bb{}, vel_bb{}, acc_bb{}, att_bb{}, omega_bb{}, angacc_bb{};  // m, m/s, m/s^2, deg...
  std::array<double, 2> scale{0.1, 3.0};                                 // diameter range, m
  // Ballistic: launch instant range (s); v0 from vel_bb with |vy| toward the far side, launched
  // from a side face of the box at a height in the box's z range.
  std::array<double, 2> launch_time{0.0, 0.0};
  // Periodic crossers: amplitude along y (m) and period (s) ranges; phase uniform.
  std::array<double, 2> amplitude{0.0, 0.0};
  std::array<double, 2> period{1.0, 1.0};
  size_t Count() const;  // ceil(dx * dy * density)
};

enum class Placement {
  kResample,    // ours: the whole sphere, over its whole trajectory, clear of the exclusion
                // zones and the environment; a failing draw is redrawn (counts stay exact)
  kDodgeDrone,  // DodgeDrone's: only the initial centre is tested, failing objects dropped
};

struct LevelConfig {
  std::string name;
  std::string source;
  std::string description;
  double dt = 0.02;        // s
  double max_time = 30.0;  // s
  std::vector<Box6> exclusion_zones;
  std::vector<ObstacleGroup> groups;
  Placement placement = Placement::kResample;
  StartSpec start = DodgeDroneEvaluationStart();
};

// Reads a `dodgebench-level/1` file or one of DodgeDrone's obstacle_config.yaml files (no
// `format` key; every mapping-valued key is a group, in file order). Strict either way.
LevelConfig LoadLevel(const std::string& file);
// A built-in level ("easy", "medium", "hard") from assets/levels/, or a file path.
LevelConfig LoadLevelByName(const std::string& name_or_file);
// The environment an option names: "none" (nullopt), a built-in environment (its asset) or a mesh
// file; throws InputError for a name that is none of these.
std::optional<EnvironmentSpec> ResolveEnvironment(const std::string& name);

struct GenerateOptions {
  uint64_t seed = 0;
  std::string environment = "none";  // "none", a built-in environment, or a mesh file
  int max_attempts = 1000;           // per object, with Placement::kResample
  bool summarize = true;             // add the difficulty summary to the provenance
};

// Throws InputError when an object cannot be placed within max_attempts.
Scenario GenerateScenario(const LevelConfig& level, const GenerateOptions& options);

struct DifficultySummary {
  size_t static_obstacles = 0, moving_obstacles = 0, environment_objects = 0;
  double density = 0.0;  // obstacles per m^2 of the course (start x to goal x, full width)
  // Radii (m) and peak speeds of the moving obstacles over the time limit (m/s).
  double radius_min = 0, radius_median = 0, radius_max = 0;
  double speed_median = 0, speed_p90 = 0, speed_max = 0;
  // The diameter of the largest ball that can travel from the start plane to the goal plane
  // among the static obstacles, the environment and the bounds (a 0.25 m grid, capped at 4 m).
  double static_gap = 0.0;
  std::string OneLine() const;
};
DifficultySummary Summarize(const Scenario& scenario);

}  // namespace dodge
