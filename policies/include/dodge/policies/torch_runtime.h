// The LibTorch runtime the policies layer is built against: version and thread settings, for
// `dodgebench version` and results headers (the loaders are in load.h).
#pragma once

#include <string>

namespace dodge {

struct TorchRuntime {
  std::string version;   // e.g. "1.13.0"
  int intra_op_threads;  // at::get_num_threads()
  bool cuda_available;
};

TorchRuntime GetTorchRuntime();

}  // namespace dodge

namespace dodge {
// LibTorch's intra-op threads (the benchmark runs episodes in parallel instead: 1).
void SetTorchThreads(int threads);
// OpenBLAS's own threads (the matrix products under LibTorch); false when the BLAS is another.
bool SetBlasThreads(int threads);
// Which BLAS LibTorch's matrix products run on.
std::string BlasName();
}  // namespace dodge
