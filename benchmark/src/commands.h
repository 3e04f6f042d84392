// The subcommands of the `dodgebench` tool. Each Add* registers its options on the CLI11 app
// and a callback that does the work; errors reach main() as exceptions.
#pragma once

#include <CLI/CLI.hpp>

namespace dodge::cli {

void AddCompareModes(CLI::App* app);
void AddDodgeDrone(CLI::App* app);
void AddFit(CLI::App* app);
void AddGenerate(CLI::App* app);
void AddReport(CLI::App* app);
void AddRun(CLI::App* app);
void AddScenario(CLI::App* app);
void AddSimulate(CLI::App* app);
void AddTrain(CLI::App* app);
void AddVersion(CLI::App* app);

}  // namespace dodge::cli
