#include "dodge/evaluation/episode.h"

#include <chrono>
#include <cmath>

#include "dodge/evaluation/observation.h"
#include "dodge/physics/check.h"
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

EpisodeResult RunEpisode(const Scenario& scenario, const CollisionWorld& world,
                         const VehicleParams& vehicle, const Policy& policy,
                         const EpisodeConfig& config, uint64_t seed) {
  EpisodeResult r;
  const PolicySpec& spec = policy.spec();
  SimulationOptions sim;
  sim.dt = 1.0 / spec.control_hz;
  const StartState start = SampleStart(scenario.start, seed);
  QuadState<double> s;
  s.p_WB = start.p_WB;
  s.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(start.yaw, Eigen::Vector3d::UnitZ()));
  if (start.motors == StartMotors::kHover) s.motor_speeds = vehicle.HoverMotorSpeeds();

  ObservationBuilder builder(spec.observation, scenario, world);
  std::vector<double> obs(builder.size());
  std::unique_ptr<PolicyState> policy_state = policy.NewEpisode();
  CommandDelay delay(config.action_delay_steps,
                     Command<double>::Ctbr(0.0, Eigen::Vector3d::Zero()));
  std::vector<DroneKeyframe> keyframes;
  Command<double> previous_applied = Command<double>::Ctbr(0.0, Eigen::Vector3d::Zero());
  DODGE_CHECK(config.latency >= 0.0 && config.latency < sim.dt,
              "latency must be shorter than one step");
  const int max_steps = static_cast<int>(std::ceil(scenario.time_limit * spec.control_hz - 1e-9));
  bool in_near_miss = false;
  Eigen::Vector3d prev_accel = Eigen::Vector3d::Zero();
  double jerk_sum = 0.0;
  int jerk_n = 0;
  r.latencies_us.reserve(static_cast<size_t>(max_steps));
  auto clearance_at = [&](const QuadState<double>& q, double t) {
    const auto n = world.Nearest(q.p_WB, q.q_WB, t, 1);
    if (n.empty()) return std::pair<double, size_t>{1e9, 0};
    return std::pair<double, size_t>{n[0].distance, n[0].object};
  };
  {
    const auto [d, i] = clearance_at(s, 0.0);
    r.min_clearance = d;
    if (d < 1e9) r.min_clearance_object = world.object(i).id;
  }
  r.end = EpisodeEnd::kTimeout;
  double t = 0.0;
  for (int k = 0; k < max_steps; ++k) {
    // The policy acts on the state at t (after the previous step).
    builder.Build(s, t, obs.data());
    Command<double> cmd;
    const auto before = std::chrono::steady_clock::now();
    try {
      cmd = policy.Act(obs.data(), policy_state.get());
    } catch (const std::exception& e) {
      r.end = EpisodeEnd::kPolicyError;
      r.error = std::string("policy threw: ") + e.what();
      break;
    }
    r.latencies_us.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - before)
            .count());
    ++r.policy_calls;
    if (!std::isfinite(cmd.collective_thrust) || !cmd.w_cmd_B.allFinite()) {
      r.end = EpisodeEnd::kPolicyError;
      r.error = "the policy returned a non-finite command";
      break;
    }
    const Command<double> applied = delay.Push(cmd);
    const Eigen::Vector3d v0 = s.v_WB;
    if (config.latency > 0.0) {
      // The previous command for the latency, then this one: two integrations, one path.
      SimulationOptions first = sim, rest = sim;
      first.dt = config.latency;
      rest.dt = sim.dt - config.latency;
      StepWithKeyframes(vehicle, previous_applied, t, first, &s, &keyframes);
      std::vector<DroneKeyframe> tail;
      StepWithKeyframes(vehicle, applied, t + config.latency, rest, &s, &tail);
      keyframes.insert(keyframes.end(), tail.begin() + 1, tail.end());
    } else {
      StepWithKeyframes(vehicle, applied, t, sim, &s, &keyframes);
    }
    previous_applied = applied;
    const double t1 = t + sim.dt;
    if (!Finite(s)) {
      r.end = EpisodeEnd::kDiverged;
      r.error = "the simulation produced a non-finite state";
      break;
    }
    // Progress metrics from the sub-step keyframes.
    for (size_t i = 1; i < keyframes.size(); ++i) {
      const DroneKeyframe& a = keyframes[i - 1];
      const DroneKeyframe& b = keyframes[i];
      r.path_length += (b.p_WB - a.p_WB).norm();
      r.max_speed = std::max(r.max_speed, b.v_WB.norm());
      for (size_t seg = 0; seg < r.segment_times.size(); ++seg) {
        const double x = 10.0 * static_cast<double>(seg + 1);
        if (!r.segment_times[seg] && a.p_WB.x() < x && b.p_WB.x() >= x) {
          r.segment_times[seg] = a.t + (b.t - a.t) * (x - a.p_WB.x()) / (b.p_WB.x() - a.p_WB.x());
        }
      }
      if (!r.time_to_finish && a.p_WB.x() < scenario.goal_x && b.p_WB.x() >= scenario.goal_x) {
        r.time_to_finish =
            a.t + (b.t - a.t) * (scenario.goal_x - a.p_WB.x()) / (b.p_WB.x() - a.p_WB.x());
      }
    }
    const Eigen::Vector3d accel = (s.v_WB - v0) / sim.dt;
    if (k > 0) {
      jerk_sum += (accel - prev_accel).norm() / sim.dt;
      ++jerk_n;
    }
    prev_accel = accel;
    // Contact, in the run's mode, between t and t1.
    const std::optional<Contact> contact = world.FirstContact(keyframes, config.mode);
    const auto [d, nearest] = clearance_at(s, t1);
    double clearance = d;
    if (contact) clearance = std::min(clearance, contact->distance);
    if (clearance < r.min_clearance) {
      r.min_clearance = clearance;
      r.min_clearance_object =
          world.object(contact && contact->distance <= d ? contact->object : nearest).id;
    }
    const bool near = !contact && d < config.near_miss_distance;
    if (near && !in_near_miss) ++r.near_misses;
    in_near_miss = near;
    if (config.record) r.steps.push_back({t1, s, applied, clearance});
    t = t1;
    r.duration = t;
    if (contact) {
      if (!r.contact_time) {
        r.contact_time = contact->t;
        r.contact_object = world.object(contact->object).id;
        r.contact_point = contact->point_W;
      }
      if (!config.dodgedrone_compat) {
        r.end = EpisodeEnd::kContact;
        r.duration = contact->t;
        break;
      }
      ++r.crashes;
    }
    if (r.time_to_finish) {
      r.end = EpisodeEnd::kGoal;
      break;
    }
    if (!Inside(scenario.bounds, s.p_WB)) {
      r.end = EpisodeEnd::kOutOfBounds;
      break;
    }
  }
  r.success = r.end == EpisodeEnd::kGoal && r.crashes == 0 && !r.contact_time;
  r.average_speed = r.duration > 0 ? r.path_length / r.duration : 0.0;
  r.mean_jerk = jerk_n > 0 ? jerk_sum / jerk_n : 0.0;
  return r;
}

}  // namespace dodge
