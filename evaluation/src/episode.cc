#include "dodge/evaluation/episode.h"

#include <chrono>
#include <cmath>

#include "dodge/evaluation/observation.h"
#include "dodge/evaluation/static_map.h"
#include "dodge/physics/check.h"
#include "dodge/physics/errors.h"
#include "dodge/physics/simulation.h"

namespace dodge {

const char* ToString(EpisodeEnd end) {
  switch (end) {
    case EpisodeEnd::kGoal:
      return "goal";
    case EpisodeEnd::kContact:
      return "contact";
    case EpisodeEnd::kOutOfBounds:
      return "out_of_bounds";
    case EpisodeEnd::kTimeout:
      return "timeout";
    case EpisodeEnd::kPolicyError:
      return "policy_error";
    case EpisodeEnd::kDiverged:
      return "diverged";
  }
  return "?";
}

namespace {

bool Finite(const QuadState<double>& s) {
  return s.p_WB.allFinite() && s.v_WB.allFinite() && s.w_WB_B.allFinite() &&
         s.q_WB.coeffs().allFinite() && s.motor_speeds.allFinite();
}

bool Inside(const AxisBox& b, const Eigen::Vector3d& p) {
  return (p.array() >= b.min.array()).all() && (p.array() <= b.max.array()).all();
}

}  // namespace

EpisodeStepper::EpisodeStepper(const Scenario& scenario, const CollisionWorld& world,
                               const VehicleParams& vehicle, const ObservationLayout& layout,
                               double control_hz, const EpisodeConfig& config, uint64_t seed)
    : scenario_(scenario),
      world_(world),
      vehicle_(vehicle),
      config_(config),
      delay_(config.action_delay_steps, Command<double>::Ctbr(0.0, Eigen::Vector3d::Zero())),
      previous_applied_(Command<double>::Ctbr(0.0, Eigen::Vector3d::Zero())) {
  dt_ = 1.0 / control_hz;
  const StartState start = SampleStart(scenario.start, seed);
  s_.p_WB = start.p_WB;
  s_.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(start.yaw, Eigen::Vector3d::UnitZ()));
  if (start.motors == StartMotors::kHover) s_.motor_speeds = vehicle.HoverMotorSpeeds();
  builder_ = std::make_unique<ObservationBuilder>(layout, scenario, world);
  DODGE_CHECK(config.latency >= 0.0 && config.latency < dt_,
              "latency must be shorter than one step");
  max_steps_ = static_cast<int>(std::ceil(scenario.time_limit * control_hz - 1e-9));
  const auto n = world.Nearest(s_.p_WB, s_.q_WB, 0.0, 1);
  if (!n.empty()) {
    r_.min_clearance = n[0].distance;
    r_.min_clearance_object = world.object(n[0].object).id;
  }
  v_prev_ = s_.v_WB;
  r_.end = EpisodeEnd::kTimeout;
  if (max_steps_ <= 0) Finish();
}

EpisodeStepper::~EpisodeStepper() = default;

size_t EpisodeStepper::observation_size() const { return builder_->size(); }

void EpisodeStepper::Observe(double* out) { builder_->Build(s_, t_, out, delay_.Next()); }

void EpisodeStepper::ShareNearest(NearestMemo* memo) { builder_->ShareNearest(memo); }

void EpisodeStepper::FailPolicy(const std::string& error) {
  DODGE_CHECK(!done_, "the episode has ended");
  r_.end = EpisodeEnd::kPolicyError;
  r_.error = error;
  Finish();
}

void EpisodeStepper::Finish() {
  done_ = true;
  r_.success = r_.end == EpisodeEnd::kGoal && r_.crashes == 0 && !r_.contact_time;
  r_.average_speed = r_.duration > 0 ? r_.path_length / r_.duration : 0.0;
  r_.mean_jerk = jerk_n_ > 0 ? jerk_sum_ / jerk_n_ : 0.0;
}

bool EpisodeStepper::Step(const Command<double>& cmd) {
  DODGE_CHECK(!done_, "the episode has ended");
  ++r_.policy_calls;
  if (!std::isfinite(cmd.collective_thrust) || !cmd.w_cmd_B.allFinite()) {
    r_.end = EpisodeEnd::kPolicyError;
    r_.error = "the policy returned a non-finite command";
    Finish();
    return true;
  }
  SimulationOptions sim;
  sim.dt = dt_;
  const Command<double> applied = delay_.Push(cmd);
  const Eigen::Vector3d v0 = s_.v_WB;
  v_prev_ = v0;
  if (config_.latency > 0.0) {
    // The previous command for the latency, then this one: two integrations, one path.
    SimulationOptions first = sim, rest = sim;
    first.dt = config_.latency;
    rest.dt = sim.dt - config_.latency;
    StepWithKeyframes(vehicle_, previous_applied_, t_, first, &s_, &keyframes_);
    StepWithKeyframes(vehicle_, applied, t_ + config_.latency, rest, &s_, &tail_);
    keyframes_.insert(keyframes_.end(), tail_.begin() + 1, tail_.end());
  } else {
    StepWithKeyframes(vehicle_, applied, t_, sim, &s_, &keyframes_);
  }
  previous_applied_ = applied;
  const double t1 = t_ + sim.dt;
  ++steps_;
  if (!Finite(s_)) {
    r_.end = EpisodeEnd::kDiverged;
    r_.error = "the simulation produced a non-finite state";
    Finish();
    return true;
  }
  // Progress metrics from the sub-step keyframes.
  for (size_t i = 1; i < keyframes_.size(); ++i) {
    const DroneKeyframe& a = keyframes_[i - 1];
    const DroneKeyframe& b = keyframes_[i];
    r_.path_length += (b.p_WB - a.p_WB).norm();
    r_.max_speed = std::max(r_.max_speed, b.v_WB.norm());
    for (size_t seg = 0; seg < r_.segment_times.size(); ++seg) {
      const double x = 10.0 * static_cast<double>(seg + 1);
      if (!r_.segment_times[seg] && a.p_WB.x() < x && b.p_WB.x() >= x) {
        r_.segment_times[seg] = a.t + (b.t - a.t) * (x - a.p_WB.x()) / (b.p_WB.x() - a.p_WB.x());
      }
    }
    if (!r_.time_to_finish && a.p_WB.x() < scenario_.goal_x && b.p_WB.x() >= scenario_.goal_x) {
      r_.time_to_finish =
          a.t + (b.t - a.t) * (scenario_.goal_x - a.p_WB.x()) / (b.p_WB.x() - a.p_WB.x());
    }
  }
  const Eigen::Vector3d accel = (s_.v_WB - v0) / sim.dt;
  if (steps_ > 1) {
    jerk_sum_ += (accel - prev_accel_).norm() / sim.dt;
    ++jerk_n_;
  }
  prev_accel_ = accel;
  // Contact, in the run's mode, between t and t1.
  const std::optional<Contact> contact = world_.FirstContact(keyframes_, config_.mode);
  const auto n = world_.Nearest(s_.p_WB, s_.q_WB, t1, 1);
  const double d = n.empty() ? 1e9 : n[0].distance;
  const size_t nearest = n.empty() ? 0 : n[0].object;
  double clearance = d;
  if (contact) clearance = std::min(clearance, contact->distance);
  if (clearance < r_.min_clearance) {
    r_.min_clearance = clearance;
    r_.min_clearance_object =
        world_.object(contact && contact->distance <= d ? contact->object : nearest).id;
  }
  const bool near = !contact && d < config_.near_miss_distance;
  if (near && !in_near_miss_) ++r_.near_misses;
  in_near_miss_ = near;
  if (config_.record) r_.steps.push_back({t1, s_, applied, clearance});
  t_ = t1;
  r_.duration = t_;
  if (contact) {
    if (!r_.contact_time) {
      r_.contact_time = contact->t;
      r_.contact_object = world_.object(contact->object).id;
      r_.contact_point = contact->point_W;
    }
    if (!config_.dodgedrone_compat) {
      r_.end = EpisodeEnd::kContact;
      r_.duration = contact->t;
      Finish();
      return true;
    }
    ++r_.crashes;
  }
  if (r_.time_to_finish) {
    r_.end = EpisodeEnd::kGoal;
  } else if (!Inside(scenario_.bounds, s_.p_WB)) {
    r_.end = EpisodeEnd::kOutOfBounds;
  } else if (steps_ < max_steps_) {
    return false;
  }
  Finish();
  return true;
}

EpisodeResult RunEpisode(const Scenario& scenario, const CollisionWorld& world,
                         const VehicleParams& vehicle, const Policy& policy,
                         const EpisodeConfig& config, uint64_t seed, const StaticMap* map) {
  const PolicySpec& spec = policy.spec();
  if (spec.static_map && map == nullptr)
    throw InputError("policy " + spec.source + " reads the static map, and none was given");
  EpisodeStepper episode(scenario, world, vehicle, spec.observation, spec.control_hz, config, seed);
  std::vector<double> obs(episode.observation_size());
  std::unique_ptr<PolicyState> policy_state = policy.NewEpisode();
  if (spec.static_map) {
    DODGE_CHECK(policy_state != nullptr, "a policy that reads the static map keeps a state");
    policy_state->map = map;
  }
  std::vector<double> latencies, features;
  latencies.reserve(static_cast<size_t>(scenario.time_limit * spec.control_hz) + 1);
  features.reserve(latencies.capacity());
  while (!episode.done()) {
    // The policy acts on the state at t (after the previous step).
    episode.Observe(obs.data());
    Command<double> cmd;
    const auto before = std::chrono::steady_clock::now();
    try {
      cmd = policy.Act(obs.data(), policy_state.get());
    } catch (const PolicyFailure& e) {
      episode.FailPolicy(e.what());
      break;
    } catch (const std::exception& e) {
      episode.FailPolicy(std::string("policy threw: ") + e.what());
      break;
    }
    latencies.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - before)
            .count());
    features.push_back(policy_state ? policy_state->feature_us : 0.0);
    if (config.record_observations)
      episode.mutable_result().decisions.push_back({episode.time(), obs, cmd});
    episode.Step(cmd);
  }
  EpisodeResult r = std::move(episode.mutable_result());
  r.latencies_us = std::move(latencies);
  r.feature_us = std::move(features);
  return r;
}

}  // namespace dodge
