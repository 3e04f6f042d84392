// dodgebench-plugin-worker: runs one C ABI plug-in for the evaluator, out of its process, so
// that a plug-in that crashes, exits or hangs costs one episode and not the run. Started by
// dodgebench (plugin.cc) as
//   dodgebench-plugin-worker --dodgebench-plugin-worker PROTOCOL LIBRARY ADDRESS_SPACE_BYTES
// with the channel's socket as fd 3 and its shared memory as fd 4 (plugin_channel.h). It sets
// its limits, opens the plug-in, sends its metadata and then answers one request at a time.
// It links the C++ runtime and libdl only, so that it starts in a few milliseconds.
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "plugin_api.h"
#include "plugin_channel.h"

namespace dodge::plugin {
namespace {

class Worker {
 public:
  explicit Worker(char* base)
      : h_(reinterpret_cast<Header*>(base)),
        request_data_(base + kRequestData),
        reply_data_(base + kReplyData) {}

  // The first message: the metadata, or why the plug-in cannot run.
  bool Open(const std::string& file) {
    opened_ = plugin::Open(file);
    if (opened_.library == nullptr) {
      ReplyText(kRefused, 0, opened_.error);
      return false;
    }
    if (opened_.metadata.size() > kDataBytes) {
      ReplyText(kRefused, 0,
                "its metadata text is longer than " + std::to_string(kDataBytes) + " bytes");
      return false;
    }
    // code 1: it exports act_map.
    ReplyText(kOk, opened_.api.act_map != nullptr ? 1 : 0, opened_.metadata);
    return true;
  }

  [[noreturn]] void Serve() {
    const Api& api = opened_.api;
    while (true) {
      AwaitRequest();
      switch (h_->request.kind) {
        case kCreate:
          handle_ = api.create();
          if (handle_ == nullptr) {
            ReplyText(kRefused, 0, "dodgebench_policy_create returned NULL");
          } else {
            Reply(kOk, 0, 0);
          }
          break;
        case kBegin:
          episode_ = api.episode_begin(handle_);
          Reply(kOk, 0, 0);
          break;
        case kAct:
          Act();
          break;
        case kEnd:
          api.episode_end(handle_, episode_);
          episode_ = nullptr;
          Reply(kOk, 0, 0);
          break;
        case kQuit:
          api.destroy(handle_);
          dlclose(opened_.library);
          Reply(kOk, 0, 0);
          _exit(0);
        default:
          ReplyText(kRefused, 0, "unknown request " + std::to_string(h_->request.kind));
          break;
      }
    }
  }

  // The map's functions as act_map sees them: queries sent to the evaluator, which answers
  // them from the scenario's StaticMap while it waits for the act.
  static size_t MapSize(const void* context) {
    return static_cast<const Worker*>(context)->map_size_;
  }
  static size_t MapNearest(const void* context, const double p_WB[3], const double q_WB[4],
                           size_t k, dodgebench_map_distance* out) {
    auto* w = const_cast<Worker*>(static_cast<const Worker*>(context));
    std::lock_guard<std::mutex> lock(w->map_mutex_);
    if (!w->in_act_map_) return 0;  // the map is valid during act_map only
    k = std::min({k, w->map_size_, kDataBytes / sizeof(dodgebench_map_distance)});
    if (k == 0) return 0;
    auto* d = reinterpret_cast<double*>(w->reply_data_);
    std::copy(p_WB, p_WB + 3, d);
    std::copy(q_WB, q_WB + 4, d + 3);
    w->h_->reply.arg = k;
    w->Reply(kMapNearest, 0, 7);
    w->AwaitRequest();
    const size_t found = std::min<size_t>(w->h_->request.count, k);
    std::memcpy(out, w->request_data_, found * sizeof(dodgebench_map_distance));
    return found;
  }
  static int MapRay(const void* context, const double from[3], const double to[3], double* distance,
                    double point[3], double normal[3]) {
    auto* w = const_cast<Worker*>(static_cast<const Worker*>(context));
    std::lock_guard<std::mutex> lock(w->map_mutex_);
    if (!w->in_act_map_) return 0;
    auto* d = reinterpret_cast<double*>(w->reply_data_);
    std::copy(from, from + 3, d);
    std::copy(to, to + 3, d + 3);
    w->Reply(kMapRay, 0, 6);
    w->AwaitRequest();
    if (w->h_->request.code == 0) return 0;
    const auto* a = reinterpret_cast<const double*>(w->request_data_);
    *distance = a[0];
    std::copy(a + 1, a + 4, point);
    std::copy(a + 4, a + 7, normal);
    return 1;
  }

 private:
  void Act() {
    const Api& api = opened_.api;
    // The plug-in reads and writes memory of its own, not the channel (whose request data the
    // answers to its map queries overwrite): a copy of the observation, a 4-value command.
    const size_t n = std::min<size_t>(h_->request.count, kDataBytes / sizeof(double));
    if (obs_.size() < n) obs_.resize(n);
    std::memcpy(obs_.data(), request_data_, n * sizeof(double));
    const double* obs = obs_.data();
    double c[4] = {0, 0, 0, 0};
    int rc = 0;
    if (h_->request.arg == kNoMap) {
      rc = api.act(handle_, episode_, obs, n, c);
    } else {
      map_size_ = h_->request.arg;
      const dodgebench_static_map map{this, MapSize, MapNearest, MapRay};
      {
        std::lock_guard<std::mutex> lock(map_mutex_);
        in_act_map_ = true;
      }
      rc = api.act_map(handle_, episode_, obs, n, &map, c);
      std::lock_guard<std::mutex> lock(map_mutex_);
      in_act_map_ = false;
    }
    if (rc != 0) {
      const char* why = api.last_error != nullptr ? api.last_error(episode_) : nullptr;
      std::string text = why != nullptr ? why : "";
      if (text.size() > 4096) text.resize(4096);
      h_->reply.arg = why != nullptr ? 1 : 0;
      ReplyText(kActFailed, rc, text);
      return;
    }
    std::memcpy(reply_data_, c, sizeof c);
    Reply(kOk, 0, 4);
  }

  void AwaitRequest() {
    if (Await(&h_->request, ++requests_, kWorkerSocketFd, nullptr) != Waited::kArrived)
      _exit(0);  // the evaluator has gone
  }
  void Reply(Status status, int32_t code, uint64_t count) {
    h_->reply.kind = status;
    h_->reply.code = code;
    h_->reply.count = count;
    Post(&h_->reply, ++replies_);
  }
  void ReplyText(Status status, int32_t code, const std::string& text) {
    const size_t n = std::min(text.size(), kDataBytes);
    std::memcpy(reply_data_, text.data(), n);
    Reply(status, code, n);
  }

  Header* h_;
  char* request_data_;
  char* reply_data_;
  uint32_t requests_ = 0, replies_ = 0;
  Opened opened_;
  void* handle_ = nullptr;
  void* episode_ = nullptr;
  std::vector<double> obs_;
  std::mutex map_mutex_;
  bool in_act_map_ = false;
  size_t map_size_ = 0;
};

}  // namespace
}  // namespace dodge::plugin

int main(int argc, char** argv) {
  using namespace dodge::plugin;
  if (argc != 5 || std::strcmp(argv[1], kWorkerFlag) != 0) {
    std::fprintf(stderr,
                 "%s runs a policy plug-in for dodgebench, which starts it; it is not meant to "
                 "be run by hand (docs/guide/submitting.md)\n",
                 kWorkerName);
    return 2;
  }
  if (std::strtoul(argv[2], nullptr, 10) != kProtocol) {
    std::fprintf(stderr, "%s: protocol %s, expected %u: this worker is from another build\n",
                 kWorkerName, argv[2], kProtocol);
    return 2;
  }
  // The terminal's signals go to the whole process group; the evaluator decides what a Ctrl-C
  // does, and its workers exit when it has gone (the socket hangs up).
  std::signal(SIGINT, SIG_IGN);
  std::signal(SIGQUIT, SIG_IGN);
  std::signal(SIGHUP, SIG_IGN);
  // No core file per crashed episode; the address space as the evaluator asked.
  const rlimit no_core{0, 0};
  setrlimit(RLIMIT_CORE, &no_core);
  const unsigned long long address_space = std::strtoull(argv[4], nullptr, 10);
  if (address_space > 0) {
    const rlimit as{address_space, address_space};
    setrlimit(RLIMIT_AS, &as);
  }
  struct stat st {};
  if (fstat(kWorkerMemoryFd, &st) != 0 || static_cast<size_t>(st.st_size) < kChannelBytes) return 3;
  void* base = mmap(nullptr, kChannelBytes, PROT_READ | PROT_WRITE, MAP_SHARED, kWorkerMemoryFd, 0);
  if (base == MAP_FAILED) return 3;
  close(kWorkerMemoryFd);
  // While the plug-in computes, a watcher ends the worker as soon as the evaluator has gone.
  std::thread([] {
    pollfd p{kWorkerSocketFd, 0, 0};
    while (poll(&p, 1, -1) < 0 && errno == EINTR) {
    }
    _exit(0);
  }).detach();
  static Worker worker(static_cast<char*>(base));
  if (!worker.Open(argv[3])) _exit(0);
  worker.Serve();
}
