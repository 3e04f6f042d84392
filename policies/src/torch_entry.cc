// The policies' entry point of LibTorch's module (torch_api.h): its table, and LibTorch's
// runtime settings.
#include <ATen/Context.h>
#include <ATen/Parallel.h>
#include <torch/version.h>

#include "torch_api.h"

namespace {

dodge::TorchRuntime Runtime() {
  return dodge::TorchRuntime{TORCH_VERSION, at::get_num_threads(), at::hasCUDA()};
}

void SetThreads(int n) { at::set_num_threads(n); }

const dodge::TorchPolicyApi kTable{
    .load_torchscript = &dodge::torch_side::LoadTorchScriptPolicy,
    .runtime = &Runtime,
    .set_threads = &SetThreads,
};

}  // namespace

extern "C" [[gnu::visibility("default")]] const dodge::TorchPolicyApi* dodgebench_torch_policies() {
  return &kTable;
}

namespace {
// The module's own copy of dodge::policies (a teacher that training loads) calls in here.
[[maybe_unused]] const bool kRegistered =
    (dodge::RegisterTorchModuleSymbol(kTorchPolicyApiSymbol,
                                      reinterpret_cast<void*>(&dodgebench_torch_policies)),
     true);
}  // namespace
