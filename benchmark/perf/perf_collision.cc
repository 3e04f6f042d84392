// Speed of the collision world for one 0.02 s control step: swept first contact plus the 10
// nearest signed distances (what an episode step costs), in two worlds:
//   - 1000 primitive obstacles over the 60 x 20 x 10 m course, a quarter of them moving;
//   - a 50k-triangle environment mesh (ground grid + 200 tree trunks, one node each).
// docs/performance.md quotes the medians from:
//   build/bin/perf_collision --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "dodge/physics/collision_world.h"
#include "dodge/physics/simulation.h"

namespace {

using dodge::DroneKeyframe;

const dodge::VehicleParams& Drone() {
  static const dodge::VehicleParams v = dodge::VehicleParams::Preset("dodgedrone");
  return v;
}

std::vector<dodge::WorldObject> PrimitiveWorld() {
  std::mt19937_64 rng(5);  // fixed seed
  std::uniform_real_distribution<double> x(0, 60), y(-10, 10), z(0, 10), r(0.05, 1.5), v(-5, 5);
  std::vector<dodge::WorldObject> objects;
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector3d p(x(rng), y(rng), z(rng));
    const dodge::Shape shape = i % 2 == 0
                                   ? dodge::Shape::Sphere(r(rng))
                                   : dodge::Shape::Box(Eigen::Vector3d(r(rng), r(rng), r(rng)));
    dodge::MotionPtr motion =
        i % 4 == 0
            ? dodge::MakeConstantVelocityMotion(p, {v(rng), v(rng), v(rng)}, dodge::Spin{}, nullptr)
            : dodge::MakeStaticMotion(p, Eigen::Quaterniond::Identity());
    objects.push_back({"o" + std::to_string(i), shape, motion});
  }
  return objects;
}

std::vector<dodge::WorldObject> MeshWorld(int* triangles) {
  std::vector<dodge::WorldObject> objects;
  auto still = dodge::MakeStaticMotion(Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity());
  // Ground: a gently rolling 60 x 20 m grid of 150 x 50 cells (15000 triangles).
  auto ground = std::make_shared<dodge::TriangleMesh>();
  const int nx = 150, ny = 50;
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      const double px = -2 + 64.0 * i / nx, py = -10 + 20.0 * j / ny;
      ground->vertices.emplace_back(px, py, 0.2 * std::sin(0.3 * px) * std::cos(0.4 * py));
    }
  }
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const int a = j * (nx + 1) + i, b = a + 1, c = a + nx + 1, d = c + 1;
      ground->triangles.push_back({a, b, d});
      ground->triangles.push_back({a, d, c});
    }
  }
  *triangles = static_cast<int>(ground->triangles.size());
  objects.push_back({"ground", dodge::Shape::Mesh(ground), still});
  // 200 trunks: 88-sided prisms, 4 m tall (176 triangles each, 35200 in all).
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> x(2, 60), y(-9, 9), r(0.1, 0.4);
  for (int t = 0; t < 200; ++t) {
    auto trunk = std::make_shared<dodge::TriangleMesh>();
    const double cx = x(rng), cy = y(rng), radius = r(rng);
    const int sides = 88;
    for (int k = 0; k < sides; ++k) {
      const double a = 2 * M_PI * k / sides;
      trunk->vertices.emplace_back(cx + radius * std::cos(a), cy + radius * std::sin(a), 0.0);
      trunk->vertices.emplace_back(cx + radius * std::cos(a), cy + radius * std::sin(a), 4.0);
    }
    for (int k = 0; k < sides; ++k) {
      const int a = 2 * k, b = 2 * ((k + 1) % sides);
      trunk->triangles.push_back({a, b, b + 1});
      trunk->triangles.push_back({a, b + 1, a + 1});
    }
    *triangles += static_cast<int>(trunk->triangles.size());
    objects.push_back({"trunk" + std::to_string(t), dodge::Shape::Mesh(trunk), still});
  }
  return objects;
}

// 64 control steps of a drone flying at 12 m/s along the course at height `z`, weaving in y.
std::vector<std::vector<DroneKeyframe>> Steps(double z) {
  std::vector<std::vector<DroneKeyframe>> steps;
  for (size_t s = 0; s < 64; ++s) {
    std::vector<DroneKeyframe> path;
    for (int k = 0; k <= 8; ++k) {
      const double t = 0.6 * static_cast<double>(s) + 0.0025 * k;
      const Eigen::Vector3d p(12 * t - 0.0, 4 * std::sin(0.5 * t), z);
      const Eigen::Vector3d v(12, 2 * std::cos(0.5 * t), 0);
      path.push_back(
          {t, p, Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY())), v});
    }
    steps.push_back(path);
  }
  return steps;
}

void RunStep(benchmark::State& bench, const dodge::CollisionWorld& world,
             const std::vector<std::vector<DroneKeyframe>>& steps) {
  size_t i = 0, contacts = 0;
  for (auto _ : bench) {
    const auto& path = steps[i++ % steps.size()];
    const auto contact = world.FirstContact(path, dodge::CollisionMode::kSwept);
    const auto nearest = world.Nearest(path.back().p_WB, path.back().q_WB, path.back().t, 10);
    contacts += contact.has_value() ? 1u : 0u;
    benchmark::DoNotOptimize(nearest);
  }
  bench.counters["contact_share"] =
      static_cast<double>(contacts) / static_cast<double>(bench.iterations());
}

void BM_Step1000Primitives(benchmark::State& bench) {
  static const dodge::CollisionWorld world(PrimitiveWorld(), Drone());
  static const auto steps = Steps(5.0);
  RunStep(bench, world, steps);
}
BENCHMARK(BM_Step1000Primitives)->Unit(benchmark::kMicrosecond);

void BM_SweptOnly1000Primitives(benchmark::State& bench) {
  static const dodge::CollisionWorld world(PrimitiveWorld(), Drone());
  static const auto steps = Steps(5.0);
  size_t i = 0;
  for (auto _ : bench) {
    benchmark::DoNotOptimize(
        world.FirstContact(steps[i++ % steps.size()], dodge::CollisionMode::kSwept));
  }
}
BENCHMARK(BM_SweptOnly1000Primitives)->Unit(benchmark::kMicrosecond);

void BM_Nearest10Of1000Primitives(benchmark::State& bench) {
  static const dodge::CollisionWorld world(PrimitiveWorld(), Drone());
  static const auto steps = Steps(5.0);
  size_t i = 0;
  for (auto _ : bench) {
    const auto& path = steps[i++ % steps.size()];
    benchmark::DoNotOptimize(world.Nearest(path.back().p_WB, path.back().q_WB, path.back().t, 10));
  }
}
BENCHMARK(BM_Nearest10Of1000Primitives)->Unit(benchmark::kMicrosecond);

void BM_Step50kTriangleEnvironment(benchmark::State& bench) {
  static int triangles = 0;
  static const dodge::CollisionWorld world(MeshWorld(&triangles), Drone());
  static const auto steps = Steps(1.5);
  RunStep(bench, world, steps);
  bench.counters["triangles"] = triangles;
}
BENCHMARK(BM_Step50kTriangleEnvironment)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
