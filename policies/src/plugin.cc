// Shared-library policies through the C ABI of dodgebench_policy_abi.h.
#include <dlfcn.h>

#include <optional>
#include <stdexcept>
#include <vector>

#include "builtin.h"
#include "dodge/evaluation/static_map.h"
#include "dodge/physics/check.h"
#include "dodge/physics/errors.h"
#include "dodge/policies/dodgebench_policy_abi.h"
#include "dodge/policies/load.h"

namespace dodge {

namespace {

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

// The C view of a StaticMap (context: the StaticMap).
size_t MapSize(const void* context) { return static_cast<const StaticMap*>(context)->size(); }

size_t MapNearest(const void* context, const double p_WB[3], const double q_WB[4], size_t k,
                  dodgebench_map_distance* out) {
  const auto* map = static_cast<const StaticMap*>(context);
  const std::vector<ObjectDistance> found =
      map->Nearest(Eigen::Vector3d(p_WB[0], p_WB[1], p_WB[2]),
                   Eigen::Quaterniond(q_WB[0], q_WB[1], q_WB[2], q_WB[3]), k);
  for (size_t i = 0; i < found.size(); ++i) {
    out[i].part = found[i].object;
    out[i].distance = found[i].distance;
    for (int j = 0; j < 3; ++j) {
      out[i].point_on_drone[j] = found[i].point_on_drone_W(j);
      out[i].point_on_part[j] = found[i].point_on_object_W(j);
    }
  }
  return found.size();
}

int MapRay(const void* context, const double from[3], const double to[3], double* distance,
           double point[3], double normal[3]) {
  const auto* map = static_cast<const StaticMap*>(context);
  const std::optional<RayHit> hit =
      map->Ray(Eigen::Vector3d(from[0], from[1], from[2]), Eigen::Vector3d(to[0], to[1], to[2]));
  if (!hit) return 0;
  *distance = hit->distance;
  for (int j = 0; j < 3; ++j) {
    point[j] = hit->point_W(j);
    normal[j] = hit->normal_W(j);
  }
  return 1;
}

class PluginPolicy;

struct PluginEpisode final : PolicyState {
  const Api* api = nullptr;
  const void* policy = nullptr;
  void* episode = nullptr;
  ~PluginEpisode() override {
    if (api != nullptr) api->episode_end(policy, episode);
  }
};

class PluginPolicy final : public Policy {
 public:
  PluginPolicy(void* lib, Api api, PolicySpec spec, void* handle)
      : lib_(lib), api_(api), spec_(std::move(spec)), handle_(handle) {}
  ~PluginPolicy() override {
    api_.destroy(handle_);
    dlclose(lib_);
  }
  const PolicySpec& spec() const override { return spec_; }
  std::unique_ptr<PolicyState> NewEpisode() const override {
    auto e = std::make_unique<PluginEpisode>();
    e->api = &api_;
    e->policy = handle_;
    e->episode = api_.episode_begin(handle_);
    return e;
  }
  Command<double> Act(const double* obs, PolicyState* state) const override {
    auto* e = static_cast<PluginEpisode*>(state);
    double c[4] = {0, 0, 0, 0};
    int rc = 0;
    if (spec_.static_map) {
      DODGE_CHECK(state->map != nullptr, "a +map policy's episode state holds the map");
      const dodgebench_static_map map{state->map, MapSize, MapNearest, MapRay};
      rc = api_.act_map(handle_, e->episode, obs, spec_.observation.Size(), &map, c);
    } else {
      rc = api_.act(handle_, e->episode, obs, spec_.observation.Size(), c);
    }
    if (rc != 0) {
      const char* why = api_.last_error != nullptr ? api_.last_error(e->episode) : nullptr;
      throw std::runtime_error("plugin act returned " + std::to_string(rc) +
                               (why != nullptr ? std::string(": ") + why : ""));
    }
    return Command<double>::Ctbr(c[0], Eigen::Vector3d(c[1], c[2], c[3]));
  }

 private:
  void* lib_;
  Api api_;
  PolicySpec spec_;
  void* handle_;
};

}  // namespace

std::shared_ptr<const Policy> LoadPluginPolicy(const std::string& file) {
  void* lib = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (lib == nullptr) throw InputError("plugin " + file + ": cannot load: " + dlerror());
  auto sym = [&](const char* name, bool required) -> void* {
    void* p = dlsym(lib, name);
    if (p == nullptr && required) {
      dlclose(lib);
      throw InputError("plugin " + file + ": missing function " + name +
                       " (see dodgebench_policy_abi.h)");
    }
    return p;
  };
  Api api{};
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
  const int version = api.abi_version();
  if (version != DODGEBENCH_POLICY_ABI_VERSION) {
    dlclose(lib);
    throw InputError("plugin " + file + ": built for ABI version " + std::to_string(version) +
                     "; this benchmark offers version " +
                     std::to_string(DODGEBENCH_POLICY_ABI_VERSION));
  }
  PolicySpec spec;
  try {
    spec = ParsePolicyMetadata(api.metadata(), "plugin " + file);
  } catch (...) {
    dlclose(lib);
    throw;
  }
  if (spec.static_map != (api.act_map != nullptr)) {
    dlclose(lib);
    throw InputError("plugin " + file +
                     (spec.static_map
                          ? ": metadata says static_map: true, but the plugin does not export "
                            "dodgebench_policy_act_map (see dodgebench_policy_abi.h)"
                          : ": exports dodgebench_policy_act_map, but its metadata does not say "
                            "static_map: true (the map is given only to a policy that declares "
                            "it)"));
  }
  void* handle = api.create();
  if (handle == nullptr) {
    dlclose(lib);
    throw InputError("plugin " + file + ": dodgebench_policy_create returned NULL");
  }
  return std::make_shared<PluginPolicy>(lib, api, std::move(spec), handle);
}

}  // namespace dodge
