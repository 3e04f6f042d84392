// Built-in policies (builtin.cc) and the loaders behind LoadPolicy (load.h).
#pragma once

#include <memory>
#include <string>

#include "dodge/evaluation/policy.h"
#include "dodge/physics/vehicle.h"

namespace dodge {

std::shared_ptr<const Policy> MakeBuiltinPolicy(const std::string& name, const std::string& options,
                                                const std::string& spec,
                                                const VehicleParams& vehicle);
// The observation of the planners: the state (position, world velocity, R_WB column-major, body
// rates: 18 values), the distances to the six bounds and `slots` FanObstacles slots.
ObservationLayout PlannerObservation(int slots);
// builtin:lookahead (lookahead.cc).
std::shared_ptr<const Policy> MakeLookaheadPolicy(const VehicleParams& vehicle, double speed,
                                                  int slots);
std::shared_ptr<const Policy> MakeReplayPolicy(const std::string& file);
std::shared_ptr<const Policy> LoadTorchScriptPolicy(const std::string& file);
std::shared_ptr<const Policy> LoadPluginPolicy(const std::string& file);

}  // namespace dodge
