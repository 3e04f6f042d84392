// Training's entry point of LibTorch's module (torch_api.h).
#include "torch_api.h"

namespace {

const dodge::TorchTrainingApi kTable{
    .train_teacher = &dodge::torch_side::TrainTeacher,
    .train_student = &dodge::torch_side::TrainStudent,
    .gae = &dodge::torch_side::Gae,
};

}  // namespace

extern "C" [[gnu::visibility("default")]] const dodge::TorchTrainingApi*
dodgebench_torch_training() {
  return &kTable;
}

namespace {
// Registered for the module's own copy of dodge::training, as the policies' entry is.
[[maybe_unused]] const bool kRegistered =
    (dodge::RegisterTorchModuleSymbol(kTorchTrainingApiSymbol,
                                      reinterpret_cast<void*>(&dodgebench_torch_training)),
     true);
}  // namespace
