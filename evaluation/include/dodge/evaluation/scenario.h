// Scenario files, `dodgebench-scenario/1`: one world (environment mesh, course bounds, start,
// goal, time limit) and its obstacles with their shapes and scripted motions. Parsed strictly:
// unknown keys, missing fields, bad shapes and NaN are InputErrors naming the file, line and
// field. A Scenario is immutable and shared by every episode.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dodge/physics/collision_world.h"
#include "dodge/physics/mesh_loading.h"
#include "dodge/physics/motion.h"
#include "dodge/physics/shapes.h"

namespace dodge {

struct EnvironmentSpec {
  std::string file;  // resolved path of the mesh file
  MeshLoadOptions options;
};

struct ObstacleSpec {
  std::string id;
  Shape shape;
  MotionPtr motion;
};

struct Scenario {
  std::string name;
  std::string source;  // the file it was read from
  std::optional<EnvironmentSpec> environment;
  AxisBox bounds{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  Eigen::Vector3d start_position = Eigen::Vector3d::Zero();
  double goal_x = 0.0;
  double time_limit = 0.0;  // s
  std::vector<ObstacleSpec> obstacles;
};

Scenario LoadScenario(const std::string& file);
// Relative file names inside (meshes, sample CSVs) are resolved against `base_dir`.
Scenario ParseScenario(const std::string& yaml, const std::string& source,
                       const std::string& base_dir);

// The world objects of a scenario: the environment's mesh nodes (ids "env/<node>"), then the
// obstacles in file order.
std::vector<WorldObject> WorldObjects(const Scenario& scenario);

}  // namespace dodge
