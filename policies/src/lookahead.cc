// builtin:lookahead, a two-segment planner for fast flight. Like builtin:reactive it scores a fan
// of wanted velocities against the observed obstacles (each moving at its current velocity), but
// it predicts the drone's path with the velocity loop it flies by (gain, acceleration limit and a
// delay) instead of a fixed turn lag, and it takes a candidate only when some second candidate,
// flown from where the first one leaves the drone, keeps a margin as well: it does not fly into a
// place it cannot leave. The constants were chosen at 10-17 m/s on the open field's medium and
// hard test suites, then checked on training seeds (docs/guide/policies.md; the runs in
// docs/experiments/).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "builtin.h"
#include "dodge/evaluation/csv.h"
#include "dodge/physics/tracking.h"
#include "dodge/policies/expert.h"
#include "dodge/policies/planning/candidate_fan.h"
#include "dodge/policies/planning/lookahead_fan.h"

namespace dodge {

namespace {

// Wanted speeds as fractions of the cruise speed, and the score's weights (per m/s of change, per
// m off the cruise height, per m off the centre line).
constexpr std::array<double, 5> kSpeedFractions{1.0, 0.85, 0.7, 0.5, kLookaheadSlowestFraction};
constexpr double kChangeWeight = 0.1, kHeightWeight = 0.1, kSideWeight = 0.03;
constexpr double kSafePreference = 1000.0;
constexpr double kCruiseZ = 2.5;
using Model = LookaheadFan;

std::vector<Eigen::Vector3d> Fan(double speed, double slow) {
  std::vector<double> speeds;
  for (double f : kSpeedFractions) speeds.push_back(f * speed);
  if (slow > 0) speeds.push_back(slow);  // a sixth, slower speed (for tight places)
  return CandidateFan(speeds, 9, 15.0, 5, 15.0);
}

class Lookahead final : public Policy, public Expert {
 public:
  Lookahead(const VehicleParams& vehicle, double speed, int slots, double behind, double slow,
            double gate)
      : vehicle_(vehicle),
        slots_(slots),
        gate_(gate),
        fast_(Fan(speed, 0.0).size()),
        model_(Fan(speed, slow), vehicle.dynamics()) {
    spec_.name =
        "lookahead (" + FormatDouble(speed) + " m/s, " +
        (slow > 0 ? "down to " + FormatDouble(slow) + " m/s" +
                        (std::isfinite(gate) ? " below " + FormatDouble(gate) + " m" : "") + ", "
                  : "") +
        std::to_string(slots) + " slots" +
        (std::isfinite(behind) ? ", none more than " + FormatDouble(behind) + " m behind" : "") +
        ")";
    spec_.source = "builtin:lookahead";
    spec_.observation = LookaheadObservation(slots, behind);
  }
  const PolicySpec& spec() const override { return spec_; }
  Command<double> Act(const double* o, PolicyState*) const override {
    const StateView s(o);
    return TrackAcceleration(vehicle_.dynamics(), s.R, Model::kGain * (Plan(o) - s.v), 0.0);
  }
  std::optional<Eigen::Vector3d> WantedVelocity(const double* o, PolicyState*) const override {
    return Plan(o);
  }
  std::vector<VelocityOption> VelocityPreferences(const double* o, PolicyState*) const override {
    std::vector<VelocityOption> options;
    Plan(o, &options);
    return options;
  }

 private:
  Eigen::Vector3d Plan(const double* o, std::vector<VelocityOption>* options = nullptr) const {
    const StateView s(o);
    LookaheadFan model = model_;
    // The state, the motor speeds and the pending command (after the box and the slots).
    QuadState<double> x;
    x.v_WB = s.v;
    x.q_WB = Eigen::Quaterniond(s.R);
    x.w_WB_B = Eigen::Vector3d(o[15], o[16], o[17]);
    const double* const loop = o + kStateSize + 6 + static_cast<size_t>(slots_ * kFanSlotSize);
    x.motor_speeds = Eigen::Vector4d(loop[0], loop[1], loop[2], loop[3]);
    const Command<double> pending =
        Command<double>::Ctbr(loop[4], Eigen::Vector3d(loop[5], loop[6], loop[7]));
    model.See(o + kStateSize, o + kStateSize + 6, slots_, x, &pending);
    const std::vector<Eigen::Vector3d>& fan = model.fan();
    const size_t n = fan.size();
    std::vector<double> score(n);
    for (size_t k = 0; k < n; ++k) {
      const Eigen::Vector3d& c = fan[k];
      const Eigen::Vector3d end = s.p + model.first_end(k) + c * Model::kSecond;
      score[k] = c.x() - kChangeWeight * (c - s.v).norm() -
                 kHeightWeight * std::abs(end.z() - kCruiseZ) - kSideWeight * std::abs(end.y());
    }
    std::vector<size_t> order(n);
    std::iota(order.begin(), order.end(), size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return score[a] > score[b]; });
    if (options) options->resize(n);
    // With a gate, the safe candidates of the slow speed are set aside (slow_safe: the best of
    // them), even where they score above the faster safe ones: the slow speed is flown only when
    // no faster candidate is safe and none has a candidate_clearance value that reaches the gate.
    const bool gated = std::isfinite(gate_);
    size_t chosen = n, fallback = order[0], slow_safe = n;
    double fallback_clearance = -1e18, fast_value = -1e18;
    std::vector<double> held;  // gated: each slow candidate's clearance (c1, or min(c1, c2))
    if (gated) held.assign(n, 0.0);
    for (size_t k : order) {
      const bool slow = k >= fast_;
      const double c1 = model.first_clearance(k);
      double preference = c1, value = c1;
      bool safe = false;
      if (c1 >= Model::kMargin) {
        const double c2 = model.Escape(k, Model::kMargin2);
        if (c2 >= Model::kMargin2) {
          safe = true;
          preference = kSafePreference + score[k];
          value = c1;
          if (gated && slow) {
            if (slow_safe == n) slow_safe = k;
            held[k] = std::min(c1, c2);
          } else if (chosen == n) {
            chosen = k;
          }
        } else {
          preference = std::min(c1, c2);
          value = std::min(c1, c2 + (Model::kMargin - Model::kMargin2));
        }
      }
      if (gated) {
        if (!slow) fast_value = std::max(fast_value, value);
        if (slow && !safe) held[k] = preference;
      }
      // (a safe candidate's preference can fall under kSafePreference: its score can be < 0)
      if (!safe && preference > fallback_clearance) {
        fallback_clearance = preference;
        fallback = k;
      }
      if (options) {
        (*options)[k] = {fan[k], preference};
      } else if (chosen < n) {
        break;
      }
    }
    if (gated && slow_safe < n) {
      const bool open = chosen == n && fast_value < gate_;
      if (open) {
        chosen = slow_safe;
      } else if (options) {
        // Held back: the slow candidates rank under what is flown (and under the fallback), by
        // their clearances.
        for (size_t k = fast_; k < n; ++k)
          (*options)[k].preference =
              (fallback_clearance > -1e17 ? std::min(held[k], fallback_clearance) : held[k]) - 1e-6;
      }
    }
    return fan[chosen < n ? chosen : fallback];
  }

  VehicleParams vehicle_;
  int slots_;
  double gate_;         // m; infinite: the slow speed is flown whenever it is the best safe one
  size_t fast_;         // the candidates of the five fractions of the speed come first
  LookaheadFan model_;  // copied per call (Act is const and may run on several threads)
  PolicySpec spec_;
};

}  // namespace

std::shared_ptr<const Policy> MakeLookaheadPolicy(const VehicleParams& vehicle, double speed,
                                                  int slots, double behind, double slow,
                                                  double gate) {
  return std::make_shared<Lookahead>(vehicle, speed, slots, behind, slow, gate);
}

}  // namespace dodge
