#include "dodge/policies/planning/feature_stage.h"

#include <algorithm>
#include <optional>
#include <sstream>
#include <string>

#include "dodge/evaluation/csv.h"
#include "dodge/physics/check.h"
#include "dodge/physics/errors.h"
#include "dodge/policies/planning/candidate_fan.h"
#include "dodge/policies/planning/lookahead_fan.h"

namespace dodge {

namespace {

using component::CandidateClearance;
using Velocities = CandidateClearance::Velocities;

// The state block: position (3), q_WB (4), world velocity (3), body rates (3), motor speeds (4),
// pending command with its presence (5), the six bound distances (6).
constexpr size_t kP = 0, kQ = 3, kV = 7, kW = 10, kMotors = 13, kPending = 17, kBox = 22;
constexpr size_t kStateSize = 28;

std::vector<ObservationComponent> StateBlock() {
  component::Velocity velocity;
  velocity.body_frame = false;
  component::PendingCommand pending;
  pending.presence = true;
  component::WorldBoxDistance box;
  box.faces = {0, 1, 2, 3, 4, 5};
  return {component::Position{},
          component::Quaternion{},
          velocity,
          component::BodyRates{},
          component::MotorSpeeds{},
          pending,
          box};
}

// The slots a feature component reads, as sensed: FanObstacles' fields, with the velocity (3)
// replaced by the centres now and one interval before (estimated) or left out (still).
component::Obstacles SensedSlots(const CandidateClearance& c) {
  component::Obstacles slots = FanObstacles(c.count);
  slots.behind = c.behind;
  using F = ObstacleField;
  if (c.velocities == Velocities::kStill) {
    slots.fields = {F::kRelativePositionWorld, F::kRadius, F::kSurfaceDistance,
                    F::kClosestPointWorld};
    slots.padding = {0, 0, 0, 0, kFanEmptySlot, 0, 0, 0};
  } else if (c.velocities == Velocities::kEstimated) {
    slots.fields = {F::kRelativePositionWorld, F::kRadius,          F::kCentreWorld,
                    F::kPreviousCentreWorld,   F::kSurfaceDistance, F::kClosestPointWorld};
    slots.padding = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, kFanEmptySlot, 0, 0, 0};
    slots.velocity_interval = c.velocity_interval;
  }
  return slots;
}

}  // namespace

struct FeatureStage::Feature {
  CandidateClearance c;  // the component
  size_t slots_at = 0;   // its slots in the sensing vector
  std::vector<Eigen::Vector3d> fan;
  std::optional<LookaheadFan> lookahead;  // the model to copy into each episode's scratch
};

namespace {

class StageScratch : public FeatureStage::Scratch {
 public:
  std::vector<double> slots;  // FanObstacles slots as the models read them
  FanClearance reactive;
  std::vector<std::optional<LookaheadFan>> lookahead;  // per feature component
};

}  // namespace

FeatureStage::FeatureStage(const ObservationLayout& network, const VehicleParams& vehicle)
    : network_(network), dynamics_(vehicle.dynamics()) {
  if (!network.HasFeatures())
    throw InputError("observation '" + network.name + "': no feature component to compute");
  sensing_.name = network.name + "-sensing";
  size_t at = 0;
  for (const ObservationComponent& c : network.components) {
    if (!IsSensed(c)) {
      sensed_at_.push_back(0);
      continue;
    }
    sensed_at_.push_back(at);
    sensing_.components.push_back(c);
    at += Size(c);
  }
  state_at_ = at;
  for (const ObservationComponent& c : StateBlock()) {
    sensing_.components.push_back(c);
    at += Size(c);
  }
  DODGE_CHECK(at - state_at_ == kStateSize, "the state block's size");
  for (const ObservationComponent& component : network.components) {
    if (IsSensed(component)) continue;
    const auto* c = std::get_if<CandidateClearance>(&component);
    DODGE_CHECK(c != nullptr, "candidate_clearance is the one feature component");
    Feature f;
    f.c = *c;
    f.slots_at = at;
    f.fan = CandidateFan(c->speeds, c->headings, c->heading_step_deg, c->climbs, c->climb_step_deg);
    if (c->model == CandidateClearance::Model::kLookahead) f.lookahead.emplace(f.fan, dynamics_);
    const component::Obstacles slots = SensedSlots(*c);
    sensing_.components.push_back(slots);
    at += slots.Size();
    features_.push_back(std::move(f));
  }
}

FeatureStage::~FeatureStage() = default;

std::unique_ptr<FeatureStage::Scratch> FeatureStage::NewScratch() const {
  auto s = std::make_unique<StageScratch>();
  size_t most = 0;
  for (const Feature& f : features_) {
    most = std::max(most, static_cast<size_t>(kFanSlotSize) * static_cast<size_t>(f.c.count));
    s->lookahead.push_back(f.lookahead);
  }
  s->slots.assign(most, 0.0);
  return s;
}

void FeatureStage::Compute(const double* sensing, double* out, Scratch* scratch) const {
  auto& sc = *static_cast<StageScratch*>(scratch);
  const double* st = sensing + state_at_;
  QuadState<double> s;
  s.p_WB = Eigen::Vector3d(st[kP], st[kP + 1], st[kP + 2]);
  s.q_WB = Eigen::Quaterniond(st[kQ], st[kQ + 1], st[kQ + 2], st[kQ + 3]);
  s.v_WB = Eigen::Vector3d(st[kV], st[kV + 1], st[kV + 2]);
  s.w_WB_B = Eigen::Vector3d(st[kW], st[kW + 1], st[kW + 2]);
  s.motor_speeds = Eigen::Vector4d(st[kMotors], st[kMotors + 1], st[kMotors + 2], st[kMotors + 3]);
  Command<double> pending;
  pending.collective_thrust = st[kPending + 1];
  pending.w_cmd_B = Eigen::Vector3d(st[kPending + 2], st[kPending + 3], st[kPending + 4]);
  const Command<double>* pending_or_none = st[kPending] != 0.0 ? &pending : nullptr;
  const double* box = st + kBox;
  size_t feature = 0;
  for (size_t j = 0; j < network_.components.size(); ++j) {
    if (IsSensed(network_.components[j])) {
      const size_t n = Size(network_.components[j]);
      std::copy_n(sensing + sensed_at_[j], n, out);
      out += n;
      continue;
    }
    const Feature& f = features_[feature];
    const CandidateClearance& c = f.c;
    // The slots as the models read them: centre minus drone (3), radius, velocity (3), surface
    // distance, nearest point minus drone (3).
    const double* in = sensing + f.slots_at;
    double* slot = sc.slots.data();
    for (int k = 0; k < c.count; ++k, slot += kFanSlotSize) {
      std::copy_n(in, 4, slot);  // centre minus drone, radius
      switch (c.velocities) {
        case Velocities::kTrue:
          std::copy_n(in + 4, 7, slot + 4);
          in += 11;
          break;
        case Velocities::kStill:
          std::fill_n(slot + 4, 3, 0.0);
          std::copy_n(in + 4, 4, slot + 7);
          in += 8;
          break;
        case Velocities::kEstimated:
          // The policy's estimate: the centre's displacement over the interval.
          for (int i = 0; i < 3; ++i) slot[4 + i] = (in[4 + i] - in[7 + i]) / c.velocity_interval;
          std::copy_n(in + 10, 4, slot + 7);
          in += 14;
          break;
      }
    }
    if (f.lookahead) {
      LookaheadFan& model = *sc.lookahead[feature];
      model.See(box, sc.slots.data(), c.count, s, pending_or_none);
      for (size_t k = 0; k < f.fan.size(); ++k) *out++ = std::min(model.Value(k), c.clip);
    } else {
      sc.reactive.See(sc.slots.data(), c.count);
      for (const Eigen::Vector3d& v : f.fan)
        *out++ = std::min(sc.reactive.Clearance(s.p_WB, s.v_WB, box, v), c.clip);
    }
    ++feature;
  }
}

std::string FeatureStage::Describe() const {
  std::ostringstream out;
  for (const Feature& f : features_) {
    const CandidateClearance& c = f.c;
    out << "candidate_clearance (" << f.fan.size() << " values): "
        << (f.lookahead ? "builtin:lookahead's two-segment model" : "builtin:reactive's model")
        << " over " << c.count << " sensed obstacle slots, the obstacles "
        << (c.velocities == Velocities::kTrue ? "moving at their sensed velocities"
            : c.velocities == Velocities::kStill
                ? "taken as standing still"
                : "moving at the velocities the policy "
                  "estimates from their centres " +
                      FormatDouble(c.velocity_interval) + " s apart")
        << "\n";
  }
  return out.str();
}

}  // namespace dodge
