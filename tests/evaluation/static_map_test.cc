// The static map view: the scenario's static parts only (moving obstacles reach a policy through
// its observation alone), queried as the collision world answers; handed to a policy that
// declares it, which makes the policy `+map`.
#include "dodge/evaluation/static_map.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dodge/evaluation/episode.h"
#include "dodge/physics/errors.h"
#include "spheres.h"

namespace dodge {
namespace {

using ::testing::HasSubstr;
using testing::Spheres;

TEST(StaticMap, HoldsTheStaticPartsOnlyAndAnswersAsTheWorld) {
  const VehicleParams vehicle = VehicleParams::Preset("dodgedrone");
  // A static sphere ahead and a moving one between it and the drone.
  const Scenario sc = Spheres({{{5, 0, 1}, 0.5}}, {{{2, 0, 1}, {0, 1, 0}}});
  const CollisionWorld world(WorldObjects(sc), vehicle);
  const StaticMap map(sc, vehicle);
  ASSERT_EQ(map.size(), 1u);
  EXPECT_EQ(map.id(0), "s0");
  const Eigen::Vector3d p(0, 0, 1);
  const Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  const std::vector<ObjectDistance> nearest = map.Nearest(p, q, 4);
  ASSERT_EQ(nearest.size(), 1u);  // the moving sphere is not in the map
  const ObjectDistance truth = world.Distance(0, p, q, 0.0);
  EXPECT_EQ(nearest[0].distance, truth.distance);
  EXPECT_EQ(nearest[0].point_on_object_W, truth.point_on_object_W);
  // Along +x the world's ray stops at the moving sphere (x = 1.5), the map's at the static one.
  const auto through_world = world.CastRay(p, Eigen::Vector3d(10, 0, 1), 0.0);
  const auto through_map = map.Ray(p, Eigen::Vector3d(10, 0, 1));
  ASSERT_TRUE(through_world && through_map);
  EXPECT_NEAR(through_world->distance, 1.5, 1e-9);
  EXPECT_NEAR(through_map->distance, 4.5, 1e-9);
  EXPECT_FALSE(map.Ray(p, Eigen::Vector3d(0, 5, 1)).has_value());
}

// Hovers, and records the map's distance to the nearest static part at every step.
class MapReader final : public Policy {
 public:
  MapReader() {
    spec_.name = "map reader";
    spec_.source = "test:map";
    spec_.observation.components.push_back(component::Position{});
    spec_.static_map = true;
  }
  const PolicySpec& spec() const override { return spec_; }
  std::unique_ptr<PolicyState> NewEpisode() const override {
    return std::make_unique<PolicyState>();
  }
  Command<double> Act(const double* o, PolicyState* state) const override {
    if (state->map == nullptr) throw std::runtime_error("no map");
    const auto n =
        state->map->Nearest(Eigen::Vector3d(o[0], o[1], o[2]), Eigen::Quaterniond::Identity(), 1);
    seen.push_back(n.empty() ? -1.0 : n[0].distance);
    return Command<double>::Ctbr(9.8066, Eigen::Vector3d::Zero());
  }
  mutable std::vector<double> seen;  // single-threaded test

 private:
  PolicySpec spec_;
};

TEST(StaticMap, ReachesAPolicyThatDeclaresItAndMakesItPlusMap) {
  const VehicleParams vehicle = VehicleParams::Preset("dodgedrone");
  Scenario sc = Spheres({{{5, 0, 1}, 0.5}}, {{{2, 0, 1}, {0, 1, 0}}});
  sc.start.position_min = sc.start.position_max = Eigen::Vector3d(0, 0, 1);
  sc.time_limit = 0.2;
  const CollisionWorld world(WorldObjects(sc), vehicle);
  const StaticMap map(sc, vehicle);
  MapReader policy;
  EXPECT_EQ(std::string(ToString(Privilege(policy.spec()))), "+map");
  const EpisodeResult r = RunEpisode(sc, world, vehicle, policy, EpisodeConfig{}, 1, &map);
  EXPECT_EQ(r.end, EpisodeEnd::kTimeout) << r.error;
  ASSERT_EQ(policy.seen.size(), 10u);
  for (double d : policy.seen) EXPECT_GT(d, 3.5);  // the static sphere, never the moving one
  try {
    RunEpisode(sc, world, vehicle, policy, EpisodeConfig{}, 1);
    FAIL() << "ran without its map";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("reads the static map, and none was given"));
  }
}

}  // namespace
}  // namespace dodge
