#include "dodge/evaluation/scenario.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "dodge/evaluation/csv.h"
#include "dodge/physics/errors.h"
#include "dodge/physics/yaml_reader.h"

namespace dodge {

namespace {

constexpr const char* kFormat = "dodgebench-scenario/1";

std::string Resolve(const std::string& file, const std::string& base_dir) {
  const std::filesystem::path p(file);
  return p.is_absolute() ? file : (std::filesystem::path(base_dir) / p).string();
}

double Positive(YamlFields* f, const std::string& key, const std::string& unit) {
  const double v = f->Number(key);
  if (!(v > 0.0)) f->Fail(key, "a positive number (" + unit + ")", FormatDouble(v));
  return v;
}

Eigen::Quaterniond Orientation(YamlFields* f, const std::string& key) {
  const Eigen::Vector4d q = f->Vector<4>(key, Eigen::Vector4d(1, 0, 0, 0));
  if (std::abs(q.norm() - 1.0) > 1e-3) {
    f->Fail(key, "a unit quaternion [w, x, y, z]", "length " + FormatDouble(q.norm()));
  }
  return Eigen::Quaterniond(q(0), q(1), q(2), q(3)).normalized();
}

AxisBox ReadBox(YamlFields f) {
  AxisBox box{f.Vector<3>("min"), f.Vector<3>("max")};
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
  const std::string up = f->String("up_axis", "");
  if (up == "y")
    options.up_axis = UpAxis::kY;
  else if (up == "z")
    options.up_axis = UpAxis::kZ;
  else if (!up.empty())
    f->Fail("up_axis", "'y' or 'z'", "'" + up + "'");
  return options;
}

Shape ReadShape(YamlFields f, const std::string& base_dir) {
  const std::string type = f.String("type");
  Shape shape = Shape::Sphere(1.0);
  if (type == "sphere") {
    shape = Shape::Sphere(Positive(&f, "radius", "m"));
  } else if (type == "box") {
    const Eigen::Vector3d size = f.Vector<3>("size");
    if (!(size.array() > 0.0).all())
      f.Fail("size", "three positive extents (m)", "a zero or negative extent");
    shape = Shape::Box(size);
  } else if (type == "capsule") {
    const double r = Positive(&f, "radius", "m");
    const double length = f.Number("length");
    if (!(length >= 0.0)) f.Fail("length", "a length >= 0 (m)", FormatDouble(length));
    shape = Shape::Capsule(r, length);
  } else if (type == "cylinder") {
    const double r = Positive(&f, "radius", "m");
    shape = Shape::Cylinder(r, Positive(&f, "length", "m"));
  } else if (type == "mesh") {
    const std::string file = Resolve(f.String("file"), base_dir);
    const MeshLoadOptions options = MeshOptions(&f);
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

Spin ReadSpin(YamlFields* f, const Eigen::Quaterniond& q0) {
  Spin spin;
  spin.q0 = q0;
  spin.w_W = f->Vector<3>("angular_velocity", Eigen::Vector3d::Zero());
  return spin;
}

std::vector<PoseSample> ReadSampleRows(YamlFields* f) {
  const YAML::Node rows = f->Raw("rows");
  if (!rows.IsSequence()) f->Fail("rows", "a list of rows", DescribeYaml(rows));
  std::vector<PoseSample> out;
  for (size_t i = 0; i < rows.size(); ++i) {
    const YAML::Node row = rows[i];
    const std::string key = "rows[" + std::to_string(i) + "]";
    if (!row.IsSequence())
      f->Fail(key, "[t, x, y, z], [t, x, y, z, qw, qx, qy, qz] or [t, absent]", DescribeYaml(row));
    PoseSample s;
    auto number = [&](size_t k) {
      double v = 0.0;
      try {
        v = row[k].as<double>();
      } catch (const YAML::Exception&) {
        f->Fail(key, "numbers", DescribeYaml(row[k]));
      }
      if (!std::isfinite(v)) f->Fail(key, "finite numbers", DescribeYaml(row[k]));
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
        s.q_WO = Eigen::Quaterniond(q(0), q(1), q(2), q(3)).normalized();
      }
    } else {
      f->Fail(key, "[t, x, y, z], [t, x, y, z, qw, qx, qy, qz] or [t, absent]",
              "a list of " + std::to_string(row.size()));
    }
    out.push_back(s);
  }
  return out;
}

std::vector<PoseSample> ReadSampleCsv(const std::string& file) {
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
  for (size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    PoseSample s;
    s.t = row[0];
    s.p_WO = Eigen::Vector3d(row[1], row[2], row[3]);
    if (has_q) {
      const Eigen::Vector4d q(row[4], row[5], row[6], row[7]);
      if (std::abs(q.norm() - 1.0) > 1e-3) {
        throw InputError(file + ":" + std::to_string(table.row_lines[r]) +
                         ": columns qw..qz: expected a unit quaternion");
      }
      s.q_WO = Eigen::Quaterniond(q(0), q(1), q(2), q(3)).normalized();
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

MotionPtr ReadMotion(YamlFields f, const std::optional<Eigen::Vector3d>& position,
                     const Eigen::Quaterniond& orientation, const std::string& base_dir,
                     YamlFields* obstacle) {
  const std::string type = f.String("type");
  auto need_position = [&]() -> Eigen::Vector3d {
    if (!position)
      obstacle->Fail("pose", "a pose with a position for motion '" + type + "'", "nothing");
    return *position;
  };
  MotionPtr motion;
  if (type == "static") {
    motion = MakeStaticMotion(need_position(), orientation);
  } else if (type == "constant_velocity") {
    const Eigen::Vector3d p0 = need_position();
    const Eigen::Vector3d v = f.Vector<3>("velocity");
    const Spin spin = ReadSpin(&f, orientation);
    if (f.Has("reflect_in")) {
      const AxisBox box = ReadBox(f.Map("reflect_in"));
      if (!((p0.array() >= box.min.array()).all() && (p0.array() <= box.max.array()).all())) {
        f.Fail("reflect_in", "a box containing the obstacle's start position",
               "a box that does not");
      }
      motion = MakeConstantVelocityMotion(p0, v, spin, &box);
    } else {
      f.Number("reflect_in", 0.0);  // known key
      motion = MakeConstantVelocityMotion(p0, v, spin, nullptr);
    }
  } else if (type == "periodic") {
    const Eigen::Vector3d centre = need_position();
    const std::string path = f.String("path");
    Sinusoids s;
    constexpr double kTwoPi = 6.283185307179586;
    if (path == "circle") {
      s = CirclePath(centre, f.Vector<3>("axis", Eigen::Vector3d::UnitZ()),
                     Positive(&f, "radius", "m"), Positive(&f, "period", "s"),
                     f.Number("phase", 0.0));
    } else if (path == "sine") {
      s.centre = centre;
      s.amplitude = f.Vector<3>("amplitude");
      s.angular_frequency = Eigen::Vector3d::Constant(kTwoPi * Positive(&f, "frequency_hz", "Hz"));
      s.phase = Eigen::Vector3d::Constant(f.Number("phase", 0.0));
    } else if (path == "lissajous") {
      s.centre = centre;
      s.amplitude = f.Vector<3>("amplitude");
      s.angular_frequency = kTwoPi * f.Vector<3>("frequency_hz");
      s.phase = f.Vector<3>("phase", Eigen::Vector3d::Zero());
    } else {
      f.Fail("path", "circle, sine or lissajous", "'" + path + "'");
    }
    motion = MakePeriodicMotion(s, ReadSpin(&f, orientation));
  } else if (type == "ballistic") {
    BallisticParams b;
    b.p0 = need_position();
    b.v0 = f.Vector<3>("velocity");
    b.launch_time = f.Number("launch_time", 0.0);
    if (b.launch_time < 0.0) f.Fail("launch_time", "a time >= 0 (s)", FormatDouble(b.launch_time));
    b.gravity = f.Number("gravity", 9.8066);
    const std::string before = f.String("before_launch", "hold");
    if (before != "hold" && before != "absent")
      f.Fail("before_launch", "'hold' or 'absent'", "'" + before + "'");
    b.absent_before_launch = before == "absent";
    if (f.Has("bounce")) {
      YamlFields bounce = f.Map("bounce");
      b.bounce = true;
      b.bounce_z = bounce.Number("z", 0.0);
      b.restitution = bounce.Number("restitution", 0.5);
      if (!(b.restitution >= 0.0 && b.restitution <= 1.0)) {
        bounce.Fail("restitution", "a number in [0, 1]", FormatDouble(b.restitution));
      }
      bounce.Finish();
    } else {
      f.Number("bounce", 0.0);
    }
    motion = MakeBallisticMotion(b, ReadSpin(&f, orientation));
  } else if (type == "samples") {
    if (position)
      obstacle->Fail("pose", "no pose for motion 'samples' (the samples give it)", "a pose");
    const std::string ends_text = f.String("ends", "hold");
    SampleEnds ends = SampleEnds::kHold;
    if (ends_text == "loop")
      ends = SampleEnds::kLoop;
    else if (ends_text == "pingpong")
      ends = SampleEnds::kPingPong;
    else if (ends_text != "hold")
      f.Fail("ends", "hold, loop or pingpong", "'" + ends_text + "'");
    std::vector<PoseSample> rows;
    if (f.Has("file") == f.Has("rows")) {
      f.Fail("rows", "either 'rows' or 'file'", f.Has("file") ? "both" : "neither");
    }
    if (f.Has("file")) {
      rows = ReadSampleCsv(Resolve(f.String("file"), base_dir));
      f.Number("rows", 0.0);
    } else {
      rows = ReadSampleRows(&f);
      f.Number("file", 0.0);
    }
    motion = MakeSampledMotion(std::move(rows), ends, f.Where("rows"));
  } else {
    f.Fail("type", "static, constant_velocity, periodic, ballistic or samples", "'" + type + "'");
  }
  f.Finish();
  return motion;
}

}  // namespace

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
    if (env == "warehouse" || env == "street" || env == "forest" || env == "wasteland") {
      f.Fail("environment", "none or a mesh file (the built-in environments are not available yet)",
             "'" + env + "'");
    }
    if (env != "none") s.environment = EnvironmentSpec{Resolve(env, base_dir), {}};
  }

  s.bounds = ReadBox(f.Map("bounds"));
  {
    YamlFields start = f.Map("start");
    s.start_position = start.Vector<3>("position");
    start.Finish();
  }
  {
    YamlFields goal = f.Map("goal");
    s.goal_x = goal.Number("x");
    goal.Finish();
  }
  s.time_limit = Positive(&f, "time_limit_s", "s");
  const auto inside = [&](const Eigen::Vector3d& p) {
    return (p.array() >= s.bounds.min.array()).all() && (p.array() <= s.bounds.max.array()).all();
  };
  if (!inside(s.start_position))
    f.Fail("start", "a start position inside the bounds", "one outside");
  if (!(s.goal_x > s.start_position.x() && s.goal_x <= s.bounds.max.x())) {
    f.Fail("goal", "a goal x ahead of the start and within the bounds", FormatDouble(s.goal_x));
  }

  std::set<std::string> ids;
  if (!f.Has("obstacles")) f.Number("obstacles", 0.0);
  for (YamlFields& o : f.Has("obstacles") ? f.MapList("obstacles") : std::vector<YamlFields>{}) {
    ObstacleSpec spec{o.String("id"), Shape::Sphere(1.0), nullptr};
    if (!ids.insert(spec.id).second) o.Fail("id", "a unique id", "'" + spec.id + "' again");
    spec.shape = ReadShape(o.Map("shape"), base_dir);
    std::optional<Eigen::Vector3d> position;
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
    if (o.Has("pose")) {
      YamlFields pose = o.Map("pose");
      position = pose.Vector<3>("position");
      orientation = Orientation(&pose, "orientation_wxyz");
      pose.Finish();
    } else {
      o.Number("pose", 0.0);
    }
    spec.motion = ReadMotion(o.Map("motion"), position, orientation, base_dir, &o);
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
