// The BLAS under LibTorch and the fast path's kernels, without LibTorch: the BLAS (OpenBLAS,
// linked into every executable, see dodge_target_defaults) is found by its symbols. LibTorch's
// own runtime (GetTorchRuntime, SetTorchThreads) is in its module: torch_module.cc.
#include "dodge/policies/torch_runtime.h"

#include <dlfcn.h>

#include <cstdlib>

#include "fast_kernels.h"

namespace dodge {

namespace {

template <typename Fn>
Fn Blas(const char* name) {
  return reinterpret_cast<Fn>(dlsym(RTLD_DEFAULT, name));
}

std::string BlasCore() {
  const auto fn = Blas<char* (*)()>("openblas_get_corename");
  return fn != nullptr ? std::string(fn()) : std::string();
}

// The OpenBLAS kernels whose products are the same for any thread count, as
// TorchRuntime.BlasProductsAreTheSameForAnyThreadCount checks (measured on an AMD Zen 5 with
// OPENBLAS_CORETYPE: SkylakeX and Cooperlake, OpenBLAS's own choice there, are; Haswell and Zen,
// its choice on CPUs without AVX-512, are not).
bool ThreadCountInvariant(const std::string& core) {
  return core == "SkylakeX" || core == "Cooperlake";
}

}  // namespace

int SetBlasThreads(int threads) {
  // OpenBLAS, when it is the BLAS loaded (its own thread pool, apart from LibTorch's).
  const auto fn = Blas<void (*)(int)>("openblas_set_num_threads");
  if (fn == nullptr) return 0;
  if (!ThreadCountInvariant(BlasCore())) threads = 1;
  fn(threads);
  return threads;
}

std::string BlasName() {
  const auto fn = Blas<char* (*)()>("openblas_get_config");
  if (fn == nullptr) return "not OpenBLAS (reference or ATLAS)";
  const std::string core = BlasCore();
  return std::string("OpenBLAS ") + fn() + ", kernels " + core +
         (ThreadCountInvariant(core) ? "" : " (one thread: their products change with the count)");
}
std::string FastPathKernels() {
  const kernels::Isa isa = kernels::Selected();
  const char* wanted = std::getenv("DODGEBENCH_KERNELS");
  return std::string(kernels::Name(isa)) +
         (wanted != nullptr && *wanted != '\0' ? " (DODGEBENCH_KERNELS)" : " (this CPU's best)") +
         "; the same bits with baseline, avx2 or avx512";
}

}  // namespace dodge
