// The LibTorch runtime the policies layer is built against: version and thread settings, for
// `dodgebench version` and results headers (the loaders are in load.h). LibTorch itself is in
// its module (torch_module.h): GetTorchRuntime opens it, SetTorchThreads does not.
#pragma once

#include <string>

namespace dodge {

struct TorchRuntime {
  std::string version;   // e.g. "1.13.0"
  int intra_op_threads;  // at::get_num_threads()
  bool cuda_available;
};

// Opens LibTorch's module (InputError when it cannot, torch_module.h).
TorchRuntime GetTorchRuntime();
// The LibTorch version the build was made with (what GetTorchRuntime says), without opening it.
std::string TorchVersion();

}  // namespace dodge

namespace dodge {
// LibTorch's intra-op threads (the benchmark runs episodes in parallel instead: 1). Before the
// module is opened the count is kept and handed to LibTorch when it is, before it runs anything.
void SetTorchThreads(int threads);
// OpenBLAS's own threads (the matrix products under LibTorch): how many it runs, 0 when the BLAS
// is another. One where its kernels' products change with the thread count (its Haswell and Zen
// kernels, which it takes on CPUs without AVX-512 or when OPENBLAS_CORETYPE says so), so that
// results stay the same for any count.
int SetBlasThreads(int threads);
// Which BLAS LibTorch's matrix products run on.
std::string BlasName();
// Which instruction set the fast path's kernels run (DODGEBENCH_KERNELS chooses; the same bits in
// each). Throws InputError for a DODGEBENCH_KERNELS it cannot honour.
std::string FastPathKernels();
}  // namespace dodge
