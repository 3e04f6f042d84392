#include "dodge/policies/torch_runtime.h"

#include <dlfcn.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "dodge/policies/torch_module.h"

namespace dodge {
namespace {

TEST(TorchRuntime, LinkedAgainstLibTorch113) {
  const TorchRuntime torch = GetTorchRuntime();
  EXPECT_EQ(torch.version.rfind("1.13", 0), 0u) << torch.version;
  EXPECT_GE(torch.intra_op_threads, 1);
}

// LibTorch is in its module (torch_module.h): opened on first need from beside this binary, not
// before; the version the build knows without it is the module's, and a thread count set before
// it opened reaches it.
TEST(TorchRuntime, TheModuleOpensOnFirstNeed) {
  const bool fresh = !TorchModuleLoaded();  // ctest runs each test in a process of its own
  SetTorchThreads(1);
  if (fresh) {
    EXPECT_FALSE(TorchModuleLoaded());
  }
  const TorchRuntime torch = GetTorchRuntime();
  EXPECT_TRUE(TorchModuleLoaded());
  EXPECT_EQ(torch.intra_op_threads, 1);
  EXPECT_EQ(TorchVersion(), torch.version);
  EXPECT_THAT(TorchModulePath(), ::testing::EndsWith("/lib/dodgebench/libdodgebench_torch.so"));
  SetTorchThreads(2);
  EXPECT_EQ(GetTorchRuntime().intra_op_threads, 2);
  SetTorchThreads(1);
}

// Training's matrix products run on OpenBLAS (setup.sh installs it), with 2 threads in the
// updates. Trained archives are the same for any thread count only if its products are: each
// output computed by one thread, its sum in the same order. Checked on the products of a
// 2 x 256 MLP's update over a 512-sample minibatch (forward A B, backward A^T B and A B^T).
// Where SetBlasThreads keeps one thread (kernels whose products change with the count), that it
// does.
TEST(TorchRuntime, BlasProductsAreTheSameForAnyThreadCount) {
  const auto threads = reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
  ASSERT_NE(threads, nullptr) << BlasName();  // OpenBLAS is the BLAS loaded
  const int before = threads();
  using Sgemm = void (*)(int, int, int, int, int, int, float, const float*, int, const float*, int,
                         float, float*, int);
  const auto sgemm = reinterpret_cast<Sgemm>(dlsym(RTLD_DEFAULT, "cblas_sgemm"));
  ASSERT_NE(sgemm, nullptr);
  const int kRowMajor = 101, kNoTrans = 111, kTrans = 112;
  const int M = 512, K = 256, N = 256;
  std::vector<float> a(static_cast<size_t>(M * K)), b(static_cast<size_t>(K * N));
  unsigned x = 12345;
  auto next = [&] {  // a fixed integer sequence, the same on every platform
    x = x * 1103515245u + 12345u;
    return static_cast<float>((x >> 8) % 2001) / 1000.0f - 1.0f;
  };
  for (float& v : a) v = next();
  for (float& v : b) v = next();
  struct Product {
    int ta, tb, m, n, k, lda, ldb;
  };
  // C [m x n] = op(A) op(B): A B (512 x 256 x 256), A^T A' (256 x 256 over the 512 samples),
  // A B^T (512 x 256 x 256).
  const Product products[] = {{kNoTrans, kNoTrans, M, N, K, K, N},
                              {kTrans, kNoTrans, K, K, M, K, K},
                              {kNoTrans, kTrans, M, K, N, K, N}};
  for (const Product& p : products) {
    std::vector<float> c1(static_cast<size_t>(p.m * p.n)), c2(c1.size());
    const float* rhs = p.ta == kTrans ? a.data() : b.data();
    SetBlasThreads(1);
    sgemm(kRowMajor, p.ta, p.tb, p.m, p.n, p.k, 1.0f, a.data(), p.lda, rhs, p.ldb, 0.0f, c1.data(),
          p.n);
    if (SetBlasThreads(2) == 1) {
      EXPECT_EQ(threads(), 1) << BlasName();
      continue;
    }
    EXPECT_EQ(threads(), 2);
    sgemm(kRowMajor, p.ta, p.tb, p.m, p.n, p.k, 1.0f, a.data(), p.lda, rhs, p.ldb, 0.0f, c2.data(),
          p.n);
    EXPECT_EQ(std::memcmp(c1.data(), c2.data(), c1.size() * sizeof(float)), 0)
        << "op " << p.ta << " " << p.tb;
    double sum = 0;
    for (float v : c1) sum += static_cast<double>(std::abs(v));
    EXPECT_GT(sum, 0.0);
  }
  SetBlasThreads(before);
}

}  // namespace
}  // namespace dodge
