// Shared-library policies through the C ABI of dodgebench_policy_abi.h. By default a plug-in
// runs out of process: each episode being flown borrows a worker process
// (dodgebench-plugin-worker, plugin_worker.cc) from the policy's pool and talks to it over the
// shared-memory channel of plugin_channel.h, with a time limit per call; a worker that crashes,
// exits, hangs or answers nonsense ends its episode as a policy error and is replaced by a
// fresh one for the next episode. With PolicyLoadOptions::in_process the plug-in runs inside
// the evaluator, as a trusted library.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <new>
#include <optional>
#include <stdexcept>
#include <thread>
#include <vector>

#include "builtin.h"
#include "dodge/evaluation/static_map.h"
#include "dodge/physics/check.h"
#include "dodge/physics/errors.h"
#include "dodge/policies/dodgebench_policy_abi.h"
#include "dodge/policies/load.h"
#include "plugin_api.h"
#include "plugin_channel.h"

extern char** environ;

namespace dodge {

namespace {

using plugin::Api;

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

// What act's non-zero return becomes (the same words in and out of process).
std::string ActFailed(int rc, const char* why) {
  return "plugin act returned " + std::to_string(rc) +
         (why != nullptr ? std::string(": ") + why : "");
}

// The agreement of the metadata and the exports, and the observation the channel carries.
void CheckPluginSpec(const std::string& file, const PolicySpec& spec, bool exports_act_map) {
  if (spec.static_map != exports_act_map) {
    throw InputError("plugin " + file +
                     (spec.static_map
                          ? ": metadata says static_map: true, but the plugin does not export "
                            "dodgebench_policy_act_map (see dodgebench_policy_abi.h)"
                          : ": exports dodgebench_policy_act_map, but its metadata does not say "
                            "static_map: true (the map is given only to a policy that declares "
                            "it)"));
  }
}

// ---------------------------------------------------------------------------------------------
// In process (PolicyLoadOptions::in_process)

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
    if (rc != 0)
      throw std::runtime_error(
          ActFailed(rc, api_.last_error != nullptr ? api_.last_error(e->episode) : nullptr));
    return Command<double>::Ctbr(c[0], Eigen::Vector3d(c[1], c[2], c[3]));
  }

 private:
  void* lib_;
  Api api_;
  PolicySpec spec_;
  void* handle_;
};

std::shared_ptr<const Policy> LoadInProcess(const std::string& file) {
  plugin::Opened o = plugin::Open(file);
  if (o.library == nullptr) throw InputError("plugin " + file + ": " + o.error);
  PolicySpec spec;
  try {
    spec = ParsePolicyMetadata(o.metadata, "plugin " + file);
    CheckPluginSpec(file, spec, o.api.act_map != nullptr);
  } catch (...) {
    dlclose(o.library);
    throw;
  }
  void* handle = o.api.create();
  if (handle == nullptr) {
    dlclose(o.library);
    throw InputError("plugin " + file + ": dodgebench_policy_create returned NULL");
  }
  spec.runtime = "in process";
  return std::make_shared<PluginPolicy>(o.library, o.api, std::move(spec), handle);
}

// ---------------------------------------------------------------------------------------------
// Out of process

using Clock = std::chrono::steady_clock;

// A worker that can no longer be used; the message names the plug-in and why.
class WorkerFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string Seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", s);
  return text;
}

// A wait status in words: "was killed by SIGSEGV (Segmentation fault)", "exited with code 3".
std::string Ended(int status) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    const char* name = sigabbrev_np(sig);
    const char* what = sigdescr_np(sig);
    return std::string("was killed by ") +
           (name != nullptr ? std::string("SIG") + name : "signal " + std::to_string(sig)) +
           (what != nullptr ? std::string(" (") + what + ")" : "");
  }
  if (WIFEXITED(status)) return "exited with code " + std::to_string(WEXITSTATUS(status));
  return "ended";
}

// Reaps `pid`, giving it `grace` to end by itself before it is killed; its wait status, or
// nothing when none is to be had (SIGCHLD ignored).
std::optional<int> Reap(pid_t pid, Clock::duration grace) {
  const Clock::time_point until = Clock::now() + grace;
  int status = 0;
  while (true) {
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) return status;
    if (r < 0 && errno != EINTR) return std::nullopt;
    if (Clock::now() >= until) break;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  kill(pid, SIGKILL);
  while (true) {
    const pid_t r = waitpid(pid, &status, 0);
    if (r == pid) return status;
    if (r < 0 && errno != EINTR) return std::nullopt;
  }
}

// Where dodgebench-plugin-worker is: $DODGEBENCH_PLUGIN_WORKER, else beside the running
// executable, else beside the shared object holding this code (the Python module), else in
// the build tree.
std::string WorkerPath() {
  namespace fs = std::filesystem;
  const char* env = std::getenv("DODGEBENCH_PLUGIN_WORKER");
  if (env != nullptr && *env != '\0') {
    if (access(env, X_OK) != 0)
      throw InputError(std::string("DODGEBENCH_PLUGIN_WORKER=") + env +
                       ": not an executable file (expected the path of " + plugin::kWorkerName +
                       ")");
    return env;
  }
  std::vector<fs::path> candidates;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) candidates.push_back(exe.parent_path() / plugin::kWorkerName);
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&WorkerPath), &info) != 0 && info.dli_fname != nullptr &&
      *info.dli_fname != '\0')
    candidates.push_back(fs::absolute(info.dli_fname, ec).parent_path() / plugin::kWorkerName);
  candidates.push_back(DODGE_PLUGIN_WORKER_BUILD_PATH);
  std::string tried;
  for (const fs::path& c : candidates) {
    if (access(c.c_str(), X_OK) == 0) return c.string();
    tried += (tried.empty() ? "" : ", ") + c.string();
  }
  throw InputError(std::string("cannot find ") + plugin::kWorkerName +
                   ", which runs plug-ins out of process (looked for " + tried +
                   "); set DODGEBENCH_PLUGIN_WORKER to it, or run trusted plug-ins with "
                   "--in-process");
}

// One worker process and its channel. Requests throw WorkerFailure when the worker crashed,
// exited, did not answer within the time limit or answered nonsense; it is stopped then.
class Worker {
 public:
  Worker(std::string file, const PolicyLoadOptions& options)
      : file_(std::move(file)),
        timeout_(std::chrono::duration_cast<Clock::duration>(
            std::chrono::duration<double>(options.timeout_s))),
        timeout_s_(options.timeout_s) {}
  Worker(const Worker&) = delete;
  Worker& operator=(const Worker&) = delete;
  ~Worker() {
    if (pid_ > 0) {
      bool quit = false;
      if (!broken_) {
        // destroy, as in process; a worker that does not quit in time is killed.
        h_->request.kind = plugin::kQuit;
        plugin::Post(&h_->request, ++requests_);
        const Clock::time_point deadline = Clock::now() + timeout_;
        quit =
            plugin::Await(&h_->reply, replies_ + 1, socket_, &deadline) == plugin::Waited::kArrived;
      }
      Reap(pid_, quit ? timeout_ : Clock::duration::zero());
    }
    if (base_ != nullptr) munmap(base_, plugin::kChannelBytes);
    if (socket_ >= 0) close(socket_);
  }

  // Starts the worker and reads its first message: the plug-in's metadata.
  void Start(const std::string& worker_path, uint64_t address_space) {
    const int memory = memfd_create("dodgebench-plugin-channel", MFD_CLOEXEC);
    if (memory < 0) throw WorkerFailure(Says("cannot create its channel", errno));
    if (ftruncate(memory, static_cast<off_t>(plugin::kChannelBytes)) != 0) {
      const int e = errno;
      close(memory);
      throw WorkerFailure(Says("cannot create its channel", e));
    }
    void* base =
        mmap(nullptr, plugin::kChannelBytes, PROT_READ | PROT_WRITE, MAP_SHARED, memory, 0);
    if (base == MAP_FAILED) {
      const int e = errno;
      close(memory);
      throw WorkerFailure(Says("cannot map its channel", e));
    }
    base_ = static_cast<char*>(base);
    h_ = new (base_) plugin::Header();
    int sockets[2];
    if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sockets) != 0) {
      const int e = errno;
      close(memory);
      throw WorkerFailure(Says("cannot create its channel", e));
    }
    socket_ = sockets[0];
    // Above the numbers the worker gets (3, 4), so that no dup2 overwrites a source.
    const int child_socket = fcntl(sockets[1], F_DUPFD_CLOEXEC, 10);
    const int child_memory = fcntl(memory, F_DUPFD_CLOEXEC, 10);
    close(sockets[1]);
    close(memory);
    const std::string protocol = std::to_string(plugin::kProtocol);
    const std::string limit = std::to_string(address_space);
    std::vector<char*> argv = {
        const_cast<char*>(worker_path.c_str()), const_cast<char*>(plugin::kWorkerFlag),
        const_cast<char*>(protocol.c_str()),    const_cast<char*>(file_.c_str()),
        const_cast<char*>(limit.c_str()),       nullptr};
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, child_socket, plugin::kWorkerSocketFd);
    posix_spawn_file_actions_adddup2(&actions, child_memory, plugin::kWorkerMemoryFd);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addclosefrom_np(&actions, plugin::kWorkerMemoryFd + 1);
    // A clean signal state: none blocked, none ignored (the worker sets its own).
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    sigset_t none, all;
    sigemptyset(&none);
    sigfillset(&all);
    posix_spawnattr_setsigmask(&attr, &none);
    posix_spawnattr_setsigdefault(&attr, &all);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, worker_path.c_str(), &actions, &attr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
    close(child_socket);
    close(child_memory);
    if (rc != 0) throw WorkerFailure(Says("cannot start its worker " + worker_path, rc));
    pid_ = pid;
    Receive("loading");
    if (h_->reply.kind == plugin::kRefused) Refused();
    if (h_->reply.kind != plugin::kOk) Malformed("loading", "an unknown answer");
    metadata_ = Text("loading");
    exports_act_map_ = h_->reply.code == 1;
  }

  const std::string& metadata() const { return metadata_; }
  bool exports_act_map() const { return exports_act_map_; }

  void Create() {
    Call(plugin::kCreate, "dodgebench_policy_create", nullptr);
    if (h_->reply.kind == plugin::kRefused) Refused();
    Expect(plugin::kOk, "dodgebench_policy_create");
  }
  void Begin() {
    Call(plugin::kBegin, "episode_begin", nullptr);
    Expect(plugin::kOk, "episode_begin");
  }
  void End() {
    Call(plugin::kEnd, "episode_end", nullptr);
    Expect(plugin::kOk, "episode_end");
  }
  // act (or act_map, with `map`): 0 and the command, or act's return value and its
  // last_error text in `why` (`has_why`: last_error gave one).
  int Act(const double* obs, size_t n, const StaticMap* map, double command[4], std::string* why,
          bool* has_why) {
    std::memcpy(base_ + plugin::kRequestData, obs, n * sizeof(double));
    h_->request.count = n;
    h_->request.arg = map != nullptr ? map->size() : plugin::kNoMap;
    Call(plugin::kAct, "act", map);
    const plugin::Slot& r = h_->reply;
    if (r.kind == plugin::kActFailed) {
      *why = Text("act");
      *has_why = r.arg != 0;
      if (r.code == 0) Malformed("act", "a failure with return value 0");
      return r.code;
    }
    Expect(plugin::kOk, "act");
    if (r.count != 4) Malformed("act", std::to_string(r.count) + " command values, not 4");
    std::memcpy(command, base_ + plugin::kReplyData, 4 * sizeof(double));
    return 0;
  }

 private:
  std::string Says(const std::string& what, int error) const {
    return "plugin " + file_ + ": " + what + ": " + std::strerror(error);
  }

  // Sends the request whose fields are written and waits for its answer, answering the map
  // queries of an act_map on the way (within the same time limit).
  void Call(plugin::Op op, const char* during, const StaticMap* map) {
    h_->request.kind = op;
    plugin::Post(&h_->request, ++requests_);
    const Clock::time_point deadline = Clock::now() + timeout_;
    while (true) {
      Receive(during, &deadline);
      const plugin::Slot& r = h_->reply;
      if (r.kind != plugin::kMapNearest && r.kind != plugin::kMapRay) return;
      if (map == nullptr) Malformed(during, "a map query outside act_map");
      const auto* in = reinterpret_cast<const double*>(base_ + plugin::kReplyData);
      char* out = base_ + plugin::kRequestData;
      if (r.kind == plugin::kMapNearest) {
        const uint64_t most = plugin::kDataBytes / sizeof(dodgebench_map_distance);
        if (r.count != 7 || r.arg > most) Malformed(during, "a malformed map query");
        h_->request.count =
            MapNearest(map, in, in + 3, r.arg, reinterpret_cast<dodgebench_map_distance*>(out));
      } else {
        if (r.count != 6) Malformed(during, "a malformed map query");
        double answer[7] = {0, 0, 0, 0, 0, 0, 0};
        h_->request.code = MapRay(map, in, in + 3, &answer[0], &answer[1], &answer[4]);
        std::memcpy(out, answer, sizeof answer);
      }
      h_->request.kind = plugin::kMapAnswer;
      plugin::Post(&h_->request, ++requests_);
    }
  }

  void Receive(const char* during, const Clock::time_point* deadline = nullptr) {
    Clock::time_point own;
    if (deadline == nullptr) {
      own = Clock::now() + timeout_;
      deadline = &own;
    }
    const plugin::Waited w = plugin::Await(&h_->reply, replies_ + 1, socket_, deadline);
    if (w == plugin::Waited::kArrived) {
      ++replies_;
      return;
    }
    broken_ = true;
    std::string why;
    if (w == plugin::Waited::kTimedOut) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        why = "the worker process " + Ended(status) + " during " + during;
      } else {
        kill(pid_, SIGKILL);
        Reap(pid_, Clock::duration::zero());
        why = std::string(during) + " did not return within " + Seconds(timeout_s_) +
              " s (--policy-timeout); the worker process was killed";
      }
    } else {
      const std::optional<int> status = Reap(pid_, std::chrono::seconds(2));
      why = "the worker process " + (status ? Ended(*status) : std::string("ended")) + " during " +
            during;
    }
    pid_ = -1;
    throw WorkerFailure("plugin " + file_ + ": " + why);
  }

  void Expect(uint32_t kind, const char* during) {
    if (h_->reply.kind != kind) Malformed(during, "an unexpected answer");
  }

  std::string Text(const char* during) {
    const uint64_t n = h_->reply.count;
    if (n > plugin::kDataBytes) Malformed(during, "a text longer than the channel");
    return std::string(base_ + plugin::kReplyData, n);
  }

  [[noreturn]] void Refused() {
    const std::string why = Text("loading");
    broken_ = true;  // it exits by itself
    throw WorkerFailure("plugin " + file_ + ": " + why);
  }

  [[noreturn]] void Malformed(const char* during, const std::string& what) {
    broken_ = true;
    throw WorkerFailure("plugin " + file_ + ": the worker process sent " + what + " to " + during +
                        "; it was stopped");
  }

  std::string file_;
  Clock::duration timeout_;
  double timeout_s_;
  pid_t pid_ = -1;
  int socket_ = -1;
  char* base_ = nullptr;
  plugin::Header* h_ = nullptr;
  uint32_t requests_ = 0, replies_ = 0;
  bool broken_ = false;
  std::string metadata_;
  bool exports_act_map_ = false;
};

// The workers of one loaded plug-in: idle ones wait here between episodes; an episode takes
// one (a new one when none is idle, so there are as many as episodes flown at once).
class WorkerPool {
 public:
  WorkerPool(std::string file, PolicyLoadOptions options, std::string worker_path)
      : file_(std::move(file)), options_(options), worker_path_(std::move(worker_path)) {}

  std::unique_ptr<Worker> Start() const {
    auto w = std::make_unique<Worker>(file_, options_);
    w->Start(worker_path_, static_cast<uint64_t>(options_.memory_limit_gib * 1073741824.0));
    return w;
  }
  // The first worker, its metadata checked by the loader and its handle created.
  void Add(std::unique_ptr<Worker> w) {
    metadata_ = w->metadata();
    Give(std::move(w));
  }
  std::unique_ptr<Worker> Take() const {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!idle_.empty()) {
        std::unique_ptr<Worker> w = std::move(idle_.back());
        idle_.pop_back();
        return w;
      }
    }
    std::unique_ptr<Worker> w = Start();
    if (w->metadata() != metadata_)
      throw WorkerFailure("plugin " + file_ +
                          ": its metadata text changed between two worker processes");
    w->Create();
    return w;
  }
  void Give(std::unique_ptr<Worker> w) const {
    std::lock_guard<std::mutex> lock(mutex_);
    idle_.push_back(std::move(w));
  }

 private:
  std::string file_;
  PolicyLoadOptions options_;
  std::string worker_path_;
  std::string metadata_;
  mutable std::mutex mutex_;
  mutable std::vector<std::unique_ptr<Worker>> idle_;
};

struct WorkerEpisode final : PolicyState {
  std::shared_ptr<const WorkerPool> pool;
  std::unique_ptr<Worker> worker;  // nullptr once it failed
  std::string error;               // why, then
  ~WorkerEpisode() override {
    if (worker == nullptr) return;
    try {
      worker->End();
      pool->Give(std::move(worker));
    } catch (const WorkerFailure& e) {
      // The episode's row is written by now; say it rather than drop it silently.
      std::fprintf(stderr, "warning: %s (after its episode ended)\n", e.what());
    }
  }
};

class WorkerPolicy final : public Policy {
 public:
  WorkerPolicy(std::shared_ptr<const WorkerPool> pool, PolicySpec spec)
      : pool_(std::move(pool)), spec_(std::move(spec)) {}
  const PolicySpec& spec() const override { return spec_; }
  // A worker that cannot start or begin the episode fails the episode at its first Act.
  std::unique_ptr<PolicyState> NewEpisode() const override {
    auto e = std::make_unique<WorkerEpisode>();
    e->pool = pool_;
    try {
      e->worker = pool_->Take();
      e->worker->Begin();
    } catch (const WorkerFailure& f) {
      e->worker.reset();
      e->error = f.what();
    }
    return e;
  }
  Command<double> Act(const double* obs, PolicyState* state) const override {
    auto* e = static_cast<WorkerEpisode*>(state);
    if (e->worker == nullptr) throw PolicyFailure(e->error);
    if (spec_.static_map) {
      DODGE_CHECK(state->map != nullptr, "a +map policy's episode state holds the map");
    }
    double c[4] = {0, 0, 0, 0};
    std::string why;
    bool has_why = false;
    int rc = 0;
    try {
      rc = e->worker->Act(obs, spec_.observation.Size(), spec_.static_map ? state->map : nullptr, c,
                          &why, &has_why);
    } catch (const WorkerFailure& f) {
      e->worker.reset();
      e->error = f.what();
      throw PolicyFailure(e->error);
    }
    if (rc != 0) throw std::runtime_error(ActFailed(rc, has_why ? why.c_str() : nullptr));
    return Command<double>::Ctbr(c[0], Eigen::Vector3d(c[1], c[2], c[3]));
  }

 private:
  std::shared_ptr<const WorkerPool> pool_;
  PolicySpec spec_;
};

std::shared_ptr<const Policy> LoadOutOfProcess(const std::string& file,
                                               const PolicyLoadOptions& options) {
  auto pool = std::make_shared<WorkerPool>(file, options, WorkerPath());
  std::unique_ptr<Worker> first;
  try {
    first = pool->Start();
  } catch (const WorkerFailure& e) {
    throw InputError(e.what());
  }
  PolicySpec spec = ParsePolicyMetadata(first->metadata(), "plugin " + file);
  CheckPluginSpec(file, spec, first->exports_act_map());
  if (spec.observation.Size() > plugin::kDataBytes / sizeof(double))
    throw InputError(
        "plugin " + file + ": an observation of " + std::to_string(spec.observation.Size()) +
        " values is more than a worker's channel carries (" +
        std::to_string(plugin::kDataBytes / sizeof(double)) + "); run it with --in-process");
  try {
    first->Create();
  } catch (const WorkerFailure& e) {
    throw InputError(e.what());
  }
  pool->Add(std::move(first));
  spec.runtime =
      "out of process (" + Seconds(options.timeout_s) + " s per call, " +
      (options.memory_limit_gib > 0 ? Seconds(options.memory_limit_gib) + " GiB address space"
                                    : std::string("no address-space limit")) +
      ")";
  return std::make_shared<WorkerPolicy>(std::move(pool), std::move(spec));
}

}  // namespace

void PolicyLoadOptions::Validate() const {
  if (!(timeout_s > 0 && timeout_s <= 1e6))
    throw InputError("--policy-timeout: expected seconds in (0, 1e6], found " + Seconds(timeout_s));
  if (!(memory_limit_gib >= 0 && memory_limit_gib <= 1e6))
    throw InputError("--policy-memory: expected GiB in [0, 1e6] (0: no limit), found " +
                     Seconds(memory_limit_gib));
  if (memory_limit_gib > 0 && memory_limit_gib < 0.0625)
    throw InputError("--policy-memory: " + Seconds(memory_limit_gib) +
                     " GiB is too little for a worker process to start (at least 0.0625)");
}

std::shared_ptr<const Policy> LoadPluginPolicy(const std::string& file,
                                               const PolicyLoadOptions& options) {
  options.Validate();
  return options.in_process ? LoadInProcess(file) : LoadOutOfProcess(file, options);
}

}  // namespace dodge
