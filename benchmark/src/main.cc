// dodgebench: the command-line tool. See README.md for every subcommand.
#include <cstdio>
#include <exception>

#include "commands.h"
#include "dodge/physics/errors.h"
#include "git_commit.h"

int main(int argc, char** argv) {
  CLI::App app{
      "dodgebench: a collision-accurate benchmark for agile quadrotor flight among obstacles"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "dodgebench " DODGE_VERSION " (" DODGE_GIT_COMMIT ")");
  dodge::cli::AddSimulate(&app);
  dodge::cli::AddVersion(&app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const dodge::InputError& e) {
    std::fprintf(stderr, "dodgebench: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dodgebench: unexpected error: %s\n", e.what());
    return 3;
  }
  return 0;
}
