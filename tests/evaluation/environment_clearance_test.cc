// The placement grid (evaluation/src/environment_clearance.h) against brute force over every
// triangle of the forest: distances, the inside test and Within give what the plain definitions
// give, and the instance shared per environment answers like one built for the test alone.
#include "environment_clearance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>

#include "dodge/physics/mesh_loading.h"

namespace dodge {
namespace {

const std::vector<MeshNode>& Forest() {
  static const std::vector<MeshNode> nodes =
      LoadMeshNodes(std::string(DODGE_SOURCE_DIR) + "/assets/environments/forest.glb", {});
  return nodes;
}

// The nearest triangle of all, capped.
double BruteSurfaceDistance(const std::vector<MeshNode>& nodes, const Eigen::Vector3d& p,
                            double cap) {
  double best = cap;
  for (const MeshNode& n : nodes)
    for (const auto& t : n.mesh->triangles)
      best = std::min(best, PointTriangleDistance(p, n.mesh->vertices[static_cast<size_t>(t[0])],
                                                  n.mesh->vertices[static_cast<size_t>(t[1])],
                                                  n.mesh->vertices[static_cast<size_t>(t[2])]));
  return best;
}

// Ray parity straight up over every triangle of every node, the test's own arithmetic.
bool BruteInside(const std::vector<MeshNode>& nodes, const Eigen::Vector3d& p_in) {
  const Eigen::Vector3d p = p_in + Eigen::Vector3d(1.3e-7, 0.7e-7, 0.0);
  for (const MeshNode& n : nodes) {
    int crossings = 0;
    for (const auto& t : n.mesh->triangles) {
      const Eigen::Vector3d& A = n.mesh->vertices[static_cast<size_t>(t[0])];
      const Eigen::Vector3d& B = n.mesh->vertices[static_cast<size_t>(t[1])];
      const Eigen::Vector3d& C = n.mesh->vertices[static_cast<size_t>(t[2])];
      auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
        return u.x() * v.y() - u.y() * v.x();
      };
      const Eigen::Vector2d a = A.head<2>(), b = B.head<2>(), c = C.head<2>(), q = p.head<2>();
      const double w0 = cross(b - a, q - a), w1 = cross(c - b, q - b), w2 = cross(a - c, q - c);
      if (!((w0 > 0 && w1 > 0 && w2 > 0) || (w0 < 0 && w1 < 0 && w2 < 0))) continue;
      if ((w1 * A.z() + w2 * B.z() + w0 * C.z()) / (w0 + w1 + w2) > p.z()) ++crossings;
    }
    if (crossings % 2 == 1) return true;
  }
  return false;
}

// Points over the course, a quarter of them close to a surface (on a trunk or the ground).
std::vector<Eigen::Vector3d> Points(size_t count) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> x(-5, 65), y(-10, 10), z(-0.5, 10), u(-0.3, 0.3);
  std::vector<Eigen::Vector3d> out;
  const auto& nodes = Forest();
  for (size_t i = 0; i < count; ++i) {
    if (i % 4 == 3) {
      const TriangleMesh& m = *nodes[i % nodes.size()].mesh;
      out.push_back(m.vertices[i % m.vertices.size()] + Eigen::Vector3d(u(rng), u(rng), u(rng)));
    } else {
      out.emplace_back(x(rng), y(rng), z(rng));
    }
  }
  return out;
}

TEST(EnvironmentClearance, AnswersLikeBruteForceOverEveryTriangle) {
  const EnvironmentClearance grid(Forest());
  int inside = 0, near = 0;
  for (const Eigen::Vector3d& p : Points(400)) {
    const double cap = 1.5;
    EXPECT_EQ(grid.SurfaceDistance(p, cap), BruteSurfaceDistance(Forest(), p, cap)) << p.transpose();
    const bool in = BruteInside(Forest(), p);
    EXPECT_EQ(grid.Inside(p), in) << p.transpose();
    inside += in ? 1 : 0;
    for (double d : {0.05, 0.3, 1.0}) {
      const bool within = in || BruteSurfaceDistance(Forest(), p, d + 1e-9) <= d;
      EXPECT_EQ(grid.Within(p, d, d + 1e-9), within) << p.transpose() << " " << d;
      EXPECT_EQ(grid.Within(p, d, d + 1e-9), grid.Distance(p, d + 1e-9) <= d);
      near += within ? 1 : 0;
    }
  }
  // The points test both answers.
  EXPECT_GT(inside, 10);
  EXPECT_GT(near, 50);
  EXPECT_LT(near, 3 * 400 - 50);
}

TEST(EnvironmentClearance, SharedPerEnvironmentAndLikeAPrivateOne) {
  const auto a = EnvironmentClearance::Shared(Forest());
  const auto b = EnvironmentClearance::Shared(Forest());
  EXPECT_EQ(a.get(), b.get());  // the same meshes: built once
  // Copies of the meshes are other meshes: another instance, the same answers.
  std::vector<MeshNode> copies = Forest();
  for (MeshNode& n : copies) n.mesh = std::make_shared<const TriangleMesh>(*n.mesh);
  const auto c = EnvironmentClearance::Shared(copies);
  EXPECT_NE(c.get(), a.get());
  const EnvironmentClearance own(Forest());
  for (const Eigen::Vector3d& p : Points(200)) {
    EXPECT_EQ(a->SurfaceDistance(p, 2.0), own.SurfaceDistance(p, 2.0));
    EXPECT_EQ(c->SurfaceDistance(p, 2.0), own.SurfaceDistance(p, 2.0));
    EXPECT_EQ(a->Inside(p), own.Inside(p));
    EXPECT_EQ(c->Within(p, 0.5, 0.5 + 1e-9), own.Within(p, 0.5, 0.5 + 1e-9));
  }
}

}  // namespace
}  // namespace dodge
