// A policy whose network reads feature components: the evaluator senses what its feature stage
// needs (FeatureStage::sensing), and its decision is the stage then the network, timed together
// by the evaluator; the stage's share is reported beside it (PolicyState::feature_us).
#include <chrono>
#include <memory>
#include <vector>

#include "dodge/policies/expert.h"
#include "dodge/policies/load.h"
#include "dodge/policies/planning/feature_stage.h"

namespace dodge {

namespace {

class FeatureState : public PolicyState {
 public:
  std::unique_ptr<FeatureStage::Scratch> scratch;
  std::vector<double> input;  // the network's input
  std::unique_ptr<PolicyState> inner;
};

class FeatureStagePolicy : public Policy, public Expert {
 public:
  FeatureStagePolicy(std::shared_ptr<const Policy> inner, const VehicleParams& vehicle)
      : inner_(std::move(inner)), stage_(inner_->spec().observation, vehicle) {
    spec_ = inner_->spec();
    spec_.observation = stage_.sensing();
    spec_.runtime = "feature stage (" + std::to_string(stage_.network().Size()) +
                    " network inputs from " + std::to_string(stage_.sensing().Size()) +
                    " sensed values)" + (spec_.runtime.empty() ? "" : " + " + spec_.runtime);
  }
  const PolicySpec& spec() const override { return spec_; }
  std::unique_ptr<PolicyState> NewEpisode() const override {
    auto s = std::make_unique<FeatureState>();
    s->scratch = stage_.NewScratch();
    s->input.assign(stage_.network().Size(), 0.0);
    s->inner = inner_->NewEpisode();
    return s;
  }
  Command<double> Act(const double* observation, PolicyState* state) const override {
    auto& s = *static_cast<FeatureState*>(state);
    Features(observation, &s);
    if (s.inner) s.inner->map = s.map;  // the evaluator gives the map to the outer state
    return inner_->Act(s.input.data(), s.inner.get());
  }
  std::optional<Eigen::Vector3d> WantedVelocity(const double* observation,
                                                PolicyState* state) const override {
    auto& s = *static_cast<FeatureState*>(state);
    const Expert* expert = AsExpert(*inner_);
    if (expert == nullptr) return std::nullopt;
    Features(observation, &s);
    return expert->WantedVelocity(s.input.data(), s.inner.get());
  }
  std::vector<VelocityOption> VelocityPreferences(const double* observation,
                                                  PolicyState* state) const override {
    auto& s = *static_cast<FeatureState*>(state);
    const Expert* expert = AsExpert(*inner_);
    if (expert == nullptr) return {};
    Features(observation, &s);
    return expert->VelocityPreferences(s.input.data(), s.inner.get());
  }
  const FeatureStage& stage() const { return stage_; }

 private:
  void Features(const double* observation, FeatureState* s) const {
    const auto before = std::chrono::steady_clock::now();
    stage_.Compute(observation, s->input.data(), s->scratch.get());
    s->feature_us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - before)
            .count();
  }

  std::shared_ptr<const Policy> inner_;
  FeatureStage stage_;
  PolicySpec spec_;
};

}  // namespace

std::shared_ptr<const Policy> WithFeatureStage(std::shared_ptr<const Policy> inner,
                                               const VehicleParams& vehicle) {
  if (!inner->spec().observation.HasFeatures()) return inner;
  return std::make_shared<FeatureStagePolicy>(std::move(inner), vehicle);
}

std::string DescribeFeatureStage(const Policy& policy) {
  const auto* p = dynamic_cast<const FeatureStagePolicy*>(&policy);
  return p ? p->stage().Describe() : "";
}

}  // namespace dodge
