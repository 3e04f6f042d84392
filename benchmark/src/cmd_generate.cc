// `dodgebench generate`: scenarios from a level (easy, medium, hard, a level file, or one of
// DodgeDrone's obstacle_config.yaml files), one per seed, with their difficulty summaries.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "commands.h"
#include "dodge/evaluation/generator.h"
#include "dodge/physics/errors.h"

namespace dodge::cli {

namespace {

namespace fs = std::filesystem;

struct GenerateArgs {
  std::string level = "medium";
  std::string environment = "none";
  uint64_t seed = 0;
  int count = 1;
  std::string out;
  std::string placement;
};

void RunGenerate(const GenerateArgs& args) {
  LevelConfig level = LoadLevelByName(args.level);
  if (args.placement == "dodgedrone")
    level.placement = Placement::kDodgeDrone;
  else if (args.placement == "resample")
    level.placement = Placement::kResample;
  else if (!args.placement.empty())
    throw InputError("--placement: expected 'resample' or 'dodgedrone', found '" + args.placement +
                     "'");
  if (args.count < 1) throw InputError("--count: expected at least 1");
  const bool one_file = fs::path(args.out).extension() == ".yaml";
  if (one_file && args.count != 1)
    throw InputError("--out: " + std::to_string(args.count) +
                     " scenarios go to a folder, not to '" + args.out + "'");
  if (!one_file) fs::create_directories(args.out);
  const auto begin = std::chrono::steady_clock::now();
  for (int i = 0; i < args.count; ++i) {
    GenerateOptions options;
    options.seed = args.seed + static_cast<uint64_t>(i);
    options.environment = args.environment;
    const Scenario s = GenerateScenario(level, options);
    const std::string file =
        one_file ? args.out : (fs::path(args.out) / (s.name + ".yaml")).string();
    SaveScenario(s, file);
    std::printf("[%d/%d] %s: %s\n", i + 1, args.count, file.c_str(),
                s.provenance.at("difficulty").c_str());
    std::fflush(stdout);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  std::printf("generated %d scenario%s in %.2f s\n", args.count, args.count == 1 ? "" : "s",
              seconds);
}

}  // namespace

void AddGenerate(CLI::App* app) {
  auto args = std::make_shared<GenerateArgs>();
  CLI::App* sub = app->add_subcommand("generate", "Generate scenarios from a level, one per seed");
  sub->add_option(
         "--level", args->level,
         "easy, medium, hard, a dodgebench-level/1 file or a DodgeDrone obstacle_config.yaml")
      ->capture_default_str();
  sub->add_option("--environment", args->environment,
                  "none, warehouse, street, forest, wasteland, or a mesh file")
      ->capture_default_str();
  sub->add_option("--seed", args->seed, "First seed")->capture_default_str();
  sub->add_option("--count", args->count, "Number of scenarios (seeds seed .. seed + count - 1)")
      ->capture_default_str();
  sub->add_option("--out", args->out, "Scenario .yaml (count 1) or output folder")->required();
  sub->add_option(
      "--placement", args->placement,
      "Override the level's placement: resample (ours) or dodgedrone (centre test, drop)");
  sub->callback([args] { RunGenerate(*args); });
}

}  // namespace dodge::cli
