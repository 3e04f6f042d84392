#include "dodge/policies/torch_runtime.h"

// Deliberately not <torch/torch.h>: this unit needs only the version and the thread pool.
#include <ATen/Context.h>
#include <ATen/Parallel.h>
#include <torch/version.h>

namespace dodge {

TorchRuntime GetTorchRuntime() {
  return TorchRuntime{TORCH_VERSION, at::get_num_threads(), at::hasCUDA()};
}

}  // namespace dodge

namespace dodge {
void SetTorchThreads(int threads) { at::set_num_threads(threads); }
}  // namespace dodge
