// Training's table in LibTorch's module (dodge/policies/torch_module.h says why the module exists
// and how it is found): what train_module.cc forwards to, what torch_entry.cc fills.
#pragma once

#include <cstddef>
#include <vector>

#include "dodge/policies/torch_module.h"
#include "dodge/training/train.h"

namespace dodge {

struct TorchTrainingApi {
  int abi = kTorchModuleAbi;
  size_t size = sizeof(TorchTrainingApi);
  void (*train_teacher)(const TrainConfig&, const VehicleParams&, const TrainRun&) = nullptr;
  void (*train_student)(const TrainConfig&, const VehicleParams&, const TrainRun&) = nullptr;
  std::vector<float> (*gae)(const std::vector<float>& rewards, const std::vector<float>& values,
                            const std::vector<float>& done, const std::vector<float>& last_value,
                            int n, double gamma, double lambda) = nullptr;
};

// The module's implementations of train.h's TrainTeacher (ppo.cc), TrainStudent (dagger.cc) and
// Gae (ppo.cc).
namespace torch_side {
void TrainTeacher(const TrainConfig& config, const VehicleParams& vehicle, const TrainRun& run);
void TrainStudent(const TrainConfig& config, const VehicleParams& vehicle, const TrainRun& run);
std::vector<float> Gae(const std::vector<float>& rewards, const std::vector<float>& values,
                       const std::vector<float>& done, const std::vector<float>& last_value, int n,
                       double gamma, double lambda);
}  // namespace torch_side

}  // namespace dodge

// Exported by the module: training's table, static for the life of the process.
inline constexpr const char* kTorchTrainingApiSymbol = "dodgebench_torch_training";
extern "C" const dodge::TorchTrainingApi* dodgebench_torch_training();
