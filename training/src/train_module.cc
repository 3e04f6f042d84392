// TrainTeacher, TrainStudent and Gae (train.h) call LibTorch's module (torch_api.h), which they
// open on first use.
#include <string>

#include "dodge/physics/errors.h"
#include "dodge/training/train.h"
#include "torch_api.h"

namespace dodge {

namespace {

const TorchTrainingApi& TrainingApi() {
  static const TorchTrainingApi& api = []() -> const TorchTrainingApi& {
    const auto entry =
        reinterpret_cast<const TorchTrainingApi* (*)()>(TorchModuleSymbol(kTorchTrainingApiSymbol));
    const TorchTrainingApi* a = entry();
    if (a == nullptr || a->abi != kTorchModuleAbi || a->size != sizeof(TorchTrainingApi))
      throw InputError(TorchModulePath() + ": LibTorch's module is from another dodgebench " +
                       "build (its training table is not this binary's, interface " +
                       std::to_string(kTorchModuleAbi) + "); rebuild it with the tool");
    return *a;
  }();
  return api;
}

}  // namespace

void TrainTeacher(const TrainConfig& config, const VehicleParams& vehicle, const TrainRun& run) {
  TrainingApi().train_teacher(config, vehicle, run);
}

void TrainStudent(const TrainConfig& config, const VehicleParams& vehicle, const TrainRun& run) {
  TrainingApi().train_student(config, vehicle, run);
}

std::vector<float> Gae(const std::vector<float>& rewards, const std::vector<float>& values,
                       const std::vector<float>& done, const std::vector<float>& last_value, int n,
                       double gamma, double lambda) {
  return TrainingApi().gae(rewards, values, done, last_value, n, gamma, lambda);
}

}  // namespace dodge
