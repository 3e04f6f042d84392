// `dodgebench compare-modes`: how many true collisions each collision mode detects, for straight
// passes at 5-30 m/s past spheres of 0.05-1.5 m (the table in docs/reference/compare-modes.md). The
// truth is exact: a body translating along x touches a sphere iff the sphere's centre, projected on
// the y-z plane, lies within R of the body's projection (a box and four thin rectangles).
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>

#include "commands.h"
#include "dodge/physics/collision_world.h"
#include "dodge/physics/errors.h"

namespace dodge::cli {

namespace {

struct CompareArgs {
  std::string vehicle = "dodgedrone";
  int passes = 1000;
  uint64_t seed = 1;
  double dt = 0.02;
};

// Distance in the y-z plane from (y, z) to an axis-aligned rectangle.
double RectangleDistance(double y, double z, double y0, double y1, double z0, double z1) {
  const double dy = std::max({y0 - y, 0.0, y - y1});
  const double dz = std::max({z0 - z, 0.0, z - z1});
  return std::hypot(dy, dz);
}

// Exact clearance between the body (identity attitude) sliding along x and a sphere at lateral
// offset (y, z): negative or zero means the pass touches it.
double TrueClearance(const VehicleParams& v, double y, double z, double radius) {
  const CollisionBodyParams& b = v.collision_body();
  double d = RectangleDistance(y, z, -0.5 * b.body_size.y(), 0.5 * b.body_size.y(),
                               -0.5 * b.body_size.z(), 0.5 * b.body_size.z());
  for (int i = 0; i < kNumRotors; ++i) {
    const double ry = v.dynamics().rotor_xy_B(1, i);
    d = std::min(d, RectangleDistance(y, z, ry - b.propeller_radius, ry + b.propeller_radius,
                                      b.propeller_z - 0.5 * b.propeller_thickness,
                                      b.propeller_z + 0.5 * b.propeller_thickness));
  }
  return d - radius;
}

void RunCompare(const CompareArgs& args) {
  if (args.passes < 1) throw InputError("--passes: expected 1 or more");
  if (!(args.dt > 0.0)) throw InputError("--dt: expected a positive step in seconds");
  const VehicleParams vehicle = VehicleParams::Load(args.vehicle);
  const double speeds[] = {5, 10, 20, 30};
  const double radii[] = {0.05, 0.15, 0.5, 1.5};
  std::printf("Straight passes of %s along x, one control check every %.3g s, %d passes per row\n",
              vehicle.name().c_str(), args.dt, args.passes);
  std::printf("(lateral offsets uniform in a disc of radius R + 0.25 m; seed %llu)\n\n",
              static_cast<unsigned long long>(args.seed));
  std::printf(
      "| speed m/s | sphere radius m | true collisions | point detects | body detects | "
      "swept detects | false alarms (any mode, clearance > 0.1 mm) |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  std::mt19937_64 rng(args.seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const CollisionMode modes[] = {CollisionMode::kPoint, CollisionMode::kBody,
                                 CollisionMode::kSwept};
  for (const double speed : speeds) {
    for (const double radius : radii) {
      int truths = 0, detected[3] = {0, 0, 0}, false_alarms = 0;
      const double tolerance = CollisionOptions{}.contact_tolerance;
      for (int pass = 0; pass < args.passes; ++pass) {
        const double a = 2 * M_PI * u(rng), rho = (radius + 0.25) * std::sqrt(u(rng));
        const double y = rho * std::cos(a), z = rho * std::sin(a);
        const double phase = u(rng);  // where the sphere sits between two checks
        const double x_sphere =
            (phase + std::ceil((radius + 0.3) / (speed * args.dt))) * speed * args.dt;
        std::vector<WorldObject> objects = {
            {"sphere", Shape::Sphere(radius),
             MakeStaticMotion({x_sphere, y, 5.0 + z}, Eigen::Quaterniond::Identity())}};
        const CollisionWorld world(std::move(objects), vehicle);
        const double clearance = TrueClearance(vehicle, y, z, radius);
        const bool truth = clearance <= 0.0;
        truths += truth ? 1 : 0;
        const int steps = static_cast<int>(std::ceil(2 * (x_sphere + 0.3) / (speed * args.dt)));
        for (int m = 0; m < 3; ++m) {
          bool hit = false;
          for (int k = 0; k < steps && !hit; ++k) {
            std::vector<DroneKeyframe> path;
            for (int s = 0; s <= 8; ++s) {
              const double t = (k + s / 8.0) * args.dt;
              path.push_back({t, Eigen::Vector3d(speed * t, 0, 5), Eigen::Quaterniond::Identity(),
                              Eigen::Vector3d(speed, 0, 0)});
            }
            hit = world.FirstContact(path, modes[m]).has_value();
          }
          if (hit && truth) ++detected[m];
          // Swept contact is declared within the contact tolerance: not a false alarm.
          if (hit && clearance > tolerance) ++false_alarms;
        }
      }
      auto share = [&](int n) { return truths == 0 ? 0.0 : 100.0 * n / truths; };
      std::printf("| %.0f | %.2f | %d | %.1f %% | %.1f %% | %.1f %% | %d |\n", speed, radius,
                  truths, share(detected[0]), share(detected[1]), share(detected[2]), false_alarms);
    }
  }
}

}  // namespace

void AddCompareModes(CLI::App* app) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* sub = app->add_subcommand(
      "compare-modes",
      "Share of true collisions that the point, body and swept checks detect (straight passes)");
  sub->add_option("--vehicle", args->vehicle, "Vehicle preset or YAML file")->capture_default_str();
  sub->add_option("--passes", args->passes, "Passes per speed and radius")->capture_default_str();
  sub->add_option("--seed", args->seed, "Random seed")->capture_default_str();
  sub->add_option("--dt", args->dt, "Seconds between checks (DodgeDrone: 0.02)")
      ->capture_default_str();
  sub->callback([args] { RunCompare(*args); });
}

}  // namespace dodge::cli
