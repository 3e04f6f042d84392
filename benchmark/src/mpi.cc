#include "mpi.h"

#include <unistd.h>

#include <chrono>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <thread>
#include <vector>

#include "dodge/physics/check.h"
#include "dodge/physics/errors.h"

#ifdef DODGE_WITH_MPI
// The C API only: OpenMPI's and MPICH's deprecated C++ bindings need a library we do not link.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace dodge::cli {

namespace {

// The number of processes mpirun (OpenMPI, MPICH, Slurm's PMI) says this job has; 0 outside.
int LaunchedRanks() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"})
    if (const char* v = std::getenv(name)) return std::max(1, std::atoi(v));
  return std::getenv("PMIX_RANK") ? 1 : 0;
}

// The subcommand named on the command line (the first argument not an option).
std::string Subcommand(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (argv[i][0] != '-') return argv[i];
  return "";
}

bool Distributable(const std::string& command) { return command == "run" || command == "train"; }

}  // namespace

#ifdef DODGE_WITH_MPI

namespace {

enum Tag : int { kRequest = 1, kJob, kOutput, kDone, kFail };

class Mpi final : public MpiRanks {
 public:
  Mpi() {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    char name[MPI_MAX_PROCESSOR_NAME];
    int n = 0;
    MPI_Get_processor_name(name, &n);
    host_.assign(name, static_cast<size_t>(n));
  }
  int rank() const override { return rank_; }
  int ranks() const override { return size_; }
  std::string Host() const override { return host_; }

  ServeStats Serve(const std::function<std::string()>& job,
                   const std::function<void(const std::string&)>& output,
                   const std::atomic<bool>& stop) override {
    ServeStats stats;
    int open = size_ - 1;
    // Polled, so that the caller can stop; the wait grows while nothing comes (10 us to 1 ms),
    // so an idle rank 0 costs next to nothing.
    auto wait = std::chrono::microseconds(10);
    while (open > 0 && !stop) {
      int flag = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
      if (!flag) {
        std::this_thread::sleep_for(wait);
        wait = std::min(wait * 2, std::chrono::microseconds(1000));
        continue;
      }
      wait = std::chrono::microseconds(10);
      const auto begin = std::chrono::steady_clock::now();
      const std::string message = Receive(status);
      switch (status.MPI_TAG) {
        case kRequest: {
          const std::string answer = job();
          MPI_Send(answer.data(), static_cast<int>(answer.size()), MPI_CHAR, status.MPI_SOURCE,
                   kJob, MPI_COMM_WORLD);
          break;
        }
        case kOutput:
          output(message);
          ++stats.outputs;
          stats.seconds +=
              std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
          break;
        case kDone:
          --open;
          break;
        case kFail:
          throw InputError("rank " + std::to_string(status.MPI_SOURCE) + " failed: " + message);
        default:
          DODGE_CHECK(false, "an MPI message of an unknown kind");
      }
    }
    return stats;
  }

  std::string Fetch() override {
    std::lock_guard<std::mutex> lock(mutex_);
    MPI_Send(nullptr, 0, MPI_CHAR, 0, kRequest, MPI_COMM_WORLD);
    MPI_Status status;
    MPI_Probe(0, kJob, MPI_COMM_WORLD, &status);
    return Receive(status);
  }
  void Send(const std::string& output) override { SendToRoot(output, kOutput); }
  void Done() override { SendToRoot("", kDone); }
  void Fail(const std::string& message) override {
    if (failed_.exchange(true)) return;
    SendToRoot("(on " + host_ + ") " + message, kFail);
  }
  bool failed() const { return failed_; }

  std::string Broadcast(const std::string& value) override {
    unsigned long long n = value.size();
    MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
    std::string out = value;
    out.resize(static_cast<size_t>(n));
    DODGE_CHECK(n < INT_MAX, "an MPI broadcast over 2 GB");
    MPI_Bcast(out.data(), static_cast<int>(n), MPI_CHAR, 0, MPI_COMM_WORLD);
    return out;
  }

  // Gathered on rank 0, summed in rank order, sent back: the same bits on every rank and for
  // every run (MPI_Allreduce promises neither).
  void SumDoubles(double* values, size_t n) override {
    DODGE_CHECK(n * static_cast<size_t>(size_) < INT_MAX, "an MPI sum over 2 G values");
    std::vector<double> all(rank_ == 0 ? n * static_cast<size_t>(size_) : 0);
    MPI_Gather(values, static_cast<int>(n), MPI_DOUBLE, all.data(), static_cast<int>(n), MPI_DOUBLE,
               0, MPI_COMM_WORLD);
    if (rank_ == 0) {
      for (size_t i = 0; i < n; ++i) {
        double sum = all[i];
        for (size_t r = 1; r < static_cast<size_t>(size_); ++r) sum += all[r * n + i];
        values[i] = sum;
      }
    }
    MPI_Bcast(values, static_cast<int>(n), MPI_DOUBLE, 0, MPI_COMM_WORLD);
  }

 private:
  std::string Receive(const MPI_Status& status) {
    int n = 0;
    MPI_Get_count(&status, MPI_CHAR, &n);
    std::string message(static_cast<size_t>(n), '\0');
    MPI_Recv(message.data(), n, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    return message;
  }
  void SendToRoot(const std::string& message, int tag) {
    DODGE_CHECK(message.size() < INT_MAX, "an MPI message over 2 GB");
    std::lock_guard<std::mutex> lock(mutex_);
    MPI_Send(message.data(), static_cast<int>(message.size()), MPI_CHAR, 0, tag, MPI_COMM_WORLD);
  }

  int rank_ = 0, size_ = 1;
  std::string host_;
  std::mutex mutex_;
  std::atomic<bool> failed_{false};
};

Mpi* the_ranks = nullptr;

}  // namespace

MpiRanks* Ranks() { return the_ranks; }

bool StartMpi(int* argc, char*** argv) {
  if (LaunchedRanks() == 0) return true;
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_SERIALIZED, &provided);
  the_ranks = new Mpi();
  if (provided < MPI_THREAD_SERIALIZED) {
    EndMpi(1,
           "this MPI library does not support calls from several threads "
           "(MPI_THREAD_SERIALIZED)");
    return false;
  }
  const std::string command = Subcommand(*argc, *argv);
  if (the_ranks->ranks() > 1 && !command.empty() && !Distributable(command)) {
    EndMpi(1, "'" + command +
                  "' runs in one process: start it without mpirun (run and train share their "
                  "work between ranks)");
    return false;
  }
  return true;
}

int EndMpi(int rc, const std::string& message, const char* prefix) {
  if (!the_ranks) {
    if (!message.empty()) std::fprintf(stderr, "%s%s\n", prefix, message.c_str());
    return rc;
  }
  if (rc == 0) {
    MPI_Finalize();
    return 0;
  }
  if (the_ranks->rank() == 0) {
    if (!message.empty()) std::fprintf(stderr, "%s%s\n", prefix, message.c_str());
    std::fflush(stderr);
    MPI_Abort(MPI_COMM_WORLD, rc);
    return rc;
  }
  // Rank 0 names this rank in its message when it hears of the failure; a failure rank 0 shares
  // (a bad argument) it reports itself. If it says nothing within a few seconds, say it here.
  the_ranks->Fail(message);
  std::this_thread::sleep_for(std::chrono::seconds(5));
  std::fprintf(stderr, "%srank %d: %s\n", prefix, the_ranks->rank(), message.c_str());
  std::fflush(stderr);
  MPI_Abort(MPI_COMM_WORLD, rc);
  return rc;
}

#else  // built without MPI

MpiRanks* Ranks() { return nullptr; }

bool StartMpi(int* argc, char*** argv) {
  if (LaunchedRanks() > 1 && Distributable(Subcommand(*argc, *argv))) {
    std::fprintf(stderr,
                 "dodgebench: error: started by mpirun with %d processes, but this dodgebench was "
                 "built without MPI (install libopenmpi-dev, then ./setup.sh): each process "
                 "would do the whole work\n",
                 LaunchedRanks());
    return false;
  }
  return true;
}

int EndMpi(int rc, const std::string& message, const char* prefix) {
  if (!message.empty()) std::fprintf(stderr, "%s%s\n", prefix, message.c_str());
  return rc;
}

#endif

}  // namespace dodge::cli
