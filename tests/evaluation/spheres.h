// Small scenes of spheres for the observation and feature-stage tests: static spheres (centre,
// radius) and moving ones (start, constant velocity; radius 0.5 m), in DodgeDrone's course.
#pragma once

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "dodge/evaluation/scenario.h"

namespace dodge::testing {

inline Scenario Spheres(const std::vector<std::pair<Eigen::Vector3d, double>>& statics,
                        const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& movers) {
  Scenario s;
  s.bounds = AxisBox{Eigen::Vector3d(-5, -10, 0), Eigen::Vector3d(65, 10, 10)};
  s.goal_x = 60;
  s.time_limit = 30;
  int k = 0;
  for (const auto& [p, r] : statics) {
    ObstacleSpec o{"s" + std::to_string(k++), Shape::Sphere(r), "", {}, {}, nullptr};
    o.motion_spec.position = p;
    o.motion = MakeMotion(o.motion_spec, o.id);
    s.obstacles.push_back(o);
  }
  for (const auto& [p, v] : movers) {
    ObstacleSpec o{"m" + std::to_string(k++), Shape::Sphere(0.5), "", {}, {}, nullptr};
    o.motion_spec.type = MotionSpec::Type::kConstantVelocity;
    o.motion_spec.position = p;
    o.motion_spec.velocity = v;
    o.motion = MakeMotion(o.motion_spec, o.id);
    s.obstacles.push_back(o);
  }
  return s;
}

}  // namespace dodge::testing
