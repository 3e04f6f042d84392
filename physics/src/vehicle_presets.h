// The preset files of assets/vehicles/, compiled into the library by CMake so that
// `--vehicle dodgedrone` works from any directory.
#pragma once

#include <cstddef>

namespace dodge::detail {

struct PresetText {
  const char* name;
  const char* yaml;
};

extern const PresetText kVehiclePresets[];
extern const size_t kNumVehiclePresets;

}  // namespace dodge::detail
