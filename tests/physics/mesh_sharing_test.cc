// Worlds share what they build from a mesh (FCL's tree, Bullet's ray shape) for as long as the
// mesh lives, across worlds built one after the other. The oracle: a world built from a copy of
// the mesh (another object, so a tree built afresh) answers every query with the same bits.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <random>
#include <vector>

#include "dodge/physics/collision_world.h"
#include "dodge/physics/motion.h"
#include "dodge/physics/shapes.h"

namespace dodge {
namespace {

const VehicleParams& Drone() {
  static const VehicleParams v = VehicleParams::Preset("dodgedrone");
  return v;
}

// A bumpy height field of n x n cells (closed enough for distances and rays), `seed` shaping it.
std::shared_ptr<const TriangleMesh> Terrain(int n, unsigned seed) {
  auto m = std::make_shared<TriangleMesh>();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> bump(-0.3, 0.3);
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) m->vertices.emplace_back(x * 0.5, y * 0.5, bump(rng));
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const int a = y * (n + 1) + x, b = a + 1, c = a + n + 1, d = c + 1;
      m->triangles.push_back({a, b, d});
      m->triangles.push_back({a, d, c});
    }
  return m;
}

std::vector<WorldObject> Objects(std::shared_ptr<const TriangleMesh> mesh) {
  std::vector<WorldObject> objects;
  objects.push_back({"terrain", Shape::Mesh(std::move(mesh)),
                     MakeStaticMotion(Eigen::Vector3d(-2, -2, 0), Eigen::Quaterniond::Identity())});
  objects.push_back({"ball", Shape::Sphere(0.4),
                     MakeStaticMotion(Eigen::Vector3d(1, 1, 2), Eigen::Quaterniond::Identity())});
  return objects;
}

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool SameBits(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0;
}

// Every answer of the world at a fixed set of poses, for comparing worlds bit for bit.
struct Answers {
  std::vector<double> numbers;
  std::vector<Eigen::Vector3d> points;
};
Answers Ask(const CollisionWorld& world) {
  Answers out;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 40; ++i) {
    const Eigen::Vector3d p(2.0 + 2.0 * u(rng), 2.0 + 2.0 * u(rng), 0.8 + 0.7 * u(rng));
    const Eigen::Quaterniond q =
        Eigen::Quaterniond(1.0, 0.2 * u(rng), 0.2 * u(rng), 0.2 * u(rng)).normalized();
    for (const ObjectDistance& d : world.Nearest(p, q, 0.0, 2)) {
      out.numbers.push_back(static_cast<double>(d.object));
      out.numbers.push_back(d.distance);
      out.points.push_back(d.point_on_drone_W);
      out.points.push_back(d.point_on_object_W);
    }
    const std::vector<DroneKeyframe> path = {
        {0.0, p, q, Eigen::Vector3d(0, 0, -8)},
        {0.02, p + Eigen::Vector3d(0, 0, -0.16), q, Eigen::Vector3d(0, 0, -8)}};
    if (const auto c = world.FirstContact(path, CollisionMode::kSwept)) {
      out.numbers.push_back(c->t);
      out.points.push_back(c->point_W);
    } else {
      out.numbers.push_back(-1.0);
    }
    if (const auto hit = world.CastRay(p, p + Eigen::Vector3d(0, 0, -5), 0.0)) {
      out.numbers.push_back(hit->distance);
      out.points.push_back(hit->point_W);
    } else {
      out.numbers.push_back(-1.0);
    }
  }
  return out;
}

void ExpectSameBits(const Answers& a, const Answers& b) {
  ASSERT_EQ(a.numbers.size(), b.numbers.size());
  ASSERT_EQ(a.points.size(), b.points.size());
  for (size_t i = 0; i < a.numbers.size(); ++i)
    EXPECT_TRUE(SameBits(a.numbers[i], b.numbers[i])) << i << ": " << a.numbers[i] << " vs "
                                                      << b.numbers[i];
  for (size_t i = 0; i < a.points.size(); ++i)
    EXPECT_TRUE(SameBits(a.points[i], b.points[i])) << i;
}

TEST(MeshSharing, ALaterWorldOnTheSameMeshAnswersLikeAFreshlyBuiltOne) {
  const auto mesh = Terrain(24, 1);
  Answers first;
  {
    const CollisionWorld world(Objects(mesh), Drone());
    first = Ask(world);
  }  // the only world is gone; the mesh lives on, and so does what was built from it
  const CollisionWorld again(Objects(mesh), Drone());
  const CollisionWorld fresh(Objects(std::make_shared<const TriangleMesh>(*mesh)), Drone());
  const Answers shared = Ask(again), oracle = Ask(fresh);
  ASSERT_FALSE(oracle.numbers.empty());
  ExpectSameBits(shared, oracle);
  ExpectSameBits(first, oracle);
}

TEST(MeshSharing, ANewMeshIsNeverAnsweredWithADeadOnesTree) {
  // Meshes die and others of other shapes take their place (often at the same address): each
  // world must answer as one built on a private copy of its own mesh.
  for (unsigned seed = 0; seed < 6; ++seed) {
    const auto mesh = Terrain(8 + static_cast<int>(seed) * 3, 100 + seed);
    const CollisionWorld world(Objects(mesh), Drone());
    const CollisionWorld fresh(Objects(std::make_shared<const TriangleMesh>(*mesh)), Drone());
    ExpectSameBits(Ask(world), Ask(fresh));
  }
}

}  // namespace
}  // namespace dodge
