// `dodgebench fit --thrust-stand`: fits a vehicle's thrust map (and yaw torque coefficient) to a
// static thrust-stand table and writes the fitted vehicle with its provenance and a report.
// (The dynamic fit to flight logs, `--log`, is not built yet.)
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <memory>
#include <sstream>

#include "commands.h"
#include "dodge/evaluation/csv.h"
#include "dodge/evaluation/sysid_files.h"
#include "dodge/physics/errors.h"
#include "dodge/physics/vehicle.h"
#include "git_commit.h"

namespace dodge::cli {

namespace {

struct FitArgs {
  std::string thrust_stand;
  std::string vehicle;
  std::string out;
  std::string report;
  std::string terms = "full";
  std::string date;  // default: today (UTC)
};

std::string Today() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buffer[16];
  std::strftime(buffer, sizeof(buffer), "%Y-%m-%d", &utc);
  return buffer;
}

std::string Sci(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.6g", x);
  return buffer;
}

void RunFit(const FitArgs& args) {
  if (args.terms != "full" && args.terms != "quadratic") {
    throw InputError("--thrust-terms: expected 'full' or 'quadratic', found '" + args.terms + "'");
  }
  const VehicleParams initial = VehicleParams::Load(args.vehicle);
  const std::vector<ThrustStandSample> table = ReadThrustStandTable(args.thrust_stand);
  const ThrustStandFit fit =
      FitThrustStand(table, args.terms == "full" ? ThrustTerms::kFull : ThrustTerms::kQuadratic);

  YAML::Node doc = YAML::Load(initial.ToYaml());
  YAML::Node map(YAML::NodeType::Sequence);
  map.push_back(FormatDouble(fit.c0.value));
  map.push_back(FormatDouble(fit.c1.value));
  map.push_back(FormatDouble(fit.c2.value));
  doc["thrust_map"] = map;
  if (fit.yaw_torque_coefficient) {
    doc["yaw_torque_coefficient"] = FormatDouble(fit.yaw_torque_coefficient->value);
  }
  YAML::Node provenance;
  provenance["method"] = "thrust-stand fit (" + args.terms + " thrust map), dodgebench fit";
  provenance["thrust_stand"] = args.thrust_stand;
  provenance["initial_vehicle"] = initial.source();
  provenance["date"] = args.date.empty() ? Today() : args.date;
  provenance["dodgebench"] = std::string(DODGE_VERSION) + " " + DODGE_GIT_COMMIT;
  doc["provenance"] = provenance;
  std::ostringstream text;
  text << doc;
  // Re-read: the fitted vehicle must pass every check the original did (it must still hover).
  VehicleParams fitted = [&] {
    try {
      return VehicleParams::FromYaml(text.str(), "fitted vehicle");
    } catch (const InputError& e) {
      throw InputError(std::string("the fitted thrust map does not give a valid vehicle (check "
                                   "motor_speed_range, or try --thrust-terms quadratic): ") +
                       e.what() + "; nothing written");
    }
  }();

  {
    AtomicFileWriter writer(args.out);
    writer.stream() << "# Fitted by dodgebench fit from " << args.thrust_stand << "\n"
                    << fitted.ToYaml();
    writer.Commit();
  }
  const auto& d0 = initial.dynamics();
  std::ostringstream report;
  report << "# Thrust-stand fit\n\n"
         << "- table: `" << args.thrust_stand << "` (" << fit.samples << " rows)\n"
         << "- initial vehicle: `" << initial.source() << "`\n"
         << "- thrust map: " << args.terms << "\n\n"
         << "| parameter | initial | fitted | standard error |\n|---|---|---|---|\n"
         << "| c0 (N/(rad/s)^2) | " << Sci(d0.thrust_map(0)) << " | " << Sci(fit.c0.value) << " | "
         << Sci(fit.c0.standard_error) << " |\n"
         << "| c1 (N/(rad/s)) | " << Sci(d0.thrust_map(1)) << " | " << Sci(fit.c1.value) << " | "
         << Sci(fit.c1.standard_error) << " |\n"
         << "| c2 (N) | " << Sci(d0.thrust_map(2)) << " | " << Sci(fit.c2.value) << " | "
         << Sci(fit.c2.standard_error) << " |\n";
  if (fit.yaw_torque_coefficient) {
    report << "| yaw torque coefficient (m) | " << Sci(d0.yaw_torque_coefficient) << " | "
           << Sci(fit.yaw_torque_coefficient->value) << " | "
           << Sci(fit.yaw_torque_coefficient->standard_error) << " |\n";
  }
  report << "\nResidual RMS: thrust " << Sci(fit.thrust_rms) << " N";
  if (fit.torque_rms) report << ", torque " << Sci(*fit.torque_rms) << " N m";
  report << ".\n\nNot determined by a static table (kept from the initial vehicle): motor time "
            "constant, inertia, drag, rate-controller gains"
         << (fit.yaw_torque_coefficient ? "" : ", yaw torque coefficient (no torque column)")
         << ".\n";
  std::printf("%s", report.str().c_str());
  if (!args.report.empty()) {
    AtomicFileWriter writer(args.report);
    writer.stream() << report.str();
    writer.Commit();
  }
  std::printf("\nwrote %s%s%s\n", args.out.c_str(), args.report.empty() ? "" : " and ",
              args.report.c_str());
}

}  // namespace

void AddFit(CLI::App* app) {
  auto args = std::make_shared<FitArgs>();
  CLI::App* sub = app->add_subcommand(
      "fit", "Fit vehicle parameters to measurements (today: a static thrust-stand table)");
  sub->add_option("--thrust-stand", args->thrust_stand,
                  "Thrust-stand CSV: speed_rad_s,thrust_n[,torque_nm], one rotor per row")
      ->required();
  sub->add_option("--vehicle", args->vehicle, "Initial vehicle: preset or YAML file")->required();
  sub->add_option("--out", args->out, "Fitted vehicle YAML to write")->required();
  sub->add_option("--report", args->report, "Markdown report to write");
  sub->add_option("--thrust-terms", args->terms, "full (c0 w^2 + c1 w + c2) or quadratic (c0 w^2)")
      ->capture_default_str();
  sub->add_option("--date", args->date, "Date written into the provenance (default: today, UTC)");
  sub->callback([args] { RunFit(*args); });
}

}  // namespace dodge::cli
