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

#include <dlfcn.h>

namespace dodge {
void SetTorchThreads(int threads) { at::set_num_threads(threads); }

bool SetBlasThreads(int threads) {
  // OpenBLAS, when it is the BLAS loaded (its own thread pool, apart from LibTorch's).
  using Fn = void (*)(int);
  auto fn = reinterpret_cast<Fn>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
  if (fn == nullptr) return false;
  fn(threads);
  return true;
}

std::string BlasName() {
  using Fn = char* (*)();
  auto fn = reinterpret_cast<Fn>(dlsym(RTLD_DEFAULT, "openblas_get_config"));
  return fn != nullptr ? std::string("OpenBLAS ") + fn()
                       : std::string("not OpenBLAS (reference or ATLAS)");
}
}  // namespace dodge
