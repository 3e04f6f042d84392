#include "dodge/evaluation/report.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "dodge/evaluation/csv.h"
#include "dodge/evaluation/run.h"
#include "dodge/evaluation/scenario.h"
#include "dodge/evaluation/suite.h"
#include "dodge/physics/errors.h"
#include "dodge/physics/vehicle.h"

namespace dodge {

namespace {

namespace fs = std::filesystem;

// ---- JSON output ------------------------------------------------------------------------------

// Exact (shortest round-trip) numbers for the tables, so the report shows what the CSV holds.
std::string JsonNumber(double x) { return std::isfinite(x) ? FormatDouble(x) : "null"; }

// Rounded numbers for geometry and time series (`decimals` after the point, trailing zeros cut):
// 0.1 mm is far below what a picture shows and keeps a hard scene's replay under a few MB.
std::string JsonRounded(double x, int decimals) {
  if (!std::isfinite(x)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

template <typename Range, typename F>
std::string JsonArray(const Range& range, F&& item) {
  std::string out = "[";
  bool first = true;
  for (const auto& x : range) {
    if (!first) out += ',';
    first = false;
    out += item(x);
  }
  return out + "]";
}

std::string JsonVector(const Eigen::Vector3d& v, int decimals) {
  return "[" + JsonRounded(v.x(), decimals) + "," + JsonRounded(v.y(), decimals) + "," +
         JsonRounded(v.z(), decimals) + "]";
}

// ---- Text CSV input ---------------------------------------------------------------------------

struct TextTable {
  bool present = false;
  std::vector<std::string> comments;  // header lines without the leading "# "
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
};

TextTable ReadTextCsv(const fs::path& file, std::vector<std::string>* problems) {
  TextTable t;
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    problems->push_back(file.filename().string() + ": missing");
    return t;
  }
  t.present = true;
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  size_t start = 0;
  int line_no = 0;
  const std::string name = file.filename().string();
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    const bool cut = end == std::string::npos;
    if (cut) end = text.size();
    std::string line = text.substr(start, end - start);
    start = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line[0] == '#') {
      t.comments.push_back(line.size() > 2 && line[1] == ' ' ? line.substr(2) : line.substr(1));
      continue;
    }
    if (t.columns.empty()) {
      t.columns = SplitCsvLine(line);
      continue;
    }
    std::vector<std::string> cells = SplitCsvLine(line);
    if (cells.size() != t.columns.size()) {
      problems->push_back(name + " line " + std::to_string(line_no) + ": " +
                          std::to_string(cells.size()) + " cells, expected " +
                          std::to_string(t.columns.size()) +
                          (cut ? " (the file ends inside this row: an interrupted run?)" : "") +
                          "; the row is left out");
      continue;
    }
    if (cut) {
      // All cells there but no line end: the last cell may be cut short.
      problems->push_back(name + " line " + std::to_string(line_no) +
                          ": the file ends without a line end (an interrupted run?); the row is "
                          "left out");
      continue;
    }
    t.rows.push_back(std::move(cells));
  }
  if (t.columns.empty()) problems->push_back(name + ": no header line (empty file?)");
  return t;
}

std::optional<double> ParseNumber(const std::string& s) {
  if (s.empty()) return std::nullopt;
  double x = 0;
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, x);
  if (r.ec != std::errc() || r.ptr != end) return std::nullopt;
  return x;
}

// Cells as JSON: numbers as numbers (exactly), empty cells as null, the rest as strings. Seeds
// are 64-bit integers, beyond a double's exact range: they stay text.
std::string JsonCell(const std::string& column, const std::string& cell) {
  if (cell.empty()) return "null";
  if (column == "seed") return JsonString(cell);
  if (const auto x = ParseNumber(cell)) return JsonNumber(*x);
  return JsonString(cell);
}

std::string JsonTable(const TextTable& t) {
  std::string out = "{\"columns\":" + JsonArray(t.columns, JsonString) + ",\"rows\":[";
  for (size_t r = 0; r < t.rows.size(); ++r) {
    if (r) out += ",\n";
    out += '[';
    for (size_t c = 0; c < t.columns.size(); ++c) {
      if (c) out += ',';
      out += JsonCell(t.columns[c], t.rows[r][c]);
    }
    out += ']';
  }
  return out + "]}";
}

int Column(const TextTable& t, const std::string& name) {
  const auto it = std::find(t.columns.begin(), t.columns.end(), name);
  return it == t.columns.end() ? -1 : static_cast<int>(it - t.columns.begin());
}

// ---- Geometry ---------------------------------------------------------------------------------

// Points on a shape's surface in its own frame, enough for its projected outline.
std::vector<Eigen::Vector3d> OutlinePoints(const Shape& shape) {
  std::vector<Eigen::Vector3d> pts;
  constexpr int kRing = 24;
  auto ring = [&](double r, double z) {
    for (int i = 0; i < kRing; ++i) {
      const double a = 2 * M_PI * i / kRing;
      pts.emplace_back(r * std::cos(a), r * std::sin(a), z);
    }
  };
  auto ball = [&](double r, double z0) {
    for (int k = 0; k <= 8; ++k) {
      const double el = M_PI * (k / 8.0 - 0.5);
      ring(r * std::cos(el), z0 + r * std::sin(el));
    }
  };
  switch (shape.type()) {
    case Shape::Type::kSphere:
      ball(shape.radius(), 0);
      break;
    case Shape::Type::kBox:
      for (int i = 0; i < 8; ++i)
        pts.push_back(0.5 * shape.size().cwiseProduct(
                                Eigen::Vector3d(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1)));
      break;
    case Shape::Type::kCapsule:
      ball(shape.radius(), -0.5 * shape.length());
      ball(shape.radius(), 0.5 * shape.length());
      break;
    case Shape::Type::kCylinder:
      ring(shape.radius(), -0.5 * shape.length());
      ring(shape.radius(), 0.5 * shape.length());
      break;
    case Shape::Type::kMesh:
      pts = shape.mesh()->vertices;
      break;
  }
  return pts;
}

// Outline polygons of `pts` (world frame) seen from above (x, y) and from the side (x, z).
std::string JsonOutlines(const std::vector<Eigen::Vector3d>& pts) {
  std::vector<std::pair<double, double>> top, side;
  for (const auto& p : pts) {
    top.emplace_back(p.x(), p.y());
    side.emplace_back(p.x(), p.z());
  }
  auto poly = [](const std::vector<std::pair<double, double>>& ps) {
    return JsonArray(ConvexHull2d(ps), [](const auto& q) {
      return "[" + JsonRounded(q.first, 3) + "," + JsonRounded(q.second, 3) + "]";
    });
  };
  return "\"top\":" + poly(top) + ",\"side\":" + poly(side);
}

std::string JsonShape(const Shape& shape) {
  std::string out = "{\"type\":" + JsonString(shape.type_name());
  switch (shape.type()) {
    case Shape::Type::kSphere:
      out += ",\"radius\":" + JsonRounded(shape.radius(), 5);
      break;
    case Shape::Type::kBox:
      out += ",\"size\":" + JsonVector(shape.size(), 5);
      break;
    case Shape::Type::kCapsule:
    case Shape::Type::kCylinder:
      out += ",\"radius\":" + JsonRounded(shape.radius(), 5) +
             ",\"length\":" + JsonRounded(shape.length(), 5);
      break;
    case Shape::Type::kMesh:
      out += ",\"vertices\":" +
             JsonArray(shape.mesh()->vertices,
                       [](const Eigen::Vector3d& v) { return JsonVector(v, 4); }) +
             ",\"triangles\":" + JsonArray(shape.mesh()->triangles, [](const auto& tri) {
               return "[" + std::to_string(tri[0]) + "," + std::to_string(tri[1]) + "," +
                      std::to_string(tri[2]) + "]";
             });
      break;
  }
  return out + "}";
}

// ---- The pieces of a results folder -----------------------------------------------------------

// The vehicle named by the header line "vehicle: NAME (SOURCE)"; the preset otherwise.
VehicleParams HeaderVehicle(const std::vector<std::string>& comments,
                            std::vector<std::string>* problems) {
  for (const std::string& line : comments) {
    if (line.rfind("vehicle: ", 0) != 0) continue;
    const size_t open = line.find(" (");
    const std::string source =
        open == std::string::npos ? "" : line.substr(open + 2, line.size() - open - 3);
    try {
      if (source.rfind("preset ", 0) == 0) return VehicleParams::Preset(source.substr(7));
      return VehicleParams::Load(source);
    } catch (const InputError& e) {
      problems->push_back("the run's vehicle (" + source + ") cannot be loaded (" + e.what() +
                          "); the replay draws the dodgedrone preset's body");
      return VehicleParams::Preset("dodgedrone");
    }
  }
  problems->push_back(
      "episodes.csv names no vehicle; the replay draws the dodgedrone preset's body");
  return VehicleParams::Preset("dodgedrone");
}

struct RecordingRef {
  fs::path file;
  std::string policy_dir, suite_dir;
  long scenario_index = -1, episode = -1;
  int row = -1;  // index into the episode table
};

std::vector<RecordingRef> FindRecordings(const fs::path& dir, std::vector<std::string>* problems) {
  std::vector<RecordingRef> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& policy : fs::directory_iterator(dir)) {
    if (!policy.is_directory()) continue;
    for (const auto& suite : fs::directory_iterator(policy.path())) {
      if (!suite.is_directory()) continue;
      for (const auto& f : fs::directory_iterator(suite.path())) {
        if (f.path().extension() != ".csv") continue;
        const std::string stem = f.path().stem().string();
        RecordingRef r;
        r.file = f.path();
        r.policy_dir = policy.path().filename().string();
        r.suite_dir = suite.path().filename().string();
        const size_t us = stem.find('_');
        const auto i = ParseNumber(stem.substr(0, us));
        const auto e = us == std::string::npos ? std::nullopt : ParseNumber(stem.substr(us + 1));
        if (!i || !e) {
          problems->push_back("recording " + fs::relative(f.path(), dir).string() +
                              ": not named <scenario>_<episode>.csv; left out");
          continue;
        }
        r.scenario_index = static_cast<long>(*i);
        r.episode = static_cast<long>(*e);
        out.push_back(r);
      }
    }
  }
  std::sort(out.begin(), out.end(), [](const RecordingRef& a, const RecordingRef& b) {
    return std::tie(a.policy_dir, a.suite_dir, a.scenario_index, a.episode) <
           std::tie(b.policy_dir, b.suite_dir, b.scenario_index, b.episode);
  });
  return out;
}

struct Recording {
  std::vector<double> t;
  std::vector<Eigen::Vector3d> p, v;
  std::vector<Eigen::Quaterniond> q;
  std::vector<double> thrust, clearance;
};

Recording ReadRecording(const fs::path& file) {
  {
    // A recording cut by a kill may end inside its last number, which would still parse.
    std::ifstream in(file, std::ios::binary | std::ios::ate);
    if (in && in.tellg() > 0) {
      in.seekg(-1, std::ios::end);
      char last = 0;
      in.get(last);
      if (last != '\n')
        throw InputError(file.string() +
                         ": the file ends inside its last row (an interrupted run?)");
    }
  }
  const NumericTable table = ReadNumericCsv(
      file.string(), {"t", "px", "py", "pz", "qw", "qx", "qy", "qz", "vx", "vy", "vz", "wx", "wy",
                      "wz", "thrust_cmd", "wx_cmd", "wy_cmd", "wz_cmd", "clearance_m"});
  Recording r;
  for (const auto& row : table.rows) {
    r.t.push_back(row[0]);
    r.p.emplace_back(row[1], row[2], row[3]);
    r.q.emplace_back(row[4], row[5], row[6], row[7]);
    r.v.emplace_back(row[8], row[9], row[10]);
    r.thrust.push_back(row[14]);
    r.clearance.push_back(row[18]);
  }
  if (r.t.empty()) throw InputError(file.string() + ": no rows");
  return r;
}

std::string Cell(const TextTable& t, int row, const std::string& column) {
  const int c = Column(t, column);
  return c < 0 ? "" : t.rows[static_cast<size_t>(row)][static_cast<size_t>(c)];
}

// One recorded flight as the browser and the PNG script draw it.
std::string EpisodeJson(const Recording& rec, const std::optional<Scenario>& scenario,
                        const VehicleParams& vehicle, const TextTable& episodes, int row,
                        const std::map<std::string, std::string>& env_files) {
  std::ostringstream o;
  const size_t n = rec.t.size();
  auto series = [&](auto&& f, int decimals) {
    std::string s = "[";
    for (size_t k = 0; k < n; ++k) {
      if (k) s += ',';
      s += JsonRounded(f(k), decimals);
    }
    return s + "]";
  };
  o << "{\"t\":" << series([&](size_t k) { return rec.t[k]; }, 4);
  for (int a = 0; a < 3; ++a)
    o << ",\"p"
      << "xyz"[a] << "\":" << series([&](size_t k) { return rec.p[k][a]; }, 4);
  o << ",\"qw\":" << series([&](size_t k) { return rec.q[k].w(); }, 5)
    << ",\"qx\":" << series([&](size_t k) { return rec.q[k].x(); }, 5)
    << ",\"qy\":" << series([&](size_t k) { return rec.q[k].y(); }, 5)
    << ",\"qz\":" << series([&](size_t k) { return rec.q[k].z(); }, 5)
    << ",\"speed\":" << series([&](size_t k) { return rec.v[k].norm(); }, 4)
    << ",\"thrust_cmd\":" << series([&](size_t k) { return rec.thrust[k]; }, 4)
    << ",\"clearance\":" << series([&](size_t k) { return rec.clearance[k]; }, 4);

  const auto& body = vehicle.collision_body();
  const auto& rotors = vehicle.dynamics().rotor_xy_B;
  o << ",\"body\":{\"vehicle\":" << JsonString(vehicle.name())
    << ",\"box\":" << JsonVector(body.body_size, 4)
    << ",\"propeller_radius\":" << JsonRounded(body.propeller_radius, 4)
    << ",\"propeller_thickness\":" << JsonRounded(body.propeller_thickness, 4)
    << ",\"propeller_z\":" << JsonRounded(body.propeller_z, 4) << ",\"rotors\":[";
  for (int i = 0; i < rotors.cols(); ++i)
    o << (i ? "," : "") << "[" << JsonRounded(rotors(0, i), 4) << ","
      << JsonRounded(rotors(1, i), 4) << "]";
  o << "]}";

  const std::string contact_object = Cell(episodes, row, "contact_object");
  const auto contact_t = ParseNumber(Cell(episodes, row, "contact_time_s"));
  if (contact_t) {
    o << ",\"contact\":{\"t\":" << JsonNumber(*contact_t)
      << ",\"object\":" << JsonString(contact_object) << ",\"point\":[";
    for (int a = 0; a < 3; ++a) {
      const auto x = ParseNumber(Cell(episodes, row, std::string("contact_") + "xyz"[a] + "_m"));
      o << (a ? "," : "") << (x ? JsonNumber(*x) : "null");
    }
    o << "]}";
  } else {
    o << ",\"contact\":null";
  }

  if (!scenario) {
    o << ",\"scene\":null}";
    return o.str();
  }
  const Scenario& s = *scenario;
  o << ",\"scene\":{\"name\":" << JsonString(s.name) << ",\"goal_x\":" << JsonNumber(s.goal_x)
    << ",\"bounds\":{\"min\":" << JsonVector(s.bounds.min, 4)
    << ",\"max\":" << JsonVector(s.bounds.max, 4) << "}";
  bool env_glb = false;
  if (s.environment) {
    const std::string name = s.environment->name.empty()
                                 ? fs::path(s.environment->file).stem().string()
                                 : s.environment->name;
    const auto it = env_files.find(s.environment->file);
    env_glb = it != env_files.end();
    const auto up = s.environment->options.up_axis;
    const std::string ext = fs::path(s.environment->file).extension().string();
    const bool y_up = up ? *up == UpAxis::kY : ext == ".glb" || ext == ".gltf";
    o << ",\"environment\":{\"name\":" << JsonString(name)
      << ",\"glb\":" << (env_glb ? JsonString(it->second) : "null")
      << ",\"scale\":" << JsonNumber(s.environment->options.scale)
      << ",\"y_up\":" << (y_up ? "true" : "false") << "}";
  } else {
    o << ",\"environment\":null";
  }

  // Obstacle poses every second recorded instant (25 Hz at the usual 50 Hz control) and at
  // the last: the replay interpolates linearly between them, which is within a millimetre for
  // these motions, and the file is half the size.
  std::vector<size_t> ks;
  for (size_t k = 0; k < n; k += 2) ks.push_back(k);
  if (ks.back() != n - 1) ks.push_back(n - 1);
  o << ",\"obstacle_t\":" << JsonArray(ks, [&](size_t k) { return JsonRounded(rec.t[k], 4); });

  // Every world object: the environment's nodes (static; drawn from the GLB in 3D when there is
  // one) and the obstacles with their poses over time.
  o << ",\"objects\":[";
  bool first = true;
  for (const WorldObject& obj : WorldObjects(s)) {
    const bool env = obj.id.rfind("env/", 0) == 0;
    const std::vector<Eigen::Vector3d> local = OutlinePoints(obj.shape);
    // The instant it is drawn at in the top and side views: the contact for the object hit,
    // else when the drone passed it (closest in x).
    // A moving obstacle's poses at the replay's instants, computed once: the replay writes them
    // and the passing instant is searched among them.
    std::vector<ObstacleState> states;
    if (!obj.motion->IsStatic()) {
      states.reserve(ks.size());
      for (const size_t k : ks) states.push_back(obj.motion->At(rec.t[k]));
    }
    size_t k_view = 0;
    if (contact_t && obj.id == contact_object) {
      k_view = static_cast<size_t>(std::lower_bound(rec.t.begin(), rec.t.end(), *contact_t) -
                                   rec.t.begin());
      k_view = std::min(k_view, n - 1);
    } else if (!states.empty()) {
      double best = 1e300;
      for (size_t j = 0; j < ks.size(); ++j) {
        const double dx = std::abs(rec.p[ks[j]].x() - states[j].p_WO.x());
        if (dx < best) best = dx, k_view = ks[j];
      }
    }
    const ObstacleState at_view = obj.motion->At(obj.motion->IsStatic() ? 0.0 : rec.t[k_view]);
    std::vector<Eigen::Vector3d> world_pts;
    world_pts.reserve(local.size());
    for (const auto& p : local) world_pts.push_back(at_view.q_WO * p + at_view.p_WO);
    if (!first) o << ",\n";
    first = false;
    o << "{\"id\":" << JsonString(obj.id) << ",\"env\":" << (env ? "true" : "false")
      << ",\"view_t\":" << JsonRounded(rec.t[k_view], 4) << ",";
    const bool sphere = obj.shape.type() == Shape::Type::kSphere;
    if (sphere) {  // outlines are circles, exactly
      const Eigen::Vector3d& c = at_view.p_WO;
      o << "\"r\":" << JsonRounded(obj.shape.radius(), 4) << ",\"top_c\":[" << JsonRounded(c.x(), 4)
        << "," << JsonRounded(c.y(), 4) << "],\"side_c\":[" << JsonRounded(c.x(), 4) << ","
        << JsonRounded(c.z(), 4) << "]";
    } else {
      o << JsonOutlines(world_pts);
    }
    const double z_extent = [&] {
      double lo = 1e300, hi = -1e300;
      for (const auto& p : world_pts) lo = std::min(lo, p.z()), hi = std::max(hi, p.z());
      return hi - lo;
    }();
    o << ",\"flat\":" << (z_extent < 0.05 ? "true" : "false");
    if (!(env && env_glb)) o << ",\"shape\":" << JsonShape(obj.shape);
    if (obj.motion->IsStatic()) {
      const ObstacleState st = obj.motion->At(0.0);
      o << ",\"static\":true,\"p\":" << JsonVector(st.p_WO, 4) << ",\"q\":["
        << JsonRounded(st.q_WO.w(), 6) << "," << JsonRounded(st.q_WO.x(), 6) << ","
        << JsonRounded(st.q_WO.y(), 6) << "," << JsonRounded(st.q_WO.z(), 6) << "]";
    } else {
      bool turns = false, vanishes = false;
      for (const ObstacleState& st : states) {
        turns = turns || (!sphere && !st.q_WO.isApprox(states.front().q_WO, 1e-9));
        vanishes = vanishes || !st.present;
      }
      // Positions as x, y, z per instant; orientations only when they change and matter (a
      // turning sphere looks the same, a spinning box does not).
      o << ",\"static\":false,\"p\":[";
      for (size_t k = 0; k < states.size(); ++k)
        o << (k ? "," : "") << JsonRounded(states[k].p_WO.x(), 4) << ","
          << JsonRounded(states[k].p_WO.y(), 4) << "," << JsonRounded(states[k].p_WO.z(), 4);
      o << "]";
      const Eigen::Quaterniond& q0 = states.front().q_WO;
      if (!turns) {
        o << ",\"q\":[" << JsonRounded(q0.w(), 6) << "," << JsonRounded(q0.x(), 6) << ","
          << JsonRounded(q0.y(), 6) << "," << JsonRounded(q0.z(), 6) << "]";
      } else {
        o << ",\"q_series\":[";
        for (size_t k = 0; k < states.size(); ++k) {
          const auto& q = states[k].q_WO;
          o << (k ? "," : "") << JsonRounded(q.w(), 5) << "," << JsonRounded(q.x(), 5) << ","
            << JsonRounded(q.y(), 5) << "," << JsonRounded(q.z(), 5);
        }
        o << "]";
      }
      if (vanishes) {
        o << ",\"present\":[";
        for (size_t k = 0; k < states.size(); ++k)
          o << (k ? "," : "") << (states[k].present ? 1 : 0);
        o << "]";
      }
    }
    o << "}";
  }
  o << "]}}";
  return o.str();
}

void WriteText(const fs::path& file, const std::string& text) {
  AtomicFileWriter w(file.string());
  w.stream() << text;
  w.Commit();
}

unsigned Byte(char c) { return static_cast<unsigned char>(c); }

std::string Base64(const std::string& bytes) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = Byte(bytes[i]) << 16 | Byte(bytes[i + 1]) << 8 | Byte(bytes[i + 2]);
    for (int s = 18; s >= 0; s -= 6) out += kAlphabet[(v >> s) & 63];
  }
  if (i < bytes.size()) {
    unsigned v = Byte(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= Byte(bytes[i + 1]) << 8;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

// The leaderboard from episodes.csv, for a folder whose summary.csv is missing or unreadable:
// the counts and the Wilson interval (the summary's other columns are left out rather than
// approximated).
TextTable SummaryFromEpisodes(const TextTable& episodes) {
  TextTable t;
  t.present = true;
  t.columns = {"policy",           "suite",     "level",        "environment",
               "episodes",         "successes", "success_rate", "success_ci95_low",
               "success_ci95_high"};
  const int cp = Column(episodes, "policy"), cs = Column(episodes, "suite"),
            cl = Column(episodes, "level"), ce = Column(episodes, "environment"),
            cok = Column(episodes, "success");
  if (cp < 0 || cs < 0 || cok < 0) return t;
  std::map<std::vector<std::string>, std::pair<int, int>> groups;
  std::vector<std::vector<std::string>> order;
  for (const auto& row : episodes.rows) {
    std::vector<std::string> key = {row[static_cast<size_t>(cp)], row[static_cast<size_t>(cs)],
                                    cl < 0 ? "-" : row[static_cast<size_t>(cl)],
                                    ce < 0 ? "-" : row[static_cast<size_t>(ce)]};
    auto [it, inserted] = groups.try_emplace(key, 0, 0);
    if (inserted) order.push_back(key);
    ++it->second.first;
    it->second.second += row[static_cast<size_t>(cok)] == "1";
  }
  for (const auto& key : order) {
    const auto [n, k] = groups[key];
    const auto [lo, hi] = WilsonInterval(k, n);
    std::vector<std::string> row = key;
    row.push_back(std::to_string(n));
    row.push_back(std::to_string(k));
    row.push_back(FormatDouble(static_cast<double>(k) / n));
    row.push_back(FormatDouble(lo));
    row.push_back(FormatDouble(hi));
    t.rows.push_back(row);
  }
  return t;
}

}  // namespace

std::vector<std::pair<double, double>> ConvexHull2d(std::vector<std::pair<double, double>> pts) {
  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  auto cross = [](const auto& o, const auto& a, const auto& b) {
    return (a.first - o.first) * (b.second - o.second) -
           (a.second - o.second) * (b.first - o.first);
  };
  std::vector<std::pair<double, double>> hull(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k - 1);
  return hull;
}

ReportDataSummary WriteReportData(const std::string& results_dir, const std::string& out_dir,
                                  const ReportOptions& options) {
  const fs::path in(results_dir);
  if (!fs::is_directory(in))
    throw InputError(results_dir + ": not a folder (expected the --out folder of dodgebench run)");
  if (!fs::exists(in / "episodes.csv") && !fs::exists(in / "summary.csv") &&
      !fs::exists(in / "recordings"))
    throw InputError(results_dir +
                     ": no episodes.csv, summary.csv or recordings/ (not a results folder of "
                     "dodgebench run)");
  ReportDataSummary summary;
  std::vector<std::string>& problems = summary.problems;
  const fs::path data = fs::path(out_dir) / "data";
  fs::create_directories(data);
  // A report written again into the same folder must not keep replays of the last one.
  for (const auto& f : fs::directory_iterator(data)) {
    const std::string name = f.path().filename().string();
    if (f.path().extension() == ".js" &&
        (name.rfind("episode-", 0) == 0 || name.rfind("env-", 0) == 0 || name == "results.js"))
      fs::remove(f.path());
  }

  const TextTable episodes = ReadTextCsv(in / "episodes.csv", &problems);
  TextTable board = ReadTextCsv(in / "summary.csv", &problems);
  bool recomputed = false;
  if (!board.present || board.columns.empty()) {
    board = SummaryFromEpisodes(episodes);
    recomputed = !board.rows.empty();
    if (recomputed)
      problems.push_back(
          "the leaderboard's success rates are recomputed from episodes.csv (summary.csv is "
          "missing or empty); its time, speed and clearance columns are left out");
  } else if (episodes.present) {
    // The two files come from one run: say so when they disagree (an interrupted run leaves
    // the old summary beside new episode rows).
    const TextTable counted = SummaryFromEpisodes(episodes);
    std::map<std::vector<std::string>, std::vector<std::string>> counts;
    for (const auto& r : counted.rows) counts[{r[0], r[1], r[2], r[3]}] = r;
    const int cp = Column(board, "policy"), cs = Column(board, "suite"),
              cl = Column(board, "level"), ce = Column(board, "environment"),
              cn = Column(board, "episodes");
    if (cp >= 0 && cs >= 0 && cl >= 0 && ce >= 0 && cn >= 0) {
      for (const auto& r : board.rows) {
        const auto key =
            std::vector<std::string>{r[static_cast<size_t>(cp)], r[static_cast<size_t>(cs)],
                                     r[static_cast<size_t>(cl)], r[static_cast<size_t>(ce)]};
        const auto it = counts.find(key);
        const std::string have = it == counts.end() ? "0" : it->second[4];
        if (have != r[static_cast<size_t>(cn)]) {
          problems.push_back("summary.csv counts " + r[static_cast<size_t>(cn)] + " episodes of " +
                             key[0] + " on " + key[1] + " but episodes.csv holds " + have +
                             " (files of different runs, or an interrupted one)");
          continue;
        }
        // The same episodes: the successes, the rate and its interval follow from them.
        const char* derived[] = {"successes", "success_rate", "success_ci95_low",
                                 "success_ci95_high"};
        for (size_t d = 0; d < 4 && it != counts.end(); ++d) {
          const int c = Column(board, derived[d]);
          if (c < 0) continue;
          const std::string& cell = r[static_cast<size_t>(c)];
          const auto a = ParseNumber(cell), b = ParseNumber(it->second[5 + d]);
          if (!a || !b || std::abs(*a - *b) > 1e-12)
            problems.push_back("summary.csv gives " + key[0] + " on " + key[1] + " " + derived[d] +
                               " " + cell + " but its episodes in episodes.csv give " +
                               it->second[5 + d] + " (an edited or damaged summary)");
        }
      }
    }
  }
  // Numbers where episodes.csv has numbers (empty where a value may be absent).
  for (const char* name :
       {"scenario_index", "episode", "success", "time_to_finish_s", "duration_s", "max_speed_mps",
        "avg_speed_mps", "path_length_m", "min_clearance_m", "near_misses", "crashes",
        "contact_time_s", "mean_jerk_mps3", "policy_calls"}) {
    const int c = Column(episodes, name);
    if (c < 0) continue;
    const bool may_be_empty =
        std::string(name) == "time_to_finish_s" || std::string(name) == "contact_time_s";
    int bad = 0;
    std::string first;
    for (size_t r = 0; r < episodes.rows.size(); ++r) {
      const std::string& cell = episodes.rows[r][static_cast<size_t>(c)];
      if (cell.empty() && may_be_empty) continue;
      const auto x = ParseNumber(cell);
      if (x && std::isfinite(*x)) continue;
      if (bad++ == 0) first = "row " + std::to_string(r + 1) + ": '" + cell + "'";
    }
    if (bad)
      problems.push_back("episodes.csv column " + std::string(name) + ": " + std::to_string(bad) +
                         " cell(s) not a finite number (the first, " + first +
                         "); the report shows them as they are");
  }
  summary.episodes = static_cast<int>(episodes.rows.size());
  summary.summary_rows = static_cast<int>(board.rows.size());

  const VehicleParams vehicle = HeaderVehicle(episodes.comments, &problems);

  // Recordings, matched to their episode rows.
  std::vector<RecordingRef> refs = FindRecordings(in / "recordings", &problems);
  std::map<std::tuple<std::string, std::string, long, long>, int> row_of;
  {
    const int cp = Column(episodes, "policy"), cs = Column(episodes, "suite"),
              ci = Column(episodes, "scenario_index"), ce = Column(episodes, "episode");
    if (cp >= 0 && cs >= 0 && ci >= 0 && ce >= 0) {
      for (size_t r = 0; r < episodes.rows.size(); ++r) {
        const auto& row = episodes.rows[r];
        const auto i = ParseNumber(row[static_cast<size_t>(ci)]);
        const auto e = ParseNumber(row[static_cast<size_t>(ce)]);
        if (!i || !e) continue;
        row_of[{SafeFileName(row[static_cast<size_t>(cp)]),
                SafeFileName(row[static_cast<size_t>(cs)]), static_cast<long>(*i),
                static_cast<long>(*e)}] = static_cast<int>(r);
      }
    }
  }
  std::vector<RecordingRef> matched;
  for (RecordingRef& r : refs) {
    const auto it = row_of.find({r.policy_dir, r.suite_dir, r.scenario_index, r.episode});
    if (it == row_of.end()) {
      problems.push_back("recording " + fs::relative(r.file, in).string() +
                         " has no row in episodes.csv; left out");
      continue;
    }
    r.row = it->second;
    matched.push_back(r);
  }
  // `run --record` records every episode: when some recordings are there, name the ones that
  // are not (a run stopped between its results row and its recording, files deleted).
  if (!refs.empty()) {
    std::set<int> recorded;
    for (const RecordingRef& r : matched) recorded.insert(r.row);
    std::map<std::pair<std::string, std::string>, std::pair<int, std::string>> missing;
    std::map<std::pair<std::string, std::string>, int> total;
    for (const auto& [key, row] : row_of) {
      const auto group =
          std::make_pair(Cell(episodes, row, "policy"), Cell(episodes, row, "suite"));
      ++total[group];
      if (recorded.count(row)) continue;
      auto& m = missing[group];
      if (m.first++ == 0)
        m.second =
            (fs::path("recordings") / std::get<0>(key) / std::get<1>(key) /
             (std::to_string(std::get<2>(key)) + "_" + std::to_string(std::get<3>(key)) + ".csv"))
                .string();
    }
    for (const auto& [group, m] : missing)
      problems.push_back(group.first + " on " + group.second + ": " + std::to_string(m.first) +
                         " of " + std::to_string(total[group]) +
                         " episodes have no recording (the first: " + m.second + ")");
  }

  // Scenario by scenario, and within one all its policies and episodes: the first recordings
  // kept then include every policy's flight of the same scenarios, to compare side by side.
  std::stable_sort(matched.begin(), matched.end(),
                   [&](const RecordingRef& a, const RecordingRef& b) {
                     return std::tie(a.suite_dir, a.scenario_index, a.episode, a.row) <
                            std::tie(b.suite_dir, b.scenario_index, b.episode, b.row);
                   });
  if (static_cast<int>(matched.size()) > options.max_recordings) {
    problems.push_back(std::to_string(matched.size()) + " recordings; the first " +
                       std::to_string(options.max_recordings) +
                       " are replayed (raise --max-recordings for more)");
    matched.resize(static_cast<size_t>(options.max_recordings));
  }

  // Scenarios: the copy the run kept, else the suite's own (a built-in suite regenerates it).
  std::map<std::pair<std::string, long>, std::optional<Scenario>> scenarios;
  std::map<std::string, std::optional<Suite>> suites;
  auto scenario_of = [&](const RecordingRef& r) -> const std::optional<Scenario>& {
    // Recordings come scenario by scenario: keep only the current one (a hard scene's sampled
    // motions take tens of MB).
    if (!scenarios.count({r.suite_dir, r.scenario_index})) scenarios.clear();
    auto [it, inserted] = scenarios.try_emplace({r.suite_dir, r.scenario_index});
    if (!inserted) return it->second;
    const fs::path kept =
        in / "scenarios" / r.suite_dir / (std::to_string(r.scenario_index) + ".yaml");
    const std::string suite_name = Cell(episodes, r.row, "suite");
    const std::string name = Cell(episodes, r.row, "scenario");
    try {
      if (fs::exists(kept)) {
        it->second = LoadScenario(kept.string());
      } else {
        auto [sit, sinserted] = suites.try_emplace(suite_name);
        if (sinserted && IsSuite(suite_name)) sit->second = LoadSuiteByName(suite_name);
        if (sit->second && static_cast<size_t>(r.scenario_index) < sit->second->size()) {
          Scenario s = SuiteScenario(*sit->second, static_cast<size_t>(r.scenario_index)).scenario;
          if (s.name == name) it->second = std::move(s);
        }
        if (!it->second)
          problems.push_back("scenario " + std::to_string(r.scenario_index) + " of suite " +
                             suite_name + " (" + name + ") is not in the folder (" + kept.string() +
                             ") nor in a built-in suite; its replays show the flight only");
      }
    } catch (const std::exception& e) {
      problems.push_back("scenario " + std::to_string(r.scenario_index) + " of suite " +
                         suite_name + ": " + e.what() + "; its replays show the flight only");
    }
    return it->second;
  };

  std::map<std::string, std::string> env_files;  // mesh file -> data/env-*.js
  std::ostringstream list;
  int k = 0;
  for (const RecordingRef& r : matched) {
    Recording rec;
    try {
      rec = ReadRecording(r.file);
    } catch (const InputError& e) {
      problems.push_back(std::string("recording ") + e.what() + "; left out");
      continue;
    }
    const std::optional<Scenario>& scenario = scenario_of(r);
    if (scenario && scenario->environment && !env_files.count(scenario->environment->file)) {
      const std::string& file = scenario->environment->file;
      if (fs::path(file).extension() == ".glb") {
        std::ifstream f(file, std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(f)),
                                std::istreambuf_iterator<char>());
        const std::string js = "env-" + std::to_string(env_files.size()) + ".js";
        WriteText(data / js, "window.DODGE_ENV = window.DODGE_ENV || {};\nwindow.DODGE_ENV[" +
                                 JsonString("data/" + js) + "] = \"" + Base64(bytes) + "\";\n");
        env_files[file] = "data/" + js;
      }
    }
    const std::string file = "episode-" + std::to_string(k) + ".js";
    WriteText(data / file,
              "window.DODGE_EPISODES = window.DODGE_EPISODES || {};\n"
              "window.DODGE_EPISODES[" +
                  std::to_string(k) +
                  "] = " + EpisodeJson(rec, scenario, vehicle, episodes, r.row, env_files) + ";\n");
    list << (k ? ",\n" : "") << "{\"index\":" << k << ",\"file\":" << JsonString("data/" + file)
         << ",\"row\":" << r.row
         << ",\"recording\":" << JsonString(fs::relative(r.file, in).string())
         << ",\"steps\":" << rec.t.size() << ",\"scene\":" << (scenario ? "true" : "false") << "}";
    ++k;
    if (options.progress) options.progress(k, static_cast<int>(matched.size()));
  }
  summary.recordings = k;

  std::ostringstream o;
  o << "window.DODGE_RESULTS = {\"format\":\"dodgebench-report-data/1\",\n\"generated_by\":"
    << JsonString(options.generated_by)
    << ",\n\"results_dir\":" << JsonString(fs::absolute(in).lexically_normal().string())
    << ",\n\"header\":" << JsonArray(episodes.comments, JsonString)
    << ",\n\"problems\":" << JsonArray(problems, JsonString)
    << ",\n\"summary_recomputed\":" << (recomputed ? "true" : "false")
    << ",\n\"summary\":" << JsonTable(board) << ",\n\"episodes\":" << JsonTable(episodes)
    << ",\n\"recordings\":[" << list.str() << "]};\n";
  WriteText(data / "results.js", o.str());
  return summary;
}

}  // namespace dodge
