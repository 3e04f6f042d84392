#include "dodge/evaluation/scenario.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "dodge/evaluation/csv.h"
#include "dodge/evaluation/random.h"
#include "dodge/physics/check.h"
#include "dodge/physics/errors.h"
#include "dodge/yaml/yaml_reader.h"

namespace dodge {

namespace {

constexpr const char* kFormat = "dodgebench-scenario/1";

std::string Resolve(const std::string& file, const std::string& base_dir) {
  const std::filesystem::path p(file);
  return p.is_absolute() ? file : (std::filesystem::path(base_dir) / p).string();
}

// The physical ranges of a scenario's numbers: generous for any world dodgebench flies (a
// drone's flight of an hour at most, in a world of 100 km), tight enough that nothing absurd
// reaches the simulator (a box of 1e300 m, a 1e19 s time limit, a 1e300 m/s obstacle).
constexpr double kMaxSize = 1e4;          // m: radii, lengths, extents, amplitudes
constexpr double kMaxCoordinate = 1e5;    // m: positions, bounds, goal
constexpr double kMaxSpeed = 1e3;         // m/s: obstacle velocities
constexpr double kMaxRate = 1e3;          // rad/s or Hz: spin, oscillation
constexpr double kMaxTime = 1e5;          // s: launch times, offsets, periods, sample times
constexpr double kMaxTimeLimit = 3600;    // s: an episode
constexpr double kMaxAcceleration = 1e3;  // m/s^2: gravity of a ballistic obstacle
constexpr double kMaxAngle = 1e3;         // rad: yaws, phases

[[noreturn]] void OutOfRange(YamlFields* f, const std::string& key, double lo, double hi,
                             const std::string& unit, const std::string& found) {
  f->Fail(key, "a number in [" + FormatDouble(lo) + ", " + FormatDouble(hi) + "] (" + unit + ")",
          found);
}

double Ranged(YamlFields* f, const std::string& key, double lo, double hi, const std::string& unit,
              std::optional<double> default_value = std::nullopt) {
  const double v = default_value && !f->Has(key) ? *default_value : f->Number(key);
  if (!(v >= lo && v <= hi)) OutOfRange(f, key, lo, hi, unit, FormatDouble(v));
  return v;
}

template <int N>
Eigen::Matrix<double, N, 1> RangedVector(
    YamlFields* f, const std::string& key, double max_abs, const std::string& unit,
    std::optional<Eigen::Matrix<double, N, 1>> default_value = std::nullopt) {
  const Eigen::Matrix<double, N, 1> v =
      default_value && !f->Has(key) ? *default_value : f->Vector<N>(key);
  for (int i = 0; i < N; ++i)
    if (!(std::abs(v(i)) <= max_abs))
      OutOfRange(f, key, -max_abs, max_abs, unit, FormatDouble(v(i)));
  return v;
}

double Positive(YamlFields* f, const std::string& key, const std::string& unit, double max) {
  const double v = f->Number(key);
  if (!(v > 0.0)) f->Fail(key, "a positive number (" + unit + ")", FormatDouble(v));
  if (!(v <= max)) OutOfRange(f, key, 0, max, unit, FormatDouble(v));
  return v;
}

Eigen::Quaterniond Orientation(YamlFields* f, const std::string& key) {
  const Eigen::Vector4d q = f->Vector<4>(key, Eigen::Vector4d(1, 0, 0, 0));
  if (std::abs(q.norm() - 1.0) > 1e-3) {
    f->Fail(key, "a unit quaternion [w, x, y, z]", "length " + FormatDouble(q.norm()));
  }
  return Eigen::Quaterniond(q(0), q(1), q(2), q(3));  // normalised where motions are built
}

AxisBox ReadBox(YamlFields f) {
  AxisBox box{RangedVector<3>(&f, "min", kMaxCoordinate, "m"),
              RangedVector<3>(&f, "max", kMaxCoordinate, "m")};
  f.Finish();
  for (int i = 0; i < 3; ++i) {
    if (!(box.min(i) <= box.max(i))) {
      f.Fail("max", "max >= min on every axis",
             "min " + FormatDouble(box.min(i)) + " > max " + FormatDouble(box.max(i)));
    }
  }
  return box;
}

MeshLoadOptions MeshOptions(YamlFields* f) {
  MeshLoadOptions options;
  options.scale = f->Number("scale", 1.0);
  if (!(options.scale > 0.0)) f->Fail("scale", "a positive scale", FormatDouble(options.scale));
  if (!(options.scale <= kMaxSize))
    OutOfRange(f, "scale", 0, kMaxSize, "factor", FormatDouble(options.scale));
  const std::string up = f->String("up_axis", "");
  if (up == "y")
    options.up_axis = UpAxis::kY;
  else if (up == "z")
    options.up_axis = UpAxis::kZ;
  else if (!up.empty())
    f->Fail("up_axis", "'y' or 'z'", "'" + up + "'");
  return options;
}

Shape ReadShape(YamlFields f, const std::string& base_dir, std::string* mesh_file,
                MeshLoadOptions* mesh_options) {
  const std::string type = f.String("type");
  Shape shape = Shape::Sphere(1.0);
  if (type == "sphere") {
    shape = Shape::Sphere(Positive(&f, "radius", "m", kMaxSize));
  } else if (type == "box") {
    const Eigen::Vector3d size = f.Vector<3>("size");
    for (int i = 0; i < 3; ++i)
      if (!(size(i) > 0.0 && size(i) <= kMaxSize))
        f.Fail("size", "three extents in (0, " + FormatDouble(kMaxSize) + "] (m)",
               FormatDouble(size(i)));
    shape = Shape::Box(size);
  } else if (type == "capsule") {
    const double r = Positive(&f, "radius", "m", kMaxSize);
    const double length = Ranged(&f, "length", 0, kMaxSize, "m");
    shape = Shape::Capsule(r, length);
  } else if (type == "cylinder") {
    const double r = Positive(&f, "radius", "m", kMaxSize);
    shape = Shape::Cylinder(r, Positive(&f, "length", "m", kMaxSize));
  } else if (type == "mesh") {
    const std::string file = Resolve(f.String("file"), base_dir);
    const MeshLoadOptions options = MeshOptions(&f);
    *mesh_file = file;
    *mesh_options = options;
    // An obstacle is one object: all nodes of its file merged.
    auto merged = std::make_shared<TriangleMesh>();
    for (const MeshNode& node : LoadMeshNodes(file, options)) {
      const int base = static_cast<int>(merged->vertices.size());
      merged->vertices.insert(merged->vertices.end(), node.mesh->vertices.begin(),
                              node.mesh->vertices.end());
      for (const auto& t : node.mesh->triangles) {
        merged->triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
      }
    }
    shape = Shape::Mesh(std::move(merged));
  } else {
    f.Fail("type", "sphere, box, capsule, cylinder or mesh", "'" + type + "'");
  }
  f.Finish();
  return shape;
}

std::vector<PoseSample> ReadSampleRows(YamlFields* f, const Eigen::Quaterniond& orientation) {
  const YAML::Node rows = f->Raw("rows");
  if (!rows.IsSequence()) f->Fail("rows", "a list of rows", DescribeYaml(rows));
  std::vector<PoseSample> out;
  for (size_t i = 0; i < rows.size(); ++i) {
    const YAML::Node row = rows[i];
    const std::string key = "rows[" + std::to_string(i) + "]";
    if (!row.IsSequence())
      f->Fail(key, "[t, x, y, z], [t, x, y, z, qw, qx, qy, qz] or [t, absent]", DescribeYaml(row));
    PoseSample s;
    s.q_WO = orientation;
    auto number = [&](size_t k) {
      double v = 0.0;
      try {
        v = row[k].as<double>();
      } catch (const YAML::Exception&) {
        f->Fail(key, "numbers", DescribeYaml(row[k]));
      }
      if (!std::isfinite(v)) f->Fail(key, "finite numbers", DescribeYaml(row[k]));
      const double limit = k == 0 ? kMaxTime : kMaxCoordinate;
      if (k < 4 && !(std::abs(v) <= limit))
        OutOfRange(f, key, -limit, limit, k == 0 ? "s" : "m", FormatDouble(v));
      return v;
    };
    if (row.size() == 2 && row[1].IsScalar() && row[1].Scalar() == "absent") {
      s.t = number(0);
      s.present = false;
    } else if (row.size() == 4 || row.size() == 8) {
      s.t = number(0);
      s.p_WO = Eigen::Vector3d(number(1), number(2), number(3));
      if (row.size() == 8) {
        const Eigen::Vector4d q(number(4), number(5), number(6), number(7));
        if (std::abs(q.norm() - 1.0) > 1e-3)
          f->Fail(key, "a unit quaternion in columns 5-8", "length " + FormatDouble(q.norm()));
        s.q_WO = Eigen::Quaterniond(q(0), q(1), q(2), q(3));
      }
    } else {
      f->Fail(key, "[t, x, y, z], [t, x, y, z, qw, qx, qy, qz] or [t, absent]",
              "a list of " + std::to_string(row.size()));
    }
    out.push_back(s);
  }
  return out;
}

std::vector<PoseSample> ReadSampleCsv(const std::string& file,
                                      const Eigen::Quaterniond& orientation) {
  const NumericTable table = ReadNumericCsv(file);
  const std::vector<std::string> pos = {"t", "px", "py", "pz"};
  const std::vector<std::string> pose = {"t", "px", "py", "pz", "qw", "qx", "qy", "qz"};
  auto starts_with = [&](const std::vector<std::string>& prefix) {
    return table.header.size() >= prefix.size() &&
           std::equal(prefix.begin(), prefix.end(), table.header.begin());
  };
  const bool has_q = starts_with(pose);
  const size_t base = has_q ? 8 : 4;
  const bool has_present = table.header.size() == base + 1 && table.header[base] == "present";
  if (!starts_with(pos) || table.header.size() != base + (has_present ? 1 : 0)) {
    throw InputError(file + ": expected header 't,px,py,pz[,qw,qx,qy,qz][,present]'");
  }
  std::vector<PoseSample> out;
  out.reserve(table.rows.size());
  for (size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    PoseSample s;
    s.t = row[0];
    s.p_WO = Eigen::Vector3d(row[1], row[2], row[3]);
    for (int k = 0; k < 4; ++k) {
      const double limit = k == 0 ? kMaxTime : kMaxCoordinate;
      if (!(std::abs(row[static_cast<size_t>(k)]) <= limit))
        throw InputError(file + ":" + std::to_string(table.row_lines[r]) + ": column " +
                         table.header[static_cast<size_t>(k)] + ": expected a number in [" +
                         FormatDouble(-limit) + ", " + FormatDouble(limit) + "] (" +
                         (k == 0 ? "s" : "m") + "), found " +
                         FormatDouble(row[static_cast<size_t>(k)]));
    }
    s.q_WO = orientation;
    if (has_q) {
      const Eigen::Vector4d q(row[4], row[5], row[6], row[7]);
      if (std::abs(q.norm() - 1.0) > 1e-3) {
        throw InputError(file + ":" + std::to_string(table.row_lines[r]) +
                         ": columns qw..qz: expected a unit quaternion");
      }
      s.q_WO = Eigen::Quaterniond(q(0), q(1), q(2), q(3));
    }
    if (has_present) {
      if (row[base] != 0.0 && row[base] != 1.0) {
        throw InputError(file + ":" + std::to_string(table.row_lines[r]) +
                         ": column 'present': expected 0 or 1");
      }
      s.present = row[base] == 1.0;
    }
    out.push_back(s);
  }
  return out;
}

MotionSpec ReadMotion(YamlFields f, const std::optional<Eigen::Vector3d>& position,
                      const Eigen::Quaterniond& orientation, const std::string& base_dir,
                      YamlFields* obstacle) {
  const std::string type = f.String("type");
  auto need_position = [&]() -> Eigen::Vector3d {
    if (!position)
      obstacle->Fail("pose", "a pose with a position for motion '" + type + "'", "nothing");
    return *position;
  };
  MotionSpec m;
  m.orientation = orientation;
  if (type != "samples" && type != "static") {
    m.angular_velocity =
        RangedVector<3>(&f, "angular_velocity", kMaxRate, "rad/s", Eigen::Vector3d::Zero().eval());
  }
  if (type == "static") {
    m.type = MotionSpec::Type::kStatic;
    m.position = need_position();
  } else if (type == "constant_velocity") {
    m.type = MotionSpec::Type::kConstantVelocity;
    m.position = need_position();
    m.velocity = RangedVector<3>(&f, "velocity", kMaxSpeed, "m/s");
    if (f.Has("reflect_in")) {
      const AxisBox box = ReadBox(f.Map("reflect_in"));
      if (!((m.position.array() >= box.min.array()).all() &&
            (m.position.array() <= box.max.array()).all())) {
        f.Fail("reflect_in", "a box containing the obstacle's start position",
               "a box that does not");
      }
      m.reflect_in = box;
    }
  } else if (type == "periodic") {
    m.type = MotionSpec::Type::kPeriodic;
    m.position = need_position();
    const std::string path = f.String("path");
    constexpr double kTwoPi = 6.283185307179586;
    if (path == "circle") {
      const Sinusoids s =
          CirclePath(m.position, f.Vector<3>("axis", Eigen::Vector3d::UnitZ()),
                     Positive(&f, "radius", "m", kMaxSize), Positive(&f, "period", "s", kMaxTime),
                     Ranged(&f, "phase", -kMaxAngle, kMaxAngle, "rad", 0.0));
      m.amplitude = s.amplitude;
      m.angular_frequency = s.angular_frequency;
      m.phase = s.phase;
    } else if (path == "sine") {
      m.amplitude = RangedVector<3>(&f, "amplitude", kMaxSize, "m");
      m.angular_frequency =
          Eigen::Vector3d::Constant(kTwoPi * Positive(&f, "frequency_hz", "Hz", kMaxRate));
      m.phase = Eigen::Vector3d::Constant(Ranged(&f, "phase", -kMaxAngle, kMaxAngle, "rad", 0.0));
    } else if (path == "lissajous") {
      m.amplitude = RangedVector<3>(&f, "amplitude", kMaxSize, "m");
      if (f.Has("frequency_hz") == f.Has("angular_frequency")) {
        f.Fail("frequency_hz", "either 'frequency_hz' or 'angular_frequency' (rad/s)",
               f.Has("frequency_hz") ? "both" : "neither");
      }
      m.angular_frequency =
          f.Has("frequency_hz")
              ? Eigen::Vector3d(kTwoPi * RangedVector<3>(&f, "frequency_hz", kMaxRate, "Hz"))
              : RangedVector<3>(&f, "angular_frequency", kMaxRate, "rad/s");
      m.phase = RangedVector<3>(&f, "phase", kMaxAngle, "rad", Eigen::Vector3d::Zero().eval());
    } else {
      f.Fail("path", "circle, sine or lissajous", "'" + path + "'");
    }
  } else if (type == "ballistic") {
    m.type = MotionSpec::Type::kBallistic;
    m.position = need_position();
    m.velocity = RangedVector<3>(&f, "velocity", kMaxSpeed, "m/s");
    m.launch_time = Ranged(&f, "launch_time", 0, kMaxTime, "s", 0.0);
    m.gravity = Ranged(&f, "gravity", -kMaxAcceleration, kMaxAcceleration, "m/s^2", 9.8066);
    const std::string before = f.String("before_launch", "hold");
    if (before != "hold" && before != "absent")
      f.Fail("before_launch", "'hold' or 'absent'", "'" + before + "'");
    m.absent_before_launch = before == "absent";
    if (f.Has("bounce")) {
      YamlFields bounce = f.Map("bounce");
      m.bounce = Eigen::Vector2d(Ranged(&bounce, "z", -kMaxCoordinate, kMaxCoordinate, "m", 0.0),
                                 bounce.Number("restitution", 0.5));
      if (!((*m.bounce)(1) >= 0.0 && (*m.bounce)(1) <= 1.0)) {
        bounce.Fail("restitution", "a number in [0, 1]", FormatDouble((*m.bounce)(1)));
      }
      bounce.Finish();
    }
  } else if (type == "samples") {
    m.type = MotionSpec::Type::kSamples;
    if (position)
      obstacle->Fail("pose", "no position for motion 'samples' (the samples give it)",
                     "a position");
    const std::string ends_text = f.String("ends", "hold");
    if (ends_text == "loop")
      m.ends = SampleEnds::kLoop;
    else if (ends_text == "pingpong")
      m.ends = SampleEnds::kPingPong;
    else if (ends_text != "hold")
      f.Fail("ends", "hold, loop or pingpong", "'" + ends_text + "'");
    m.time_offset = Ranged(&f, "time_offset_s", 0, kMaxTime, "s", 0.0);
    if (f.Has("file") == f.Has("rows")) {
      f.Fail("rows", "either 'rows' or 'file'", f.Has("file") ? "both" : "neither");
    }
    m.rows = f.Has("file") ? ReadSampleCsv(Resolve(f.String("file"), base_dir), orientation)
                           : ReadSampleRows(&f, orientation);
    // Validated here so that the message names the field.
    MakeSampledMotion(m.rows, m.ends, f.Where(f.Has("file") ? "file" : "rows"));
  } else {
    f.Fail("type", "static, constant_velocity, periodic, ballistic or samples", "'" + type + "'");
  }
  f.Finish();
  return m;
}

}  // namespace

StartSpec ReadStart(YamlFields* parent, const AxisBox& bounds) {
  StartSpec start;
  const YAML::Node raw = parent->Raw("start");
  if (raw.IsScalar()) {
    const std::string name = raw.Scalar();
    if (name == "dodgedrone_evaluation") return DodgeDroneEvaluationStart();
    if (name == "dodgedrone_training") return DodgeDroneTrainingStart();
    parent->Fail("start", "a mapping, 'dodgedrone_evaluation' or 'dodgedrone_training'",
                 "'" + name + "'");
  }
  YamlFields f = parent->Map("start");
  if (f.Has("position")) {
    start.position_min = start.position_max = RangedVector<3>(&f, "position", kMaxCoordinate, "m");
  } else {
    start.position_min = RangedVector<3>(&f, "position_min", kMaxCoordinate, "m");
    start.position_max = RangedVector<3>(&f, "position_max", kMaxCoordinate, "m");
    if (!(start.position_min.array() <= start.position_max.array()).all())
      f.Fail("position_max", "position_max >= position_min on every axis", "a smaller value");
  }
  if (f.Has("yaw_range")) {
    const Eigen::Vector2d yaw = RangedVector<2>(&f, "yaw_range", kMaxAngle, "rad");
    if (!(yaw(0) <= yaw(1))) f.Fail("yaw_range", "[min, max] with min <= max (rad)", "min > max");
    start.yaw_min = yaw(0);
    start.yaw_max = yaw(1);
  } else {
    start.yaw_min = start.yaw_max = Ranged(&f, "yaw", -kMaxAngle, kMaxAngle, "rad", 0.0);
  }
  const std::string motors = f.String("motors", "hover");
  if (motors == "rest")
    start.motors = StartMotors::kRest;
  else if (motors != "hover")
    f.Fail("motors", "'hover' or 'rest'", "'" + motors + "'");
  const auto inside = [&](const Eigen::Vector3d& p) {
    return (p.array() >= bounds.min.array()).all() && (p.array() <= bounds.max.array()).all();
  };
  if (!inside(start.position_min) || !inside(start.position_max))
    f.Fail(f.Has("position") ? "position" : "position_min", "start positions inside the bounds",
           "positions outside");
  f.Finish();
  return start;
}

const std::vector<std::string>& BuiltinEnvironments() {
  static const std::vector<std::string> names = {"warehouse", "street", "forest", "wasteland"};
  return names;
}

std::string AssetDir() {
  const char* env = std::getenv("DODGEBENCH_ASSETS");
  if (env != nullptr && *env != '\0') return env;
  return DODGE_SOURCE_ASSET_DIR;
}

StartSpec DodgeDroneEvaluationStart() {
  StartSpec s;
  s.position_min = s.position_max = Eigen::Vector3d(0, 0, 1);
  s.motors = StartMotors::kHover;
  return s;
}

StartSpec DodgeDroneTrainingStart() {
  StartSpec s;
  s.position_min = Eigen::Vector3d(-1, -9, 1);
  s.position_max = Eigen::Vector3d(1, 9, 9);
  s.motors = StartMotors::kRest;
  return s;
}

StartState SampleStart(const StartSpec& start, uint64_t seed) {
  Rng rng(seed);
  StartState out;
  for (int i = 0; i < 3; ++i)
    out.p_WB(i) = rng.Uniform(start.position_min(i), start.position_max(i));
  out.yaw = rng.Uniform(start.yaw_min, start.yaw_max);
  out.motors = start.motors;
  return out;
}

const char* MotionTypeName(MotionSpec::Type type) {
  switch (type) {
    case MotionSpec::Type::kStatic:
      return "static";
    case MotionSpec::Type::kConstantVelocity:
      return "constant_velocity";
    case MotionSpec::Type::kPeriodic:
      return "periodic";
    case MotionSpec::Type::kBallistic:
      return "ballistic";
    case MotionSpec::Type::kSamples:
      return "samples";
  }
  return "?";
}

MotionPtr MakeMotion(const MotionSpec& m, const std::string& where) {
  Spin spin;
  spin.q0 = m.orientation.normalized();
  spin.w_W = m.angular_velocity;
  switch (m.type) {
    case MotionSpec::Type::kStatic:
      return MakeStaticMotion(m.position, spin.q0);
    case MotionSpec::Type::kConstantVelocity:
      return MakeConstantVelocityMotion(m.position, m.velocity, spin,
                                        m.reflect_in ? &*m.reflect_in : nullptr);
    case MotionSpec::Type::kPeriodic:
      return MakePeriodicMotion(Sinusoids{m.position, m.amplitude, m.angular_frequency, m.phase},
                                spin);
    case MotionSpec::Type::kBallistic: {
      BallisticParams b;
      b.p0 = m.position;
      b.v0 = m.velocity;
      b.launch_time = m.launch_time;
      b.gravity = m.gravity;
      b.absent_before_launch = m.absent_before_launch;
      b.bounce = m.bounce.has_value();
      if (m.bounce) {
        b.bounce_z = (*m.bounce)(0);
        b.restitution = (*m.bounce)(1);
      }
      return MakeBallisticMotion(b, spin);
    }
    case MotionSpec::Type::kSamples:
      return MakeTimeShiftedMotion(MakeSampledMotion(m.rows, m.ends, where), m.time_offset);
  }
  DODGE_CHECK(false, "unknown motion type");
  return nullptr;
}

Scenario ParseScenario(const std::string& yaml, const std::string& source,
                       const std::string& base_dir) {
  YamlFields f(YamlFields::ParseDocument(yaml, source), source);
  f.RequireFormat(kFormat);
  Scenario s;
  s.source = source;
  s.name = f.String("name");

  if (f.Has("environment") && f.Raw("environment").IsMap()) {
    YamlFields env = f.Map("environment");
    EnvironmentSpec spec;
    spec.file = Resolve(env.String("file"), base_dir);
    spec.options = MeshOptions(&env);
    env.Finish();
    s.environment = spec;
  } else {
    const std::string env = f.String("environment", "none");
    const auto& builtin = BuiltinEnvironments();
    if (std::find(builtin.begin(), builtin.end(), env) != builtin.end()) {
      const std::string file = AssetDir() + "/environments/" + env + ".glb";
      if (!std::filesystem::exists(file)) {
        f.Fail("environment", "a built-in environment whose mesh exists", "no file " + file);
      }
      s.environment = EnvironmentSpec{env, file, {}};
    } else if (env != "none") {
      s.environment = EnvironmentSpec{"", Resolve(env, base_dir), {}};
    }
  }

  s.bounds = ReadBox(f.Map("bounds"));
  s.start = ReadStart(&f, s.bounds);
  {
    YamlFields goal = f.Map("goal");
    s.goal_x = Ranged(&goal, "x", -kMaxCoordinate, kMaxCoordinate, "m");
    goal.Finish();
  }
  s.time_limit = Positive(&f, "time_limit_s", "s", kMaxTimeLimit);
  if (!(s.goal_x > s.start.position_max.x() && s.goal_x <= s.bounds.max.x())) {
    f.Fail("goal", "a goal x ahead of the start and within the bounds", FormatDouble(s.goal_x));
  }
  if (f.Has("provenance")) {
    const YAML::Node node = f.Raw("provenance");
    if (!node.IsMap()) f.Fail("provenance", "a mapping of text", DescribeYaml(node));
    for (const auto& kv : node) {
      if (!kv.second.IsScalar()) f.Fail("provenance", "text values", DescribeYaml(kv.second));
      s.provenance[kv.first.Scalar()] = kv.second.Scalar();
    }
  }

  std::set<std::string> ids;
  if (!f.Has("obstacles")) f.Number("obstacles", 0.0);
  for (YamlFields& o : f.Has("obstacles") ? f.MapList("obstacles") : std::vector<YamlFields>{}) {
    ObstacleSpec spec{o.String("id"), Shape::Sphere(1.0), "", {}, {}, nullptr};
    if (!ids.insert(spec.id).second) o.Fail("id", "a unique id", "'" + spec.id + "' again");
    spec.shape = ReadShape(o.Map("shape"), base_dir, &spec.mesh_file, &spec.mesh_options);
    std::optional<Eigen::Vector3d> position;
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
    if (o.Has("pose")) {
      YamlFields pose = o.Map("pose");
      if (pose.Has("position")) position = RangedVector<3>(&pose, "position", kMaxCoordinate, "m");
      orientation = Orientation(&pose, "orientation_wxyz");
      pose.Finish();
    }
    spec.motion_spec = ReadMotion(o.Map("motion"), position, orientation, base_dir, &o);
    spec.motion = MakeMotion(spec.motion_spec, o.Where("motion"));
    o.Finish();
    s.obstacles.push_back(std::move(spec));
  }
  f.Finish();
  return s;
}

Scenario LoadScenario(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open scenario file");
  std::stringstream text;
  text << in.rdbuf();
  const std::string dir = std::filesystem::path(file).parent_path().string();
  return ParseScenario(text.str(), file, dir.empty() ? "." : dir);
}

namespace {

std::string Num(double x) { return FormatDouble(x); }

template <typename V>
std::string List(const V& v) {
  std::string out = "[";
  for (int i = 0; i < v.size(); ++i) out += (i ? ", " : "") + Num(v(i));
  return out + "]";
}

std::string Quat(const Eigen::Quaterniond& q) {
  return List(Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()));
}

bool IsIdentity(const Eigen::Quaterniond& q) {
  return q.w() == 1.0 && q.x() == 0.0 && q.y() == 0.0 && q.z() == 0.0;
}

bool SameQuat(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.coeffs() == b.coeffs();
}

std::string RelativeTo(const std::string& file, const std::string& dir) {
  const std::filesystem::path p = std::filesystem::absolute(file).lexically_normal();
  const std::filesystem::path d = std::filesystem::absolute(dir).lexically_normal();
  const std::filesystem::path rel = p.lexically_relative(d);
  return rel.empty() ? p.string() : rel.string();
}

std::string Quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

constexpr size_t kMaxInlineRows = 16;

void WriteSampleCsv(const std::string& file, const std::vector<PoseSample>& rows, bool with_q) {
  bool any_absent = false;
  for (const auto& r : rows) any_absent = any_absent || !r.present;
  AtomicFileWriter w(file);
  auto& out = w.stream();
  out << "t,px,py,pz" << (with_q ? ",qw,qx,qy,qz" : "") << (any_absent ? ",present" : "") << "\n";
  for (const auto& r : rows) {
    out << Num(r.t) << ',' << Num(r.p_WO.x()) << ',' << Num(r.p_WO.y()) << ',' << Num(r.p_WO.z());
    if (with_q)
      out << ',' << Num(r.q_WO.w()) << ',' << Num(r.q_WO.x()) << ',' << Num(r.q_WO.y()) << ','
          << Num(r.q_WO.z());
    if (any_absent) out << ',' << (r.present ? 1 : 0);
    out << '\n';
  }
  w.Commit();
}

std::string ShapeYaml(const ObstacleSpec& o, const std::string& dir) {
  const Shape& sh = o.shape;
  switch (sh.type()) {
    case Shape::Type::kSphere:
      return "{type: sphere, radius: " + Num(sh.radius()) + "}";
    case Shape::Type::kBox:
      return "{type: box, size: " + List(sh.size()) + "}";
    case Shape::Type::kCapsule:
      return "{type: capsule, radius: " + Num(sh.radius()) + ", length: " + Num(sh.length()) + "}";
    case Shape::Type::kCylinder:
      return "{type: cylinder, radius: " + Num(sh.radius()) + ", length: " + Num(sh.length()) + "}";
    case Shape::Type::kMesh: {
      DODGE_CHECK(!o.mesh_file.empty(), "mesh obstacle without its file");
      std::string out = "{type: mesh, file: " + Quoted(RelativeTo(o.mesh_file, dir));
      if (o.mesh_options.scale != 1.0) out += ", scale: " + Num(o.mesh_options.scale);
      if (o.mesh_options.up_axis)
        out += std::string(", up_axis: ") + (*o.mesh_options.up_axis == UpAxis::kY ? "y" : "z");
      return out + "}";
    }
  }
  return "";
}

}  // namespace

void SaveScenario(const Scenario& s, const std::string& file) {
  namespace fs = std::filesystem;
  const fs::path path(file);
  const std::string dir = path.parent_path().empty() ? "." : path.parent_path().string();
  fs::path stem = path;
  stem.replace_extension("");
  const fs::path samples_dir = stem.string() + ".samples";
  std::ostringstream y;
  y << "format: " << kFormat << "\n";
  y << "name: " << Quoted(s.name) << "\n";
  if (!s.provenance.empty()) {
    y << "provenance:\n";
    for (const auto& [k, v] : s.provenance) y << "  " << Quoted(k) << ": " << Quoted(v) << "\n";
  }
  if (!s.environment) {
    y << "environment: none\n";
  } else if (!s.environment->name.empty()) {
    y << "environment: " << s.environment->name << "\n";
  } else {
    y << "environment: {file: " << Quoted(RelativeTo(s.environment->file, dir));
    if (s.environment->options.scale != 1.0) y << ", scale: " << Num(s.environment->options.scale);
    if (s.environment->options.up_axis)
      y << ", up_axis: " << (*s.environment->options.up_axis == UpAxis::kY ? "y" : "z");
    y << "}\n";
  }
  y << "bounds: {min: " << List(s.bounds.min) << ", max: " << List(s.bounds.max) << "}\n";
  const StartSpec& st = s.start;
  y << "start: {";
  if (st.position_min == st.position_max)
    y << "position: " << List(st.position_min);
  else
    y << "position_min: " << List(st.position_min) << ", position_max: " << List(st.position_max);
  if (st.yaw_min == st.yaw_max) {
    if (st.yaw_min != 0.0) y << ", yaw: " << Num(st.yaw_min);
  } else {
    y << ", yaw_range: [" << Num(st.yaw_min) << ", " << Num(st.yaw_max) << "]";
  }
  y << ", motors: " << (st.motors == StartMotors::kHover ? "hover" : "rest") << "}\n";
  y << "goal: {x: " << Num(s.goal_x) << "}\n";
  y << "time_limit_s: " << Num(s.time_limit) << "\n";
  bool made_samples_dir = false;
  y << "obstacles:" << (s.obstacles.empty() ? " []" : "") << "\n";
  for (const ObstacleSpec& o : s.obstacles) {
    const MotionSpec& m = o.motion_spec;
    y << "  - id: " << Quoted(o.id) << "\n";
    y << "    shape: " << ShapeYaml(o, dir) << "\n";
    bool rows_have_q = false;
    if (m.type == MotionSpec::Type::kSamples) {
      for (const auto& r : m.rows) rows_have_q = rows_have_q || !SameQuat(r.q_WO, m.orientation);
      if (!IsIdentity(m.orientation))
        y << "    pose: {orientation_wxyz: " << Quat(m.orientation) << "}\n";
    } else {
      y << "    pose: {position: " << List(m.position);
      if (!IsIdentity(m.orientation)) y << ", orientation_wxyz: " << Quat(m.orientation);
      y << "}\n";
    }
    y << "    motion: {type: " << MotionTypeName(m.type);
    const bool spins = !m.angular_velocity.isZero(0.0);
    switch (m.type) {
      case MotionSpec::Type::kStatic:
        break;
      case MotionSpec::Type::kConstantVelocity:
        y << ", velocity: " << List(m.velocity);
        if (m.reflect_in)
          y << ", reflect_in: {min: " << List(m.reflect_in->min)
            << ", max: " << List(m.reflect_in->max) << "}";
        break;
      case MotionSpec::Type::kPeriodic:
        y << ", path: lissajous, amplitude: " << List(m.amplitude)
          << ", angular_frequency: " << List(m.angular_frequency) << ", phase: " << List(m.phase);
        break;
      case MotionSpec::Type::kBallistic:
        y << ", velocity: " << List(m.velocity) << ", launch_time: " << Num(m.launch_time)
          << ", gravity: " << Num(m.gravity)
          << ", before_launch: " << (m.absent_before_launch ? "absent" : "hold");
        if (m.bounce)
          y << ", bounce: {z: " << Num((*m.bounce)(0)) << ", restitution: " << Num((*m.bounce)(1))
            << "}";
        break;
      case MotionSpec::Type::kSamples: {
        y << ", ends: "
          << (m.ends == SampleEnds::kHold   ? "hold"
              : m.ends == SampleEnds::kLoop ? "loop"
                                            : "pingpong");
        if (m.time_offset != 0.0) y << ", time_offset_s: " << Num(m.time_offset);
        if (m.rows.size() > kMaxInlineRows) {
          if (!made_samples_dir) {
            fs::create_directories(samples_dir);
            made_samples_dir = true;
          }
          const fs::path csv = samples_dir / (SafeFileName(o.id) + ".csv");
          WriteSampleCsv(csv.string(), m.rows, rows_have_q);
          y << ", file: " << Quoted(RelativeTo(csv.string(), dir));
        } else {
          y << ", rows: [";
          for (size_t k = 0; k < m.rows.size(); ++k) {
            const PoseSample& r = m.rows[k];
            y << (k ? ", " : "") << "[" << Num(r.t);
            if (!r.present) {
              y << ", absent]";
              continue;
            }
            y << ", " << Num(r.p_WO.x()) << ", " << Num(r.p_WO.y()) << ", " << Num(r.p_WO.z());
            if (rows_have_q)
              y << ", " << Num(r.q_WO.w()) << ", " << Num(r.q_WO.x()) << ", " << Num(r.q_WO.y())
                << ", " << Num(r.q_WO.z());
            y << "]";
          }
          y << "]";
        }
        break;
      }
    }
    if (spins && m.type != MotionSpec::Type::kSamples && m.type != MotionSpec::Type::kStatic)
      y << ", angular_velocity: " << List(m.angular_velocity);
    y << "}\n";
  }
  AtomicFileWriter w(file);
  w.stream() << y.str();
  w.Commit();
}

namespace {

class Differ {
 public:
  explicit Differ(std::string* out) : out_(out) {}
  template <typename T>
  void Check(const T& a, const T& b, const std::string& what) {
    if (ok_ && !(a == b)) {
      ok_ = false;
      if (out_ != nullptr) *out_ = what;
    }
  }
  void Quat(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b, const std::string& what) {
    Check(a.coeffs(), b.coeffs(), what);
  }
  bool ok() const { return ok_; }

 private:
  std::string* out_;
  bool ok_ = true;
};

}  // namespace

bool SameScenario(const Scenario& a, const Scenario& b, std::string* difference) {
  Differ d(difference);
  d.Check(a.environment.has_value(), b.environment.has_value(), "environment");
  if (a.environment && b.environment) {
    d.Check(a.environment->name, b.environment->name, "environment");
    d.Check(std::filesystem::weakly_canonical(a.environment->file),
            std::filesystem::weakly_canonical(b.environment->file), "environment.file");
    d.Check(a.environment->options.scale, b.environment->options.scale, "environment.scale");
    d.Check(a.environment->options.up_axis, b.environment->options.up_axis, "environment.up_axis");
  }
  d.Check(a.bounds.min, b.bounds.min, "bounds.min");
  d.Check(a.bounds.max, b.bounds.max, "bounds.max");
  d.Check(a.start.position_min, b.start.position_min, "start.position_min");
  d.Check(a.start.position_max, b.start.position_max, "start.position_max");
  d.Check(a.start.yaw_min, b.start.yaw_min, "start.yaw");
  d.Check(a.start.yaw_max, b.start.yaw_max, "start.yaw");
  d.Check(a.start.motors, b.start.motors, "start.motors");
  d.Check(a.goal_x, b.goal_x, "goal.x");
  d.Check(a.time_limit, b.time_limit, "time_limit_s");
  d.Check(a.obstacles.size(), b.obstacles.size(), "number of obstacles");
  for (size_t i = 0; d.ok() && i < a.obstacles.size(); ++i) {
    const ObstacleSpec& x = a.obstacles[i];
    const ObstacleSpec& y = b.obstacles[i];
    const std::string at = "obstacles[" + std::to_string(i) + "] (" + x.id + ").";
    d.Check(x.id, y.id, at + "id");
    d.Check(x.shape.type(), y.shape.type(), at + "shape.type");
    d.Check(x.shape.radius(), y.shape.radius(), at + "shape.radius");
    d.Check(x.shape.size(), y.shape.size(), at + "shape.size");
    d.Check(x.shape.length(), y.shape.length(), at + "shape.length");
    if (x.shape.type() == Shape::Type::kMesh && y.shape.type() == Shape::Type::kMesh) {
      d.Check(std::filesystem::weakly_canonical(x.mesh_file),
              std::filesystem::weakly_canonical(y.mesh_file), at + "shape.file");
    }
    const MotionSpec& m = x.motion_spec;
    const MotionSpec& n = y.motion_spec;
    d.Check(m.type, n.type, at + "motion.type");
    d.Check(m.position, n.position, at + "pose.position");
    d.Quat(m.orientation, n.orientation, at + "pose.orientation_wxyz");
    d.Check(m.velocity, n.velocity, at + "motion.velocity");
    d.Check(m.angular_velocity, n.angular_velocity, at + "motion.angular_velocity");
    d.Check(m.reflect_in.has_value(), n.reflect_in.has_value(), at + "motion.reflect_in");
    if (m.reflect_in && n.reflect_in) {
      d.Check(m.reflect_in->min, n.reflect_in->min, at + "motion.reflect_in.min");
      d.Check(m.reflect_in->max, n.reflect_in->max, at + "motion.reflect_in.max");
    }
    d.Check(m.amplitude, n.amplitude, at + "motion.amplitude");
    d.Check(m.angular_frequency, n.angular_frequency, at + "motion.angular_frequency");
    d.Check(m.phase, n.phase, at + "motion.phase");
    d.Check(m.launch_time, n.launch_time, at + "motion.launch_time");
    d.Check(m.gravity, n.gravity, at + "motion.gravity");
    d.Check(m.absent_before_launch, n.absent_before_launch, at + "motion.before_launch");
    d.Check(m.bounce, n.bounce, at + "motion.bounce");
    d.Check(m.ends, n.ends, at + "motion.ends");
    d.Check(m.time_offset, n.time_offset, at + "motion.time_offset_s");
    d.Check(m.rows.size(), n.rows.size(), at + "motion: number of sample rows");
    for (size_t k = 0; d.ok() && k < m.rows.size(); ++k) {
      const std::string row = at + "motion.rows[" + std::to_string(k) + "]";
      d.Check(m.rows[k].t, n.rows[k].t, row + ".t");
      d.Check(m.rows[k].present, n.rows[k].present, row + ".present");
      if (m.rows[k].present) {
        d.Check(m.rows[k].p_WO, n.rows[k].p_WO, row + ".position");
        d.Quat(m.rows[k].q_WO, n.rows[k].q_WO, row + ".orientation");
      }
    }
  }
  return d.ok();
}

std::vector<WorldObject> WorldObjects(const Scenario& scenario) {
  std::vector<WorldObject> objects;
  if (scenario.environment) {
    for (const MeshNode& node :
         LoadMeshNodes(scenario.environment->file, scenario.environment->options)) {
      objects.push_back(
          {"env/" + node.name, Shape::Mesh(node.mesh),
           MakeStaticMotion(Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity())});
    }
  }
  for (const ObstacleSpec& o : scenario.obstacles) objects.push_back({o.id, o.shape, o.motion});
  return objects;
}

}  // namespace dodge
