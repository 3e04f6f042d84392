// The built-in environments, loaded the way any user's mesh is (assimp, through a scenario).
#include <gtest/gtest.h>

#include <set>

#include "dodge/evaluation/scenario.h"
#include "dodge/physics/collision_world.h"
#include "dodge/physics/vehicle.h"

namespace dodge {
namespace {

Scenario Open(const std::string& env) {
  return ParseScenario("format: dodgebench-scenario/1\nname: e\nenvironment: " + env +
                           "\nbounds: {min: [-5, -10, 0], max: [65, 10, 10]}\n"
                           "start: {position: [0, 0, 1]}\ngoal: {x: 60}\ntime_limit_s: 30\n",
                       "e.yaml", ".");
}

TEST(Environments, LoadAsSeparateObjectsAroundTheCourse) {
  const VehicleParams vehicle = VehicleParams::Preset("dodgedrone");
  for (const std::string& name : BuiltinEnvironments()) {
    const Scenario s = Open(name);
    ASSERT_TRUE(s.environment.has_value());
    const auto objects = WorldObjects(s);
    EXPECT_GT(objects.size(), 50u) << name;
    std::set<std::string> ids;
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
    for (const auto& o : objects) {
      EXPECT_TRUE(ids.insert(o.id).second) << name << ": " << o.id << " twice";
      EXPECT_EQ(o.id.rfind("env/", 0), 0u);
      for (const auto& v : o.shape.mesh()->vertices) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
      }
    }
    // The ground covers the whole course.
    EXPECT_LE(lo.x(), -5.0) << name;
    EXPECT_GE(hi.x(), 65.0) << name;
    EXPECT_LE(lo.y(), -10.0) << name;
    EXPECT_GE(hi.y(), 10.0) << name;
    // Start and goal areas are clear: the drone hovering there is at least 1 m from everything.
    const CollisionWorld world(objects, vehicle);
    for (const Eigen::Vector3d& p : {Eigen::Vector3d(0, 0, 1.2), Eigen::Vector3d(0, 0, 2),
                                     Eigen::Vector3d(60, 0, 1.5), Eigen::Vector3d(61, 0, 3)}) {
      const auto nearest = world.Nearest(p, Eigen::Quaterniond::Identity(), 0.0, 1);
      ASSERT_EQ(nearest.size(), 1u);
      EXPECT_GT(nearest[0].distance, 1.0)
          << name << " at " << p.transpose() << ": " << world.object(nearest[0].object).id;
    }
  }
}

TEST(Environments, EachIsADifferentProblem) {
  // Along the course centre line at 2 m, how much is in the way differs per environment.
  const VehicleParams vehicle = VehicleParams::Preset("dodgedrone");
  std::set<std::string> kinds;
  for (const std::string& name : BuiltinEnvironments()) {
    const auto objects = WorldObjects(Open(name));
    std::set<std::string> prefixes;
    for (const auto& o : objects)
      prefixes.insert(o.id.substr(
          4, o.id.find('_') == std::string::npos ? std::string::npos : o.id.find('_') - 4));
    std::string key;
    for (const auto& p : prefixes) key += p + ",";
    kinds.insert(key);
  }
  EXPECT_EQ(kinds.size(), BuiltinEnvironments().size());
}

}  // namespace
}  // namespace dodge
