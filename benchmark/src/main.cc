// dodgebench: the command-line tool. docs/reference/ has a page per subcommand.
#include <malloc.h>

#include <cstdio>
#include <exception>

#include "commands.h"
#include "dodge/physics/errors.h"
#include "git_commit.h"
#include "mpi.h"

namespace {

// First touch of a 4 KiB page costs ~10 us on the machines we run on; keep freed memory in the
// heap (no mmap for buffers under 64 MiB, no trimming) so long runs reuse pages instead of
// faulting in new ones.
void KeepFreedMemory() {
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  mallopt(M_TOP_PAD, 16 << 20);
}

}  // namespace

int main(int argc, char** argv) {
  KeepFreedMemory();
  if (!dodge::cli::StartMpi(&argc, &argv)) return 1;
  CLI::App app{
      "dodgebench: a collision-accurate benchmark for agile quadrotor flight among obstacles"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "dodgebench " DODGE_VERSION " (" DODGE_GIT_COMMIT ")");
  dodge::cli::AddSimulate(&app);
  dodge::cli::AddCompareModes(&app);
  dodge::cli::AddFit(&app);
  dodge::cli::AddDodgeDrone(&app);
  dodge::cli::AddGenerate(&app);
  dodge::cli::AddScenario(&app);
  dodge::cli::AddRun(&app);
  dodge::cli::AddReport(&app);
  dodge::cli::AddTrain(&app);
  dodge::cli::AddVersion(&app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return dodge::cli::EndMpi(rc);  // CLI11 has said what is wrong
  } catch (const dodge::InputError& e) {
    return dodge::cli::EndMpi(1, e.what());
  } catch (const std::exception& e) {
    return dodge::cli::EndMpi(3, e.what(), "dodgebench: unexpected error: ");
  }
  return dodge::cli::EndMpi(0);
}
