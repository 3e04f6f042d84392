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
#include "dodge/policies/expert.h"
#include "dodge/policies/planning/candidate_fan.h"
#include "dodge/policies/planning/lookahead_fan.h"

namespace dodge {

namespace {

// The state part every built-in reads first: position (3), world velocity (3), R_WB
// column-major (9), body rates (3).
std::vector<ObservationComponent> StateComponents() {
  return {component::Position{}, component::Velocity{}, component::RotationMatrix{},
          component::BodyRates{}};
}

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

constexpr int kReactiveMaxSlots = kFanMaxSlots;
constexpr int kReactiveDefaultSlots = 16;

// A velocity-obstacle planner: every step it scores a fan of candidate velocities (9 headings
// x 5 climb angles x 3 speeds) by the closest approach, over the next second or so, to each
// observed obstacle moving at its current velocity, and tracks the fastest forward candidate that
// keeps a margin (or, if none does, the one that keeps the most). The clearance model is
// FanClearance (candidate_fan.h).
class Reactive final : public Policy, public Expert {
 public:
  Reactive(const VehicleParams& vehicle, double speed, int slots)
      : vehicle_(vehicle), speed_(speed), slots_(slots) {
    spec_.name = "reactive (" + FormatDouble(speed) + " m/s" +
                 (slots == kReactiveDefaultSlots ? "" : ", " + std::to_string(slots) + " slots") +
                 ")";
    spec_.source = "builtin:reactive";
    spec_.observation = PlannerObservation(slots);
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
    constexpr double kMargin = 0.4;  // m, clearance wanted beyond the drone's reach
    // What each observed obstacle is, once per step (the candidates below only read it).
    FanClearance model;
    model.See(box + 6, slots_);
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
          const double clearance = model.Clearance(s.p, s.v, box, v);
          const Eigen::Vector3d end = FanClearance::End(s.p, s.v, v);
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

ObservationLayout PlannerObservation(int slots, double behind) {
  ObservationLayout layout;
  layout.name = "builtin-reactive";
  layout.components = StateComponents();
  component::WorldBoxDistance box;
  box.faces = {0, 1, 2, 3, 4, 5};
  layout.components.push_back(box);
  component::Obstacles obstacles = FanObstacles(slots);
  obstacles.behind = behind;
  layout.components.push_back(obstacles);
  return layout;
}

ObservationLayout LookaheadObservation(int slots, double behind) {
  ObservationLayout layout = PlannerObservation(slots, behind);
  layout.name = "builtin-lookahead";
  layout.components.push_back(component::MotorSpeeds{});
  layout.components.push_back(component::PendingCommand{});
  return layout;
}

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
  if (name == "reactive" || name == "lookahead") {
    const auto o = Options(
        options,
        name == "lookahead" ? std::vector<std::string>{"speed", "slots", "behind", "slow", "gate"}
                            : std::vector<std::string>{"speed", "slots"},
        spec);
    const double slots = Get(o, "slots", name == "reactive" ? kReactiveDefaultSlots : 160);
    if (slots != std::floor(slots) || slots > kReactiveMaxSlots)
      throw InputError("policy '" + spec + "': slots must be a whole number from 1 to " +
                       std::to_string(kReactiveMaxSlots));
    if (name == "lookahead") {
      const double speed = Get(o, "speed", 16.0), slow = Get(o, "slow", 0.0);
      if (slow >= kLookaheadSlowestFraction * speed)
        throw InputError("policy '" + spec + "': slow must be below the fan's slowest speed, " +
                         FormatDouble(kLookaheadSlowestFraction * speed) + " m/s (" +
                         FormatDouble(kLookaheadSlowestFraction) + " x speed)");
      const double gate = Get(o, "gate", std::numeric_limits<double>::infinity());
      if (std::isfinite(gate) && slow <= 0)
        throw InputError("policy '" + spec + "': gate needs slow (it gates the slow speed)");
      if (std::isfinite(gate) && gate >= LookaheadFan::kMargin)
        throw InputError("policy '" + spec + "': gate must be below the planner's margin, " +
                         FormatDouble(LookaheadFan::kMargin) + " m");
      return MakeLookaheadPolicy(vehicle, speed, static_cast<int>(slots),
                                 Get(o, "behind", kLookaheadDefaultBehind), slow, gate);
    }
    return std::make_shared<Reactive>(vehicle, Get(o, "speed", 6.0), static_cast<int>(slots));
  }
  throw InputError("policy '" + spec +
                   "': unknown built-in (hover, straight, reactive, lookahead)");
}

std::shared_ptr<const Policy> MakeReplayPolicy(const std::string& file) {
  return std::make_shared<Replay>(file);
}

}  // namespace dodge
