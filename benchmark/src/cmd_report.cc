// `dodgebench report`: a static report of a results folder (leaderboard, charts, per-episode
// views, 3D replay) that opens from disk with no server and no network; --png adds the key
// charts and top views as PNG files through matplotlib.
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>

#include "commands.h"
#include "dodge/evaluation/csv.h"
#include "dodge/evaluation/report.h"
#include "dodge/physics/errors.h"
#include "git_commit.h"
#include "report_assets.h"

namespace dodge::cli {

namespace {

namespace fs = std::filesystem;

struct ReportArgs {
  std::string results;
  std::string out;
  bool png = false;
  int max_recordings = 100;
  int png_episodes = 6;
  std::string python = "/usr/bin/python3";
};

void Write(const fs::path& file, std::string_view text) {
  AtomicFileWriter w(file.string());
  w.stream() << text;
  w.Commit();
}

std::string Quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

void RunReport(const ReportArgs& args) {
  const fs::path out = args.out.empty() ? fs::path(args.results) / "report" : fs::path(args.out);
  if (args.max_recordings < 0) throw InputError("--max-recordings: expected 0 or more");
  ReportOptions options;
  options.max_recordings = args.max_recordings;
  options.generated_by = "dodgebench " DODGE_VERSION " (commit " DODGE_GIT_COMMIT ")";
  const auto begin = std::chrono::steady_clock::now();
  double last = 0;
  options.progress = [&](int done, int total) {
    const double t =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    if (t - last < 5.0 && done < total) return;
    last = t;
    std::fprintf(stderr, "[report] %d/%d recordings, %.0f s\n", done, total, t);
  };
  if (!fs::is_directory(args.results))
    throw InputError(args.results + ": not a folder (expected the --out folder of dodgebench run)");
  fs::create_directories(out);
  const ReportDataSummary s = WriteReportData(args.results, out.string(), options);
  Write(out / "index.html", ReportIndexHtml());
  Write(out / "dodgebench-report.js", ReportBundleJs());
  std::printf("[report] %d episodes, %d leaderboard rows, %d recordings replayed\n", s.episodes,
              s.summary_rows, s.recordings);
  for (const std::string& p : s.problems) std::printf("[report] note: %s\n", p.c_str());
  std::printf("[report] open %s\n", fs::absolute(out / "index.html").lexically_normal().c_str());
  if (args.png) {
    const fs::path script = out / "plots.py";
    Write(script, ReportPlotsPy());
    if (!fs::exists(args.python))
      throw InputError("--png: " + args.python +
                       " not found (install python3-matplotlib, or give --python)");
    const std::string cmd = Quote(args.python) + " " + Quote(script.string()) + " " +
                            Quote(out.string()) + " --episodes " +
                            std::to_string(args.png_episodes);
    std::fflush(stdout);
    const int rc = std::system(cmd.c_str());
    if (rc != 0)
      throw InputError("--png: " + cmd + " failed (exit status " +
                       std::to_string(WIFEXITED(rc) ? WEXITSTATUS(rc) : rc) +
                       "); the HTML report is written");
  }
}

}  // namespace

void AddReport(CLI::App* app) {
  auto args = std::make_shared<ReportArgs>();
  CLI::App* sub = app->add_subcommand(
      "report", "Write a static HTML report (tables, charts, 3D replay) of a results folder");
  sub->add_option("results", args->results, "The --out folder of `dodgebench run`")->required();
  sub->add_option("--out", args->out, "Report folder (default RESULTS/report)");
  sub->add_flag("--png", args->png, "Also write PNG charts and top views (matplotlib)");
  sub->add_option("--max-recordings", args->max_recordings,
                  "Recorded episodes to replay, the first ones in order (default 100)");
  sub->add_option("--png-episodes", args->png_episodes,
                  "Top views as PNG for the first N recordings (default 6)");
  sub->add_option("--python", args->python, "Python with matplotlib (default /usr/bin/python3)");
  sub->callback([args] { RunReport(*args); });
}

}  // namespace dodge::cli
