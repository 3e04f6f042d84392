#include "dodge/evaluation/static_map.h"

namespace dodge {

namespace {

std::vector<WorldObject> StaticParts(const Scenario& scenario) {
  std::vector<WorldObject> parts;
  for (WorldObject& o : WorldObjects(scenario))
    if (o.motion->IsStatic()) parts.push_back(std::move(o));
  return parts;
}

}  // namespace

StaticMap::StaticMap(const Scenario& scenario, const VehicleParams& vehicle)
    : world_(StaticParts(scenario), vehicle) {}

}  // namespace dodge
