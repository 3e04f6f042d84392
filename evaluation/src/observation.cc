#include "dodge/evaluation/observation.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <sstream>

#include "dodge/evaluation/csv.h"
#include "dodge/physics/check.h"
#include "dodge/physics/errors.h"
#include "dodge/physics/yaml_reader.h"

namespace dodge {

namespace {

using Kind = ObservationComponent::Kind;

size_t FieldSize(ObstacleField f) {
  switch (f) {
    case ObstacleField::kSurfaceDistance:
    case ObstacleField::kRadius:
    case ObstacleField::kDiameter:
      return 1;
    default:
      return 3;
  }
}

const char* FieldName(ObstacleField f) {
  switch (f) {
    case ObstacleField::kRelativePositionWorld:
      return "relative_position_world";
    case ObstacleField::kRelativePositionBody:
      return "relative_position_body";
    case ObstacleField::kClosestPointWorld:
      return "closest_point_world";
    case ObstacleField::kClosestPointBody:
      return "closest_point_body";
    case ObstacleField::kSurfaceDistance:
      return "surface_distance";
    case ObstacleField::kRadius:
      return "radius";
    case ObstacleField::kDiameter:
      return "diameter";
    case ObstacleField::kVelocityWorld:
      return "velocity_world";
    case ObstacleField::kRelativeVelocityBody:
      return "relative_velocity_body";
    case ObstacleField::kVelocityDirection:
      return "velocity_direction";
    case ObstacleField::kEstimatedVelocityWorld:
      return "estimated_velocity_world";
    case ObstacleField::kCentreWorld:
      return "centre_world";
    case ObstacleField::kPreviousCentreWorld:
      return "previous_centre_world";
  }
  return "?";
}

bool Privileged(ObstacleField f) {
  return f == ObstacleField::kVelocityWorld || f == ObstacleField::kRelativeVelocityBody ||
         f == ObstacleField::kVelocityDirection;
}

std::string FanVelocitiesText(const ObservationComponent& c) {
  switch (c.fan_velocities) {
    case ObservationComponent::FanVelocities::kTrue:
      return "moving at their velocities [privileged]";
    case ObservationComponent::FanVelocities::kStill:
      return "as if they stood still";
    case ObservationComponent::FanVelocities::kEstimated:
      return "moving at the velocities estimated from their centres " +
             FormatDouble(c.velocity_interval) + " s apart";
  }
  return "?";
}

const char* kFaces[6] = {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"};

ObservationComponent Obstacles(int count, std::vector<ObstacleField> fields,
                               ObservationComponent::Sort sort, double clip, bool pad,
                               std::vector<double> padding) {
  ObservationComponent c;
  c.kind = Kind::kObstacles;
  c.count = count;
  c.fields = std::move(fields);
  c.sort = sort;
  c.clip_range = clip;
  c.pad_beyond_range = pad;
  c.padding = std::move(padding);
  return c;
}

ObservationComponent Simple(Kind kind) {
  ObservationComponent c;
  c.kind = kind;
  return c;
}

}  // namespace

size_t ObservationComponent::SlotSize() const {
  size_t n = 0;
  for (ObstacleField f : fields) n += FieldSize(f);
  return n;
}

size_t ObservationComponent::Size() const {
  switch (kind) {
    case Kind::kGoalVelocity:
    case Kind::kPosition:
    case Kind::kVelocity:
    case Kind::kBodyRates:
      return 3;
    case Kind::kMotorSpeeds:
    case Kind::kQuaternion:
      return 4;
    case Kind::kPendingCommand:
      return pending_presence ? 5 : 4;
    case Kind::kRotationMatrix:
      return 9;
    case Kind::kWorldBoxDistance:
      return faces.size();
    case Kind::kObstacles:
      return static_cast<size_t>(count) * SlotSize();
    case Kind::kCandidateClearance:
      return fan_speeds.size() * static_cast<size_t>(fan_headings * fan_climbs);
  }
  return 0;
}

size_t ObservationLayout::Size() const {
  size_t n = 0;
  for (const auto& c : components) n += c.Size();
  return n;
}

bool ObservationLayout::Privileged() const {
  for (const auto& c : components) {
    if (c.kind == Kind::kCandidateClearance &&
        c.fan_velocities == ObservationComponent::FanVelocities::kTrue)
      return true;  // obstacle velocities
    for (ObstacleField f : c.fields)
      if (dodge::Privileged(f)) return true;
  }
  return false;
}

PrivilegeClass Privilege(const PolicySpec& spec) {
  if (spec.observation.Privileged()) return PrivilegeClass::kVelocities;
  return spec.static_map ? PrivilegeClass::kMap : PrivilegeClass::kState;
}

const char* ToString(PrivilegeClass c) {
  switch (c) {
    case PrivilegeClass::kState:
      return "state";
    case PrivilegeClass::kMap:
      return "+map";
    case PrivilegeClass::kVelocities:
      return "+velocities";
  }
  return "?";
}

bool ObservationLayout::HasFeatures() const {
  for (const auto& c : components)
    if (c.kind == Kind::kCandidateClearance) return true;
  return false;
}

std::string ObservationLayout::Describe() const {
  std::ostringstream out;
  size_t i = 0;
  auto line = [&](size_t n, const std::string& what) {
    out << "| " << i << (n > 1 ? "-" + std::to_string(i + n - 1) : "") << " | " << what << " |\n";
    i += n;
  };
  for (const auto& c : components) {
    switch (c.kind) {
      case Kind::kGoalVelocity:
        line(3, "goal velocity, the constant (" + FormatDouble(c.value.x()) + ", " +
                    FormatDouble(c.value.y()) + ", " + FormatDouble(c.value.z()) + ") m/s");
        break;
      case Kind::kRotationMatrix:
        line(9, std::string("R_WB, ") +
                    (c.column_major ? "column-major (body x, y, z axes in W)" : "row-major"));
        break;
      case Kind::kPosition:
        line(3, "position p_WB (m)");
        break;
      case Kind::kVelocity:
        line(3, std::string("velocity (m/s), ") + (c.body_frame ? "body axes" : "world axes"));
        break;
      case Kind::kBodyRates:
        line(3, "body rates w_WB_B (rad/s)");
        break;
      case Kind::kQuaternion:
        line(4, "attitude q_WB: w, x, y, z");
        break;
      case Kind::kMotorSpeeds:
        line(4, "motor speeds (rad/s), rotors in the vehicle's order");
        break;
      case Kind::kPendingCommand:
        if (c.pending_presence) line(1, "1 when a command is pending (an action delay), else 0");
        line(4,
             "the command applied over the next step (action delay): collective thrust (m/s^2), "
             "body rates (rad/s); zeros without a delay");
        break;
      case Kind::kWorldBoxDistance: {
        std::string f;
        for (int face : c.faces) f += std::string(f.empty() ? "" : ", ") + kFaces[face] + " - p";
        line(c.faces.size(), "distance to the bounds: " + f + " (m)");
        break;
      }
      case Kind::kObstacles: {
        std::string f;
        for (ObstacleField field : c.fields)
          f += std::string(f.empty() ? "" : ", ") + FieldName(field) + " (" +
               std::to_string(FieldSize(field)) + ")";
        if (c.clamp_velocity_direction)
          f += " [velocity_direction: negative components clamped to 0]";
        if (std::find(c.fields.begin(), c.fields.end(), ObstacleField::kEstimatedVelocityWorld) !=
            c.fields.end())
          f += " [estimated_velocity_world: from the centres " + FormatDouble(c.velocity_interval) +
               " s apart]";
        if (std::find(c.fields.begin(), c.fields.end(), ObstacleField::kPreviousCentreWorld) !=
            c.fields.end())
          f += " [previous_centre_world: " + FormatDouble(c.velocity_interval) + " s before]";
        std::string sort = c.sort == ObservationComponent::Sort::kSurfaceDistance
                               ? "nearest by signed surface distance"
                               : "nearest by centre distance clipped at " +
                                     FormatDouble(c.clip_range) + " m (stable sort)";
        if (std::isfinite(c.behind))
          sort += ", those more than " + FormatDouble(c.behind) + " m behind along x left out";
        std::string beyond = c.pad_beyond_range
                                 ? "slots beyond " + FormatDouble(c.clip_range) + " m padded"
                                 : "slots beyond the range keep true values";
        std::string pad;
        for (double v : c.padding) pad += (pad.empty() ? "" : ", ") + FormatDouble(v);
        line(c.Size(), std::to_string(c.count) + " obstacle slots, " + sort + ", each: " + f +
                           "; " + beyond + "; empty slots (" + pad + ")");
        break;
      }
      case Kind::kCandidateClearance: {
        std::string speeds;
        for (double v : c.fan_speeds) speeds += (speeds.empty() ? "" : ", ") + FormatDouble(v);
        line(c.Size(),
             "[feature, computed by the policy] clearance (m, at most " +
                 FormatDouble(c.clearance_clip) + ") of each candidate velocity, speeds (" +
                 speeds + ") m/s x " + std::to_string(c.fan_headings) + " headings every " +
                 FormatDouble(c.fan_heading_step_deg) + " deg x " + std::to_string(c.fan_climbs) +
                 " climbs every " + FormatDouble(c.fan_climb_step_deg) +
                 " deg (innermost), from the " + std::to_string(c.count) + " nearest obstacles " +
                 (std::isfinite(c.behind)
                      ? "(none more than " + FormatDouble(c.behind) + " m behind) "
                      : "") +
                 FanVelocitiesText(c) +
                 (c.fan_model == ObservationComponent::FanModel::kLookahead
                      ? "; builtin:lookahead's two-segment model"
                      : ""));
        break;
      }
    }
  }
  return out.str();
}

std::vector<std::string> ObservationPresetNames() {
  return {"dodgedrone-v1", "teacher-v1", "student-v1"};
}

ObservationLayout ObservationPreset(const std::string& name) {
  using F = ObstacleField;
  using S = ObservationComponent::Sort;
  ObservationLayout l;
  l.name = name;
  ObservationComponent goal = Simple(Kind::kGoalVelocity);
  goal.value = Eigen::Vector3d(3, 0, 0);
  ObservationComponent rot = Simple(Kind::kRotationMatrix);
  ObservationComponent vel = Simple(Kind::kVelocity);
  if (name == "dodgedrone-v1") {
    ObservationComponent obs = Obstacles(10, {F::kRelativePositionWorld, F::kRadius},
                                         S::kClippedCentreDistance, 10.0, false, {10, 10, 10, 0});
    obs.tie_order = ObservationComponent::TieOrder::kDynamicFirst;
    l.components = {goal, rot, vel, obs};
    return l;
  }
  if (name == "teacher-v1" || name == "student-v1") {
    ObservationComponent box = Simple(Kind::kWorldBoxDistance);
    box.faces = {2, 3, 4, 5};
    std::vector<F> fields = {F::kClosestPointBody, F::kSurfaceDistance, F::kRadius};
    std::vector<double> padding = {10, 0, 0, 10, 0};
    if (name == "teacher-v1") {
      fields.push_back(F::kRelativeVelocityBody);
      padding.insert(padding.end(), {0, 0, 0});
    }
    ObservationComponent obs = Obstacles(10, fields, S::kSurfaceDistance, 10.0, true, padding);
    l.components = {goal, rot, Simple(Kind::kPosition), vel, Simple(Kind::kBodyRates), box, obs};
    return l;
  }
  std::string names;
  for (const auto& n : ObservationPresetNames()) names += (names.empty() ? "" : ", ") + n;
  throw InputError("observation preset '" + name + "': expected one of " + names);
}

namespace {

[[noreturn]] void Bad(const std::string& where, const std::string& what) {
  throw InputError(where + ": " + what);
}

std::vector<double> Doubles(const YAML::Node& n, const std::string& where) {
  if (!n.IsSequence()) Bad(where, "expected a list of numbers");
  std::vector<double> out;
  for (const auto& v : n) {
    try {
      out.push_back(v.as<double>());
    } catch (const YAML::Exception&) {
      Bad(where, "expected numbers, found " + DescribeYaml(v));
    }
  }
  return out;
}

std::string Text(const YAML::Node& n, const std::string& key, const std::string& fallback,
                 const std::string& where) {
  if (!n[key]) return fallback;
  if (!n[key].IsScalar()) Bad(where + "." + key, "expected text");
  return n[key].Scalar();
}

// A whole number from lo to hi under `key` (required), counting `what`.
int Whole(const YAML::Node& n, const std::string& key, int lo, int hi, const std::string& what,
          const std::string& where) {
  double v = 0;
  try {
    v = n[key].as<double>();
  } catch (const YAML::Exception&) {
    Bad(where + "." + key, "expected a number of " + what);
  }
  if (!(v >= lo && v <= hi && v == std::floor(v)))
    Bad(where + "." + key, "expected a whole number of " + what + " (" + std::to_string(lo) +
                               " to " + std::to_string(hi) + ")");
  return static_cast<int>(v);
}

double Number(const YAML::Node& n, const std::string& key, double fallback,
              const std::string& where) {
  if (!n[key]) return fallback;
  try {
    const double v = n[key].as<double>();
    if (std::isfinite(v)) return v;
  } catch (const YAML::Exception&) {
  }
  Bad(where + "." + key, "expected a number, found " + DescribeYaml(n[key]));
}

// `behind` (obstacles, candidate_clearance): a distance >= 0 (m); infinite (off) when absent.
double Behind(const YAML::Node& n, const std::string& where) {
  const double behind = Number(n, "behind", std::numeric_limits<double>::infinity(), where);
  if (!(behind >= 0)) Bad(where + ".behind", "expected a distance >= 0 (m)");
  return behind;
}

// A component's keys are its own: a key this benchmark does not know is refused, not ignored
// (a layout that silently drops `obstacle_velocities: false` trains a privileged policy). A few
// descriptive keys of the plugin format are accepted with the one value the benchmark implements.
void OnlyKeys(const YAML::Node& n, std::initializer_list<const char*> keys, const std::string& at) {
  for (const auto& kv : n) {
    const std::string key = kv.first.Scalar();
    if (key == "component" || key == "size") continue;
    if (std::find_if(keys.begin(), keys.end(), [&](const char* k) { return key == k; }) !=
        keys.end())
      continue;
    std::string known;
    for (const char* k : keys) known += std::string(known.empty() ? "" : ", ") + k;
    Bad(at + "." + key, "unknown key for component '" + n["component"].Scalar() + "' (" +
                            (known.empty() ? "it takes none besides size" : "known: " + known) +
                            ")");
  }
}

void FixedValue(const YAML::Node& n, const char* key, const char* value, const std::string& at) {
  if (n[key] && n[key].Scalar() != value)
    Bad(at + "." + key, std::string("the benchmark implements only '") + value + "', found '" +
                            n[key].Scalar() + "'");
}

}  // namespace

std::string ObservationLayoutJson(const ObservationLayout& layout) {
  const std::vector<std::string> presets = ObservationPresetNames();
  if (std::find(presets.begin(), presets.end(), layout.name) != presets.end())
    return JsonString(layout.name);
  auto numbers = [](const std::vector<double>& v) {
    std::string s = "[";
    for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + FormatDouble(v[i]);
    return s + "]";
  };
  std::string out = "[";
  for (size_t k = 0; k < layout.components.size(); ++k) {
    const ObservationComponent& c = layout.components[k];
    std::string e;
    switch (c.kind) {
      case Kind::kGoalVelocity:
        e = "\"component\": \"goal_velocity\", \"value\": " +
            numbers({c.value.x(), c.value.y(), c.value.z()});
        break;
      case Kind::kRotationMatrix:
        e = std::string("\"component\": \"rotation_matrix\", \"order\": ") +
            (c.column_major ? "\"column_major\"" : "\"row_major\"");
        break;
      case Kind::kPosition:
        e = "\"component\": \"position\"";
        break;
      case Kind::kVelocity:
        e = std::string("\"component\": \"velocity\", \"frame\": ") +
            (c.body_frame ? "\"body\"" : "\"world\"");
        break;
      case Kind::kBodyRates:
        e = "\"component\": \"body_rates\"";
        break;
      case Kind::kQuaternion:
        e = "\"component\": \"quaternion\"";
        break;
      case Kind::kMotorSpeeds:
        e = "\"component\": \"motor_speeds\"";
        break;
      case Kind::kPendingCommand:
        e = "\"component\": \"pending_command\"";
        if (c.pending_presence) e += ", \"presence\": true";
        break;
      case Kind::kWorldBoxDistance: {
        e = "\"component\": \"world_box_distance\", \"faces\": [";
        for (size_t i = 0; i < c.faces.size(); ++i)
          e += std::string(i ? ", " : "") + "\"" + kFaces[c.faces[i]] + "\"";
        e += "]";
        break;
      }
      case Kind::kObstacles: {
        e = "\"component\": \"obstacles\", \"count\": " + std::to_string(c.count) +
            ", \"fields\": [";
        for (size_t i = 0; i < c.fields.size(); ++i) {
          const std::string name = std::string("\"") + FieldName(c.fields[i]) + "\"";
          const bool clamp =
              c.fields[i] == ObstacleField::kVelocityDirection && c.clamp_velocity_direction;
          e += (i ? ", " : "") + (clamp ? "{" + name + ": {\"clamp\": true}}" : name);
        }
        e += "], \"sort\": ";
        e += c.sort == ObservationComponent::Sort::kSurfaceDistance ? "\"surface_distance\""
                                                                    : "\"clipped_centre_distance\"";
        e += ", \"clip_range\": " + FormatDouble(c.clip_range);
        if (std::isfinite(c.behind)) e += ", \"behind\": " + FormatDouble(c.behind);
        e += ", \"tie_order\": ";
        e += c.tie_order == ObservationComponent::TieOrder::kSceneList ? "\"scene_list\""
                                                                       : "\"dynamic_first\"";
        e += std::string(", \"beyond_range\": ") +
             (c.pad_beyond_range ? "\"pad\"" : "\"true_value\"") +
             ", \"padding\": " + numbers(c.padding);
        if (std::find(c.fields.begin(), c.fields.end(), ObstacleField::kEstimatedVelocityWorld) !=
                c.fields.end() ||
            std::find(c.fields.begin(), c.fields.end(), ObstacleField::kPreviousCentreWorld) !=
                c.fields.end())
          e += ", \"velocity_interval\": " + FormatDouble(c.velocity_interval);
        break;
      }
      case Kind::kCandidateClearance:
        e = "\"component\": \"candidate_clearance\", \"count\": " + std::to_string(c.count) +
            ", \"speeds\": " + numbers(c.fan_speeds) +
            ", \"headings\": " + std::to_string(c.fan_headings) +
            ", \"heading_step_deg\": " + FormatDouble(c.fan_heading_step_deg) +
            ", \"climbs\": " + std::to_string(c.fan_climbs) +
            ", \"climb_step_deg\": " + FormatDouble(c.fan_climb_step_deg) +
            ", \"clip\": " + FormatDouble(c.clearance_clip) +
            (c.fan_model == ObservationComponent::FanModel::kLookahead
                 ? ", \"model\": \"lookahead\""
                 : "") +
            (std::isfinite(c.behind) ? ", \"behind\": " + FormatDouble(c.behind) : "") +
            ", \"obstacle_velocities\": ";
        switch (c.fan_velocities) {
          case ObservationComponent::FanVelocities::kTrue:
            e += "true";
            break;
          case ObservationComponent::FanVelocities::kStill:
            e += "false";
            break;
          case ObservationComponent::FanVelocities::kEstimated:
            e += "\"estimated\", \"velocity_interval\": " + FormatDouble(c.velocity_interval);
            break;
        }
        break;
    }
    out += std::string(k ? ", " : "") + "{" + e + ", \"size\": " + std::to_string(c.Size()) + "}";
  }
  return out + "]";
}

ObservationLayout ParseObservationLayout(const YAML::Node& node, const std::string& where) {
  if (node.IsScalar()) return ObservationPreset(node.Scalar());
  if (!node.IsSequence()) Bad(where, "expected a preset name or a list of components");
  ObservationLayout l;
  l.name = "custom";
  for (size_t i = 0; i < node.size(); ++i) {
    const YAML::Node n = node[i];
    const std::string at = where + "[" + std::to_string(i) + "]";
    if (!n.IsMap() || !n["component"]) Bad(at, "expected a mapping with a 'component'");
    const std::string kind = n["component"].Scalar();
    ObservationComponent c;
    if (kind == "goal_velocity") {
      c.kind = Kind::kGoalVelocity;
      OnlyKeys(n, {"value", "frame"}, at);
      FixedValue(n, "frame", "world", at);
      const auto v = Doubles(n["value"], at + ".value");
      if (v.size() != 3) Bad(at + ".value", "expected 3 numbers");
      c.value = Eigen::Vector3d(v[0], v[1], v[2]);
    } else if (kind == "rotation_matrix") {
      c.kind = Kind::kRotationMatrix;
      OnlyKeys(n, {"order", "frame"}, at);
      FixedValue(n, "frame", "R_WB", at);
      const std::string order = Text(n, "order", "column_major", at);
      if (order != "column_major" && order != "row_major")
        Bad(at + ".order", "expected column_major or row_major, found '" + order + "'");
      c.column_major = order == "column_major";
    } else if (kind == "position") {
      c.kind = Kind::kPosition;
      OnlyKeys(n, {}, at);
    } else if (kind == "velocity") {
      c.kind = Kind::kVelocity;
      OnlyKeys(n, {"frame"}, at);
      const std::string frame = Text(n, "frame", "world", at);
      if (frame != "world" && frame != "body")
        Bad(at + ".frame", "expected world or body, found '" + frame + "'");
      c.body_frame = frame == "body";
    } else if (kind == "body_rates") {
      c.kind = Kind::kBodyRates;
      OnlyKeys(n, {}, at);
    } else if (kind == "quaternion") {
      c.kind = Kind::kQuaternion;
      OnlyKeys(n, {}, at);
    } else if (kind == "motor_speeds") {
      c.kind = Kind::kMotorSpeeds;
      OnlyKeys(n, {}, at);
    } else if (kind == "pending_command") {
      c.kind = Kind::kPendingCommand;
      OnlyKeys(n, {"presence"}, at);
      if (n["presence"]) {
        const std::string v = n["presence"].Scalar();
        if (v != "true" && v != "false") Bad(at + ".presence", "expected true or false");
        c.pending_presence = v == "true";
      }
    } else if (kind == "world_box_distance") {
      c.kind = Kind::kWorldBoxDistance;
      OnlyKeys(n, {"faces"}, at);
      if (!n["faces"] || !n["faces"].IsSequence()) Bad(at + ".faces", "expected a list of faces");
      for (const auto& f : n["faces"]) {
        const auto* it = std::find_if(std::begin(kFaces), std::end(kFaces),
                                      [&](const char* s) { return f.Scalar() == s; });
        if (it == std::end(kFaces))
          Bad(at + ".faces",
              "expected x_min, x_max, y_min, y_max, z_min or z_max, found '" + f.Scalar() + "'");
        c.faces.push_back(static_cast<int>(it - std::begin(kFaces)));
      }
    } else if (kind == "obstacles") {
      c.kind = Kind::kObstacles;
      OnlyKeys(n,
               {"count", "fields", "sort", "clip_range", "behind", "tie_order", "beyond_range",
                "padding", "candidates", "velocity_interval"},
               at);
      FixedValue(n, "candidates", "all", at);
      c.count = Whole(n, "count", 1, 1000, "slots", at);
      if (!n["fields"] || !n["fields"].IsSequence())
        Bad(at + ".fields", "expected a list of fields");
      for (const auto& f : n["fields"]) {
        std::string name = f.IsScalar() ? f.Scalar() : "";
        if (f.IsMap() && f.size() == 1) {
          name = f.begin()->first.Scalar();
          if (name == "velocity_direction" && f.begin()->second.IsMap() &&
              f.begin()->second["clamp"])
            c.clamp_velocity_direction = f.begin()->second["clamp"].as<bool>();
        }
        bool found = false;
        for (int k = 0; k <= static_cast<int>(ObstacleField::kPreviousCentreWorld); ++k) {
          if (name == FieldName(static_cast<ObstacleField>(k))) {
            c.fields.push_back(static_cast<ObstacleField>(k));
            found = true;
          }
        }
        if (!found) Bad(at + ".fields", "unknown obstacle field '" + name + "'");
      }
      const std::string sort = Text(n, "sort", "surface_distance", at);
      if (sort == "clipped_centre_distance")
        c.sort = ObservationComponent::Sort::kClippedCentreDistance;
      else if (sort != "surface_distance")
        Bad(at + ".sort",
            "expected clipped_centre_distance or surface_distance, found '" + sort + "'");
      if (n["clip_range"]) c.clip_range = n["clip_range"].as<double>();
      if (!(c.clip_range > 0)) Bad(at + ".clip_range", "expected a positive range (m)");
      if (n["behind"] && c.sort != ObservationComponent::Sort::kSurfaceDistance)
        Bad(at + ".behind", "only with sort: surface_distance");
      c.behind = Behind(n, at);
      const std::string tie = Text(n, "tie_order", "dynamic_first", at);
      if (tie == "scene_list")
        c.tie_order = ObservationComponent::TieOrder::kSceneList;
      else if (tie != "dynamic_first")
        Bad(at + ".tie_order", "expected dynamic_first or scene_list, found '" + tie + "'");
      const std::string beyond = Text(n, "beyond_range", "pad", at);
      if (beyond != "pad" && beyond != "true_value")
        Bad(at + ".beyond_range", "expected pad or true_value, found '" + beyond + "'");
      c.pad_beyond_range = beyond == "pad";
      if (n["velocity_interval"] &&
          std::find(c.fields.begin(), c.fields.end(), ObstacleField::kEstimatedVelocityWorld) ==
              c.fields.end() &&
          std::find(c.fields.begin(), c.fields.end(), ObstacleField::kPreviousCentreWorld) ==
              c.fields.end())
        Bad(at + ".velocity_interval",
            "only with the estimated_velocity_world or previous_centre_world field");
      c.velocity_interval = Number(n, "velocity_interval", c.velocity_interval, at);
      if (!(c.velocity_interval > 0))
        Bad(at + ".velocity_interval", "expected a positive time (s)");
      c.padding = n["padding"] ? Doubles(n["padding"], at + ".padding")
                               : std::vector<double>(c.SlotSize(), 0.0);
      if (c.padding.size() != c.SlotSize())
        Bad(at + ".padding", "expected " + std::to_string(c.SlotSize()) +
                                 " values (one slot), found " + std::to_string(c.padding.size()));
    } else if (kind == "candidate_clearance") {
      c.kind = Kind::kCandidateClearance;
      OnlyKeys(n,
               {"count", "speeds", "headings", "heading_step_deg", "climbs", "climb_step_deg",
                "clip", "obstacle_velocities", "velocity_interval", "model", "behind"},
               at);
      const std::string model = Text(n, "model", "reactive", at);
      if (model == "lookahead")
        c.fan_model = ObservationComponent::FanModel::kLookahead;
      else if (model != "reactive")
        Bad(at + ".model", "expected reactive or lookahead, found '" + model + "'");
      c.behind = Behind(n, at);
      c.count = Whole(n, "count", 1, kMaxFeatureSlots, "obstacle slots", at);
      if (n["speeds"]) c.fan_speeds = Doubles(n["speeds"], at + ".speeds");
      if (c.fan_speeds.empty() || *std::min_element(c.fan_speeds.begin(), c.fan_speeds.end()) < 0)
        Bad(at + ".speeds", "expected a list of speeds >= 0 (m/s)");
      if (n["headings"]) c.fan_headings = Whole(n, "headings", 1, 360, "headings", at);
      if (n["climbs"]) c.fan_climbs = Whole(n, "climbs", 1, 181, "climb angles", at);
      c.fan_heading_step_deg = Number(n, "heading_step_deg", c.fan_heading_step_deg, at);
      c.fan_climb_step_deg = Number(n, "climb_step_deg", c.fan_climb_step_deg, at);
      if (!(std::abs(c.fan_climb_step_deg) * (c.fan_climbs - 1) / 2 <= 90))
        Bad(at + ".climb_step_deg", "expected climb angles within +-90 degrees");
      c.clearance_clip = Number(n, "clip", c.clearance_clip, at);
      if (!(c.clearance_clip > 0)) Bad(at + ".clip", "expected a positive clearance (m)");
      if (n["obstacle_velocities"]) {
        const std::string moving = n["obstacle_velocities"].Scalar();
        if (moving != "true" && moving != "false" && moving != "estimated")
          Bad(at + ".obstacle_velocities",
              "expected true, false or estimated, found '" + moving + "'");
        c.fan_velocities = moving == "true"    ? ObservationComponent::FanVelocities::kTrue
                           : moving == "false" ? ObservationComponent::FanVelocities::kStill
                                               : ObservationComponent::FanVelocities::kEstimated;
      }
      if (n["velocity_interval"] &&
          c.fan_velocities != ObservationComponent::FanVelocities::kEstimated)
        Bad(at + ".velocity_interval", "only with obstacle_velocities: estimated");
      c.velocity_interval = Number(n, "velocity_interval", c.velocity_interval, at);
      if (!(c.velocity_interval > 0))
        Bad(at + ".velocity_interval", "expected a positive time (s)");
    } else {
      Bad(at + ".component",
          "unknown component '" + kind +
              "' (goal_velocity, rotation_matrix, position, velocity, "
              "body_rates, quaternion, motor_speeds, pending_command, world_box_distance, "
              "obstacles, candidate_clearance)");
    }
    if (n["size"]) {
      const double size = n["size"].as<double>();
      if (size != static_cast<double>(c.Size()))
        Bad(at + ".size", "the component declares " + FormatDouble(size) +
                              " values; the benchmark computes " + std::to_string(c.Size()) +
                              " for it");
    }
    l.components.push_back(c);
  }
  return l;
}

ObservationBuilder::ObservationBuilder(const ObservationLayout& layout, const Scenario& scenario,
                                       const CollisionWorld& world)
    : layout_(layout), scenario_(scenario), world_(world), size_(layout.Size()) {
  for (int pass = 0; pass < 2; ++pass) {
    for (size_t i = 0; i < world.num_objects(); ++i) {
      if (world.object(i).motion->IsStatic() == (pass == 1)) dynamic_first_.push_back(i);
    }
  }
  scene_order_.resize(world.num_objects());
  for (size_t i = 0; i < scene_order_.size(); ++i) scene_order_[i] = i;
  scratch_.reserve(world.num_objects());
  for (const ObservationComponent& c : layout.components)
    if (c.kind == Kind::kCandidateClearance)
      throw InputError("observation '" + layout.name +
                       "': candidate_clearance is a feature component, computed by the policy "
                       "from what it senses (its feature stage), not by the evaluator");
}

void ObservationBuilder::Build(const QuadState<double>& s, double t, double* out,
                               const Command<double>* pending) {
  const Eigen::Matrix3d R = s.q_WB.toRotationMatrix();
  // Bound minus position along a face's axis (faces 0..5: x_min, x_max, ..., z_max).
  auto bound_gap = [&](int face) {
    const int axis = face / 2;
    return (face % 2 == 0 ? scenario_.bounds.min(axis) : scenario_.bounds.max(axis)) - s.p_WB(axis);
  };
  for (size_t index = 0; index < layout_.components.size(); ++index) {
    const ObservationComponent& c = layout_.components[index];
    switch (c.kind) {
      case Kind::kGoalVelocity:
        for (int i = 0; i < 3; ++i) *out++ = c.value(i);
        break;
      case Kind::kRotationMatrix:
        for (int k = 0; k < 9; ++k) *out++ = c.column_major ? R(k % 3, k / 3) : R(k / 3, k % 3);
        break;
      case Kind::kPosition:
        for (int i = 0; i < 3; ++i) *out++ = s.p_WB(i);
        break;
      case Kind::kVelocity: {
        const Eigen::Vector3d v = c.body_frame ? Eigen::Vector3d(R.transpose() * s.v_WB) : s.v_WB;
        for (int i = 0; i < 3; ++i) *out++ = v(i);
        break;
      }
      case Kind::kBodyRates:
        for (int i = 0; i < 3; ++i) *out++ = s.w_WB_B(i);
        break;
      case Kind::kQuaternion:
        *out++ = s.q_WB.w();
        *out++ = s.q_WB.x();
        *out++ = s.q_WB.y();
        *out++ = s.q_WB.z();
        break;
      case Kind::kMotorSpeeds:
        for (int i = 0; i < 4; ++i) *out++ = s.motor_speeds(i);
        break;
      case Kind::kPendingCommand:
        if (c.pending_presence) *out++ = pending ? 1.0 : 0.0;
        *out++ = pending ? pending->collective_thrust : 0.0;
        for (int i = 0; i < 3; ++i) *out++ = pending ? pending->w_cmd_B(i) : 0.0;
        break;
      case Kind::kWorldBoxDistance:
        for (int face : c.faces) *out++ = bound_gap(face);
        break;
      case Kind::kObstacles:
        Obstacles(c, s, R, t, out);
        out += c.Size();
        break;
      case Kind::kCandidateClearance:
        DODGE_CHECK(false, "the constructor refuses feature components");
    }
  }
}

void ObservationBuilder::Obstacles(const ObservationComponent& c, const QuadState<double>& s,
                                   const Eigen::Matrix3d& R, double t, double* out) {
  const size_t slots = static_cast<size_t>(c.count);
  // The chosen objects, nearest first, with their surface distances when known.
  scratch_.clear();
  std::vector<ObjectDistance> nearest;
  if (c.sort == ObservationComponent::Sort::kSurfaceDistance) {
    auto query = [&](size_t k) {
      if (memo_ != nullptr && memo_->world == &world_ && memo_->k == k && memo_->t == t &&
          memo_->p_WB == s.p_WB && memo_->q_WB == s.q_WB.coeffs())
        return memo_->nearest;
      std::vector<ObjectDistance> found = world_.Nearest(s.p_WB, s.q_WB, t, k);
      if (memo_ != nullptr) *memo_ = {&world_, s.p_WB, s.q_WB.coeffs(), t, k, found};
      return found;
    };
    if (std::isfinite(c.behind)) {
      // The nearest `slots` of those not behind: ask for twice as many, then twice as many again,
      // until enough are left or the world has no more.
      for (size_t k = 2 * slots;; k *= 2) {
        std::vector<ObjectDistance> found = query(k);
        nearest.clear();
        for (const ObjectDistance& d : found)
          if (nearest.size() < slots && d.point_on_object_W.x() >= s.p_WB.x() - c.behind)
            nearest.push_back(d);
        if (nearest.size() == slots || found.size() < k) break;
      }
    } else {
      nearest = query(slots);
    }
    for (size_t k = 0; k < nearest.size(); ++k)
      scratch_.push_back({nearest[k].distance, k, nearest[k].object});
  } else {
    const std::vector<size_t>* order = c.tie_order == ObservationComponent::TieOrder::kDynamicFirst
                                           ? &dynamic_first_
                                           : &scene_order_;
    for (size_t k = 0; k < order->size(); ++k) {
      const size_t i = (*order)[k];
      const WorldObject& o = world_.object(i);
      const ObstacleState st = o.motion->At(t);
      if (!st.present) continue;
      const Eigen::Vector3d centre = st.p_WO + st.q_WO * o.shape.bounding_centre();
      scratch_.push_back({std::min((centre - s.p_WB).norm(), c.clip_range), k, i});
    }
    // Stable by key: equal keys (everything beyond the range) keep list order.
    const size_t keep = std::min(slots, scratch_.size());
    std::partial_sort(scratch_.begin(), scratch_.begin() + static_cast<long>(keep), scratch_.end(),
                      [](const Candidate& a, const Candidate& b) {
                        return a.key != b.key ? a.key < b.key : a.order < b.order;
                      });
    scratch_.resize(keep);
  }
  const Eigen::Matrix3d Rt = R.transpose();
  for (size_t slot = 0; slot < slots; ++slot) {
    const bool have = slot < scratch_.size();
    const bool beyond = have && c.pad_beyond_range && scratch_[slot].key >= c.clip_range;
    if (!have || beyond) {
      std::copy(c.padding.begin(), c.padding.end(), out);
      out += c.padding.size();
      continue;
    }
    const size_t i = scratch_[slot].object;
    const WorldObject& o = world_.object(i);
    const ObstacleState st = o.motion->At(t);
    const Eigen::Vector3d centre = st.p_WO + st.q_WO * o.shape.bounding_centre();
    std::optional<ObjectDistance> surface;
    if (c.sort == ObservationComponent::Sort::kSurfaceDistance)
      surface = nearest[scratch_[slot].order];
    auto need_surface = [&]() -> const ObjectDistance& {
      if (!surface) surface = world_.Distance(i, s.p_WB, s.q_WB, t);
      return *surface;
    };
    auto put3 = [&](const Eigen::Vector3d& v) {
      for (int k = 0; k < 3; ++k) *out++ = v(k);
    };
    for (ObstacleField f : c.fields) {
      switch (f) {
        case ObstacleField::kRelativePositionWorld:
          put3(centre - s.p_WB);
          break;
        case ObstacleField::kRelativePositionBody:
          put3(Rt * (centre - s.p_WB));
          break;
        case ObstacleField::kClosestPointWorld:
          put3(need_surface().point_on_object_W - s.p_WB);
          break;
        case ObstacleField::kClosestPointBody:
          put3(Rt * (need_surface().point_on_object_W - s.p_WB));
          break;
        case ObstacleField::kSurfaceDistance:
          *out++ = need_surface().distance;
          break;
        case ObstacleField::kRadius:
          *out++ = o.shape.bounding_radius();
          break;
        case ObstacleField::kDiameter:
          *out++ = 2.0 * o.shape.bounding_radius();
          break;
        case ObstacleField::kVelocityWorld:
          put3(st.v_WO);
          break;
        case ObstacleField::kRelativeVelocityBody:
          put3(Rt * (st.v_WO - s.v_WB));
          break;
        case ObstacleField::kEstimatedVelocityWorld: {
          // What a tracker sees: the centre's displacement over the last interval.
          Eigen::Vector3d v = Eigen::Vector3d::Zero();
          const double h = c.velocity_interval;
          if (t >= h * (1 - 1e-9)) {
            const ObstacleState past = o.motion->At(std::max(0.0, t - h));
            if (past.present)
              v = (centre - (past.p_WO + past.q_WO * o.shape.bounding_centre())) / h;
          }
          put3(v);
          break;
        }
        case ObstacleField::kCentreWorld:
          put3(centre);
          break;
        case ObstacleField::kPreviousCentreWorld: {
          // As kEstimatedVelocityWorld reads it: (centre - this) / interval is that estimate.
          Eigen::Vector3d before = centre;
          const double h = c.velocity_interval;
          if (t >= h * (1 - 1e-9)) {
            const ObstacleState past = o.motion->At(std::max(0.0, t - h));
            if (past.present) before = past.p_WO + past.q_WO * o.shape.bounding_centre();
          }
          put3(before);
          break;
        }
        case ObstacleField::kVelocityDirection: {
          const double speed = st.v_WO.norm();
          Eigen::Vector3d d =
              speed > 1e-9 ? Eigen::Vector3d(st.v_WO / speed) : Eigen::Vector3d::Zero();
          if (c.clamp_velocity_direction) d = d.cwiseMax(0.0);
          put3(d);
          break;
        }
      }
    }
  }
}

}  // namespace dodge
