// Built-in policies (builtin.cc) and the loaders behind LoadPolicy (load.h).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <memory>
#include <string>

#include "dodge/evaluation/policy.h"
#include "dodge/physics/vehicle.h"

namespace dodge {

std::shared_ptr<const Policy> MakeBuiltinPolicy(const std::string& name, const std::string& options,
                                                const std::string& spec,
                                                const VehicleParams& vehicle);
// The state part every built-in reads first, as the state components write it: position (3),
// world velocity (3), R_WB column-major (9), body rates (3).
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

// The observation of the planners: the state (position, world velocity, R_WB column-major, body
// rates: 18 values), the distances to the six bounds and `slots` FanObstacles slots (those more
// than `behind` m behind the drone along x left out).
ObservationLayout PlannerObservation(int slots,
                                     double behind = std::numeric_limits<double>::infinity());
// builtin:lookahead's: PlannerObservation, then the motor speeds (4) and the pending command (4).
ObservationLayout LookaheadObservation(int slots,
                                       double behind = std::numeric_limits<double>::infinity());
// builtin:lookahead (lookahead.cc).
constexpr double kLookaheadDefaultBehind = std::numeric_limits<double>::infinity();
// Its fan's slowest speed as a fraction of the cruise speed; `slow` (m/s, below that speed, or 0
// for none) adds a sixth. `gate` (m, below LookaheadFan::kMargin; infinite for none) flies the
// sixth only when no candidate of the other five has a candidate_clearance value of `gate`.
constexpr double kLookaheadSlowestFraction = 0.3;
std::shared_ptr<const Policy> MakeLookaheadPolicy(
    const VehicleParams& vehicle, double speed, int slots, double behind, double slow = 0.0,
    double gate = std::numeric_limits<double>::infinity());
std::shared_ptr<const Policy> MakeReplayPolicy(const std::string& file);
std::shared_ptr<const Policy> LoadTorchScriptPolicy(const std::string& file);
struct PolicyLoadOptions;
std::shared_ptr<const Policy> LoadPluginPolicy(const std::string& file,
                                               const PolicyLoadOptions& options);

}  // namespace dodge
