// `dodgebench import-dodgedrone` and `dodgebench export-dodgedrone`: DodgeDrone's scenario
// folders to dodgebench scenarios (one scene, or a whole <level>/environment_<N>/ suite) and back.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "commands.h"
#include "dodge/evaluation/csv.h"
#include "dodge/evaluation/dodgedrone.h"
#include "dodge/physics/errors.h"

namespace dodge::cli {

namespace {

namespace fs = std::filesystem;

struct ImportArgs {
  std::string dir;
  std::string out;
  std::string playback = "recorded";
  long start_step = 0;
  std::string start = "evaluation";
};

void RunImport(const ImportArgs& args) {
  DodgeDroneImportOptions options;
  if (args.playback == "ros")
    options.playback = DodgeDronePlayback::kRos;
  else if (args.playback != "recorded")
    throw InputError("--playback: expected 'recorded' or 'ros', found '" + args.playback + "'");
  options.start_step = args.start_step;
  if (args.start == "training")
    options.start = DodgeDroneTrainingStart();
  else if (args.start != "evaluation")
    throw InputError("--start: expected 'evaluation' or 'training', found '" + args.start + "'");

  const auto begin = std::chrono::steady_clock::now();
  if (IsDodgeDroneScene(args.dir)) {
    if (fs::path(args.out).extension() != ".yaml")
      throw InputError("--out: a single scene is written to a .yaml file, found '" + args.out +
                       "'");
    const Scenario s = ImportDodgeDrone(args.dir, options);
    SaveScenario(s, args.out);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    std::printf("imported %s: %zu obstacles -> %s (%.3f s)\n", args.dir.c_str(), s.obstacles.size(),
                args.out.c_str(), seconds);
    return;
  }
  // A suite folder: read every scene first, so that a bad file stops the import before any
  // output is written.
  const auto scenes = FindDodgeDroneScenes(args.dir);
  std::vector<Scenario> scenarios;
  for (size_t i = 0; i < scenes.size(); ++i) {
    scenarios.push_back(ImportDodgeDrone(scenes[i].dir, options));
    std::fprintf(stderr, "\rread %zu/%zu scenes", i + 1, scenes.size());
  }
  std::fprintf(stderr, "\n");
  fs::create_directories(args.out);
  std::string list;
  for (size_t i = 0; i < scenes.size(); ++i) {
    const std::string rel =
        scenes[i].level + "/environment_" + std::to_string(scenes[i].environment) + ".yaml";
    fs::create_directories(fs::path(args.out) / scenes[i].level);
    SaveScenario(scenarios[i], (fs::path(args.out) / rel).string());
    list += "  - file: " + rel + "\n";
  }
  AtomicFileWriter suite((fs::path(args.out) / "suite.yaml").string());
  suite.stream() << "# Imported from the DodgeDrone suite folder " << args.dir << "\n"
                 << "format: dodgebench-suite/1\nname: "
                 << fs::absolute(args.dir).lexically_normal().filename().string()
                 << "-imported\nversion: 1\nsplit: any\nscenarios:\n"
                 << list;
  suite.Commit();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  std::printf("imported %zu scenes from %s -> %s/suite.yaml (%.3f s)\n", scenes.size(),
              args.dir.c_str(), args.out.c_str(), seconds);
}

struct ExportArgs {
  std::string scenario;
  std::string out;
};

void RunExport(const ExportArgs& args) {
  const Scenario s = LoadScenario(args.scenario);
  const DodgeDroneExportReport report = ExportDodgeDrone(s, args.out);
  std::printf("exported %s: %zu static + %zu dynamic spheres -> %s\n", args.scenario.c_str(),
              report.static_obstacles, report.dynamic_obstacles, args.out.c_str());
  if (!report.resampled.empty()) {
    std::printf(
        "note: %zu motions are not DodgeDrone recordings and were sampled every 0.02 s "
        "over the %.6g s time limit:",
        report.resampled.size(), s.time_limit);
    for (const auto& id : report.resampled) std::printf(" %s", id.c_str());
    std::printf("\n");
  }
}

}  // namespace

void AddDodgeDrone(CLI::App* app) {
  auto in = std::make_shared<ImportArgs>();
  CLI::App* imp = app->add_subcommand(
      "import-dodgedrone", "Read a DodgeDrone scene folder (or a <level>/environment_<N>/ suite)");
  imp->add_option("dir", in->dir, "Scene folder (static_obstacles.csv, ...) or suite folder")
      ->required();
  imp->add_option("--out", in->out, "Scenario .yaml (one scene) or output folder (suite)")
      ->required();
  imp->add_option("--playback", in->playback,
                  "recorded: one trajectory row per 0.02 s; ros: per 0.01 s, as DodgeDrone's ROS "
                  "evaluation ran them")
      ->capture_default_str();
  imp->add_option("--start-step", in->start_step,
                  "Start every recording this many rows into its ping-pong playback")
      ->capture_default_str();
  imp->add_option("--start", in->start,
                  "evaluation: hover at (0, 0, 1); training: DodgeDrone's random RL start")
      ->capture_default_str();
  imp->callback([in] { RunImport(*in); });

  auto out = std::make_shared<ExportArgs>();
  CLI::App* exp = app->add_subcommand("export-dodgedrone",
                                      "Write a scenario as a folder DodgeDrone's loader reads");
  exp->add_option("scenario", out->scenario, "Scenario YAML")->required();
  exp->add_option("--out", out->out, "Output folder")->required();
  exp->callback([out] { RunExport(*out); });
}

}  // namespace dodge::cli
