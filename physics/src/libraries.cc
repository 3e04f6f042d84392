#include "dodge/physics/libraries.h"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <LinearMath/btScalar.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/version.h>
#include <ceres/ceres.h>
#include <ceres/version.h>
#include <fcl/config.h>
#include <fcl/narrowphase/distance.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <assimp/Importer.hpp>
#include <cmath>
#include <sstream>

static_assert(sizeof(btScalar) == 8, "dodgebench needs Bullet's double-precision build");

namespace dodge {

namespace {

std::string Format(double x) {
  std::ostringstream out;
  out.precision(17);
  out << x;
  return out.str();
}

struct ParabolaResidual {
  template <typename T>
  bool operator()(const T* x, T* residual) const {
    residual[0] = x[0] - T(3.0);
    return true;
  }
};

}  // namespace

std::vector<std::pair<std::string, std::string>> PhysicsLibraryVersions() {
  const int bullet = btGetVersion();
  return {
      {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) +
                    "." + std::to_string(EIGEN_MINOR_VERSION)},
      {"bullet", std::to_string(bullet / 100) + "." + std::to_string(bullet % 100) + " (double)"},
      {"fcl", FCL_VERSION},
      {"assimp", std::to_string(aiGetVersionMajor()) + "." + std::to_string(aiGetVersionMinor()) +
                     "." + std::to_string(aiGetVersionPatch())},
      {"ceres", CERES_VERSION_STRING},
      {"yaml-cpp", DODGE_YAML_CPP_VERSION},
  };
}

std::vector<LibraryCheck> CheckPhysicsLibraries() {
  std::vector<LibraryCheck> checks;

  {  // Bullet: support point of a box far along a direction is its corner (+ margin).
    btBoxShape box(btVector3(1.0, 2.0, 3.0));
    box.setMargin(0.0);
    const btVector3 s = box.localGetSupportingVertex(btVector3(1.0, -1.0, 1.0));
    const bool ok = s.x() == 1.0 && s.y() == -2.0 && s.z() == 3.0;
    checks.push_back({"bullet", ok,
                      "box (1,2,3) support along (1,-1,1) = (" + Format(s.x()) + ", " +
                          Format(s.y()) + ", " + Format(s.z()) + "), expected (1, -2, 3)"});
  }
  {  // FCL: distance between unit spheres 3 m apart is 1 m.
    auto a = std::make_shared<fcl::Sphered>(1.0);
    auto b = std::make_shared<fcl::Sphered>(1.0);
    fcl::CollisionObjectd oa(a, fcl::Transform3d::Identity());
    fcl::Transform3d tb = fcl::Transform3d::Identity();
    tb.translation() = Eigen::Vector3d(3.0, 0.0, 0.0);
    fcl::CollisionObjectd ob(b, tb);
    fcl::DistanceRequestd request;
    request.enable_nearest_points = true;
    request.enable_signed_distance = true;
    fcl::DistanceResultd result;
    const double d = fcl::distance(&oa, &ob, request, result);
    checks.push_back({"fcl", std::abs(d - 1.0) < 1e-12,
                      "sphere-sphere distance = " + Format(d) + ", expected 1"});
  }
  {  // assimp: one triangle from an in-memory OBJ.
    const char obj[] = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    Assimp::Importer importer;
    const aiScene* scene =
        importer.ReadFileFromMemory(obj, sizeof(obj) - 1, aiProcess_Triangulate, "obj");
    const unsigned vertices =
        (scene != nullptr && scene->mNumMeshes == 1) ? scene->mMeshes[0]->mNumVertices : 0u;
    checks.push_back(
        {"assimp", vertices == 3,
         "in-memory OBJ triangle: " + std::to_string(vertices) + " vertices, expected 3"});
  }
  {  // Ceres: minimise (x - 3)^2 with automatic differentiation.
    double x = 0.0;
    ceres::Problem problem;
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<ParabolaResidual, 1, 1>(new ParabolaResidual), nullptr, &x);
    ceres::Solver::Options options;
    options.logging_type = ceres::SILENT;
    options.function_tolerance = 1e-15;
    options.gradient_tolerance = 1e-15;
    options.parameter_tolerance = 1e-15;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    checks.push_back(
        {"ceres", std::abs(x - 3.0) < 1e-9, "argmin (x - 3)^2 = " + Format(x) + ", expected 3"});
  }
  {  // yaml-cpp: parse a number.
    const double v = YAML::Load("{a: 0.125}")["a"].as<double>();
    checks.push_back({"yaml-cpp", v == 0.125, "'{a: 0.125}'.a = " + Format(v)});
  }
  return checks;
}

}  // namespace dodge
