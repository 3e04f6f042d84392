#include "dodge/training/archive_metadata.h"

#include <sstream>

#include "dodge/evaluation/csv.h"
#include "dodge/evaluation/policy.h"

namespace dodge {

std::string ArchiveMetadata(const ArchiveInfo& a, const VehicleParams& vehicle,
                            const TrainConfig& config, const ValidationResult& v) {
  std::ostringstream m;
  m.precision(10);
  m << "{\"format\": \"dodgebench-policy/1\", \"name\": " << JsonString(a.name)
    << ", \"action\": \"ctbr\", \"control_hz\": 50, \"recurrent\": "
    << (a.lstm > 0 ? "true" : "false");
  if (a.lstm > 0) m << ", \"state_shapes\": [[1, 1, " << a.lstm << "], [1, 1, " << a.lstm << "]]";
  m << ", \"observation\": " << ObservationLayoutJson(a.observation)
    << ", \"obs_dim\": " << a.obs_dim << ", \"action_delay_steps\": " << a.action_delay_steps
    << ", \"vehicle_assumed\": {\"name\": " << JsonString(vehicle.name())
    << ", \"mass_kg\": " << vehicle.dynamics().mass << "}, \"training\": {" << a.training_fields
    << ", \"git_commit\": " << JsonString(a.git_commit) << ", \"steps\": " << a.steps
    << ", \"wall_time_s\": " << a.wall_time_s << ", \"iteration\": " << a.iteration
    << ", \"validation\": {";
  // One suite: its level and environment; several: the list, with each one's successes.
  const auto& suites = config.validation.suites;
  if (suites.size() == 1) {
    m << "\"level\": " << JsonString(suites[0].level)
      << ", \"environment\": " << JsonString(suites[0].environment);
  } else {
    m << "\"suites\": [";
    for (size_t k = 0; k < suites.size(); ++k)
      m << (k ? ", " : "") << "{\"level\": " << JsonString(suites[k].level)
        << ", \"environment\": " << JsonString(suites[k].environment)
        << ", \"episodes\": " << suites[k].episodes
        << ", \"successes\": " << (k < v.suite_successes.size() ? v.suite_successes[k] : 0) << "}";
    m << "]";
  }
  m << ", \"episodes\": " << v.episodes << ", \"successes\": " << v.successes
    << ", \"average_speed\": " << v.average_speed
    << "}, \"config_file\": " << JsonString(config.source)
    << ", \"config\": " << JsonString(config.text) << "}}";
  return m.str();
}

}  // namespace dodge
