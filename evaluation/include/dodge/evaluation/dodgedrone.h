// DodgeDrone's scenario folders (static_obstacles.csv, dynamic_obstacles.yaml, csvtrajs/) read
// into dodgebench scenarios and written back in a form DodgeDrone's own loader accepts.
//
// Import follows what DodgeDrone's simulator actually did: only Object1..ObjectN of the dynamic
// file, radius = scale / 2, quaternions w first, static rows at (1000, 1000, 1000) skipped,
// trajectory rows at 1000 making the obstacle absent, one trajectory row per 0.02 s step
// played forward then backward forever (the CSV's own time column is checked but not used).
// Obstacles come out as the moving ones ("Object<k>", in k order) then the static ones
// ("static_<k>", in file order): DodgeDrone's order for ties in its observation.
//
// Export writes spheres only (DodgeDrone knows no other shape) and refuses environments. A
// sampled motion whose rows are 0.02 s apart from t = 0 with ping-pong ends and no time offset
// is written row for row; any other motion is sampled every 0.02 s over the time limit (the
// result then says which obstacles were resampled). ImportDodgeDrone(ExportDodgeDrone(x)) == x
// for every x that ImportDodgeDrone produced.
#pragma once

#include <string>
#include <vector>

#include "dodge/evaluation/scenario.h"

namespace dodge {

enum class DodgeDronePlayback {
  kRecorded,  // one row per 0.02 s, as the files were recorded and as training ran them
  kRos,       // one row per 0.01 s: DodgeDrone's ROS evaluation stepped 0.01 s per row
};

struct DodgeDroneImportOptions {
  DodgeDronePlayback playback = DodgeDronePlayback::kRecorded;
  // Start the recordings this many rows into their playback (ping-pong included): DodgeDrone
  // never reset its obstacles, so one of its recorded flights saw them at some phase.
  long start_step = 0;
  StartSpec start = DodgeDroneEvaluationStart();
};

// True when `dir` holds a DodgeDrone scene (a static_obstacles.csv file).
bool IsDodgeDroneScene(const std::string& dir);
Scenario ImportDodgeDrone(const std::string& dir, const DodgeDroneImportOptions& options = {});

// The scenes of a suite folder laid out as <level>/environment_<N>/, sorted by level then N.
struct DodgeDroneSceneDir {
  std::string level;
  int environment = 0;
  std::string dir;
};
std::vector<DodgeDroneSceneDir> FindDodgeDroneScenes(const std::string& root);

struct DodgeDroneExportReport {
  size_t static_obstacles = 0;
  size_t dynamic_obstacles = 0;
  std::vector<std::string> resampled;  // ids of obstacles whose motion was sampled at 0.02 s
};
DodgeDroneExportReport ExportDodgeDrone(const Scenario& scenario, const std::string& dir);

}  // namespace dodge
