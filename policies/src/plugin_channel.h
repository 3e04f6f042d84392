// The channel between the evaluator (plugin.cc) and a worker process that runs a C ABI plug-in
// out of process (plugin_worker.cc): one block of shared memory with a request slot and a reply
// slot, each published by a sequence number that the receiver spins on, then sleeps on (a
// futex), and a socket pair that only says when the other side has gone: the evaluator sees a
// crashed worker (within kHangUpCheck when it sleeps), and a worker whose evaluator died
// (killed, Ctrl-C) exits at once. The worker is started by dodgebench with its socket as fd 3
// and the shared memory as fd 4; both sides are built from this header, and the protocol
// number in the worker's arguments guards against a worker from another build.
#pragma once

#include <linux/futex.h>
#include <poll.h>
#include <sched.h>
#include <sys/syscall.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstddef>
#include <cstdint>

namespace dodge::plugin {

constexpr uint32_t kProtocol = 1;
constexpr const char* kWorkerName = "dodgebench-plugin-worker";
constexpr const char* kWorkerFlag = "--dodgebench-plugin-worker";
constexpr int kWorkerSocketFd = 3;
constexpr int kWorkerMemoryFd = 4;

// Requests (evaluator -> worker).
enum Op : uint32_t {
  kCreate = 1,  // after the worker's first message (the metadata)
  kBegin,       // episode_begin
  kAct,         // act (arg: kNoMap) or act_map (arg: the map's size); data: the observation
  kEnd,         // episode_end
  kQuit,        // destroy, then exit
  kMapAnswer,   // the answer to a map query of the reply slot
};
constexpr uint64_t kNoMap = ~uint64_t{0};

// Replies (worker -> evaluator).
enum Status : uint32_t {
  kOk = 1,      // act: data holds the 4 command values; the first message: the metadata text
  kRefused,     // the plug-in cannot run: data holds why (text)
  kActFailed,   // act returned `code` != 0; data holds last_error's text (count 0 without one)
  kMapNearest,  // act_map queries the map: data p_WB (3), q_WB (4); arg k
  kMapRay,      // data from (3), to (3)
};

struct alignas(64) Slot {
  std::atomic<uint32_t> seq{0};               // the sender's message count, stored last
  std::atomic<uint32_t> receiver_waiting{0};  // the receiver sleeps (on the futex seq)
  std::atomic<int32_t> sender_cpu{-1};        // where the sender ran when it posted
  uint32_t kind = 0;                          // Op or Status
  int32_t code = 0;
  uint64_t count = 0;  // values (or bytes of text) in the slot's data
  uint64_t arg = 0;
};
static_assert(std::atomic<uint32_t>::is_always_lock_free);

struct Header {
  Slot request;
  Slot reply;
};

constexpr size_t kDataBytes = size_t{2} << 20;
constexpr size_t kRequestData = 4096;
constexpr size_t kReplyData = kRequestData + kDataBytes;
constexpr size_t kChannelBytes = kReplyData + kDataBytes;
static_assert(sizeof(Header) <= kRequestData);

// How a waiting side waits: it spins on the CPU for kSpinOnCpu (the other side answers within
// a microsecond or two when it runs on a core of its own; skipped when both last ran on the same
// CPU, where spinning only delays the other), then checks between sched_yield calls (on a busy
// machine the other side, or another episode's thread, gets the core) up to kSpin in all, then
// sleeps on the futex of the slot's sequence number. A worker waits for its next request through
// an episode's step (about 5-50 us), so it is still spinning when the request comes.
constexpr std::chrono::microseconds kSpinOnCpu{5};
constexpr std::chrono::microseconds kSpin{200};

inline long Futex(std::atomic<uint32_t>* word, int op, uint32_t value, const timespec* timeout) {
  // Not FUTEX_PRIVATE_FLAG: the word is shared between two processes.
  return syscall(SYS_futex, reinterpret_cast<uint32_t*>(word), op, value, timeout, nullptr, 0);
}

// Publishes the message whose fields and data are written: the sequence number last, then a
// wake-up for the receiver if it sleeps (sequentially consistent, as the receiver's
// flag-then-check, so that one of the two always sees the other).
inline void Post(Slot* slot, uint32_t seq) {
  slot->sender_cpu.store(sched_getcpu(), std::memory_order_relaxed);
  slot->seq.store(seq, std::memory_order_seq_cst);
  if (slot->receiver_waiting.load(std::memory_order_seq_cst) != 0)
    Futex(&slot->seq, FUTEX_WAKE, 1, nullptr);
}

enum class Waited { kArrived, kTimedOut, kHungUp };

inline void Relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// Whether the other side has closed its end of the socket (exited, crashed or was killed).
inline bool HungUp(int socket) {
  pollfd p{socket, 0, 0};
  return poll(&p, 1, 0) > 0 && (p.revents & (POLLHUP | POLLERR | POLLNVAL)) != 0;
}

// How often a sleeping evaluator looks at the socket for a worker that has gone.
constexpr std::chrono::milliseconds kHangUpCheck{5};

// Waits until `slot` holds message `seq`; with a deadline, also until it passes, or until the
// other side hangs up (seen within kHangUpCheck). Without one (the worker), it waits for good:
// the worker's watcher thread ends it when the evaluator has gone.
inline Waited Await(Slot* slot, uint32_t seq, int socket,
                    const std::chrono::steady_clock::time_point* deadline) {
  using Clock = std::chrono::steady_clock;
  if (slot->seq.load(std::memory_order_acquire) == seq) return Waited::kArrived;
  const Clock::time_point start = Clock::now();
  // Spinning on the CPU only helps when the other side runs on another one.
  const bool same_cpu = slot->sender_cpu.load(std::memory_order_relaxed) == sched_getcpu();
  for (int i = 1; !same_cpu; ++i) {
    if (slot->seq.load(std::memory_order_acquire) == seq) return Waited::kArrived;
    Relax();
    if (i % 64 == 0 && Clock::now() - start >= kSpinOnCpu) break;
  }
  while (Clock::now() - start < kSpin) {
    if (slot->seq.load(std::memory_order_acquire) == seq) return Waited::kArrived;
    sched_yield();
  }
  slot->receiver_waiting.store(1, std::memory_order_seq_cst);
  Waited result = Waited::kArrived;
  while (true) {
    const uint32_t now = slot->seq.load(std::memory_order_seq_cst);
    if (now == seq) break;
    if (deadline == nullptr) {
      Futex(&slot->seq, FUTEX_WAIT, now, nullptr);
      continue;
    }
    const auto left = *deadline - Clock::now();
    if (left <= Clock::duration::zero()) {
      result = Waited::kTimedOut;
      break;
    }
    if (HungUp(socket)) {
      if (slot->seq.load(std::memory_order_seq_cst) != seq) result = Waited::kHungUp;
      break;
    }
    const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                        std::min<Clock::duration>(left, kHangUpCheck))
                        .count();
    const timespec wait{static_cast<time_t>(ns / 1000000000), static_cast<long>(ns % 1000000000)};
    Futex(&slot->seq, FUTEX_WAIT, now, &wait);
  }
  slot->receiver_waiting.store(0, std::memory_order_relaxed);
  return result;
}

}  // namespace dodge::plugin
