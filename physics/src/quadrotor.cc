#include "dodge/physics/quadrotor.h"

#include <cmath>

#include "dodge/physics/check.h"

namespace dodge {

SubStepPlan PlanSubSteps(double dt, const DynamicsOptions& options) {
  DODGE_CHECK(std::isfinite(dt) && dt > 0.0, "control step must be positive");
  DODGE_CHECK(std::isfinite(options.max_substep) && options.max_substep > 0.0,
              "max_substep must be positive");
  const double ratio = dt / options.max_substep;
  SubStepPlan plan;
  plan.full_substeps = static_cast<int>(std::floor(ratio + 1e-9));
  plan.remainder = dt - plan.full_substeps * options.max_substep;
  if (plan.remainder <= 1e-9 * options.max_substep) plan.remainder = 0.0;
  return plan;
}

template void Step<double>(const DynamicsParams<double>&, const Command<double>&, double,
                           const DynamicsOptions&, QuadState<double>*);

}  // namespace dodge
