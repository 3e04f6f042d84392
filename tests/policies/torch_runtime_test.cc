#include "dodge/policies/torch_runtime.h"

#include <gtest/gtest.h>

namespace dodge {
namespace {

TEST(TorchRuntime, LinkedAgainstLibTorch113) {
  const TorchRuntime torch = GetTorchRuntime();
  EXPECT_EQ(torch.version.rfind("1.13", 0), 0u) << torch.version;
  EXPECT_GE(torch.intra_op_threads, 1);
}

}  // namespace
}  // namespace dodge
