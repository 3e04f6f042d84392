#include "dodge/evaluation/generator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>
#include <numeric>

#include "dodge/evaluation/csv.h"
#include "dodge/evaluation/random.h"
#include "dodge/physics/errors.h"
#include "dodge/yaml/yaml_reader.h"
#include "environment_clearance.h"

namespace dodge {

namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

// The physical ranges of a level's numbers (as for scenario files, docs/formats.md): nothing
// absurd reaches the generator, and no level asks for more obstacles than a world can hold.
constexpr double kMaxCoordinate = 1e5;    // m: placement boxes, exclusion zones
constexpr double kMaxRate = 1e3;          // m/s, m/s^2, deg/s: velocities, accelerations, spin
constexpr double kMaxAngle = 1e4;         // deg: attitudes
constexpr double kMaxSize = 1e4;          // m: scales, amplitudes
constexpr double kMaxTime = 1e5;          // s: launch times, periods
constexpr double kMaxDensity = 10;        // objects per m^2
constexpr size_t kMaxObstacles = 100000;  // per group

[[noreturn]] void OutOfRange(YamlFields* f, const std::string& key, double lo, double hi,
                             const std::string& unit, double found) {
  f->Fail(key, "numbers in [" + FormatDouble(lo) + ", " + FormatDouble(hi) + "] (" + unit + ")",
          FormatDouble(found));
}

Box6 ReadBox6(YamlFields* f, const std::string& key, const Box6& fallback, bool positive_extent,
              double max_abs, const std::string& unit) {
  if (!f->Has(key)) return fallback;
  const std::vector<double> v = f->Numbers(key, 6);
  for (double x : v)
    if (!(std::abs(x) <= max_abs)) OutOfRange(f, key, -max_abs, max_abs, unit, x);
  Box6 b{};
  std::copy(v.begin(), v.end(), b.begin());
  for (int i = 0; i < 3; ++i) {
    const double lo = b[static_cast<size_t>(2 * i)], hi = b[static_cast<size_t>(2 * i + 1)];
    if (!(lo <= hi))
      f->Fail(key, "[min_x, max_x, min_y, max_y, min_z, max_z] with min <= max", "min > max");
    if (positive_extent && i < 2 && !(hi > lo))
      f->Fail(key, "a box with a positive x-y area", "a flat box");
  }
  return b;
}

std::array<double, 2> ReadRange(YamlFields* f, const std::string& key,
                                const std::array<double, 2>& fallback, bool positive, double max,
                                const std::string& unit) {
  if (!f->Has(key)) return fallback;
  const std::vector<double> v = f->Numbers(key, 2);
  for (double x : v)
    if (!(std::abs(x) <= max)) OutOfRange(f, key, -max, max, unit, x);
  if (!(v[0] <= v[1])) f->Fail(key, "[min, max] with min <= max", "min > max");
  if (positive && !(v[0] > 0.0)) f->Fail(key, "positive values", FormatDouble(v[0]));
  return {v[0], v[1]};
}

// The group keys DodgeDrone's generator understands, with its global values as defaults.
void ReadDodgeDroneGroupKeys(YamlFields* g, const ObstacleGroup& defaults, ObstacleGroup* out) {
  out->density = g->Has("density") ? g->Number("density") : defaults.density;
  if (!(out->density >= 0.0 && out->density <= kMaxDensity))
    g->Fail("density", "a density in [0, " + FormatDouble(kMaxDensity) + "] (objects per m^2)",
            FormatDouble(out->density));
  out->scale = ReadRange(g, "scale", defaults.scale, true, kMaxSize, "m");
  out->pos_bb = ReadBox6(g, "pos_bb", defaults.pos_bb, true, kMaxCoordinate, "m");
  out->vel_bb = ReadBox6(g, "vel_bb", defaults.vel_bb, false, kMaxRate, "m/s");
  out->acc_bb = ReadBox6(g, "acc_bb", defaults.acc_bb, false, kMaxRate, "m/s^2");
  out->att_bb = ReadBox6(g, "att_bb", defaults.att_bb, false, kMaxAngle, "deg");
  out->omega_bb = ReadBox6(g, "omega_bb", defaults.omega_bb, false, kMaxRate, "deg/s");
  out->angacc_bb = ReadBox6(g, "angacc_bb", defaults.angacc_bb, false, kMaxRate, "deg/s^2");
  if (out->Count() > kMaxObstacles)
    g->Fail("density",
            "at most " + std::to_string(kMaxObstacles) + " obstacles in the group's pos_bb",
            std::to_string(out->Count()));
  g->String("prefab_name", "");  // DodgeDrone's Unity prefab: always a sphere here
}

std::string ReadTrajType(YamlFields* g) {
  const std::string code = g->String("traj_type");
  bool ok = code.size() == 6;
  for (char c : code) ok = ok && (c == '0' || c == 'c' || c == 'r');
  if (!ok)
    g->Fail("traj_type",
            "6 characters from '0', 'c', 'r' (position, attitude, velocity, "
            "angular rate, acceleration, angular acceleration)",
            "'" + code + "'");
  if (code[0] == '0' || code[0] == 'r')
    g->Fail("traj_type", "'c' for the position (a start point held, then integrated)",
            "'" + code + "'");
  return code;
}

}  // namespace

size_t ObstacleGroup::Count() const {
  const double area = (pos_bb[1] - pos_bb[0]) * (pos_bb[3] - pos_bb[2]);
  return static_cast<size_t>(std::ceil(area * density));
}

namespace {

LevelConfig ParseLevel(const std::string& file) {
  YamlFields f(YamlFields::LoadFile(file), file);
  LevelConfig level;
  level.source = file;
  const bool ours = f.Has("format");
  if (ours) f.RequireFormat("dodgebench-level/1");
  level.name = ours ? f.String("name") : std::filesystem::path(file).stem().string();
  if (ours) level.description = f.String("description", "");
  level.dt = f.Number("dt", 0.02);
  level.max_time = f.Number("max_time", 30.0);
  if (!(level.dt > 0.0 && level.dt <= 1.0))
    f.Fail("dt", "a step in (0, 1] (s)", FormatDouble(level.dt));
  if (!(level.max_time >= level.dt && level.max_time <= 3600))
    f.Fail("max_time", "a time in [dt, 3600] (s)", FormatDouble(level.max_time));
  ObstacleGroup defaults;
  defaults.pos_bb = {0, 60, -10, 10, 0, 10};
  ReadDodgeDroneGroupKeys(&f, ObstacleGroup(defaults), &defaults);
  if (f.Has("exclusion_zone")) {
    const YAML::Node zones = f.Raw("exclusion_zone");
    if (!zones.IsSequence()) f.Fail("exclusion_zone", "a list of boxes", DescribeYaml(zones));
    for (size_t i = 0; i < zones.size(); ++i) {
      YAML::Node holder;
      holder["zone"] = zones[i];
      YamlFields z(holder, file, "exclusion_zone[" + std::to_string(i) + "]");
      level.exclusion_zones.push_back(ReadBox6(&z, "zone", {}, false, kMaxCoordinate, "m"));
    }
  }
  const std::string placement = f.String("placement", ours ? "resample" : "dodgedrone");
  if (placement == "dodgedrone")
    level.placement = Placement::kDodgeDrone;
  else if (placement != "resample")
    f.Fail("placement", "'resample' or 'dodgedrone'", "'" + placement + "'");

  if (ours) {
    if (f.Has("start")) {
      const std::string start = f.String("start");
      if (start == "dodgedrone_training")
        level.start = DodgeDroneTrainingStart();
      else if (start != "dodgedrone_evaluation")
        f.Fail("start", "'dodgedrone_evaluation' or 'dodgedrone_training'", "'" + start + "'");
    }
    for (YamlFields& g : f.MapList("groups")) {
      ObstacleGroup group;
      group.name = g.String("name");
      ReadDodgeDroneGroupKeys(&g, defaults, &group);
      if (g.Has("count")) {
        // A count instead of a density: stored as the density that gives exactly this count.
        const double count = g.Number("count");
        if (!(count >= 0 && count == std::floor(count) &&
              count <= static_cast<double>(kMaxObstacles)))
          g.Fail("count", "a whole number in [0, " + std::to_string(kMaxObstacles) + "]",
                 FormatDouble(count));
        const double area =
            (group.pos_bb[1] - group.pos_bb[0]) * (group.pos_bb[3] - group.pos_bb[2]);
        group.density = count / area;
        while (group.Count() > static_cast<size_t>(count))
          group.density = std::nextafter(group.density, 0.0);
      }
      const std::string kind = g.String("motion", "dodgedrone");
      if (kind == "dodgedrone") {
        group.traj_type = ReadTrajType(&g);
      } else if (kind == "ballistic") {
        group.kind = ObstacleGroup::Kind::kBallistic;
        group.launch_time = ReadRange(&g, "launch_time", {0.0, 0.0}, false, kMaxTime, "s");
        if (group.launch_time[0] < 0)
          g.Fail("launch_time", "times >= 0 (s)", FormatDouble(group.launch_time[0]));
      } else if (kind == "periodic") {
        group.kind = ObstacleGroup::Kind::kPeriodic;
        group.amplitude = ReadRange(&g, "amplitude", {0.0, 0.0}, true, kMaxSize, "m");
        group.period = ReadRange(&g, "period", {1.0, 1.0}, true, kMaxTime, "s");
      } else {
        g.Fail("motion", "dodgedrone, ballistic or periodic", "'" + kind + "'");
      }
      g.Finish();
      level.groups.push_back(group);
    }
  } else {
    // DodgeDrone's file: every mapping is a group, in file order.
    const YAML::Node root = YamlFields::LoadFile(file);
    for (const auto& kv : root) {
      if (!kv.second.IsMap()) continue;
      ObstacleGroup group;
      group.name = kv.first.Scalar();
      YamlFields g = f.Map(group.name);
      ReadDodgeDroneGroupKeys(&g, defaults, &group);
      group.traj_type = ReadTrajType(&g);
      g.Finish();
      level.groups.push_back(group);
    }
  }
  f.Finish();
  if (level.groups.empty()) throw InputError(file + ": no obstacle groups");
  return level;
}

}  // namespace

LevelConfig LoadLevel(const std::string& file) {
  // A suite generates each of its scenarios from the same level file: parsed once per content.
  // The file is read every time (so the cache is never stale), and the key is its whole content.
  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const std::string key = file + '\n' + bytes;
  static std::mutex mutex;
  static std::map<std::string, LevelConfig> cache;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    const auto hit = cache.find(key);
    if (hit != cache.end()) return hit->second;
  }
  LevelConfig level = ParseLevel(file);
  const std::lock_guard<std::mutex> lock(mutex);
  return cache.emplace(key, std::move(level)).first->second;
}

LevelConfig LoadLevelByName(const std::string& name_or_file) {
  if (name_or_file.find('/') == std::string::npos && name_or_file.find('.') == std::string::npos) {
    const std::string file = AssetDir() + "/levels/" + name_or_file + ".yaml";
    if (!std::filesystem::exists(file)) {
      throw InputError("level '" + name_or_file +
                       "': expected easy, medium, hard or a level file (no " + file + ")");
    }
    return LoadLevel(file);
  }
  return LoadLevel(name_or_file);
}

namespace {

double Draw(Rng* rng, const Box6& b, int axis) {
  return rng->Uniform(b[static_cast<size_t>(2 * axis)], b[static_cast<size_t>(2 * axis + 1)]);
}

Eigen::Vector3d DrawVec(Rng* rng, const Box6& b) {
  const double x = Draw(rng, b, 0);
  const double y = Draw(rng, b, 1);
  const double z = Draw(rng, b, 2);
  return {x, y, z};
}

bool InBox(const Eigen::Vector3d& p, const Box6& b) {
  return p.x() >= b[0] && p.x() <= b[1] && p.y() >= b[2] && p.y() <= b[3] && p.z() >= b[4] &&
         p.z() <= b[5];
}

double BoxDistance(const Eigen::Vector3d& p, const Box6& b) {
  Eigen::Vector3d d;
  for (int i = 0; i < 3; ++i) {
    const double lo = b[static_cast<size_t>(2 * i)], hi = b[static_cast<size_t>(2 * i + 1)];
    d(i) = std::max({lo - p(i), 0.0, p(i) - hi});
  }
  return d.norm();
}

// Euler angles (degrees) as roll about x, pitch about y, yaw about z: R = Rz Ry Rx.
Eigen::Quaterniond FromEuler(const Eigen::Vector3d& deg) {
  const Eigen::Vector3d r = deg * kDegree;
  return Eigen::Quaterniond(Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX()));
}

struct Candidate {
  double radius = 0.0;
  MotionSpec motion;
  std::vector<Eigen::Vector3d> path;  // centre samples covering the motion (for placement)
};

// DodgeDrone's group model for one object. Without `rows`, only what placement reads (radius,
// path, motion type): most draws in a crowded world are rejected, and a sampled motion's rows
// were most of a draw's cost; the placed draw is then made again with its rows (the same numbers
// from the same seed: the path does not depend on `rows`).
Candidate DrawDodgeDrone(const ObstacleGroup& g, const LevelConfig& level, Rng* rng, bool rows) {
  Candidate c;
  c.radius = rng->Uniform(g.scale[0], g.scale[1]) / 2.0;
  const std::string& code = g.traj_type;
  auto draw = [&](char mode, const Box6& b) -> Eigen::Vector3d {
    return mode == '0' ? Eigen::Vector3d::Zero() : DrawVec(rng, b);
  };
  Eigen::Vector3d p = DrawVec(rng, g.pos_bb);
  Eigen::Vector3d euler = draw(code[1], g.att_bb);
  Eigen::Vector3d v = draw(code[2], g.vel_bb);
  Eigen::Vector3d omega = draw(code[3], g.omega_bb);
  Eigen::Vector3d a = draw(code[4], g.acc_bb);
  Eigen::Vector3d alpha = draw(code[5], g.angacc_bb);
  if (code.substr(2) == "0000") {
    c.motion.type = MotionSpec::Type::kStatic;
    c.motion.position = p;
    if (rows) c.motion.orientation = FromEuler(euler);
    c.path = {p};
    return c;
  }
  c.motion.type = MotionSpec::Type::kSamples;
  c.motion.ends = SampleEnds::kPingPong;
  if (rows) c.motion.orientation = FromEuler(euler);
  Eigen::Vector3d last_euler = euler;
  const long steps = static_cast<long>(std::floor(level.max_time / level.dt + 1e-9));
  for (long k = 0; k <= steps; ++k) {
    if (!InBox(p, g.pos_bb)) break;  // cut at the first sample outside the group box
    if (rows) {
      PoseSample s;
      s.t = static_cast<double>(k) * level.dt;
      s.p_WO = p;
      // The same angles as the last row's, bit for bit (-0 and +0 differ in their sines), give
      // its attitude: a constant-velocity object keeps one for all its rows.
      const bool same = k > 0 && std::memcmp(euler.data(), last_euler.data(), sizeof euler) == 0;
      s.q_WO = same ? c.motion.rows.back().q_WO : FromEuler(euler);
      last_euler = euler;
      c.motion.rows.push_back(s);
    }
    c.path.push_back(p);
    omega += alpha * level.dt;
    v += a * level.dt;
    if (rows) euler += omega * level.dt;  // the path does not depend on it
    p += v * level.dt;
    // 'r': a fresh draw for the next step.
    if (code[2] == 'r') v = DrawVec(rng, g.vel_bb);
    if (code[3] == 'r') omega = DrawVec(rng, g.omega_bb);
    if (code[4] == 'r') a = DrawVec(rng, g.acc_bb);
    if (code[5] == 'r') alpha = DrawVec(rng, g.angacc_bb);
  }
  return c;
}

Candidate DrawBallistic(const ObstacleGroup& g, const LevelConfig& level, Rng* rng) {
  Candidate c;
  c.radius = rng->Uniform(g.scale[0], g.scale[1]) / 2.0;
  const bool from_left = rng->Uniform01() < 0.5;  // +y side, thrown toward -y
  const double x = Draw(rng, g.pos_bb, 0);
  const double z = Draw(rng, g.pos_bb, 2);
  const Eigen::Vector3d v = DrawVec(rng, g.vel_bb);
  const double launch = rng->Uniform(g.launch_time[0], g.launch_time[1]);
  MotionSpec& m = c.motion;
  m.type = MotionSpec::Type::kBallistic;
  m.position = Eigen::Vector3d(x, from_left ? g.pos_bb[3] : g.pos_bb[2], z);
  m.velocity = Eigen::Vector3d(v.x(), (from_left ? -1.0 : 1.0) * std::abs(v.y()), v.z());
  m.launch_time = launch;
  m.absent_before_launch = true;
  m.bounce = Eigen::Vector2d(c.radius, 0.5);  // on the floor z = 0
  const MotionPtr motion = MakeMotion(m, "ballistic group");
  // Placement samples: the flight while inside the group box (after that it only leaves).
  for (double t = launch; t <= level.max_time; t += level.dt) {
    const ObstacleState s = motion->At(t);
    if (!InBox(s.p_WO, g.pos_bb) && t > launch) break;
    c.path.push_back(s.p_WO);
  }
  return c;
}

Candidate DrawPeriodic(const ObstacleGroup& g, Rng* rng) {
  Candidate c;
  c.radius = rng->Uniform(g.scale[0], g.scale[1]) / 2.0;
  const Eigen::Vector3d centre = DrawVec(rng, g.pos_bb);
  const double amplitude = rng->Uniform(g.amplitude[0], g.amplitude[1]);
  const double period = rng->Uniform(g.period[0], g.period[1]);
  const double phase = rng->Uniform(0.0, 2.0 * 3.14159265358979323846);
  MotionSpec& m = c.motion;
  m.type = MotionSpec::Type::kPeriodic;
  m.position = centre;
  m.amplitude = Eigen::Vector3d(0.0, amplitude, 0.0);
  m.angular_frequency = Eigen::Vector3d(0.0, 2.0 * 3.14159265358979323846 / period, 0.0);
  m.phase = Eigen::Vector3d(0.0, phase, 0.0);
  // Its whole path is the segment centre +- amplitude along y.
  for (int k = 0; k <= 64; ++k) {
    c.path.push_back(centre + Eigen::Vector3d(0.0, amplitude * (2.0 * k / 64.0 - 1.0), 0.0));
  }
  return c;
}

// Clear of every exclusion zone and the environment along the whole path: with L the longest
// step, distance >= r + L / 2 at every sample covers the segments in between.
bool Clear(const Candidate& c, const LevelConfig& level, const EnvironmentClearance& env) {
  double step = 0.0;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (size_t k = 0; k < c.path.size(); ++k) {
    if (k > 0) step = std::max(step, (c.path[k] - c.path[k - 1]).norm());
    lo = lo.cwiseMin(c.path[k]);
    hi = hi.cwiseMax(c.path[k]);
  }
  const double need = c.radius + step / 2.0;
  // Only the zones that the path's box does not clear by more than `need` along some axis: a
  // point's gap to the zone along that axis is then above `need` too (rounding is monotone),
  // and BoxDistance is at least that gap, so the skipped tests would all have passed. The same
  // holds for one point's own gaps, which spare most BoxDistance calls.
  std::vector<const Box6*> zones;
  auto axis_gap = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Box6& z) {
    double gap = -1e300;  // largest of the gaps of [a, b] to the zone along each axis
    for (int i = 0; i < 3; ++i)
      gap = std::max(
          {gap, z[static_cast<size_t>(2 * i)] - b(i), a(i) - z[static_cast<size_t>(2 * i + 1)]});
    return gap;
  };
  for (const Box6& zone : level.exclusion_zones)
    if (!(axis_gap(lo, hi, zone) > need)) zones.push_back(&zone);
  for (const Eigen::Vector3d& p : c.path) {
    for (const Box6* zone : zones) {
      if (axis_gap(p, p, *zone) > need) continue;
      if (BoxDistance(p, *zone) <= need) return false;
    }
    if (!env.empty() && env.Within(p, need, need + 1e-9)) return false;
  }
  return true;
}

std::vector<MeshNode> EnvironmentNodes(const std::optional<EnvironmentSpec>& env) {
  if (!env) return {};
  return LoadMeshNodes(env->file, env->options);
}

}  // namespace

std::optional<EnvironmentSpec> ResolveEnvironment(const std::string& name) {
  const auto& builtin = BuiltinEnvironments();
  if (std::find(builtin.begin(), builtin.end(), name) != builtin.end()) {
    const std::string file = AssetDir() + "/environments/" + name + ".glb";
    if (!std::filesystem::exists(file))
      throw InputError("environment '" + name + "': no file " + file);
    return EnvironmentSpec{name, file, {}};
  }
  if (name == "none") return std::nullopt;
  if (!std::filesystem::exists(name)) throw InputError("environment: no file '" + name + "'");
  return EnvironmentSpec{"", name, {}};
}

Scenario GenerateScenario(const LevelConfig& level, const GenerateOptions& options) {
  Scenario s;
  const std::string env_name = options.environment;
  s.name = level.name +
           (env_name == "none" ? "" : "-" + std::filesystem::path(env_name).stem().string()) +
           "-seed" + std::to_string(options.seed);
  s.source = "generated";
  s.bounds = AxisBox{Eigen::Vector3d(-5, -10, 0), Eigen::Vector3d(65, 10, 10)};
  s.start = level.start;
  s.goal_x = 60.0;
  s.time_limit = 30.0;
  s.environment = ResolveEnvironment(env_name);
  // One grid per environment, shared by every scenario and thread.
  const std::shared_ptr<const EnvironmentClearance> shared_env =
      EnvironmentClearance::Shared(EnvironmentNodes(s.environment));
  const EnvironmentClearance& env = *shared_env;
  s.provenance["generator"] = "dodgebench generate";
  s.provenance["level"] =
      level.name + " (" + std::filesystem::path(level.source).filename().string() + ")";
  s.provenance["seed"] = std::to_string(options.seed);
  s.provenance["placement"] = level.placement == Placement::kResample ? "resample" : "dodgedrone";

  for (size_t gi = 0; gi < level.groups.size(); ++gi) {
    const ObstacleGroup& g = level.groups[gi];
    const uint64_t group_seed = DeriveSeed(options.seed, gi);
    const size_t count = g.Count();
    for (size_t i = 0; i < count; ++i) {
      const uint64_t object_seed = DeriveSeed(group_seed, i);
      Candidate c;
      bool placed = false;
      for (int attempt = 0; attempt < options.max_attempts && !placed; ++attempt) {
        Rng rng(DeriveSeed(object_seed, static_cast<uint64_t>(attempt)));
        switch (g.kind) {
          case ObstacleGroup::Kind::kDodgeDrone:
            c = DrawDodgeDrone(g, level, &rng, false);
            break;
          case ObstacleGroup::Kind::kBallistic:
            c = DrawBallistic(g, level, &rng);
            break;
          case ObstacleGroup::Kind::kPeriodic:
            c = DrawPeriodic(g, &rng);
            break;
        }
        if (level.placement == Placement::kDodgeDrone) {
          // DodgeDrone: the start centre alone decides; a failing object is dropped.
          // (A sampled motion has one path point per row.)
          bool inside = c.motion.type == MotionSpec::Type::kSamples && c.path.empty();
          const Eigen::Vector3d p0 = c.path.empty() ? c.motion.position : c.path.front();
          for (const Box6& zone : level.exclusion_zones) inside = inside || InBox(p0, zone);
          placed = !inside;
        } else if (!(c.motion.type == MotionSpec::Type::kSamples && c.path.empty())) {
          placed = Clear(c, level, env);
        }
        if (placed && g.kind == ObstacleGroup::Kind::kDodgeDrone) {
          Rng again(DeriveSeed(object_seed, static_cast<uint64_t>(attempt)));
          c = DrawDodgeDrone(g, level, &again, true);
        }
        if (level.placement == Placement::kDodgeDrone) break;
      }
      if (!placed) {
        if (level.placement == Placement::kDodgeDrone) continue;
        throw InputError(
            level.source + ": group '" + g.name + "': object " + std::to_string(i + 1) +
            " could not be placed clear of the exclusion zones and the environment in " +
            std::to_string(options.max_attempts) + " draws (too dense for this world?)");
      }
      ObstacleSpec o{
          g.name + "/" + std::to_string(i + 1), Shape::Sphere(c.radius), "", {}, c.motion, nullptr};
      o.motion = MakeMotion(o.motion_spec, o.id);
      s.obstacles.push_back(std::move(o));
    }
  }
  if (options.summarize) s.provenance["difficulty"] = Summarize(s).OneLine();
  return s;
}

namespace {

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int Find(int x) {
    while (parent[static_cast<size_t>(x)] != x) {
      parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
      x = parent[static_cast<size_t>(x)];
    }
    return x;
  }
  void Join(int a, int b) { parent[static_cast<size_t>(Find(a))] = Find(b); }
};

}  // namespace

DifficultySummary Summarize(const Scenario& s) {
  DifficultySummary d;
  std::vector<double> radii, speeds;
  for (const ObstacleSpec& o : s.obstacles) {
    radii.push_back(o.shape.bounding_radius());
    if (o.motion->IsStatic()) {
      ++d.static_obstacles;
    } else {
      ++d.moving_obstacles;
      speeds.push_back(o.motion->MaxSpeed(0.0, s.time_limit));
    }
  }
  const double x0 = s.start.position_min.x(), x1 = s.goal_x;
  const double width = s.bounds.max.y() - s.bounds.min.y();
  d.density = static_cast<double>(s.obstacles.size()) / ((x1 - x0) * width);
  d.radius_min = radii.empty() ? 0 : *std::min_element(radii.begin(), radii.end());
  d.radius_median = Quantile(radii, 0.5);
  d.radius_max = radii.empty() ? 0 : *std::max_element(radii.begin(), radii.end());
  d.speed_median = Quantile(speeds, 0.5);
  d.speed_p90 = Quantile(speeds, 0.9);
  d.speed_max = speeds.empty() ? 0 : *std::max_element(speeds.begin(), speeds.end());

  // Clearance on a grid of cell centres from the start plane to the goal plane.
  constexpr double h = 0.25, cap = 2.0;
  const Eigen::Vector3d lo(x0, s.bounds.min.y(), s.bounds.min.z());
  const Eigen::Vector3d hi(x1, s.bounds.max.y(), s.bounds.max.z());
  // Grid nodes on multiples of h from the bounds' corner (so a symmetric course has nodes on
  // its centre lines).
  const Eigen::Vector3i n = ((hi - lo) / h).array().ceil().cast<int>().max(1) + 1;
  const size_t cells = static_cast<size_t>(n.prod());
  auto index = [&](int x, int y, int z) {
    return static_cast<size_t>((z * n.y() + y) * n.x() + x);
  };
  auto centre = [&](int x, int y, int z) {
    return Eigen::Vector3d(std::min(hi.x(), lo.x() + x * h), std::min(hi.y(), lo.y() + y * h),
                           std::min(hi.z(), lo.z() + z * h));
  };
  std::vector<double> clearance(cells, cap);
  for (int z = 0; z < n.z(); ++z)
    for (int y = 0; y < n.y(); ++y)
      for (int x = 0; x < n.x(); ++x) {
        const Eigen::Vector3d c = centre(x, y, z);
        const double walls = std::min({c.y() - s.bounds.min.y(), s.bounds.max.y() - c.y(),
                                       c.z() - s.bounds.min.z(), s.bounds.max.z() - c.z()});
        clearance[index(x, y, z)] = std::min(cap, walls);
      }
  for (const ObstacleSpec& o : s.obstacles) {
    if (!o.motion->IsStatic()) continue;
    const ObstacleState st = o.motion->At(0.0);
    const Eigen::Vector3d bc = st.p_WO + st.q_WO * o.shape.bounding_centre();
    // Spheres exactly; other shapes by their bounding sphere (conservative).
    const double r = o.shape.bounding_radius();
    const Eigen::Vector3i a = ((bc.array() - r - cap - lo.array()) / h).floor().cast<int>().max(0);
    const Eigen::Vector3i b =
        ((bc.array() + r + cap - lo.array()) / h).ceil().cast<int>().min(n.array() - 1).max(-1);
    for (int z = a.z(); z <= b.z(); ++z)
      for (int y = a.y(); y <= b.y(); ++y)
        for (int x = a.x(); x <= b.x(); ++x) {
          double& cl = clearance[index(x, y, z)];
          cl = std::min(cl, (centre(x, y, z) - bc).norm() - r);
        }
  }
  if (s.environment) {
    const std::vector<MeshNode> nodes = EnvironmentNodes(s.environment);
    const std::shared_ptr<const EnvironmentClearance> env = EnvironmentClearance::Shared(nodes);
    d.environment_objects = nodes.size();
    for (int z = 0; z < n.z(); ++z)
      for (int y = 0; y < n.y(); ++y)
        for (int x = 0; x < n.x(); ++x) {
          double& cl = clearance[index(x, y, z)];
          if (cl <= 0.0) continue;
          cl = std::min(cl, env->SurfaceDistance(centre(x, y, z), cl));
        }
  }
  // Widest path: add cells from the clearest down, until the start plane and the goal plane
  // meet; the clearance of the cell that joined them is the bottleneck.
  std::vector<int> order(cells);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return clearance[static_cast<size_t>(a)] > clearance[static_cast<size_t>(b)];
  });
  UnionFind uf(cells + 2);
  const int start_node = static_cast<int>(cells), goal_node = static_cast<int>(cells + 1);
  std::vector<char> added(cells, 0);
  double bottleneck = 0.0;
  for (int id : order) {
    const double cl = clearance[static_cast<size_t>(id)];
    if (cl <= 0.0) break;
    added[static_cast<size_t>(id)] = 1;
    const int x = id % n.x(), y = (id / n.x()) % n.y(), z = id / (n.x() * n.y());
    if (x == 0) uf.Join(id, start_node);
    if (x == n.x() - 1) uf.Join(id, goal_node);
    const int dx[6] = {1, -1, 0, 0, 0, 0}, dy[6] = {0, 0, 1, -1, 0, 0}, dz[6] = {0, 0, 0, 0, 1, -1};
    for (int k = 0; k < 6; ++k) {
      const int X = x + dx[k], Y = y + dy[k], Z = z + dz[k];
      if (X < 0 || Y < 0 || Z < 0 || X >= n.x() || Y >= n.y() || Z >= n.z()) continue;
      if (added[index(X, Y, Z)]) uf.Join(id, static_cast<int>(index(X, Y, Z)));
    }
    if (uf.Find(start_node) == uf.Find(goal_node)) {
      bottleneck = cl;
      break;
    }
  }
  d.static_gap = 2.0 * bottleneck;
  return d;
}

std::string DifficultySummary::OneLine() const {
  char buffer[400];
  std::snprintf(
      buffer, sizeof(buffer),
      "%zu static + %zu moving obstacles (%.3f per m^2), %zu environment objects; radius "
      "%.2f/%.2f/%.2f m (min/median/max); peak speed %.2f/%.2f/%.2f m/s (median/p90/max); "
      "static gap %.2f m",
      static_obstacles, moving_obstacles, density, environment_objects, radius_min, radius_median,
      radius_max, speed_median, speed_p90, speed_max, static_gap);
  return buffer;
}

}  // namespace dodge
