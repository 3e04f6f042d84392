// The MPI ranks `dodgebench` runs among when mpirun starts it (a build with MPI: DODGE_WITH_MPI).
// Started by anything else, or built without MPI, it is one process: Ranks() is null and every
// function here does nothing.
//
// `run` shares its scenarios between the ranks (RunChannel: rank 0 hands them out and writes the
// run folder); `train` averages its gradients over them. Every other command refuses more than
// one rank.
#pragma once

#include <string>

#include "dodge/evaluation/run.h"

namespace dodge::cli {

// The ranks of this job, or null outside mpirun.
class MpiRanks : public RunChannel {
 public:
  // Element-wise sum over the ranks, in place, the same bits on every rank (collective).
  virtual void SumDoubles(double* values, size_t n) = 0;
  virtual std::string Host() const = 0;  // this rank's processor name
};

MpiRanks* Ranks();

// Called first thing in main: initialises MPI when mpirun started this process, and refuses a
// command other than `run` and `train` on more than one rank (returns false, message printed).
bool StartMpi(int* argc, char*** argv);

// Called last in main with its exit code: finalises MPI on success. On failure rank 0 prints
// `prefix` and `message` and ends the whole job (MPI_Abort); another rank tells rank 0 (which names
// it in its message) and ends the job if rank 0 has not within a few seconds.
int EndMpi(int rc, const std::string& message = "", const char* prefix = "dodgebench: error: ");

}  // namespace dodge::cli
