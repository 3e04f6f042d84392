// The read-only static map a policy may declare it reads (PolicySpec::static_map): the
// scenario's static obstacles and its environment mesh, what a prior map of the course gives,
// queried for body distances, nearest points and rays. Moving obstacles are not in it: they
// reach a policy only through its observation. Built once per scenario and shared by every
// episode and thread; the evaluator hands it to the policy in its per-episode state
// (PolicyState::map).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dodge/evaluation/scenario.h"
#include "dodge/physics/collision_world.h"
#include "dodge/physics/vehicle.h"

namespace dodge {

class StaticMap {
 public:
  StaticMap(const Scenario& scenario, const VehicleParams& vehicle);
  StaticMap(const StaticMap&) = delete;
  StaticMap& operator=(const StaticMap&) = delete;

  // The static parts, in scenario order (ids as in results files: obstacle ids, env/<node>).
  size_t size() const { return world_.num_objects(); }
  const std::string& id(size_t part) const { return world_.object(part).id; }
  // The k parts nearest to the drone body at (p_WB, q_WB) by signed surface distance, nearest
  // first (ObjectDistance::object indexes the parts, not the scenario's obstacles).
  std::vector<ObjectDistance> Nearest(const Eigen::Vector3d& p_WB, const Eigen::Quaterniond& q_WB,
                                      size_t k) const {
    return world_.Nearest(p_WB, q_WB, 0.0, k);
  }
  // The first static surface on the segment from `from_W` to `to_W`.
  std::optional<RayHit> Ray(const Eigen::Vector3d& from_W, const Eigen::Vector3d& to_W) const {
    return world_.CastRay(from_W, to_W, 0.0);
  }

 private:
  CollisionWorld world_;
};

}  // namespace dodge
