// Opening a C ABI plug-in (dodgebench_policy_abi.h): its functions and the checks that need no
// metadata parsing (every required function, the ABI version, a metadata text). Shared by the
// in-process loader (plugin.cc) and the worker process that runs a plug-in out of process
// (plugin_worker.cc), so that both refuse a plug-in with the same words. Standard C++ and
// libdl only: the worker links nothing else.
#pragma once

#include <dlfcn.h>

#include <cstddef>
#include <string>

#include "dodge/policies/dodgebench_policy_abi.h"

namespace dodge::plugin {

struct Api {
  int (*abi_version)();
  const char* (*metadata)();
  void* (*create)();
  void (*destroy)(void*);
  void* (*episode_begin)(const void*);
  void (*episode_end)(const void*, void*);
  int (*act)(const void*, void*, const double*, size_t, double*);
  const char* (*last_error)(void*);
  int (*act_map)(const void*, void*, const double*, size_t, const dodgebench_static_map*, double*);
};

struct Opened {
  void* library = nullptr;  // nullptr when refused
  Api api{};
  std::string metadata;
  std::string error;  // why it was refused, after "plugin FILE: "
};

// dlopens `file` and checks it; on a refusal the library is closed again.
inline Opened Open(const std::string& file) {
  Opened o;
  void* lib = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (lib == nullptr) {
    const char* why = dlerror();
    o.error = std::string("cannot load: ") + (why != nullptr ? why : "dlopen failed");
    return o;
  }
  auto refuse = [&](const std::string& why) {
    dlclose(lib);
    o.error = why;
    return o;
  };
  const char* missing = nullptr;
  auto sym = [&](const char* name, bool required) -> void* {
    void* p = dlsym(lib, name);
    if (p == nullptr && required && missing == nullptr) missing = name;
    return p;
  };
  Api& api = o.api;
  api.abi_version = reinterpret_cast<int (*)()>(sym("dodgebench_policy_abi_version", true));
  api.metadata = reinterpret_cast<const char* (*)()>(sym("dodgebench_policy_metadata", true));
  api.create = reinterpret_cast<void* (*)()>(sym("dodgebench_policy_create", true));
  api.destroy = reinterpret_cast<void (*)(void*)>(sym("dodgebench_policy_destroy", true));
  api.episode_begin =
      reinterpret_cast<void* (*)(const void*)>(sym("dodgebench_policy_episode_begin", true));
  api.episode_end =
      reinterpret_cast<void (*)(const void*, void*)>(sym("dodgebench_policy_episode_end", true));
  api.act = reinterpret_cast<int (*)(const void*, void*, const double*, size_t, double*)>(
      sym("dodgebench_policy_act", true));
  api.last_error =
      reinterpret_cast<const char* (*)(void*)>(sym("dodgebench_policy_last_error", false));
  api.act_map = reinterpret_cast<int (*)(const void*, void*, const double*, size_t,
                                         const dodgebench_static_map*, double*)>(
      sym("dodgebench_policy_act_map", false));
  if (missing != nullptr)
    return refuse(std::string("missing function ") + missing + " (see dodgebench_policy_abi.h)");
  const int version = api.abi_version();
  if (version != DODGEBENCH_POLICY_ABI_VERSION) {
    return refuse("built for ABI version " + std::to_string(version) +
                  "; this benchmark offers version " +
                  std::to_string(DODGEBENCH_POLICY_ABI_VERSION));
  }
  const char* metadata = api.metadata();
  if (metadata == nullptr)
    return refuse("dodgebench_policy_metadata returned NULL (expected the metadata text)");
  o.metadata = metadata;
  o.library = lib;
  return o;
}

}  // namespace dodge::plugin
