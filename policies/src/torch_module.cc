// Finding and opening LibTorch's module (torch_module.h), and the policies' calls that go to it:
// LoadTorchScriptPolicy, GetTorchRuntime, SetTorchThreads.
#include "dodge/policies/torch_module.h"

#include <dlfcn.h>
#include <link.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <vector>

#include "builtin.h"
#include "dodge/physics/errors.h"
#include "torch_api.h"

namespace dodge {

namespace {

namespace fs = std::filesystem;

// All of it is constant-initialised: the module registers its entry points while it starts,
// before any dynamic initialiser of this file could be relied on.
struct Registered {
  const char* symbol;
  void* address;
};
constinit std::mutex mutex;
constinit Registered registered[4] = {};
constinit int registered_count = 0;
constinit void* handle = nullptr;   // the module, once opened
constinit std::string opened_path;  // its file
constinit int pending_threads = 0;  // SetTorchThreads before the module was opened

// The binary holding this code: the executable, or the shared object (the Python extension).
fs::path ThisBinary() {
  Dl_info info{};
  void* extra = nullptr;
  if (dladdr1(reinterpret_cast<void*>(&TorchModuleSymbol), &info, &extra, RTLD_DL_LINKMAP) == 0)
    return {};
  const auto* map = static_cast<const link_map*>(extra);
  std::error_code ec;
  // The main program's link map has no name (dladdr gives argv[0] for it, not a path).
  const fs::path file = map == nullptr || map->l_name == nullptr || map->l_name[0] == '\0'
                            ? fs::read_symlink("/proc/self/exe", ec)
                            : fs::path(map->l_name);
  if (ec || file.empty()) return {};
  const fs::path resolved = fs::weakly_canonical(file, ec);
  return ec ? fs::absolute(file, ec) : resolved;
}

std::vector<fs::path> Candidates() {
  const char* chosen = std::getenv("DODGEBENCH_TORCH_MODULE");
  if (chosen != nullptr && *chosen != '\0') return {fs::path(chosen)};
  const fs::path binary = ThisBinary();
  if (binary.empty()) return {};
  const fs::path dir = binary.parent_path();
  return {dir / kTorchModuleFile, (dir / ".." / "lib" / "dodgebench" / kTorchModuleFile),
          (dir / ".." / ".." / "lib" / "dodgebench" / kTorchModuleFile)};
}

void* Open(std::string* path) {
  std::string tried;
  for (const fs::path& raw : Candidates()) {
    const fs::path candidate = raw.lexically_normal();
    std::error_code ec;
    if (!fs::exists(candidate, ec)) {
      tried += "\n  " + candidate.string() + ": no such file";
      continue;
    }
    // RTLD_LOCAL: LibTorch and the module's copy of our libraries stay out of the global scope.
    if (void* h = dlopen(candidate.c_str(), RTLD_LAZY | RTLD_LOCAL)) {
      *path = candidate.string();
      return h;
    }
    const char* why = dlerror();
    tried += "\n  " + candidate.string() + ": " + (why != nullptr ? why : "dlopen failed");
  }
  if (tried.empty()) tried = "\n  (none: dladdr could not tell where this binary is)";
  const char* chosen = std::getenv("DODGEBENCH_TORCH_MODULE");
  const bool named = chosen != nullptr && *chosen != '\0';
  throw InputError(std::string("LibTorch's module ") + kTorchModuleFile +
                   " (for TorchScript policies and training) could not be loaded; tried" +
                   (named ? " DODGEBENCH_TORCH_MODULE's file:" : ":") + tried +
                   (named ? ""
                          : "\nThe build puts it in lib/dodgebench/ beside bin/dodgebench; "
                            "DODGEBENCH_TORCH_MODULE may name it."));
}

void* Registry(const char* symbol) {
  for (int k = 0; k < registered_count; ++k)
    if (std::strcmp(registered[k].symbol, symbol) == 0) return registered[k].address;
  return nullptr;
}

// The policies' table behind an entry point, checked against this binary's.
const TorchPolicyApi& Table(void* entry) {
  const TorchPolicyApi* api = reinterpret_cast<const TorchPolicyApi* (*)()>(entry)();
  if (api == nullptr || api->abi != kTorchModuleAbi || api->size != sizeof(TorchPolicyApi))
    throw InputError(opened_path + ": LibTorch's module is from another dodgebench build (its " +
                     "policies' table is not this binary's, interface " +
                     std::to_string(kTorchModuleAbi) + "); rebuild it with the tool");
  return *api;
}

const TorchPolicyApi& PolicyApi() {
  static const TorchPolicyApi& api = Table(TorchModuleSymbol(kTorchPolicyApiSymbol));
  return api;
}

void* Lookup(const char* symbol) {  // in the opened module; mutex held
  dlerror();
  void* address = dlsym(handle, symbol);
  if (address == nullptr) {
    const char* why = dlerror();
    throw InputError(opened_path + ": LibTorch's module has no " + symbol + " (" +
                     (why != nullptr ? why : "dlsym failed") + "): not dodgebench's module");
  }
  return address;
}

}  // namespace

void RegisterTorchModuleSymbol(const char* symbol, void* address) {
  const std::lock_guard lock(mutex);
  if (registered_count < static_cast<int>(std::size(registered)))
    registered[registered_count++] = Registered{symbol, address};
}

void* TorchModuleSymbol(const char* symbol) {
  const std::lock_guard lock(mutex);
  if (void* linked = Registry(symbol)) return linked;
  if (handle == nullptr) {
    handle = Open(&opened_path);
    // LibTorch gets the thread count asked for before it was there, before anything runs on it.
    if (pending_threads > 0) Table(Lookup(kTorchPolicyApiSymbol)).set_threads(pending_threads);
  }
  return Lookup(symbol);
}

bool TorchModuleLoaded() {
  const std::lock_guard lock(mutex);
  return handle != nullptr || registered_count > 0;
}

std::string TorchModulePath() {
  const std::lock_guard lock(mutex);
  return opened_path;
}

std::string TorchVersion() { return DODGE_TORCH_VERSION; }

TorchRuntime GetTorchRuntime() { return PolicyApi().runtime(); }

void SetTorchThreads(int threads) {
  {
    const std::lock_guard lock(mutex);
    if (handle == nullptr && registered_count == 0) {  // kept for the module, when it opens
      pending_threads = threads;
      return;
    }
  }
  PolicyApi().set_threads(threads);
}

std::shared_ptr<const Policy> LoadTorchScriptPolicy(const std::string& file) {
  return PolicyApi().load_torchscript(file);
}

}  // namespace dodge
