// The policies' table in LibTorch's module (dodge/policies/torch_module.h says why the module
// exists and how it is found): what torch_module.cc forwards to, what torch_entry.cc fills.
#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include "dodge/evaluation/policy.h"
#include "dodge/policies/torch_module.h"
#include "dodge/policies/torch_runtime.h"

namespace dodge {

struct TorchPolicyApi {
  int abi = kTorchModuleAbi;
  size_t size = sizeof(TorchPolicyApi);
  // LoadTorchScriptPolicy (builtin.h): the archive's network, without its feature stage.
  std::shared_ptr<const Policy> (*load_torchscript)(const std::string& file) = nullptr;
  TorchRuntime (*runtime)() = nullptr;   // GetTorchRuntime
  void (*set_threads)(int n) = nullptr;  // SetTorchThreads
};

// The module's implementations (torchscript.cc).
namespace torch_side {
std::shared_ptr<const Policy> LoadTorchScriptPolicy(const std::string& file);
}  // namespace torch_side

}  // namespace dodge

// Exported by the module: its policies' table, static for the life of the process.
inline constexpr const char* kTorchPolicyApiSymbol = "dodgebench_torch_policies";
extern "C" const dodge::TorchPolicyApi* dodgebench_torch_policies();
