// The training configuration's `environment` mapping and its parts read from parsed YAML (the
// public functions in env.h take text); for config.cc, which reads the whole file.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "dodge/training/env.h"

namespace dodge {

ActionConfig ParseActionConfig(const YAML::Node& node, const std::string& where);
RewardConfig ParseRewardConfig(const YAML::Node& node, const std::string& where);
EnvConfig ParseEnvConfig(const YAML::Node& node, const std::string& where);

}  // namespace dodge
