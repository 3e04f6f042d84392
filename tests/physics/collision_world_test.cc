// The collision world against the independent oracle of collision_oracle.h: exact distances for
// every obstacle shape, and thousands of seeded random passes (relative speeds up to 40 m/s,
// radii 0.05-3 m, grazing passes, spinning drone, both bodies moving) sampled densely in time.
// Bounds stated per shape pair in kDistanceBounds; for passes: no missed contact where the
// oracle finds penetration deeper than 1 mm, no reported contact where its clearance exceeds
// 1 mm.
#include "dodge/physics/collision_world.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>

#include "collision_oracle.h"
#include "dodge/physics/errors.h"

namespace dodge {
namespace {

const VehicleParams& Drone() {
  static const VehicleParams v = VehicleParams::Preset("dodgedrone");
  return v;
}

Eigen::Isometry3d Pose(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = q.toRotationMatrix();
  X.translation() = p;
  return X;
}

Eigen::Quaterniond RandomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
}

Eigen::Vector3d RandomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
}

Shape RandomShape(Shape::Type type, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> log_size(std::log(0.05), std::log(3.0));
  auto size = [&] { return std::exp(log_size(rng)); };
  switch (type) {
    case Shape::Type::kSphere:
      return Shape::Sphere(size());
    case Shape::Type::kBox:
      return Shape::Box(Eigen::Vector3d(size(), size(), size()));
    case Shape::Type::kCapsule:
      return Shape::Capsule(size(), size());
    case Shape::Type::kCylinder:
      return Shape::Cylinder(size(), size());
    case Shape::Type::kMesh:
      break;
  }
  return Shape::Sphere(1.0);
}

// Oracle distance from the drone body at X_WB to a shape at X_WO: exact for spheres (signed),
// alternating projections otherwise (0 when overlapping).
double OracleDistance(const Eigen::Isometry3d& X_WB, const Shape& shape,
                      const Eigen::Isometry3d& X_WO) {
  const auto drone = oracle::DroneSolids(Drone(), X_WB);
  if (shape.type() == Shape::Type::kSphere) {
    return oracle::DroneSphereDistance(drone, X_WO.translation(), shape.radius());
  }
  return oracle::DroneSolidDistance(drone, oracle::Solid::FromShape(shape, X_WO));
}

// Does the obstacle, eroded by `depth`, still overlap the drone (a penetration deeper than it)?
bool OraclePenetrates(const Eigen::Isometry3d& X_WB, const Shape& shape,
                      const Eigen::Isometry3d& X_WO, double depth) {
  const auto drone = oracle::DroneSolids(Drone(), X_WB);
  if (shape.type() == Shape::Type::kSphere) {
    return oracle::DroneSphereDistance(drone, X_WO.translation(), shape.radius()) < -depth;
  }
  const oracle::Solid eroded = oracle::Solid::FromShape(shape, X_WO).Eroded(depth);
  return oracle::DroneSolidDistance(drone, eroded) == 0.0 ||
         oracle::DroneSolidDistance(drone, eroded) < 1e-12;
}

struct DistanceBound {
  Shape::Type type;
  double separated;  // |world - oracle| when apart, m
};
// Error bounds of CollisionWorld::Distance per shape pair (drone box/disc vs obstacle).
constexpr DistanceBound kDistanceBounds[] = {
    {Shape::Type::kSphere, 1e-9},
    {Shape::Type::kBox, 1e-8},
    {Shape::Type::kCapsule, 1e-8},
    {Shape::Type::kCylinder, 1e-8},
};

TEST(CollisionWorld, DistancesMatchTheOracleForEveryShape) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const DistanceBound& bound : kDistanceBounds) {
    int separated = 0, overlapping = 0;
    double worst = 0.0;
    for (int i = 0; i < 300; ++i) {
      const Shape shape = RandomShape(bound.type, rng);
      const Eigen::Vector3d p_WO(0, 0, 0);
      const Eigen::Quaterniond q_WO = RandomRotation(rng);
      const double reach = shape.bounding_radius() + 0.3;
      const Eigen::Vector3d p_WB = RandomUnit(rng) * reach * (0.1 + 1.1 * (u(rng) + 1) / 2);
      const Eigen::Quaterniond q_WB = RandomRotation(rng);
      std::vector<WorldObject> objects = {{"o", shape, MakeStaticMotion(p_WO, q_WO)}};
      const CollisionWorld world(std::move(objects), Drone());
      const ObjectDistance d = world.Distance(0, p_WB, q_WB, 0.0);
      const double truth = OracleDistance(Pose(p_WB, q_WB), shape, Pose(p_WO, q_WO));
      if (truth > 1e-6) {
        ++separated;
        worst = std::max(worst, std::abs(d.distance - truth));
        EXPECT_NEAR(d.distance, truth, bound.separated) << shape.type_name() << " case " << i;
        // The witness points are on the two surfaces and `distance` apart.
        EXPECT_NEAR((d.point_on_drone_W - d.point_on_object_W).norm(), truth, 1e-6)
            << shape.type_name() << " witnesses, case " << i;
      } else if (bound.type == Shape::Type::kSphere) {
        ++overlapping;
        EXPECT_NEAR(d.distance, truth, 1e-6) << "sphere penetration depth, case " << i;
      } else if (OraclePenetrates(Pose(p_WB, q_WB), shape, Pose(p_WO, q_WO), 1e-6)) {
        ++overlapping;
        EXPECT_LT(d.distance, 0.0) << shape.type_name() << " overlap reported apart, case " << i;
      }
    }
    std::printf("%-8s separated %3d (max error %.2g m), overlapping %3d\n",
                Shape::TypeName(bound.type), separated, worst, overlapping);
    EXPECT_GT(separated, 100);
    EXPECT_GT(overlapping, 20);
  }
}

// One random pass: the drone with constant acceleration and spin over one 0.02 s step, the
// obstacle with constant velocity and spin, aimed so that the closest approach falls inside
// the step with a clearance around zero.
struct Pass {
  Eigen::Vector3d p0, v0, a, w_drone;
  Eigen::Quaterniond q0;
  Shape shape = Shape::Sphere(1.0);
  Eigen::Vector3d c0, v_obstacle, w_obstacle;
  Eigen::Quaterniond q_obstacle;

  Eigen::Isometry3d DroneAt(double t) const {
    const Eigen::Vector3d p = p0 + v0 * t + 0.5 * a * t * t;
    const double angle = w_drone.norm() * t;
    const Eigen::Quaterniond q =
        angle > 0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, w_drone.normalized())) * q0 : q0;
    return Pose(p, q);
  }
  Eigen::Isometry3d ObstacleAt(double t) const {
    const double angle = w_obstacle.norm() * t;
    const Eigen::Quaterniond q =
        angle > 0
            ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, w_obstacle.normalized())) * q_obstacle
            : q_obstacle;
    return Pose(c0 + v_obstacle * t, q);
  }
  std::vector<DroneKeyframe> Keyframes() const {
    std::vector<DroneKeyframe> path;
    for (int k = 0; k <= 8; ++k) {
      const double t = 0.0025 * k;
      const Eigen::Isometry3d X = DroneAt(t);
      path.push_back({t, X.translation(), Eigen::Quaterniond(X.linear()), v0 + a * t});
    }
    return path;
  }
};

Pass RandomPass(Shape::Type type, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Pass p;
  p.shape = RandomShape(type, rng);
  p.p0 = Eigen::Vector3d(0, 0, 2);
  p.q0 = RandomRotation(rng);
  p.v0 = RandomUnit(rng) * 30.0 * u(rng);
  p.a = RandomUnit(rng) * 20.0 * u(rng);
  p.w_drone = RandomUnit(rng) * 10.0 * u(rng);
  Eigen::Vector3d v_obstacle = RandomUnit(rng) * 20.0 * u(rng);
  // Keep relative speeds within 40 m/s.
  if ((v_obstacle - p.v0).norm() > 40.0)
    v_obstacle = p.v0 + (v_obstacle - p.v0).normalized() * 40.0;
  p.v_obstacle = v_obstacle;
  p.w_obstacle = RandomUnit(rng) * 5.0 * u(rng);
  p.q_obstacle = RandomRotation(rng);
  const double tc = 0.02 * u(rng);
  const Eigen::Vector3d drone_tc = p.DroneAt(tc).translation();
  const Eigen::Vector3d rel = p.v_obstacle - (p.v0 + p.a * tc);
  Eigen::Vector3d side = RandomUnit(rng);
  if (rel.norm() > 1e-9) side = (side - side.dot(rel.normalized()) * rel.normalized()).normalized();
  // Offsets from 0 to beyond the bounding spheres' touching distance: a mix of clear misses,
  // grazes and hits.
  const double offset = 1.15 * (p.shape.bounding_radius() + 0.19) * u(rng);
  p.c0 = drone_tc + side * offset - p.v_obstacle * tc;
  return p;
}

struct PassVerdict {
  double min_distance;      // oracle clearance over the step (signed for spheres)
  bool penetrates_1mm;      // oracle: deeper than 1 mm at some instant
  double first_touch = -1;  // oracle: first instant with distance <= 0
};

PassVerdict Oracle(const Pass& p) {
  // Dense sampling: at most 0.1 mm of relative motion between samples near the obstacle; far
  // from it (distance > 5 mm) the sampling may skip ahead by what the surfaces could close.
  const double closing = (p.v_obstacle - p.v0).norm() + p.a.norm() * 0.02 + p.w_drone.norm() * 0.2 +
                         p.w_obstacle.norm() * p.shape.max_extent_from_origin();
  const double fine = 1e-4 / std::max(closing, 1.0);
  PassVerdict v{std::numeric_limits<double>::infinity(), false};
  for (double t = 0.0; t <= 0.02 + 1e-12;) {
    const double d = OracleDistance(p.DroneAt(t), p.shape, p.ObstacleAt(t));
    v.min_distance = std::min(v.min_distance, d);
    if (d <= 0.0 && v.first_touch < 0) v.first_touch = t;
    if (d <= 0.0 && !v.penetrates_1mm) {
      v.penetrates_1mm = OraclePenetrates(p.DroneAt(t), p.shape, p.ObstacleAt(t), 1e-3);
    }
    t += d > 5e-3 ? std::max(fine, (d - 2e-3) / closing) : fine;
  }
  return v;
}

void RunPasses(Shape::Type type, int count, uint64_t seed) {
  std::mt19937_64 rng(seed);
  int hits = 0, misses = 0, ambiguous = 0;
  for (int i = 0; i < count; ++i) {
    const Pass pass = RandomPass(type, rng);
    std::vector<WorldObject> objects = {
        {"o", pass.shape,
         MakeConstantVelocityMotion(pass.c0, pass.v_obstacle,
                                    Spin{pass.q_obstacle, pass.w_obstacle}, nullptr)}};
    const CollisionWorld world(std::move(objects), Drone());
    const auto contact = world.FirstContact(pass.Keyframes(), CollisionMode::kSwept);
    const PassVerdict truth = Oracle(pass);
    if (truth.penetrates_1mm) {
      ++hits;
      ASSERT_TRUE(contact.has_value())
          << "missed a " << pass.shape.type_name() << " contact, pass " << i
          << " (oracle min distance " << truth.min_distance << ")";
      // Reported no later than the oracle's first touch (plus its sampling), and at an instant
      // where the surfaces are within a millimetre.
      EXPECT_LE(contact->t, truth.first_touch + 1e-4 / 1.0) << "pass " << i;
      EXPECT_LT(OracleDistance(pass.DroneAt(contact->t), pass.shape, pass.ObstacleAt(contact->t)),
                1e-3)
          << "pass " << i;
    } else if (truth.min_distance > 1e-3) {
      ++misses;
      ASSERT_FALSE(contact.has_value()) << "false " << pass.shape.type_name() << " contact, pass "
                                        << i << " (oracle clearance " << truth.min_distance << ")";
    } else {
      ++ambiguous;
    }
  }
  std::printf("%-8s passes: %d contacts, %d clear, %d within 1 mm of grazing\n",
              Shape::TypeName(type), hits, misses, ambiguous);
  EXPECT_GT(hits, count / 5);
  EXPECT_GT(misses, count / 5);
}

TEST(SweptContact, RandomPassesAgainstSpheres) { RunPasses(Shape::Type::kSphere, 2000, 41); }
TEST(SweptContact, RandomPassesAgainstBoxes) { RunPasses(Shape::Type::kBox, 150, 42); }
TEST(SweptContact, RandomPassesAgainstCapsules) { RunPasses(Shape::Type::kCapsule, 150, 43); }
TEST(SweptContact, RandomPassesAgainstCylinders) { RunPasses(Shape::Type::kCylinder, 150, 44); }

std::vector<DroneKeyframe> StraightStep(const Eigen::Vector3d& p0, const Eigen::Vector3d& v,
                                        double t0 = 0.0) {
  std::vector<DroneKeyframe> path;
  for (int k = 0; k <= 8; ++k) {
    const double t = t0 + 0.0025 * k;
    path.push_back({t, p0 + v * (t - t0), Eigen::Quaterniond::Identity(), v});
  }
  return path;
}

TEST(CollisionModes, OnlySweptCatchesAThinObstacleBetweenSamples) {
  // 30 m/s along x; a 5 cm sphere at x = 0.3 m is passed between t = 0 and t = 0.02 (0.6 m).
  std::vector<WorldObject> objects = {
      {"thin", Shape::Sphere(0.05), MakeStaticMotion({0.3, 0, 2}, Eigen::Quaterniond::Identity())}};
  const CollisionWorld world(std::move(objects), Drone());
  const auto path = StraightStep({0, 0, 2}, {30, 0, 0});
  EXPECT_FALSE(world.FirstContact(path, CollisionMode::kPoint).has_value());
  EXPECT_FALSE(world.FirstContact(path, CollisionMode::kBody).has_value());
  const auto swept = world.FirstContact(path, CollisionMode::kSwept);
  ASSERT_TRUE(swept.has_value());
  // The front rotor discs (centres at x = 0.075, y = +-0.1, radius 0.0648) touch the sphere
  // before the body box does (box: when the centre is 0.11 behind the sphere's; discs: when
  // it is 0.075 + sqrt(0.1148^2 - 0.1^2) = 0.1314 behind).
  const double lead = 0.075 + std::sqrt(0.1148 * 0.1148 - 0.1 * 0.1);
  // Within the contact tolerance (1e-4 m) of closing along the contact normal (about half of
  // the 30 m/s here).
  EXPECT_LE(swept->t, (0.3 - lead) / 30.0);
  EXPECT_NEAR(swept->t, (0.3 - lead) / 30.0, 1e-4 / 14.0);
  EXPECT_EQ(swept->object, 0u);
  EXPECT_NEAR(swept->normal_W.norm(), 1.0, 1e-9);
  EXPECT_LT(swept->normal_W.x(), -0.4);  // pointing back toward the drone
  EXPECT_NEAR((swept->point_W - Eigen::Vector3d(0.3, 0, 2)).norm(), 0.05, 1e-6);
}

TEST(CollisionModes, PointModeIsTheCentreInsideAnObstacle) {
  std::vector<WorldObject> objects = {
      {"big", Shape::Sphere(1.0), MakeStaticMotion({1.5, 0, 2}, Eigen::Quaterniond::Identity())}};
  const CollisionWorld world(std::move(objects), Drone());
  // Ends at x = 0.45: the body touches the sphere (surface at 0.5) but the centre is outside.
  const auto touching = StraightStep({0.29, 0, 2}, {8, 0, 0});
  EXPECT_FALSE(world.FirstContact(touching, CollisionMode::kPoint).has_value());
  EXPECT_TRUE(world.FirstContact(touching, CollisionMode::kBody).has_value());
  const auto inside = StraightStep({0.45, 0, 2}, {5, 0, 0});  // ends at x = 0.55 > 0.5
  EXPECT_TRUE(world.FirstContact(inside, CollisionMode::kPoint).has_value());
}

TEST(SweptContact, AnObstacleCrossingThePathBetweenSamplesIsCaught) {
  // Both move: the drone at 10 m/s along x, a 5 cm sphere at 50 m/s along -y crossing its path
  // at t = 0.01; at both step ends it is 0.28 m clear of the nearest rotor disc.
  std::vector<WorldObject> objects = {
      {"crosser", Shape::Sphere(0.05),
       MakeConstantVelocityMotion({0.1, 0.5, 2}, {0, -50, 0}, Spin{}, nullptr)}};
  const CollisionWorld world(std::move(objects), Drone());
  const auto path = StraightStep({0, 0, 2}, {10, 0, 0});
  EXPECT_FALSE(world.FirstContact(path, CollisionMode::kBody).has_value());
  const auto swept = world.FirstContact(path, CollisionMode::kSwept);
  ASSERT_TRUE(swept.has_value());
  EXPECT_GT(swept->t, 0.0);
  EXPECT_LT(swept->t, 0.01);
}

TEST(SweptContact, AnObstacleAppearingInsideTheDroneCountsAtItsAppearance) {
  std::vector<PoseSample> rows(3);
  rows[0].t = 0.0;
  rows[0].present = false;
  rows[1].t = 0.0125;
  rows[1].p_WO = {0.02, 0, 2};
  rows[2].t = 1.0;
  rows[2].p_WO = {0.02, 0, 2};
  std::vector<WorldObject> objects = {
      {"teleport", Shape::Sphere(0.3), MakeSampledMotion(rows, SampleEnds::kHold, "test")}};
  const CollisionWorld world(std::move(objects), Drone());
  const auto contact =
      world.FirstContact(StraightStep({0, 0, 2}, {0, 0, 0}), CollisionMode::kSwept);
  ASSERT_TRUE(contact.has_value());
  EXPECT_DOUBLE_EQ(contact->t, 0.0125);
  EXPECT_LT(contact->distance, 0.0);
}

TEST(SweptContact, StaticAndDynamicCandidatesAllCount) {
  // Many objects: the first contact is the earliest over all of them, in either list.
  std::vector<WorldObject> objects;
  for (int i = 0; i < 50; ++i) {
    objects.push_back({"s" + std::to_string(i), Shape::Box({0.2, 0.2, 0.2}),
                       MakeStaticMotion({3.0 + i, 5.0, 2}, Eigen::Quaterniond::Identity())});
  }
  objects.push_back({"wall", Shape::Box({0.1, 4, 4}),
                     MakeStaticMotion({0.5, 0, 2}, Eigen::Quaterniond::Identity())});
  objects.push_back({"ball", Shape::Sphere(0.1),
                     MakeConstantVelocityMotion({0.3, 0, 2}, {0, 0, 0.1}, Spin{}, nullptr)});
  const CollisionWorld world(std::move(objects), Drone());
  const auto contact =
      world.FirstContact(StraightStep({0, 0, 2}, {20, 0, 0}), CollisionMode::kSwept);
  ASSERT_TRUE(contact.has_value());
  // The ball (radius 0.1 at x = 0.3) is reached by the front discs when the drone's centre is
  // 0.075 + sqrt(0.1648^2 - 0.1^2) behind it; the wall's face (x = 0.45) only later.
  EXPECT_EQ(world.object(contact->object).id, "ball");
  const double lead = 0.075 + std::sqrt(0.1648 * 0.1648 - 0.1 * 0.1);
  EXPECT_NEAR(contact->t, (0.3 - lead) / 20.0, 1e-5);
}

TEST(Nearest, KNearestBySurfaceDistanceMatchTheOracle) {
  std::mt19937_64 rng(51);
  std::uniform_real_distribution<double> u(-6.0, 6.0);
  std::vector<WorldObject> objects;
  std::vector<Eigen::Isometry3d> poses;
  for (int i = 0; i < 200; ++i) {
    const Shape shape = RandomShape(i % 2 == 0 ? Shape::Type::kSphere : Shape::Type::kBox, rng);
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    const Eigen::Quaterniond q = RandomRotation(rng);
    // A quarter move: at the query time t = 0.5 s they are at p + 0.5 v.
    const Eigen::Vector3d v =
        i % 4 == 0 ? Eigen::Vector3d(u(rng), u(rng), u(rng)) : Eigen::Vector3d::Zero();
    poses.push_back(Pose(p + 0.5 * v, q));
    objects.push_back(
        {"o" + std::to_string(i), shape,
         i % 4 == 0 ? MakeConstantVelocityMotion(p, v, Spin{q, Eigen::Vector3d::Zero()}, nullptr)
                    : MakeStaticMotion(p, q)});
  }
  const CollisionWorld world(objects, Drone());
  int moving_among_nearest = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    const Eigen::Quaterniond q = RandomRotation(rng);
    std::vector<std::pair<double, size_t>> truth;
    for (size_t j = 0; j < objects.size(); ++j) {
      const double d = OracleDistance(Pose(p, q), objects[j].shape, poses[j]);
      truth.emplace_back(d, j);
    }
    std::sort(truth.begin(), truth.end());
    const auto nearest = world.Nearest(p, q, 0.5, 10);
    ASSERT_EQ(nearest.size(), 10u);
    for (size_t i = 0; i < 10; ++i) {
      // Overlapping boxes have oracle distance 0 but a negative world distance: compare the
      // clearance, and the order where the oracle separates them by more than the bound.
      EXPECT_NEAR(std::max(nearest[i].distance, 0.0), std::max(truth[i].first, 0.0), 1e-6);
      const bool apart_from_next = truth[i + 1].first - truth[i].first > 1e-5;
      const bool apart_from_previous = i == 0 || truth[i].first - truth[i - 1].first > 1e-5;
      if (truth[i].first > 1e-6 && apart_from_next && apart_from_previous) {
        EXPECT_EQ(nearest[i].object, truth[i].second)
            << "rank " << i << " world " << nearest[i].distance << " truth " << truth[i].first
            << " (next " << truth[i + 1].first << ", previous " << (i ? truth[i - 1].first : -1.0)
            << "), world's pick has oracle distance "
            << OracleDistance(Pose(p, q), objects[nearest[i].object].shape,
                              poses[nearest[i].object]);
      }
      moving_among_nearest += nearest[i].object % 4 == 0 ? 1 : 0;
    }
  }
  EXPECT_GT(moving_among_nearest, 40);  // the moving objects were really ranked
}

// Witness points in world axes: a 20 m square floor, as a mesh and as a thin box, posed off the
// origin and tilted, seen from a drone 1-3 m above it. The oracle is the plane (and a thin box
// under it for the mesh's distance): the object's witness lies on it, at the drone's foot point
// (within the drone's reach), and the two witnesses are `distance` apart along the normal.
// A closed box of 12 triangles, centred on the origin.
std::shared_ptr<TriangleMesh> BoxMesh(const Eigen::Vector3d& size) {
  auto m = std::make_shared<TriangleMesh>();
  for (int i = 0; i < 8; ++i)
    m->vertices.push_back(0.5 * Eigen::Vector3d(i & 1 ? size.x() : -size.x(),
                                                i & 2 ? size.y() : -size.y(),
                                                i & 4 ? size.z() : -size.z()));
  m->triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                  {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

// The k-nearest search bounds each mesh's BVH search by the k-th distance found so far, and
// each drone part's by the best part so far: what it returns must be, bit for bit, the first k
// of every object's own distance sorted (ties by object order), in a world of static mesh
// boxes (some twice, for exact ties), a mesh floor, and primitives (a quarter moving); and each
// mesh box's distance must match the oracle's for the box. Poses are near the objects, so most
// queries reach several parts and many meshes.
TEST(Nearest, MeshWorldsGiveEveryObjectsOwnDistanceBitForBit) {
  std::mt19937_64 rng(53);
  std::uniform_real_distribution<double> u(-5.0, 5.0), size(0.1, 2.5);
  std::vector<WorldObject> objects;
  struct Tessellated {
    size_t object;
    Shape box;
    Eigen::Isometry3d pose;
  };
  std::vector<Tessellated> boxes;  // the mesh boxes, for the oracle
  auto floor = std::make_shared<TriangleMesh>();
  floor->vertices = {{-20, -20, -5}, {20, -20, -5}, {20, 20, -5}, {-20, 20, -5}};
  floor->triangles = {{0, 1, 2}, {0, 2, 3}};
  objects.push_back({"floor", Shape::Mesh(floor),
                     MakeStaticMotion(Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity())});
  for (int i = 0; i < 120; ++i) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    const Eigen::Quaterniond q = RandomRotation(rng);
    if (i % 2 == 0) {
      const Eigen::Vector3d extent(size(rng), size(rng), size(rng));
      boxes.push_back({objects.size(), Shape::Box(extent), Pose(p, q)});
      objects.push_back(
          {"mesh" + std::to_string(i), Shape::Mesh(BoxMesh(extent)), MakeStaticMotion(p, q)});
      // A third of them twice, at the same pose: exact ties, also at the k-th place.
      if (i % 6 == 0) objects.push_back(objects.back());
      continue;
    }
    const Shape shape = RandomShape(i % 4 == 1 ? Shape::Type::kSphere : Shape::Type::kBox, rng);
    const Eigen::Vector3d v(u(rng), u(rng), u(rng));
    objects.push_back(
        {"o" + std::to_string(i), shape,
         i % 8 == 1 ? MakeConstantVelocityMotion(p, v, Spin{q, Eigen::Vector3d::Zero()}, nullptr)
                    : MakeStaticMotion(p, q)});
  }
  const CollisionWorld world(objects, Drone());
  int meshes_among_nearest = 0, overlapping = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    const Eigen::Quaterniond q = RandomRotation(rng);
    const double t = 0.5;
    std::vector<ObjectDistance> all;
    for (size_t j = 0; j < world.num_objects(); ++j) all.push_back(world.Distance(j, p, q, t));
    for (const Tessellated& b : boxes) {  // each part's own search is exact too
      const double truth = OracleDistance(Pose(p, q), b.box, b.pose);
      if (truth > 1e-6) {
        EXPECT_NEAR(all[b.object].distance, truth, 1e-6) << "mesh " << b.object;
      }
    }
    std::stable_sort(all.begin(), all.end(), [](const ObjectDistance& a, const ObjectDistance& b) {
      return a.distance < b.distance;
    });
    for (const size_t k : {size_t{1}, size_t{12}, size_t{48}}) {
      const auto nearest = world.Nearest(p, q, t, k);
      ASSERT_EQ(nearest.size(), k);
      for (size_t i = 0; i < k; ++i) {
        const std::string what = "trial " + std::to_string(trial) + " k " + std::to_string(k) +
                                 " rank " + std::to_string(i);
        EXPECT_EQ(nearest[i].object, all[i].object) << what;
        EXPECT_EQ(nearest[i].distance, all[i].distance) << what;
        EXPECT_EQ(nearest[i].point_on_object_W, all[i].point_on_object_W) << what;
        EXPECT_EQ(nearest[i].point_on_drone_W, all[i].point_on_drone_W) << what;
        EXPECT_EQ(nearest[i].v_object_W, all[i].v_object_W) << what;
        if (k == 48) {
          meshes_among_nearest += world.object(all[i].object).shape.type() == Shape::Type::kMesh;
          overlapping += all[i].distance <= 0.0;
        }
      }
    }
  }
  EXPECT_GT(meshes_among_nearest, 60 * 48 / 3);  // the test is about meshes
  EXPECT_GT(overlapping, 10);                    // and reaches overlaps (mesh 0, convex < 0)
}

// A tie at the k-th place found after it: the drone overlaps two meshes (both at distance 0).
// The second, moving and large, has the smaller bound and is searched first; the first, static,
// still wins the single place by object order, as in the sorted list of every distance.
TEST(Nearest, ATieFoundLaterGoesByObjectOrder) {
  const Eigen::Quaterniond identity = Eigen::Quaterniond::Identity();
  std::vector<WorldObject> objects = {
      {"small", Shape::Mesh(BoxMesh(Eigen::Vector3d(0.3, 0.3, 0.3))),
       MakeStaticMotion(Eigen::Vector3d(0.1, 0, 0), identity)},
      {"large", Shape::Mesh(BoxMesh(Eigen::Vector3d(8, 8, 0.01))),
       MakeConstantVelocityMotion(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                  Spin{identity, Eigen::Vector3d::Zero()}, nullptr)}};
  const CollisionWorld world(std::move(objects), Drone());
  const Eigen::Vector3d p = Eigen::Vector3d::Zero();
  ASSERT_EQ(world.Distance(0, p, identity, 0.0).distance, 0.0);
  ASSERT_EQ(world.Distance(1, p, identity, 0.0).distance, 0.0);
  const auto nearest = world.Nearest(p, identity, 0.0, 1);
  ASSERT_EQ(nearest.size(), 1u);
  EXPECT_EQ(nearest[0].object, 0u);
}

// Deep inside static boxes (as when contacts do not end the episode): penetrations deeper than
// the drone's size must still rank. Three boxes hold the drone's centre, 1.0, 0.6 and 0.9 m
// deep; the two nearest are the first and the third.
TEST(Nearest, DeepPenetrationsRankByTheirDepth) {
  const Eigen::Quaterniond identity = Eigen::Quaterniond::Identity();
  std::vector<WorldObject> objects;
  for (const double depth : {1.0, 0.6, 0.9})  // the centre this far above each box's floor
    objects.push_back({"box", Shape::Box(Eigen::Vector3d(8, 8, 4)),
                       MakeStaticMotion(Eigen::Vector3d(0, 0, 2.0 - depth), identity)});
  const CollisionWorld world(std::move(objects), Drone());
  const Eigen::Vector3d p = Eigen::Vector3d::Zero();
  ASSERT_LT(world.Distance(1, p, identity, 0.0).distance, -world.drone_bounding_radius());
  const auto nearest = world.Nearest(p, identity, 0.0, 2);
  ASSERT_EQ(nearest.size(), 2u);
  EXPECT_EQ(nearest[0].object, 0u);
  EXPECT_EQ(nearest[1].object, 2u);
  EXPECT_EQ(nearest[1].distance, world.Distance(2, p, identity, 0.0).distance);
}

TEST(CollisionWorld, WitnessPointsAreOnTheObjectInWorldAxes) {
  auto floor = std::make_shared<TriangleMesh>();
  floor->vertices = {{-10, -10, 0}, {10, -10, 0}, {10, 10, 0}, {-10, 10, 0}};
  floor->triangles = {{0, 1, 2}, {0, 2, 3}};
  const Eigen::Vector3d p_WO(3.0, -2.0, 0.5);
  const Eigen::Quaterniond q_WO(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 0).normalized()));
  const Eigen::Vector3d normal = q_WO * Eigen::Vector3d::UnitZ();
  const Shape slab = Shape::Box(Eigen::Vector3d(20, 20, 0.02));
  const Eigen::Vector3d p_slab = p_WO - 0.01 * normal;  // its top face is the floor's plane
  std::vector<WorldObject> objects = {{"floor", Shape::Mesh(floor), MakeStaticMotion(p_WO, q_WO)},
                                      {"slab", slab, MakeStaticMotion(p_slab, q_WO)}};
  const CollisionWorld world(std::move(objects), Drone());
  std::mt19937_64 rng(61);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (size_t object = 0; object < 2; ++object) {
    for (int i = 0; i < 50; ++i) {
      const Eigen::Vector3d foot = p_WO + q_WO * Eigen::Vector3d(4 * u(rng), 4 * u(rng), 0);
      const Eigen::Vector3d p_WB = foot + normal * (2.0 + u(rng));
      const Eigen::Quaterniond q_WB = RandomRotation(rng);
      const ObjectDistance d = world.Distance(object, p_WB, q_WB, 0.0);
      const double truth = OracleDistance(Pose(p_WB, q_WB), slab, Pose(p_slab, q_WO));
      const std::string what = world.object(object).id + " case " + std::to_string(i);
      EXPECT_NEAR(d.distance, truth, 1e-8) << what;
      EXPECT_NEAR(normal.dot(d.point_on_object_W - p_WO), 0.0, 1e-8) << "on the plane, " << what;
      EXPECT_LT((d.point_on_object_W - foot).norm(), 0.3) << "below the drone, " << what;
      EXPECT_NEAR(normal.dot(d.point_on_drone_W - d.point_on_object_W), d.distance, 1e-8)
          << "witnesses along the normal, " << what;
    }
  }
}

// Exact first hit of a segment with a solid sphere or box (slab method); -1 when it misses.
double RaySphere(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& c,
                 double r) {
  const Eigen::Vector3d m = o - c;
  const double b = m.dot(d), cc = m.squaredNorm() - r * r;
  const double disc = b * b - cc;
  if (disc < 0) return -1;
  const double s = -b - std::sqrt(disc);
  return s >= 0 ? s : -1;
}
double RayBox(const Eigen::Vector3d& o_W, const Eigen::Vector3d& d_W, const Eigen::Isometry3d& X,
              const Eigen::Vector3d& half) {
  const Eigen::Vector3d o = X.inverse() * o_W, d = X.linear().transpose() * d_W;
  double lo = 0, hi = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    const double a = (-half(i) - o(i)) / d(i), b = (half(i) - o(i)) / d(i);
    lo = std::max(lo, std::min(a, b));
    hi = std::min(hi, std::max(a, b));
  }
  return lo <= hi ? lo : -1;
}

TEST(Rays, FirstHitsMatchAnalyticIntersections) {
  std::mt19937_64 rng(71);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int hits = 0;
  for (int i = 0; i < 300; ++i) {
    const bool sphere = i % 2 == 0;
    const Eigen::Vector3d c(3 * u(rng), 3 * u(rng), 3 * u(rng));
    const Eigen::Quaterniond q = RandomRotation(rng);
    const Eigen::Vector3d size(0.5 + u(rng) * 0.4, 1.0 + u(rng) * 0.5, 0.8 + u(rng) * 0.3);
    const double radius = 0.7 + 0.5 * u(rng);
    std::vector<WorldObject> objects = {
        {"o", sphere ? Shape::Sphere(radius) : Shape::Box(size),
         MakeConstantVelocityMotion(c - Eigen::Vector3d(1, 0, 0), {2, 0, 0}, Spin{q, {0, 0, 0}},
                                    nullptr)}};  // at c when t = 0.5
    const CollisionWorld world(std::move(objects), Drone());
    const Eigen::Vector3d from(-8, u(rng), u(rng));
    const Eigen::Vector3d dir =
        (c + Eigen::Vector3d(0, 1.5 * u(rng), 1.5 * u(rng)) - from).normalized();
    const double truth =
        sphere ? RaySphere(from, dir, c, radius) : RayBox(from, dir, Pose(c, q), 0.5 * size);
    const auto hit = world.CastRay(from, from + 20 * dir, 0.5);
    if (truth < 0) {
      EXPECT_FALSE(hit.has_value()) << "case " << i;
      continue;
    }
    ++hits;
    ASSERT_TRUE(hit.has_value()) << "case " << i;
    EXPECT_NEAR(hit->distance, truth, 1e-6) << (sphere ? "sphere" : "box") << " case " << i;
    EXPECT_LT((hit->point_W - (from + truth * dir)).norm(), 1e-6);
    EXPECT_LT(hit->normal_W.dot(dir), 0.0);
    // Too short a segment misses.
    EXPECT_FALSE(world.CastRay(from, from + 0.99 * truth * dir, 0.5).has_value());
  }
  EXPECT_GT(hits, 40);
  EXPECT_LT(hits, 260);
}

TEST(CollisionModes, ParseAndPrint) {
  EXPECT_EQ(ParseCollisionMode("swept"), CollisionMode::kSwept);
  EXPECT_STREQ(ToString(ParseCollisionMode("point")), "point");
  EXPECT_THROW(ParseCollisionMode("continuous"), InputError);
}

}  // namespace
}  // namespace dodge
