// `dodgebench version`: the tool's version and commit, the libraries it runs on, and a
// self-check that each library answers a known question correctly.
#include <cstdio>
#include <memory>

#include "commands.h"
#include "dodge/physics/errors.h"
#include "dodge/physics/libraries.h"
#include "dodge/physics/vehicle.h"
#include "dodge/policies/torch_runtime.h"
#include "git_commit.h"

namespace dodge::cli {

void AddVersion(CLI::App* app) {
  auto check = std::make_shared<bool>(false);
  CLI::App* sub = app->add_subcommand(
      "version", "Print the version, the libraries, the vehicle presets; --check tests them");
  sub->add_flag("--check", *check, "Run a known computation through each library");
  sub->callback([check] {
    std::printf("dodgebench %s (commit %s)\n", DODGE_VERSION, DODGE_GIT_COMMIT);
    for (const auto& [name, version] : PhysicsLibraryVersions()) {
      std::printf("  %-9s %s\n", name.c_str(), version.c_str());
    }
    const TorchRuntime torch = GetTorchRuntime();
    std::printf("  %-9s %s (%d intra-op threads, CUDA %s)\n", "libtorch", torch.version.c_str(),
                torch.intra_op_threads, torch.cuda_available ? "available" : "not available");
    std::printf("  %-9s %s\n", "blas", BlasName().c_str());
    std::printf("  %-9s %s\n", "kernels", FastPathKernels().c_str());
    std::string presets;
    for (const auto& n : VehicleParams::PresetNames()) presets += " " + n;
    std::printf("vehicle presets:%s\n", presets.c_str());
    if (*check) {
      bool all_ok = true;
      for (const LibraryCheck& c : CheckPhysicsLibraries()) {
        std::printf("check %-9s %s  %s\n", c.library.c_str(), c.ok ? "ok    " : "FAILED",
                    c.detail.c_str());
        all_ok = all_ok && c.ok;
      }
      if (!all_ok) throw InputError("a library self-check failed (see above)");
    }
  });
}

}  // namespace dodge::cli
