// `dodgebench scenario stats|validate|suites`: what is in a scenario or a suite (counts, sizes,
// speeds, the difficulty summary), whether files are valid without running anything, and
// which suites are built in.
#include <algorithm>
#include <cstdio>
#include <memory>

#include "commands.h"
#include "dodge/evaluation/csv.h"
#include "dodge/evaluation/generator.h"
#include "dodge/evaluation/suite.h"
#include "dodge/physics/collision_world.h"
#include "dodge/physics/errors.h"
#include "dodge/physics/vehicle.h"

namespace dodge::cli {

namespace {

// Scenario files and suites named on the command line, in order, as (label, loader).
struct Source {
  std::string arg;
  bool suite = false;
  Suite s;
  size_t size() const { return suite ? s.size() : 1; }
  SuiteItem Get(size_t i, bool summarize) const {
    if (suite) return SuiteScenario(s, i, summarize);
    return SuiteItem{arg, 0, LoadScenario(arg)};
  }
};

Source Open(const std::string& arg) {
  Source src;
  src.arg = arg;
  if (IsSuite(arg)) {
    src.suite = true;
    src.s = LoadSuiteByName(arg);
  }
  return src;
}

std::string Histogram(std::vector<double> values, double lo, double hi, int bins,
                      const char* unit) {
  std::string out;
  if (values.empty()) return "  (none)\n";
  std::vector<int> count(static_cast<size_t>(bins), 0);
  for (double v : values) {
    const int b = std::clamp(static_cast<int>((v - lo) / (hi - lo) * bins), 0, bins - 1);
    ++count[static_cast<size_t>(b)];
  }
  const int most = *std::max_element(count.begin(), count.end());
  for (int b = 0; b < bins; ++b) {
    char line[160];
    const int bar =
        most == 0 ? 0 : static_cast<int>(40.0 * count[static_cast<size_t>(b)] / most + 0.5);
    std::snprintf(line, sizeof line, "  %6.2f-%6.2f %s %5d %s\n", lo + (hi - lo) * b / bins,
                  lo + (hi - lo) * (b + 1) / bins, unit, count[static_cast<size_t>(b)],
                  std::string(static_cast<size_t>(bar), '#').c_str());
    out += line;
  }
  return out;
}

// One row of `stats --csv`; `seed` is empty for a scenario file.
void WriteCsvRow(std::ostream& out, const SuiteItem& item, const std::string& seed,
                 const DifficultySummary& d) {
  out << item.label << ',' << item.scenario.name << ',' << seed << ',' << d.static_obstacles << ','
      << d.moving_obstacles << ',' << d.environment_objects << ',' << FormatDouble(d.density)
      << ',' << FormatDouble(d.radius_min) << ',' << FormatDouble(d.radius_median) << ','
      << FormatDouble(d.radius_max) << ',' << FormatDouble(d.speed_median) << ','
      << FormatDouble(d.speed_p90) << ',' << FormatDouble(d.speed_max) << ','
      << FormatDouble(d.static_gap) << '\n';
}

void PrintOne(const SuiteItem& item, const DifficultySummary& d) {
  const Scenario& s = item.scenario;
  std::printf("%s: %s\n", item.label.c_str(), s.name.c_str());
  for (const auto& [k, v] : s.provenance) {
    if (k != "difficulty") std::printf("  %s: %s\n", k.c_str(), v.c_str());
  }
  std::printf("  environment: %s\n", !s.environment                ? "none"
                                     : s.environment->name.empty() ? s.environment->file.c_str()
                                                                   : s.environment->name.c_str());
  std::printf("  %s\n", d.OneLine().c_str());
  std::vector<double> radii, speeds;
  for (const ObstacleSpec& o : s.obstacles) {
    radii.push_back(o.shape.bounding_radius());
    if (!o.motion->IsStatic()) speeds.push_back(o.motion->MaxSpeed(0.0, s.time_limit));
  }
  const double rmax =
      std::max(0.5, radii.empty() ? 0.5 : *std::max_element(radii.begin(), radii.end()));
  std::printf("  bounding radius:\n%s", Histogram(radii, 0.0, rmax, 6, "m  ").c_str());
  const double vmax =
      std::max(1.0, speeds.empty() ? 1.0 : *std::max_element(speeds.begin(), speeds.end()));
  std::printf("  peak speed of the moving obstacles:\n%s",
              Histogram(speeds, 0.0, vmax, 6, "m/s").c_str());
}

struct StatsArgs {
  std::vector<std::string> inputs;
  std::string csv;
};

void RunStats(const StatsArgs& args) {
  std::unique_ptr<AtomicFileWriter> csv;
  if (!args.csv.empty()) {
    csv = std::make_unique<AtomicFileWriter>(args.csv);
    csv->stream() << "scenario,name,seed,static_obstacles,moving_obstacles,environment_objects,"
                     "density_per_m2,radius_min_m,radius_median_m,radius_max_m,speed_median_m_s,"
                     "speed_p90_m_s,speed_max_m_s,static_gap_m\n";
  }
  for (const std::string& arg : args.inputs) {
    const Source src = Open(arg);
    if (!src.suite) {
      const SuiteItem item = src.Get(0, false);
      const DifficultySummary d = Summarize(item.scenario);
      PrintOne(item, d);
      if (csv) WriteCsvRow(csv->stream(), item, "", d);
      continue;
    }
    std::printf("suite %s (version %d, %s split, %zu scenarios): %s\n", src.s.name.c_str(),
                src.s.version,
                src.s.split == SuiteSplit::kTest    ? "test"
                : src.s.split == SuiteSplit::kTrain ? "train"
                                                    : "any",
                src.size(), src.s.description.c_str());
    std::printf("  %-26s %8s %6s %6s %8s %8s %8s\n", "scenario", "seed", "static", "moving",
                "gap_m", "v_p90", "v_max");
    std::vector<double> gaps, statics, movings, vmax;
    for (size_t i = 0; i < src.size(); ++i) {
      const SuiteItem item = src.Get(i, false);
      const DifficultySummary d = Summarize(item.scenario);
      std::printf("  %-26s %8llu %6zu %6zu %8.2f %8.2f %8.2f\n", item.label.c_str(),
                  static_cast<unsigned long long>(item.seed), d.static_obstacles,
                  d.moving_obstacles, d.static_gap, d.speed_p90, d.speed_max);
      std::fflush(stdout);
      gaps.push_back(d.static_gap);
      statics.push_back(static_cast<double>(d.static_obstacles));
      movings.push_back(static_cast<double>(d.moving_obstacles));
      vmax.push_back(d.speed_max);
      if (csv) WriteCsvRow(csv->stream(), item, std::to_string(item.seed), d);
    }
    auto median = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
    };
    std::printf(
        "  median: %.0f static, %.0f moving, static gap %.2f m (min %.2f, max %.2f), peak "
        "speed %.2f m/s\n",
        median(statics), median(movings), median(gaps), *std::min_element(gaps.begin(), gaps.end()),
        *std::max_element(gaps.begin(), gaps.end()), median(vmax));
  }
  if (csv) csv->Commit();
}

struct ValidateArgs {
  std::vector<std::string> inputs;
  std::string vehicle = "dodgedrone";
};

void RunValidate(const ValidateArgs& args) {
  const VehicleParams vehicle = VehicleParams::Load(args.vehicle);
  size_t bad = 0, total = 0;
  for (const std::string& arg : args.inputs) {
    Source src;
    try {
      src = Open(arg);
    } catch (const InputError& e) {
      std::printf("INVALID %s: %s\n", arg.c_str(), e.what());
      ++bad;
      ++total;
      continue;
    }
    for (size_t i = 0; i < src.size(); ++i) {
      ++total;
      try {
        const SuiteItem item = src.Get(i, false);
        const Scenario& s = item.scenario;
        const CollisionWorld world(WorldObjects(s), vehicle);
        // The drone must start clear of everything, at every corner of the start box.
        std::string problem;
        for (int c = 0; c < 8 && problem.empty(); ++c) {
          const Eigen::Vector3d p((c & 1 ? s.start.position_max : s.start.position_min).x(),
                                  (c & 2 ? s.start.position_max : s.start.position_min).y(),
                                  (c & 4 ? s.start.position_max : s.start.position_min).z());
          for (const ObjectDistance& d : world.Nearest(p, Eigen::Quaterniond::Identity(), 0.0, 1)) {
            if (d.distance <= 0.0) {
              problem = "the drone starts in contact with '" + world.object(d.object).id +
                        "' at (" + FormatDouble(p.x()) + ", " + FormatDouble(p.y()) + ", " +
                        FormatDouble(p.z()) + ")";
            }
          }
        }
        if (problem.empty()) {
          std::printf("ok %s (%zu objects)\n", item.label.c_str(), world.num_objects());
        } else {
          std::printf("INVALID %s: %s\n", item.label.c_str(), problem.c_str());
          ++bad;
        }
      } catch (const InputError& e) {
        std::printf("INVALID %s/%zu: %s\n", arg.c_str(), i, e.what());
        ++bad;
      }
      std::fflush(stdout);
    }
  }
  std::printf("%zu of %zu scenarios valid\n", total - bad, total);
  if (bad > 0) throw InputError(std::to_string(bad) + " invalid scenario" + (bad == 1 ? "" : "s"));
}

void RunSuites() {
  std::printf("%-26s %7s %6s %9s  %s\n", "suite", "version", "split", "scenarios", "description");
  for (const std::string& name : BuiltinSuites()) {
    const Suite s = LoadSuiteByName(name);
    std::printf("%-26s %7d %6s %9zu  %s\n", s.name.c_str(), s.version,
                s.split == SuiteSplit::kTest    ? "test"
                : s.split == SuiteSplit::kTrain ? "train"
                                                : "any",
                s.size(), s.description.c_str());
  }
}

// One line per scenario: "<suite> <version> <index> <fingerprint>", the format of the frozen
// table tests/data/frozen_suites.txt.
void RunFingerprints(const std::vector<std::string>& inputs) {
  for (const std::string& arg : inputs) {
    const Suite s = LoadSuiteByName(arg);
    for (size_t i = 0; i < s.size(); ++i) {
      std::printf("%s %d %zu %016llx\n", s.name.c_str(), s.version, i,
                  static_cast<unsigned long long>(Fingerprint(SuiteScenario(s, i).scenario)));
    }
    std::fflush(stdout);
  }
}

}  // namespace

void AddScenario(CLI::App* app) {
  CLI::App* sub = app->add_subcommand("scenario", "Inspect and check scenarios and suites");
  sub->require_subcommand(1);
  auto stats = std::make_shared<StatsArgs>();
  CLI::App* st = sub->add_subcommand("stats", "Counts, sizes, speeds and the difficulty summary");
  st->add_option("inputs", stats->inputs, "Scenario files or suites (built-in names or files)")
      ->required();
  st->add_option("--csv", stats->csv, "Also write one row per scenario to this CSV file");
  st->callback([stats] { RunStats(*stats); });
  auto validate = std::make_shared<ValidateArgs>();
  CLI::App* va =
      sub->add_subcommand("validate", "Check scenario files or suites without running anything");
  va->add_option("inputs", validate->inputs, "Scenario files or suites")->required();
  va->add_option("--vehicle", validate->vehicle, "Vehicle whose body must start clear")
      ->capture_default_str();
  va->callback([validate] { RunValidate(*validate); });
  auto prints = std::make_shared<std::vector<std::string>>();
  CLI::App* fp = sub->add_subcommand("fingerprints",
                                     "Print each scenario's fingerprint (for freezing suites)");
  fp->add_option("suites", *prints, "Suites")->required();
  fp->callback([prints] { RunFingerprints(*prints); });
  CLI::App* su = sub->add_subcommand("suites", "List the built-in suites");
  su->callback([] { RunSuites(); });
}

}  // namespace dodge::cli
