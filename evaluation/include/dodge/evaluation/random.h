// The project's random numbers: a fully specified generator (xoshiro256**, seeded through
// splitmix64) and uniform draws computed by our own arithmetic, so that the same seed gives
// the same numbers with any compiler, standard library or machine (the distributions of
// <random> are implementation-defined). Seeds for sub-streams (scenario i of a suite, episode
// j of a scenario) are derived, never drawn, so results do not depend on evaluation order.
#pragma once

#include <cstdint>

namespace dodge {

// splitmix64's finaliser over (seed, stream): a well-mixed seed for sub-stream `stream`.
uint64_t DeriveSeed(uint64_t seed, uint64_t stream);

class Rng {
 public:
  explicit Rng(uint64_t seed);
  uint64_t Next();
  double Uniform01();                    // [0, 1), 53 random bits
  double Uniform(double lo, double hi);  // lo + (hi - lo) * Uniform01(); lo when lo == hi
  // An integer in [0, n), n > 0 (rejection sampling: unbiased).
  uint64_t Below(uint64_t n);

 private:
  uint64_t s_[4];
};

}  // namespace dodge
