// The data of `dodgebench report`: reads a results folder written by `dodgebench run`
// (episodes.csv, summary.csv, their provenance header, recordings/ and scenarios/) and writes
// what the browser report and the PNG script draw, as JSON, into REPORT/data/:
//
//   results.js         window.DODGE_RESULTS = {...}: header lines, the problems found, the
//                      summary and episode tables (typed cells), the list of recordings
//   episode-<k>.js     window.DODGE_EPISODES[k] = {...}: one recorded flight with its drone
//                      body, the obstacles' shapes and their poses at every recorded instant
//                      (from the scenario's own motion models), top and side footprints and
//                      the contact
//   env-<name>.js      an environment's GLB mesh, base64 (a page opened from disk may not
//                      fetch() files beside it, but it may run scripts)
//
// Nothing in the folder is trusted. A missing or cut file, a row with the wrong number of
// cells, a recording without its episode row or without its scenario, more recordings than the
// limit: each becomes a line in `problems` (shown at the top of the report, printed by the
// command) and the rest is still reported; no number is made up to fill a gap.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace dodge {

struct ReportOptions {
  int max_recordings = 100;  // recorded episodes replayed (the first ones, in file order)
  std::string generated_by;  // "dodgebench 0.1.0 (commit ...)", written into the data
  std::function<void(int done, int total)> progress;  // after each recording, when set
};

struct ReportDataSummary {
  int episodes = 0;      // rows of episodes.csv read
  int summary_rows = 0;  // rows of the leaderboard
  int recordings = 0;    // episode files written
  std::vector<std::string> problems;
};

// Throws InputError when `results_dir` is not a folder; everything else is a problem.
ReportDataSummary WriteReportData(const std::string& results_dir, const std::string& out_dir,
                                  const ReportOptions& options);

// 2-D convex hull (Andrew's monotone chain), counter-clockwise, without repeated points.
std::vector<std::pair<double, double>> ConvexHull2d(std::vector<std::pair<double, double>> points);

}  // namespace dodge
