// The built-in policies: hover, straight, reactive (a classical avoidance planner on privileged
// obstacle positions and velocities) and replay (open-loop commands from a CSV file).
#include "builtin.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "dodge/evaluation/csv.h"
#include "dodge/evaluation/trajectory_files.h"
#include "dodge/physics/errors.h"
#include "dodge/physics/tracking.h"

namespace dodge {

namespace {

using Kind = ObservationComponent::Kind;

ObservationComponent Component(Kind kind) {
  ObservationComponent c;
  c.kind = kind;
  return c;
}

// The state part every built-in reads first: position (3), world velocity (3), R_WB
// column-major (9), body rates (3).
std::vector<ObservationComponent> StateComponents() {
  return {Component(Kind::kPosition), Component(Kind::kVelocity), Component(Kind::kRotationMatrix),
          Component(Kind::kBodyRates)};
}
constexpr size_t kStateSize = 18;

struct StateView {
  Eigen::Vector3d p, v;
  Eigen::Matrix3d R;
  explicit StateView(const double* o) {
    p = Eigen::Vector3d(o[0], o[1], o[2]);
    v = Eigen::Vector3d(o[3], o[4], o[5]);
    for (int k = 0; k < 9; ++k) R(k % 3, k / 3) = o[6 + k];
  }
};

// The acceleration tracker (physics/tracking.h) from the observed state.
Command<double> TrackAcceleration(const VehicleParams& vehicle, const StateView& s,
                                  const Eigen::Vector3d& a_cmd, double yaw_des) {
  return dodge::TrackAcceleration(vehicle.dynamics(), s.R, a_cmd, yaw_des);
}

struct AnchorState final : PolicyState {
  bool have = false;
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero();
};

// A policy that remembers where its episode started and commands an acceleration from that
// anchor and the current state.
class Anchored : public Policy {
 public:
  Anchored(const VehicleParams& vehicle, std::string name, std::string source) : vehicle_(vehicle) {
    spec_.name = std::move(name);
    spec_.source = std::move(source);
    spec_.observation.name = "builtin-state";
    spec_.observation.components = StateComponents();
  }
  const PolicySpec& spec() const override { return spec_; }
  std::unique_ptr<PolicyState> NewEpisode() const override {
    return std::make_unique<AnchorState>();
  }
  Command<double> Act(const double* o, PolicyState* state) const override {
    auto* a = static_cast<AnchorState*>(state);
    const StateView s(o);
    if (!a->have) {
      a->p0 = s.p;
      a->have = true;
    }
    return TrackAcceleration(vehicle_, s, Acceleration(s, a->p0), 0.0);
  }

 protected:
  virtual Eigen::Vector3d Acceleration(const StateView& s, const Eigen::Vector3d& p0) const = 0;

 private:
  VehicleParams vehicle_;
  PolicySpec spec_;
};

class Hover final : public Anchored {
 public:
  explicit Hover(const VehicleParams& vehicle) : Anchored(vehicle, "hover", "builtin:hover") {}

 protected:
  Eigen::Vector3d Acceleration(const StateView& s, const Eigen::Vector3d& p0) const override {
    return 4.0 * (p0 - s.p) - 3.0 * s.v;
  }
};

class Straight final : public Anchored {
 public:
  Straight(const VehicleParams& vehicle, double speed)
      : Anchored(vehicle, "straight (" + FormatDouble(speed) + " m/s)", "builtin:straight"),
        speed_(speed) {}

 protected:
  // Forward at the set speed along x, holding the start's y and height.
  Eigen::Vector3d Acceleration(const StateView& s, const Eigen::Vector3d& p0) const override {
    return Eigen::Vector3d(std::clamp(2.0 * (speed_ - s.v.x()), -6.0, 6.0),
                           3.0 * (p0.y() - s.p.y()) - 2.5 * s.v.y(),
                           4.0 * (p0.z() - s.p.z()) - 3.0 * s.v.z());
  }

 private:
  double speed_;
};

constexpr int kReactiveMaxSlots = 256;
constexpr int kReactiveDefaultSlots = 16;
// centre (3), radius, velocity (3), surface distance, closest surface point (3)
constexpr int kReactiveSlotSize = 11;

// A velocity-obstacle planner: every step it scores a fan of candidate velocities (9 headings
// x 5 climb angles x 3 speeds) by the closest approach, over the next second or so, to each
// observed obstacle moving at its current velocity, and tracks the fastest forward candidate that
// keeps a margin (or, if none does, the one that keeps the most). An obstacle is its bounding
// sphere when that is its shape (its surface is as near as the sphere's); any other part, and
// every part larger than kLargest (walls, floors, terrain, shelves), is the plane tangent to it at
// its nearest surface point.
class Reactive final : public Policy {
 public:
  Reactive(const VehicleParams& vehicle, double speed, int slots)
      : vehicle_(vehicle), speed_(speed), slots_(slots) {
    spec_.name = "reactive (" + FormatDouble(speed) + " m/s" +
                 (slots == kReactiveDefaultSlots ? "" : ", " + std::to_string(slots) + " slots") +
                 ")";
    spec_.source = "builtin:reactive";
    spec_.observation.name = "builtin-reactive";
    spec_.observation.components = StateComponents();
    ObservationComponent box = Component(Kind::kWorldBoxDistance);
    box.faces = {0, 1, 2, 3, 4, 5};
    spec_.observation.components.push_back(box);
    ObservationComponent obs = Component(Kind::kObstacles);
    obs.count = slots;
    obs.fields = {ObstacleField::kRelativePositionWorld, ObstacleField::kRadius,
                  ObstacleField::kVelocityWorld, ObstacleField::kSurfaceDistance,
                  ObstacleField::kClosestPointWorld};
    obs.sort = ObservationComponent::Sort::kSurfaceDistance;
    obs.clip_range = 12.0;
    obs.pad_beyond_range = true;
    obs.padding = {0, 0, 0, 0, 0, 0, 0, 1e9, 0, 0, 0};
    spec_.observation.components.push_back(obs);
  }
  const PolicySpec& spec() const override { return spec_; }
  Command<double> Act(const double* o, PolicyState*) const override {
    const StateView s(o);
    return TrackAcceleration(vehicle_, s, 3.0 * (Plan(o, s) - s.v), 0.0);
  }
  std::optional<Eigen::Vector3d> WantedVelocity(const double* o, PolicyState*) const override {
    return Plan(o, StateView(o));
  }
  // Every candidate of the fan: a candidate that keeps the margin is preferred to any that does
  // not (1000 plus its score, scores are a few m/s); among the others, the one that keeps the
  // most clearance (its clearance in m, below the margin).
  std::vector<VelocityOption> VelocityPreferences(const double* o, PolicyState*) const override {
    std::vector<VelocityOption> options;
    Plan(o, StateView(o), &options);
    return options;
  }

 private:
  static constexpr double kSafePreference = 1000.0;

  // The velocity to steer toward; with `options`, every candidate and its preference.
  Eigen::Vector3d Plan(const double* o, const StateView& s,
                       std::vector<VelocityOption>* options = nullptr) const {
    const double* box =
        o + kStateSize;  // x_min - x, x_max - x, y_min - y, y_max - y, z_min - z, z_max - z
    const double* slots = box + 6;
    constexpr double kBody = 0.25;         // m, the drone's reach from its centre
    constexpr double kMargin = 0.4;        // m, clearance wanted beyond it
    constexpr double kHorizon = 1.2;       // s, after the turn
    constexpr double kLag = 0.25;          // s, how long the velocity takes to change
    constexpr double kLargest = 5.0;       // m: larger bounding spheres are never taken as spheres
    constexpr double kPlaneHorizon = 0.9;  // s, after the turn, toward a part seen as a plane
    // m: a part whose nearest surface point is farther than its bounding sphere by more is not a
    // sphere
    constexpr double kSphereTolerance = 0.05;
    // What each observed obstacle is, once per step (the candidates below only read it).
    struct Seen {
      Eigen::Vector3d rel0, vo, n;  // centre minus drone, velocity, unit normal toward a plane
      double radius = 0.0, reach = 0.0;
      bool plane = false;  // seen as the plane tangent at its nearest surface point
    };
    std::array<Seen, kReactiveMaxSlots> seen;
    int count = 0;
    for (; count < slots_; ++count) {
      const double* f = slots + kReactiveSlotSize * count;
      if (f[7] > 1e8) break;
      Seen& ob = seen[static_cast<size_t>(count)];
      ob.rel0 = Eigen::Vector3d(f[0], f[1], f[2]);
      ob.radius = f[3];
      ob.vo = Eigen::Vector3d(f[4], f[5], f[6]);
      const Eigen::Vector3d cp(f[8], f[9], f[10]);
      ob.reach = cp.norm();
      ob.plane = ob.radius > kLargest || ob.rel0.norm() - ob.radius < ob.reach - kSphereTolerance;
      if (ob.plane && ob.reach >= 1e-9) ob.n = cp / ob.reach;
    }
    double best_score = -1e18, best_unsafe = -1e18;
    Eigen::Vector3d best = Eigen::Vector3d::Zero(), best_fallback = Eigen::Vector3d::Zero();
    const double cruise_z = 2.5;
    for (double fraction : {1.0, 0.6, 0.3}) {
      for (int h = -4; h <= 4; ++h) {
        for (int c = -2; c <= 2; ++c) {
          const double yaw = h * 15.0 * M_PI / 180.0, climb = c * 15.0 * M_PI / 180.0;
          const Eigen::Vector3d v =
              speed_ * fraction *
              Eigen::Vector3d(std::cos(climb) * std::cos(yaw), std::cos(climb) * std::sin(yaw),
                              std::sin(climb));
          // Closest approach to every obstacle over the horizon.
          double clearance = 1e9;
          for (int k = 0; k < count; ++k) {
            const Seen& ob = seen[static_cast<size_t>(k)];
            const Eigen::Vector3d& rel0 = ob.rel0;
            const Eigen::Vector3d& vo = ob.vo;
            const double radius = ob.radius;
            if (ob.plane) {
              // The tangent plane at its nearest point, moving with the part: how far the drone
              // closes in on it over the two legs.
              if (ob.reach < 1e-9) {
                clearance = -1.0;
                continue;
              }
              const Eigen::Vector3d u1 = (s.v - vo) * kLag, u2 = u1 + (v - vo) * kPlaneHorizon;
              clearance = std::min(clearance,
                                   ob.reach - kBody - std::max({0.0, ob.n.dot(u1), ob.n.dot(u2)}));
              continue;
            }
            // Two legs: the current velocity while the controller turns (kLag), then the candidate.
            const Eigen::Vector3d dv0 = vo - s.v;
            const double t0 = dv0.squaredNorm() > 1e-12
                                  ? std::clamp(-rel0.dot(dv0) / dv0.squaredNorm(), 0.0, kLag)
                                  : 0.0;
            clearance = std::min(clearance, (rel0 + dv0 * t0).norm() - radius - kBody);
            const Eigen::Vector3d rel = rel0 + dv0 * kLag;
            const Eigen::Vector3d dv = vo - v;  // obstacle relative to us
            const double t = dv.squaredNorm() > 1e-12
                                 ? std::clamp(-rel.dot(dv) / dv.squaredNorm(), 0.0, kHorizon)
                                 : 0.0;
            clearance = std::min(clearance, (rel + dv * t).norm() - radius - kBody);
          }
          // The bounds, at the end of the horizon.
          const Eigen::Vector3d end = s.p + s.v * kLag + v * kHorizon;
          const double y_min = s.p.y() + box[2], y_max = s.p.y() + box[3];
          const double z_min = s.p.z() + box[4], z_max = s.p.z() + box[5];
          const double bound_gap =
              std::min({end.y() - y_min, y_max - end.y(), end.z() - z_min - 0.3, z_max - end.z()}) -
              0.5;
          clearance = std::min(clearance, bound_gap);
          const double score = v.x() - 0.25 * (v - s.v).norm() -
                               0.3 * std::abs(end.z() - cruise_z) - 0.1 * std::abs(end.y());
          if (options)
            options->push_back({v, clearance >= kMargin ? kSafePreference + score : clearance});
          if (clearance >= kMargin) {
            if (score > best_score) {
              best_score = score;
              best = v;
            }
          } else if (clearance > best_unsafe) {
            best_unsafe = clearance;
            best_fallback = v;
          }
        }
      }
    }
    return best_score > -1e17 ? best : best_fallback;
  }

  VehicleParams vehicle_;
  double speed_;
  int slots_;
  PolicySpec spec_;
};

struct Counter final : PolicyState {
  size_t step = 0;
};

class Replay final : public Policy {
 public:
  explicit Replay(const std::string& file) : commands_(ReadCommands(file)) {
    if (commands_.empty()) throw InputError(file + ": no commands to replay");
    spec_.name = "replay " + file;
    spec_.source = "replay:" + file;
    spec_.observation.name = "none";
  }
  const PolicySpec& spec() const override { return spec_; }
  std::unique_ptr<PolicyState> NewEpisode() const override { return std::make_unique<Counter>(); }
  Command<double> Act(const double*, PolicyState* state) const override {
    auto* c = static_cast<Counter*>(state);
    const size_t k = std::min(c->step++, commands_.size() - 1);  // the last one held
    return commands_[k];
  }

 private:
  std::vector<Command<double>> commands_;
  PolicySpec spec_;
};

// The options of a built-in ("key=value,key=value"), each a positive number and one of `keys`.
std::map<std::string, double> Options(const std::string& options,
                                      const std::vector<std::string>& keys,
                                      const std::string& spec) {
  std::map<std::string, double> out;
  if (options.empty()) return out;
  std::string list;
  for (const std::string& k : keys) list += (list.empty() ? "'" : ", '") + k + "=<number>'";
  size_t from = 0;
  while (from <= options.size()) {
    const size_t comma = std::min(options.find(',', from), options.size());
    const std::string item = options.substr(from, comma - from);
    const size_t eq = item.find('=');
    const std::string key = item.substr(0, eq);
    if (eq == std::string::npos || std::find(keys.begin(), keys.end(), key) == keys.end())
      throw InputError("policy '" + spec + "': expected options " + list +
                       " (comma-separated), found '" + item + "'");
    if (out.count(key)) throw InputError("policy '" + spec + "': option '" + key + "' given twice");
    try {
      size_t used = 0;
      const std::string text = item.substr(eq + 1);
      const double v = std::stod(text, &used);
      if (used != text.size() || !(v > 0)) throw std::invalid_argument("");
      out[key] = v;
    } catch (const std::exception&) {
      throw InputError("policy '" + spec + "': expected a positive number after '" + key + "='");
    }
    from = comma + 1;
  }
  return out;
}

double Get(const std::map<std::string, double>& options, const std::string& key, double fallback) {
  const auto it = options.find(key);
  return it == options.end() ? fallback : it->second;
}

}  // namespace

std::shared_ptr<const Policy> MakeBuiltinPolicy(const std::string& name, const std::string& options,
                                                const std::string& spec,
                                                const VehicleParams& vehicle) {
  if (name == "hover") {
    if (!options.empty()) throw InputError("policy '" + spec + "': builtin:hover takes no options");
    return std::make_shared<Hover>(vehicle);
  }
  if (name == "straight")
    return std::make_shared<Straight>(vehicle,
                                      Get(Options(options, {"speed"}, spec), "speed", 5.0));
  if (name == "reactive") {
    const auto o = Options(options, {"speed", "slots"}, spec);
    const double slots = Get(o, "slots", kReactiveDefaultSlots);
    if (slots != std::floor(slots) || slots > kReactiveMaxSlots)
      throw InputError("policy '" + spec + "': slots must be a whole number from 1 to " +
                       std::to_string(kReactiveMaxSlots));
    return std::make_shared<Reactive>(vehicle, Get(o, "speed", 6.0), static_cast<int>(slots));
  }
  throw InputError("policy '" + spec + "': unknown built-in (hover, straight, reactive)");
}

std::shared_ptr<const Policy> MakeReplayPolicy(const std::string& file) {
  return std::make_shared<Replay>(file);
}

}  // namespace dodge
