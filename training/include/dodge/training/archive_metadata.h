// The dodgebench-policy/1 metadata that training writes into its archives: what the policy
// expects (observation, sizes, delay, vehicle) and how it was made (method, commit, steps, wall
// time, the iteration kept and its validation, the configuration's text). No LibTorch here.
#pragma once

#include <cstdint>
#include <string>

#include "dodge/evaluation/observation.h"
#include "dodge/physics/vehicle.h"
#include "dodge/training/train.h"

namespace dodge {

// `lstm` > 0 makes it recurrent with state shapes [[1, 1, lstm], [1, 1, lstm]];
// `training_fields` are the method's own fields of the "training" object (`"method": ...,
// ...`), written first.
struct ArchiveInfo {
  std::string name;
  ObservationLayout observation;
  int64_t obs_dim = 0;
  int lstm = 0;
  int action_delay_steps = 1;
  std::string training_fields;
  std::string git_commit;
  double steps = 0, wall_time_s = 0;
  int iteration = 0;
};

// The metadata JSON. Its "validation" object gives the validation's level and environment when
// it has one suite, and the list of suites with each one's episodes and successes when several;
// then the totals (episodes, successes, average_speed) of `v`.
std::string ArchiveMetadata(const ArchiveInfo& a, const VehicleParams& vehicle,
                            const TrainConfig& config, const ValidationResult& v);

}  // namespace dodge
