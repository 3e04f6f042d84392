// Meshes through assimp: one object per node, units and axes, a GLB round trip; and mesh
// obstacles in the collision world against the analytic box they tessellate.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "../evaluation/test_files.h"
#include "collision_oracle.h"
#include "dodge/physics/collision_world.h"
#include "dodge/physics/errors.h"
#include "dodge/physics/mesh_loading.h"

namespace dodge {
namespace {

// OBJ text for an axis-aligned box from lo to hi, as object `name`, vertex indices from `base`.
std::string ObjBox(const std::string& name, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                   int base) {
  std::string s = "o " + name + "\n";
  for (int i = 0; i < 8; ++i) {
    s += "v " + std::to_string(i & 1 ? hi.x() : lo.x()) + " " +
         std::to_string(i & 2 ? hi.y() : lo.y()) + " " + std::to_string(i & 4 ? hi.z() : lo.z()) +
         "\n";
  }
  // 12 triangles, outward winding.
  const int faces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                            {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& f : faces) {
    s += "f " + std::to_string(base + f[0] + 1) + " " + std::to_string(base + f[1] + 1) + " " +
         std::to_string(base + f[2] + 1) + "\n";
  }
  return s;
}

TEST(MeshLoading, EveryNodeIsItsOwnObject) {
  testing::TempDir dir;
  const std::string file = dir.Write("two.obj", ObjBox("shelf", {0, 0, 0}, {1, 2, 3}, 0) +
                                                    ObjBox("crate", {5, 5, 0}, {6, 6, 1}, 8));
  const auto nodes = LoadMeshNodes(file);
  ASSERT_EQ(nodes.size(), 2u);
  EXPECT_EQ(nodes[0].name, "shelf");
  EXPECT_EQ(nodes[1].name, "crate");
  for (const auto& n : nodes) EXPECT_EQ(n.mesh->triangles.size(), 12u);
  const Shape shelf = Shape::Mesh(nodes[0].mesh);
  EXPECT_LT((shelf.bounding_centre() - Eigen::Vector3d(0.5, 1, 1.5)).norm(), 1e-12);
  EXPECT_NEAR(shelf.bounding_radius(), 0.5 * std::sqrt(14.0), 1e-12);

  MeshLoadOptions scaled;
  scaled.scale = 2.0;
  const auto big = LoadMeshNodes(file, scaled);
  EXPECT_NEAR(Shape::Mesh(big[1].mesh).bounding_centre().x(), 11.0, 1e-12);
}

TEST(MeshLoading, GlbRoundTripKeepsNodesAndZUp) {
  testing::TempDir dir;
  const auto nodes = LoadMeshNodes(dir.Write(
      "two.obj", ObjBox("a", {0, 0, 0}, {1, 2, 3}, 0) + ObjBox("b", {5, 5, 0}, {6, 6, 1}, 8)));
  WriteGlb(dir.File("two.glb"), nodes);
  const auto back = LoadMeshNodes(dir.File("two.glb"));  // glTF: +Y up, converted to +Z up
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].name, "a");
  EXPECT_EQ(back[1].name, "b");
  for (size_t i = 0; i < 2; ++i) {
    const Shape a = Shape::Mesh(nodes[i].mesh), b = Shape::Mesh(back[i].mesh);
    EXPECT_LT((a.bounding_centre() - b.bounding_centre()).norm(), 1e-6);
    EXPECT_NEAR(a.bounding_radius(), b.bounding_radius(), 1e-6);
    EXPECT_EQ(back[i].mesh->triangles.size(), 12u);
  }
  // Read as z-up explicitly, the same file comes out lying on its side (y and z swapped).
  MeshLoadOptions raw;
  raw.up_axis = UpAxis::kZ;
  const auto side = LoadMeshNodes(dir.File("two.glb"), raw);
  EXPECT_NEAR(Shape::Mesh(side[0].mesh).bounding_centre().y(), 1.5, 1e-6);
}

// Every scenario in an environment loads the same file: it is read once per content and options,
// and the scenarios share its meshes (and the worlds their trees); a file changed on disk, or
// other options, load anew.
TEST(MeshLoading, TheSameContentIsLoadedOnceAndAChangedFileAgain) {
  testing::TempDir dir;
  const std::string file = dir.Write("one.obj", ObjBox("crate", {0, 0, 0}, {1, 1, 1}, 0));
  const auto first = LoadMeshNodes(file), again = LoadMeshNodes(file);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].mesh.get(), again[0].mesh.get());
  MeshLoadOptions scaled;
  scaled.scale = 2.0;
  const auto big = LoadMeshNodes(file, scaled);
  EXPECT_NE(big[0].mesh.get(), first[0].mesh.get());
  EXPECT_NEAR(Shape::Mesh(big[0].mesh).bounding_radius(),
              2.0 * Shape::Mesh(first[0].mesh).bounding_radius(), 1e-9);
  dir.Write("one.obj", ObjBox("crate", {0, 0, 0}, {3, 1, 1}, 0));  // rewritten in place
  const auto changed = LoadMeshNodes(file);
  EXPECT_NE(changed[0].mesh.get(), first[0].mesh.get());
  EXPECT_NEAR(Shape::Mesh(changed[0].mesh).bounding_centre().x(), 1.5, 1e-6);
}

TEST(MeshLoading, ReadsStlAndPly) {
  testing::TempDir dir;
  const std::string stl = dir.Write("tri.stl",
                                    "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
                                    "vertex 2 0 0\nvertex 0 2 0\nendloop\nendfacet\nendsolid t\n");
  const std::string ply = dir.Write(
      "tri.ply",
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n2 0 0\n0 2 0\n3 0 1 2\n");
  for (const std::string& file : {stl, ply}) {
    const auto nodes = LoadMeshNodes(file);
    ASSERT_EQ(nodes.size(), 1u) << file;
    ASSERT_EQ(nodes[0].mesh->triangles.size(), 1u) << file;
    Eigen::Vector3d hi = Eigen::Vector3d::Constant(-1e9);
    for (const auto& v : nodes[0].mesh->vertices) hi = hi.cwiseMax(v);
    EXPECT_LT((hi - Eigen::Vector3d(2, 2, 0)).norm(), 1e-6) << file;  // z-up, metres, unscaled
  }
}

TEST(MeshLoading, BadFilesAreInputErrors) {
  testing::TempDir dir;
  EXPECT_THROW(LoadMeshNodes(dir.File("none.glb")), InputError);
  EXPECT_THROW(LoadMeshNodes(dir.Write("junk.obj", "this is not a mesh\n")), InputError);
  try {
    LoadMeshNodes(dir.Write("junk.ply", "ply\nnonsense\n"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("junk.ply"));
  }
}

TEST(MeshInWorld, ATessellatedBoxBehavesLikeTheBox) {
  testing::TempDir dir;
  const Eigen::Vector3d lo(-0.4, -0.3, -0.2), hi(0.4, 0.3, 0.2);
  const auto nodes = LoadMeshNodes(dir.Write("box.obj", ObjBox("box", lo, hi, 0)));
  const VehicleParams drone = VehicleParams::Preset("dodgedrone");
  std::mt19937_64 rng(61);
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int apart = 0, touching = 0;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Quaterniond q_WO = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
    const Eigen::Vector3d p_WO(1, 2, 3);
    std::vector<WorldObject> objects = {
        {"mesh", Shape::Mesh(nodes[0].mesh), MakeStaticMotion(p_WO, q_WO)}};
    const CollisionWorld world(std::move(objects), drone);
    const Eigen::Vector3d p_WB =
        p_WO + Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized() * (0.2 + 0.6 * u(rng));
    const Eigen::Quaterniond q_WB = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
    Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity(), X_WO = Eigen::Isometry3d::Identity();
    X_WB.linear() = q_WB.toRotationMatrix();
    X_WB.translation() = p_WB;
    X_WO.linear() = q_WO.toRotationMatrix();
    X_WO.translation() = p_WO;
    const double truth = oracle::DroneSolidDistance(
        oracle::DroneSolids(drone, X_WB), oracle::Solid::FromShape(Shape::Box(hi - lo), X_WO));
    const double d = world.Distance(0, p_WB, q_WB, 0.0).distance;
    if (truth > 1e-6) {
      ++apart;
      EXPECT_NEAR(d, truth, 1e-6) << "case " << i;
    } else {
      // Overlap: FCL's mesh distance is unsigned, reported as 0. (A drone wholly inside a
      // closed mesh touches no triangle and would read as apart: meshes are surfaces.)
      const bool any_surface_contact = d <= 1e-9;
      touching += any_surface_contact ? 1 : 0;
    }
  }
  EXPECT_GT(apart, 80);
  EXPECT_GT(touching, 20);
}

TEST(MeshInWorld, RaysHitTheTessellatedBoxWhereTheyHitTheBox) {
  testing::TempDir dir;
  const Eigen::Vector3d lo(-0.4, -0.3, -0.2), hi(0.4, 0.3, 0.2);
  const auto nodes = LoadMeshNodes(dir.Write("box.obj", ObjBox("box", lo, hi, 0)));
  const VehicleParams drone = VehicleParams::Preset("dodgedrone");
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -1, 2).normalized()));
  std::vector<WorldObject> mesh = {
      {"m", Shape::Mesh(nodes[0].mesh), MakeStaticMotion({2, 0, 1}, q)}};
  std::vector<WorldObject> box = {{"b", Shape::Box(hi - lo), MakeStaticMotion({2, 0, 1}, q)}};
  const CollisionWorld with_mesh(std::move(mesh), drone), with_box(std::move(box), drone);
  std::mt19937_64 rng(62);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  int hits = 0;
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d from(-3, u(rng), 1 + u(rng));
    const Eigen::Vector3d to =
        Eigen::Vector3d(2, u(rng), 1 + u(rng)) + (Eigen::Vector3d(2, 0, 1) - from);
    const auto a = with_mesh.CastRay(from, to, 0.0), b = with_box.CastRay(from, to, 0.0);
    ASSERT_EQ(a.has_value(), b.has_value()) << i;
    if (!a) continue;
    ++hits;
    EXPECT_NEAR(a->distance, b->distance, 1e-6) << i;
  }
  EXPECT_GT(hits, 50);
}

TEST(MeshInWorld, SweptContactWithAMeshMatchesTheBox) {
  testing::TempDir dir;
  const Eigen::Vector3d lo(-0.4, -0.3, -0.2), hi(0.4, 0.3, 0.2);
  const auto nodes = LoadMeshNodes(dir.Write("box.obj", ObjBox("box", lo, hi, 0)));
  const VehicleParams drone = VehicleParams::Preset("dodgedrone");
  const Eigen::Quaterniond q_WO(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()));
  std::vector<WorldObject> mesh_objects = {
      {"mesh", Shape::Mesh(nodes[0].mesh), MakeStaticMotion({1, 0.1, 2}, q_WO)}};
  std::vector<WorldObject> box_objects = {
      {"box", Shape::Box(hi - lo), MakeStaticMotion({1, 0.1, 2}, q_WO)}};
  const CollisionWorld with_mesh(std::move(mesh_objects), drone);
  const CollisionWorld with_box(std::move(box_objects), drone);
  std::vector<DroneKeyframe> path;
  const Eigen::Quaterniond q_WB(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()));
  for (int k = 0; k <= 8; ++k) {
    const double t = 0.0025 * k;
    path.push_back({t, Eigen::Vector3d(0.2 + 25 * t, 0, 2), q_WB, Eigen::Vector3d(25, 0, 0)});
  }
  const auto a = with_mesh.FirstContact(path, CollisionMode::kSwept);
  const auto b = with_box.FirstContact(path, CollisionMode::kSwept);
  ASSERT_TRUE(a.has_value());
  ASSERT_TRUE(b.has_value());
  EXPECT_NEAR(a->t, b->t, 1e-4 / 25.0);
  EXPECT_LT((a->point_W - b->point_W).norm(), 1e-3);
}

}  // namespace
}  // namespace dodge
