#include "dodge/evaluation/dodgedrone.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "dodge/evaluation/csv.h"
#include "dodge/physics/errors.h"
#include "dodge/yaml/yaml_reader.h"

namespace dodge {

namespace {

namespace fs = std::filesystem;

constexpr double kRecordedStep = 0.02;  // s per trajectory row, as DodgeDrone recorded them
constexpr double kRemoved = 1000.0;     // DodgeDrone's "not in the world" coordinate

std::string ReadWholeFile(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file + ": cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Splits text into lines (\n or \r\n); a missing final newline is fine.
std::vector<std::string_view> Lines(const std::string& text) {
  std::vector<std::string_view> out;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    out.push_back(line);
    start = end + 1;
  }
  return out;
}

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> Fields(std::string_view line) {
  std::vector<std::string_view> out;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    out.push_back(
        Trim(line.substr(start, comma == std::string_view::npos ? line.npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

double ParseNumber(std::string_view cell, const std::string& where, const char* column) {
  const char* first = cell.data();
  const char* last = cell.data() + cell.size();
  if (first != last && *first == '+') ++first;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(first, last, v);
  if (cell.empty() || ec != std::errc() || end != last) {
    throw InputError(where + ": column '" + column + "': expected a number, found '" +
                     std::string(cell) + "'");
  }
  if (!std::isfinite(v)) {
    throw InputError(where + ": column '" + column + "': expected a finite number, found '" +
                     std::string(cell) + "'");
  }
  return v;
}

Eigen::Quaterniond UnitQuaternion(const Eigen::Vector4d& wxyz, const std::string& where) {
  if (std::abs(wxyz.norm() - 1.0) > 1e-3) {
    throw InputError(where + ": expected a unit quaternion (w, x, y, z), found length " +
                     FormatDouble(wxyz.norm()));
  }
  return Eigen::Quaterniond(wxyz(0), wxyz(1), wxyz(2), wxyz(3));
}

bool IsRemoved(const Eigen::Vector3d& p) {
  return p.x() == kRemoved && p.y() == kRemoved && p.z() == kRemoved;
}

std::vector<ObstacleSpec> ReadStatic(const std::string& file) {
  static const char* kColumns[] = {"prefab", "x",  "y",  "z",  "qw", "qx",
                                   "qy",     "qz", "sx", "sy", "sz"};
  std::vector<ObstacleSpec> out;
  const std::string text = ReadWholeFile(file);
  const auto lines = Lines(text);
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string where = file + ":" + std::to_string(i + 1);
    if (Trim(lines[i]).empty()) {
      // Only trailing blank lines are tolerated.
      for (size_t j = i; j < lines.size(); ++j) {
        if (!Trim(lines[j]).empty())
          throw InputError(where + ": empty line in the middle of the file");
      }
      break;
    }
    const auto f = Fields(lines[i]);
    if (f.size() != 11) {
      throw InputError(where +
                       ": expected 11 fields (prefab, x, y, z, qw, qx, qy, qz, sx, sy, "
                       "sz), found " +
                       std::to_string(f.size()));
    }
    double v[11];
    for (int c = 1; c < 11; ++c) v[c] = ParseNumber(f[static_cast<size_t>(c)], where, kColumns[c]);
    const Eigen::Vector3d p(v[1], v[2], v[3]);
    if (IsRemoved(p)) continue;
    if (!(v[8] > 0.0)) {
      throw InputError(where +
                       ": column 'sx': expected a positive scale (the diameter, m), found " +
                       std::string(f[8]));
    }
    ObstacleSpec o{
        "static_" + std::to_string(out.size() + 1), Shape::Sphere(v[8] / 2.0), "", {}, {}, nullptr};
    o.motion_spec.type = MotionSpec::Type::kStatic;
    o.motion_spec.position = p;
    o.motion_spec.orientation = UnitQuaternion(Eigen::Vector4d(v[4], v[5], v[6], v[7]), where);
    o.motion = MakeMotion(o.motion_spec, where);
    out.push_back(std::move(o));
  }
  return out;
}

std::vector<PoseSample> ReadTrajectory(const std::string& file, double row_step) {
  static const char* kColumns[] = {"t", "x", "y", "z", "qw", "qx", "qy", "qz"};
  const std::string text = ReadWholeFile(file);
  const auto lines = Lines(text);
  std::vector<PoseSample> rows;
  rows.reserve(lines.size());
  bool trailing_blank = false;
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string_view line = Trim(lines[i]);
    const std::string where = file + ":" + std::to_string(i + 1);
    if (line.empty()) {
      trailing_blank = true;
      continue;
    }
    if (trailing_blank) throw InputError(where + ": row after an empty line");
    if (line.front() == '#') {
      if (!rows.empty()) throw InputError(where + ": '#' line after the first row");
      continue;
    }
    const auto f = Fields(line);
    if (f.size() != 8) {
      throw InputError(where + ": expected 8 fields (t, x, y, z, qw, qx, qy, qz), found " +
                       std::to_string(f.size()));
    }
    double v[8];
    for (int c = 0; c < 8; ++c) v[c] = ParseNumber(f[static_cast<size_t>(c)], where, kColumns[c]);
    PoseSample s;
    s.t = static_cast<double>(rows.size()) * row_step;
    s.p_WO = Eigen::Vector3d(v[1], v[2], v[3]);
    s.q_WO = UnitQuaternion(Eigen::Vector4d(v[4], v[5], v[6], v[7]), where);
    s.present = !IsRemoved(s.p_WO);
    rows.push_back(s);
  }
  if (rows.empty()) throw InputError(file + ": no trajectory rows");
  return rows;
}

std::vector<ObstacleSpec> ReadDynamic(const std::string& dir,
                                      const DodgeDroneImportOptions& options) {
  const std::string file = (fs::path(dir) / "dynamic_obstacles.yaml").string();
  YamlFields f(YamlFields::LoadFile(file), file);
  const double n_value = f.Number("N");
  if (!(n_value >= 0.0 && n_value == std::floor(n_value) && n_value < 1e6)) {
    f.Fail("N", "a whole number of dynamic obstacles", FormatDouble(n_value));
  }
  const long n = static_cast<long>(n_value);
  const double step =
      options.playback == DodgeDronePlayback::kRos ? kRecordedStep / 2.0 : kRecordedStep;
  std::vector<ObstacleSpec> out;
  for (long k = 1; k <= n; ++k) {
    const std::string key = "Object" + std::to_string(k);
    if (!f.Has(key))
      f.Fail(key, "Object1 .. Object" + std::to_string(n) + " (N: " + std::to_string(n) + ")",
             "no " + key);
    YamlFields o = f.Map(key);
    const Eigen::Vector3d scale = o.Vector<3>("scale");
    if (!(scale(0) > 0.0))
      o.Fail("scale", "a positive scale (the diameter, m)", FormatDouble(scale(0)));
    o.Vector<3>("position");
    o.Vector<4>("rotation");
    o.String("prefab", "");
    o.Raw("loop");  // never read by DodgeDrone either
    const std::string stem = o.String("csvtraj");
    const std::string traj = (fs::path(dir) / "csvtrajs" / (stem + ".csv")).string();
    if (!fs::exists(traj))
      o.Fail("csvtraj", "a trajectory file csvtrajs/" + stem + ".csv", "no such file");
    ObstacleSpec spec{key, Shape::Sphere(scale(0) / 2.0), "", {}, {}, nullptr};
    MotionSpec& m = spec.motion_spec;
    m.type = MotionSpec::Type::kSamples;
    m.rows = ReadTrajectory(traj, step);
    m.ends = SampleEnds::kPingPong;
    m.time_offset = static_cast<double>(options.start_step) * step;
    // Orientation for rows: the first row's, so constant-attitude recordings store it once.
    m.orientation = m.rows.front().q_WO;
    spec.motion = MakeMotion(m, traj);
    out.push_back(std::move(spec));
  }
  return out;
}

}  // namespace

bool IsDodgeDroneScene(const std::string& dir) {
  return fs::is_regular_file(fs::path(dir) / "static_obstacles.csv");
}

Scenario ImportDodgeDrone(const std::string& dir, const DodgeDroneImportOptions& options) {
  if (!fs::is_directory(dir)) throw InputError(dir + ": not a folder");
  if (!IsDodgeDroneScene(dir)) {
    throw InputError(dir +
                     ": not a DodgeDrone scene (no static_obstacles.csv; a suite folder "
                     "has <level>/environment_<N>/ folders)");
  }
  if (options.start_step < 0) throw InputError("start step: expected a number >= 0");
  Scenario s;
  const fs::path path = fs::absolute(dir).lexically_normal();
  const std::string leaf = (path.has_filename() ? path : path.parent_path()).filename().string();
  const std::string parent =
      (path.has_filename() ? path : path.parent_path()).parent_path().filename().string();
  s.name = parent.empty() ? leaf : parent + "/" + leaf;
  s.source = dir;
  s.bounds = AxisBox{Eigen::Vector3d(-5, -10, 0), Eigen::Vector3d(65, 10, 10)};
  s.start = options.start;
  s.goal_x = 60.0;
  s.time_limit = 30.0;
  s.provenance["imported_from"] = "DodgeDrone scene " + s.name;
  s.provenance["playback"] = options.playback == DodgeDronePlayback::kRos
                                 ? "ros (one trajectory row per 0.01 s)"
                                 : "recorded (one trajectory row per 0.02 s)";
  if (options.start_step != 0) s.provenance["start_step"] = std::to_string(options.start_step);
  const bool has_dynamic = fs::exists(fs::path(dir) / "dynamic_obstacles.yaml");
  if (has_dynamic) s.obstacles = ReadDynamic(dir, options);
  for (ObstacleSpec& o : ReadStatic((fs::path(dir) / "static_obstacles.csv").string())) {
    s.obstacles.push_back(std::move(o));
  }
  return s;
}

std::vector<DodgeDroneSceneDir> FindDodgeDroneScenes(const std::string& root) {
  if (!fs::is_directory(root)) throw InputError(root + ": not a folder");
  std::vector<DodgeDroneSceneDir> out;
  // What the folder holds, for the message when it holds no scene.
  std::vector<std::string> entries;
  std::vector<std::string> without_csv;  // <level>/environment_<N> folders lacking the file
  for (const auto& level : fs::directory_iterator(root)) {
    entries.push_back(level.path().filename().string() + (level.is_directory() ? "/" : ""));
    if (!level.is_directory()) continue;
    for (const auto& env : fs::directory_iterator(level.path())) {
      const std::string name = env.path().filename().string();
      const std::string prefix = "environment_";
      if (!env.is_directory() || name.rfind(prefix, 0) != 0) continue;
      int n = 0;
      const char* first = name.data() + prefix.size();
      const auto [end, ec] = std::from_chars(first, name.data() + name.size(), n);
      if (ec != std::errc() || end != name.data() + name.size()) continue;
      if (!IsDodgeDroneScene(env.path().string())) {
        without_csv.push_back(level.path().filename().string() + "/" + name);
        continue;
      }
      out.push_back({level.path().filename().string(), n, env.path().string()});
    }
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    return a.level != b.level ? a.level < b.level : a.environment < b.environment;
  });
  if (out.empty()) {
    // Lists at most a few names: a wrong folder may hold thousands of files.
    const auto list = [](std::vector<std::string> names) {
      std::sort(names.begin(), names.end());
      constexpr size_t kShown = 5;
      std::string text;
      for (size_t i = 0; i < names.size() && i < kShown; ++i) text += (i ? ", " : "") + names[i];
      if (names.size() > kShown) text += " and " + std::to_string(names.size() - kShown) + " more";
      return text;
    };
    std::string found;
    if (!without_csv.empty())
      found = "found " + list(without_csv) + " without static_obstacles.csv";
    else if (entries.empty())
      found = "the folder is empty";
    else
      found = "found no <level>/environment_<N>/ folder among " + list(entries);
    throw InputError(root + ": expected a DodgeDrone scene or a suite of them, found neither: no " +
                     (fs::path(root) / "static_obstacles.csv").string() +
                     ", and no <level>/environment_<N>/static_obstacles.csv inside (" + found +
                     ")");
  }
  return out;
}

namespace {

bool ExactRecording(const MotionSpec& m) {
  if (m.type != MotionSpec::Type::kSamples || m.ends != SampleEnds::kPingPong ||
      m.time_offset != 0.0)
    return false;
  for (size_t k = 0; k < m.rows.size(); ++k) {
    if (m.rows[k].t != static_cast<double>(k) * kRecordedStep) return false;
  }
  return true;
}

std::string Q(const Eigen::Quaterniond& q) {
  return FormatDouble(q.w()) + ", " + FormatDouble(q.x()) + ", " + FormatDouble(q.y()) + ", " +
         FormatDouble(q.z());
}

}  // namespace

DodgeDroneExportReport ExportDodgeDrone(const Scenario& s, const std::string& dir) {
  if (s.environment) {
    throw InputError("scenario '" + s.name +
                     "': DodgeDrone scenes are open field; the environment '" +
                     (s.environment->name.empty() ? s.environment->file : s.environment->name) +
                     "' cannot be exported");
  }
  for (const ObstacleSpec& o : s.obstacles) {
    if (o.shape.type() != Shape::Type::kSphere) {
      throw InputError("scenario '" + s.name + "': obstacle '" + o.id + "' is a " +
                       o.shape.type_name() + "; DodgeDrone's format has spheres only");
    }
  }
  fs::create_directories(fs::path(dir) / "csvtrajs");
  DodgeDroneExportReport report;
  std::string statics;
  std::map<std::string, std::string> objects;  // sorted as strings, like DodgeDrone's files
  for (const ObstacleSpec& o : s.obstacles) {
    const MotionSpec& m = o.motion_spec;
    const std::string scale = FormatDouble(2.0 * o.shape.radius());
    if (m.type == MotionSpec::Type::kStatic) {
      statics += std::string(statics.empty() ? "" : "\n") + "rpg_box01, " +
                 FormatDouble(m.position.x()) + ", " + FormatDouble(m.position.y()) + ", " +
                 FormatDouble(m.position.z()) + ", " + Q(m.orientation) + ", " + scale + ", " +
                 scale + ", " + scale;
      ++report.static_obstacles;
      continue;
    }
    ++report.dynamic_obstacles;
    const std::string key = "Object" + std::to_string(report.dynamic_obstacles);
    const std::string stem = "traj_" + std::to_string(report.dynamic_obstacles);
    std::vector<PoseSample> rows;
    if (ExactRecording(m)) {
      rows = m.rows;
    } else {
      report.resampled.push_back(o.id);
      const long n = static_cast<long>(std::floor(s.time_limit / kRecordedStep + 1e-9)) + 1;
      for (long k = 0; k < n; ++k) {
        const double t = static_cast<double>(k) * kRecordedStep;
        const ObstacleState st = o.motion->At(t);
        rows.push_back({t, st.p_WO, st.q_WO, st.present});
      }
    }
    AtomicFileWriter w((fs::path(dir) / "csvtrajs" / (stem + ".csv")).string());
    w.stream() << "# t, x, y, z, qw, qx, qy, qz\n";
    for (const PoseSample& r : rows) {
      const Eigen::Vector3d p = r.present ? r.p_WO : Eigen::Vector3d::Constant(kRemoved);
      w.stream() << FormatDouble(r.t) << ',' << FormatDouble(p.x()) << ',' << FormatDouble(p.y())
                 << ',' << FormatDouble(p.z()) << ',' << FormatDouble(r.q_WO.w()) << ','
                 << FormatDouble(r.q_WO.x()) << ',' << FormatDouble(r.q_WO.y()) << ','
                 << FormatDouble(r.q_WO.z()) << '\n';
    }
    w.Commit();
    const PoseSample& first = rows.front();
    const Eigen::Vector3d p0 = first.present ? first.p_WO : Eigen::Vector3d::Constant(kRemoved);
    std::ostringstream y;
    y << key << ":\n  csvtraj: " << stem << "\n  loop: false\n  position:\n";
    for (int i = 0; i < 3; ++i) y << "  - " << FormatDouble(p0(i)) << "\n";
    y << "  prefab: rpg_box01\n  rotation:\n";
    for (double c : {first.q_WO.w(), first.q_WO.x(), first.q_WO.y(), first.q_WO.z()})
      y << "  - " << FormatDouble(c) << "\n";
    y << "  scale:\n";
    for (int i = 0; i < 3; ++i) y << "  - " << scale << "\n";
    objects[key] = y.str();
  }
  {
    AtomicFileWriter w((fs::path(dir) / "static_obstacles.csv").string());
    w.stream() << statics;  // no trailing newline, like DodgeDrone's files
    w.Commit();
  }
  {
    AtomicFileWriter w((fs::path(dir) / "dynamic_obstacles.yaml").string());
    w.stream() << "N: " << report.dynamic_obstacles << "\n";
    for (const auto& [key, text] : objects) w.stream() << text;
    w.Commit();
  }
  return report;
}

}  // namespace dodge
