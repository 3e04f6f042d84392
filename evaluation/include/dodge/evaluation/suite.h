// Suites, `dodgebench-suite/1`: a named, versioned list of scenarios, each entry either a
// scenario file or a seed range of the generator (level x environment). Suites live in
// benchmark/suites/. Splits keep training and testing apart: `test` suites draw seeds from
// [1000000, 2000000), `train` suites from [0, 1000000), so no training scenario is ever a test
// scenario; the test suites are frozen (tests/evaluation/suite_test.cc holds their
// fingerprints). Scenarios are produced on demand, deterministically, by index.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dodge/evaluation/scenario.h"

namespace dodge {

enum class SuiteSplit { kTest, kTrain, kAny };
constexpr uint64_t kFirstTestSeed = 1000000;
constexpr uint64_t kEndTestSeed = 2000000;

struct SuiteEntry {
  std::string file;  // a scenario file (resolved), or "" for a generated range
  std::string level;
  std::string environment = "none";
  uint64_t first_seed = 0;
  size_t count = 1;
};

struct Suite {
  std::string name;
  std::string source;
  int version = 1;
  SuiteSplit split = SuiteSplit::kAny;
  std::string description;
  std::vector<SuiteEntry> entries;
  size_t size() const;
};

// The folder of the built-in suites: DODGEBENCH_SUITES when set, else benchmark/suites/ in the
// source tree.
std::string SuiteDir();
std::vector<std::string> BuiltinSuites();  // names, sorted
Suite LoadSuite(const std::string& file);
// A built-in suite's name or a suite file.
Suite LoadSuiteByName(const std::string& name_or_file);
// True when `arg` names a suite (a built-in name or a file with format dodgebench-suite/1).
bool IsSuite(const std::string& arg);

struct SuiteItem {
  std::string label;  // "<suite>/<index>"
  uint64_t seed = 0;  // the generator seed, or 0 for a file
  Scenario scenario;
};
// The index-th scenario (0-based, in entry order). `summarize` adds the generator's difficulty
// summary to generated scenarios (slower).
SuiteItem SuiteScenario(const Suite& suite, size_t index, bool summarize = false);

// A 64-bit fingerprint of everything that defines a scenario's world (FNV-1a over the exact
// bits of every number and every string), for freezing suites.
uint64_t Fingerprint(const Scenario& scenario);

}  // namespace dodge
