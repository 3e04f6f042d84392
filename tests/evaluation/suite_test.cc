#include "dodge/evaluation/suite.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "dodge/evaluation/dodgedrone.h"
#include "dodge/physics/errors.h"
#include "test_files.h"

namespace dodge {
namespace {

using ::testing::HasSubstr;

struct Frozen {
  int version = 0;
  std::vector<std::string> fingerprints;
};

std::map<std::string, Frozen> ReadFrozen() {
  std::ifstream in(std::string(DODGE_TEST_DATA_DIR) + "/frozen_suites.txt");
  std::map<std::string, Frozen> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string name, print;
    int version = 0;
    size_t index = 0;
    fields >> name >> version >> index >> print;
    Frozen& f = out[name];
    f.version = version;
    EXPECT_EQ(index, f.fingerprints.size()) << line;
    f.fingerprints.push_back(print);
  }
  return out;
}

std::vector<std::string> TestSuites() {
  std::vector<std::string> names;
  for (const std::string& n : BuiltinSuites()) {
    if (LoadSuiteByName(n).split == SuiteSplit::kTest) names.push_back(n);
  }
  return names;
}

TEST(Suites, EveryTestSuiteIsFrozen) {
  const auto frozen = ReadFrozen();
  const auto names = TestSuites();
  EXPECT_GE(names.size(), 3u + 12u);
  for (const std::string& n : names)
    EXPECT_TRUE(frozen.count(n)) << n << " is not in frozen_suites.txt";
  for (const char* n : {"dodgedrone-easy", "dodgedrone-medium", "dodgedrone-hard", "forest-hard",
                        "warehouse-easy", "street-medium", "wasteland-hard"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  }
}

class FrozenSuite : public ::testing::TestWithParam<std::string> {};

TEST_P(FrozenSuite, ScenariosAreUnchanged) {
  const auto frozen = ReadFrozen();
  const Suite suite = LoadSuiteByName(GetParam());
  ASSERT_TRUE(frozen.count(suite.name));
  const Frozen& f = frozen.at(suite.name);
  ASSERT_EQ(suite.version, f.version) << "a new version needs new fingerprints";
  ASSERT_EQ(suite.size(), f.fingerprints.size());
  for (size_t i = 0; i < suite.size(); ++i) {
    char print[32];
    std::snprintf(print, sizeof print, "%016llx",
                  static_cast<unsigned long long>(Fingerprint(SuiteScenario(suite, i).scenario)));
    ASSERT_EQ(print, f.fingerprints[i]) << suite.name << " scenario " << i << " changed";
  }
}

INSTANTIATE_TEST_SUITE_P(Builtin, FrozenSuite, ::testing::ValuesIn(TestSuites()),
                         [](const auto& param_info) {
                           std::string n = param_info.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

TEST(Suites, TrainingAndTestSeedsAreDisjoint) {
  testing::TempDir dir;
  auto error = [&](const std::string& text) {
    try {
      LoadSuite(dir.Write("s.yaml", text));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  const std::string head = "format: dodgebench-suite/1\nname: x\nversion: 1\n";
  EXPECT_THAT(
      error(head +
            "split: test\nscenarios:\n  - generate: {level: easy, first_seed: 5, count: 10}\n"),
      HasSubstr("expected test seeds within [1000000, 2000000)"));
  EXPECT_THAT(
      error(
          head +
          "split: train\nscenarios:\n  - generate: {level: easy, first_seed: 999995, count: 10}\n"),
      HasSubstr("expected training seeds below 1000000"));
  EXPECT_THAT(error(head + "split: train\nscenarios:\n  - {file: a.yaml, generate: {level: easy, "
                           "first_seed: 0, count: 1}}\n"),
              HasSubstr("expected either 'file' or 'generate', found both"));
  EXPECT_THAT(error(head + "split: sometimes\nscenarios: []\n"),
              HasSubstr("expected test, train or any"));
  const Suite train = LoadSuiteByName("train");
  EXPECT_EQ(train.split, SuiteSplit::kTrain);
  for (const SuiteEntry& e : train.entries) EXPECT_LE(e.first_seed + e.count, kFirstTestSeed);
  for (const std::string& n : TestSuites()) {
    for (const SuiteEntry& e : LoadSuiteByName(n).entries) {
      if (e.file.empty()) {
        EXPECT_GE(e.first_seed, kFirstTestSeed) << n;
      }
    }
  }
}

TEST(Suites, PrereleaseSceneIsTheOrganisersFile) {
  const Suite s = LoadSuiteByName("dodgedrone-prerelease");
  const Scenario shipped = SuiteScenario(s, 0).scenario;
  const Scenario fixture = ImportDodgeDrone(std::string(DODGE_TEST_DATA_DIR) +
                                            "/dodgedrone/fm-hard-prerelease/environment_0");
  std::string difference;
  EXPECT_TRUE(SameScenario(shipped, fixture, &difference)) << difference;
  EXPECT_EQ(Fingerprint(shipped), Fingerprint(fixture));
}

TEST(Suites, ScenariosByIndexAcrossEntries) {
  testing::TempDir dir;
  const std::string file = dir.Write("s.yaml", R"(format: dodgebench-suite/1
name: mixed
version: 2
split: any
scenarios:
  - generate: {level: easy, first_seed: 7, count: 2}
  - generate: {level: hard, environment: none, first_seed: 100, count: 1}
)");
  const Suite s = LoadSuite(file);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(SuiteScenario(s, 1).seed, 8u);
  EXPECT_EQ(SuiteScenario(s, 2).seed, 100u);
  EXPECT_EQ(SuiteScenario(s, 2).label, "mixed/2");
  EXPECT_EQ(SuiteScenario(s, 2).scenario.provenance.at("level").substr(0, 4), "hard");
  EXPECT_THROW(SuiteScenario(s, 3), InputError);
  EXPECT_NE(Fingerprint(SuiteScenario(s, 0).scenario), Fingerprint(SuiteScenario(s, 1).scenario));
}

}  // namespace
}  // namespace dodge
