// The observation vocabulary's functions and the builder. Each component type has its five
// functions side by side in one section below: Parse (from its YAML mapping), Describe (its
// lines for policy-info), Json (its keys beyond `component` and `size`), Privileged and Put (its
// values, for the sensed ones). Size is the type's own (observation_layout.h).
#include "dodge/evaluation/observation.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <type_traits>
#include <utility>

#include "dodge/evaluation/csv.h"
#include "dodge/physics/check.h"
#include "dodge/physics/errors.h"
#include "dodge/yaml/yaml_reader.h"

namespace dodge {

const char* ToString(ObstacleField f) {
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

bool IsPrivileged(ObstacleField f) {
  return f == ObstacleField::kVelocityWorld || f == ObstacleField::kRelativeVelocityBody ||
         f == ObstacleField::kVelocityDirection;
}

size_t component::Obstacles::SlotSize() const {
  size_t n = 0;
  for (ObstacleField f : fields) n += FieldSize(f);
  return n;
}

bool component::Obstacles::Has(ObstacleField field) const {
  return std::find(fields.begin(), fields.end(), field) != fields.end();
}

namespace {

using namespace component;  // NOLINT: the vocabulary's types, in this file only

// ---------------------------------------------------------------------------------------------
// Reading a component's mapping: the helpers every Parse below uses.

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

std::string JsonNumbers(const std::vector<double>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + FormatDouble(v[i]);
  return s + "]";
}

// Describe's output: one table row per run of value indices.
class Lines {
 public:
  void operator()(size_t n, const std::string& what) {
    out_ << "| " << i_ << (n > 1 ? "-" + std::to_string(i_ + n - 1) : "") << " | " << what
         << " |\n";
    i_ += n;
  }
  std::string str() const { return out_.str(); }

 private:
  std::ostringstream out_;
  size_t i_ = 0;
};

// What the evaluator senses at one instant, for the components' Put.
struct Sensed {
  const QuadState<double>& s;
  const Eigen::Matrix3d& R_WB;
  const AxisBox& bounds;
  const Command<double>* pending;
};

// Defaults, for the components that take no settings.
template <typename T>
void Parse(const YAML::Node& n, const std::string& at, T*) {
  OnlyKeys(n, {}, at);
}
template <typename T>
std::string Json(const T&) {
  return "";
}
template <typename T>
bool Privileged(const T&) {
  return false;
}

double* Put3(const Eigen::Vector3d& v, double* out) {
  for (int i = 0; i < 3; ++i) *out++ = v(i);
  return out;
}

// ---------------------------------------------------------------------------------------------
// goal_velocity

void Parse(const YAML::Node& n, const std::string& at, GoalVelocity* c) {
  OnlyKeys(n, {"value", "frame"}, at);
  FixedValue(n, "frame", "world", at);
  const auto v = Doubles(n["value"], at + ".value");
  if (v.size() != 3) Bad(at + ".value", "expected 3 numbers");
  c->value = Eigen::Vector3d(v[0], v[1], v[2]);
}
void Describe(const GoalVelocity& c, Lines& line) {
  line(3, "goal velocity, the constant (" + FormatDouble(c.value.x()) + ", " +
              FormatDouble(c.value.y()) + ", " + FormatDouble(c.value.z()) + ") m/s");
}
std::string Json(const GoalVelocity& c) {
  return ", \"value\": " + JsonNumbers({c.value.x(), c.value.y(), c.value.z()});
}
double* Put(const GoalVelocity& c, const Sensed&, double* out) { return Put3(c.value, out); }

// ---------------------------------------------------------------------------------------------
// rotation_matrix

void Parse(const YAML::Node& n, const std::string& at, RotationMatrix* c) {
  OnlyKeys(n, {"order", "frame"}, at);
  FixedValue(n, "frame", "R_WB", at);
  const std::string order = Text(n, "order", "column_major", at);
  if (order != "column_major" && order != "row_major")
    Bad(at + ".order", "expected column_major or row_major, found '" + order + "'");
  c->column_major = order == "column_major";
}
void Describe(const RotationMatrix& c, Lines& line) {
  line(9, std::string("R_WB, ") +
              (c.column_major ? "column-major (body x, y, z axes in W)" : "row-major"));
}
std::string Json(const RotationMatrix& c) {
  return std::string(", \"order\": ") + (c.column_major ? "\"column_major\"" : "\"row_major\"");
}
double* Put(const RotationMatrix& c, const Sensed& in, double* out) {
  const Eigen::Matrix3d& R = in.R_WB;
  for (int k = 0; k < 9; ++k) *out++ = c.column_major ? R(k % 3, k / 3) : R(k / 3, k % 3);
  return out;
}

// ---------------------------------------------------------------------------------------------
// position

void Describe(const Position&, Lines& line) { line(3, "position p_WB (m)"); }
double* Put(const Position&, const Sensed& in, double* out) { return Put3(in.s.p_WB, out); }

// ---------------------------------------------------------------------------------------------
// velocity

void Parse(const YAML::Node& n, const std::string& at, Velocity* c) {
  OnlyKeys(n, {"frame"}, at);
  const std::string frame = Text(n, "frame", "world", at);
  if (frame != "world" && frame != "body")
    Bad(at + ".frame", "expected world or body, found '" + frame + "'");
  c->body_frame = frame == "body";
}
void Describe(const Velocity& c, Lines& line) {
  line(3, std::string("velocity (m/s), ") + (c.body_frame ? "body axes" : "world axes"));
}
std::string Json(const Velocity& c) {
  return std::string(", \"frame\": ") + (c.body_frame ? "\"body\"" : "\"world\"");
}
double* Put(const Velocity& c, const Sensed& in, double* out) {
  return Put3(c.body_frame ? Eigen::Vector3d(in.R_WB.transpose() * in.s.v_WB) : in.s.v_WB, out);
}

// ---------------------------------------------------------------------------------------------
// body_rates

void Describe(const BodyRates&, Lines& line) { line(3, "body rates w_WB_B (rad/s)"); }
double* Put(const BodyRates&, const Sensed& in, double* out) { return Put3(in.s.w_WB_B, out); }

// ---------------------------------------------------------------------------------------------
// quaternion

void Describe(const Quaternion&, Lines& line) { line(4, "attitude q_WB: w, x, y, z"); }
double* Put(const Quaternion&, const Sensed& in, double* out) {
  *out++ = in.s.q_WB.w();
  *out++ = in.s.q_WB.x();
  *out++ = in.s.q_WB.y();
  *out++ = in.s.q_WB.z();
  return out;
}

// ---------------------------------------------------------------------------------------------
// motor_speeds

void Describe(const MotorSpeeds&, Lines& line) {
  line(4, "motor speeds (rad/s), rotors in the vehicle's order");
}
double* Put(const MotorSpeeds&, const Sensed& in, double* out) {
  for (int i = 0; i < 4; ++i) *out++ = in.s.motor_speeds(i);
  return out;
}

// ---------------------------------------------------------------------------------------------
// pending_command

void Parse(const YAML::Node& n, const std::string& at, PendingCommand* c) {
  OnlyKeys(n, {"presence"}, at);
  if (n["presence"]) {
    const std::string v = n["presence"].Scalar();
    if (v != "true" && v != "false") Bad(at + ".presence", "expected true or false");
    c->presence = v == "true";
  }
}
void Describe(const PendingCommand& c, Lines& line) {
  if (c.presence) line(1, "1 when a command is pending (an action delay), else 0");
  line(4,
       "the command applied over the next step (action delay): collective thrust (m/s^2), "
       "body rates (rad/s); zeros without a delay");
}
std::string Json(const PendingCommand& c) { return c.presence ? ", \"presence\": true" : ""; }
double* Put(const PendingCommand& c, const Sensed& in, double* out) {
  if (c.presence) *out++ = in.pending ? 1.0 : 0.0;
  *out++ = in.pending ? in.pending->collective_thrust : 0.0;
  for (int i = 0; i < 3; ++i) *out++ = in.pending ? in.pending->w_cmd_B(i) : 0.0;
  return out;
}

// ---------------------------------------------------------------------------------------------
// world_box_distance

const char* kFaces[6] = {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"};

void Parse(const YAML::Node& n, const std::string& at, WorldBoxDistance* c) {
  OnlyKeys(n, {"faces"}, at);
  if (!n["faces"] || !n["faces"].IsSequence()) Bad(at + ".faces", "expected a list of faces");
  for (const auto& f : n["faces"]) {
    const auto* it = std::find_if(std::begin(kFaces), std::end(kFaces),
                                  [&](const char* s) { return f.Scalar() == s; });
    if (it == std::end(kFaces))
      Bad(at + ".faces",
          "expected x_min, x_max, y_min, y_max, z_min or z_max, found '" + f.Scalar() + "'");
    c->faces.push_back(static_cast<int>(it - std::begin(kFaces)));
  }
}
void Describe(const WorldBoxDistance& c, Lines& line) {
  std::string f;
  for (int face : c.faces) f += std::string(f.empty() ? "" : ", ") + kFaces[face] + " - p";
  line(c.faces.size(), "distance to the bounds: " + f + " (m)");
}
std::string Json(const WorldBoxDistance& c) {
  std::string e = ", \"faces\": [";
  for (size_t i = 0; i < c.faces.size(); ++i)
    e += std::string(i ? ", " : "") + "\"" + kFaces[c.faces[i]] + "\"";
  return e + "]";
}
double* Put(const WorldBoxDistance& c, const Sensed& in, double* out) {
  // Bound minus position along a face's axis (faces 0..5: x_min, x_max, ..., z_max).
  for (int face : c.faces) {
    const int axis = face / 2;
    *out++ = (face % 2 == 0 ? in.bounds.min(axis) : in.bounds.max(axis)) - in.s.p_WB(axis);
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// obstacles (Put is ObservationBuilder::PutObstacles: it keeps the builder's scratch)

void Parse(const YAML::Node& n, const std::string& at, Obstacles* c) {
  OnlyKeys(n,
           {"count", "fields", "sort", "clip_range", "behind", "tie_order", "beyond_range",
            "padding", "candidates", "velocity_interval"},
           at);
  FixedValue(n, "candidates", "all", at);
  c->count = Whole(n, "count", 1, 1000, "slots", at);
  if (!n["fields"] || !n["fields"].IsSequence()) Bad(at + ".fields", "expected a list of fields");
  for (const auto& f : n["fields"]) {
    std::string name = f.IsScalar() ? f.Scalar() : "";
    if (f.IsMap() && f.size() == 1) {
      name = f.begin()->first.Scalar();
      if (name == "velocity_direction" && f.begin()->second.IsMap() && f.begin()->second["clamp"])
        c->clamp_velocity_direction = f.begin()->second["clamp"].as<bool>();
    }
    bool found = false;
    for (int k = 0; k <= static_cast<int>(ObstacleField::kPreviousCentreWorld); ++k) {
      if (name == ToString(static_cast<ObstacleField>(k))) {
        c->fields.push_back(static_cast<ObstacleField>(k));
        found = true;
      }
    }
    if (!found) Bad(at + ".fields", "unknown obstacle field '" + name + "'");
  }
  const std::string sort = Text(n, "sort", "surface_distance", at);
  if (sort == "clipped_centre_distance")
    c->sort = Obstacles::Sort::kClippedCentreDistance;
  else if (sort != "surface_distance")
    Bad(at + ".sort", "expected clipped_centre_distance or surface_distance, found '" + sort + "'");
  if (n["clip_range"]) c->clip_range = n["clip_range"].as<double>();
  if (!(c->clip_range > 0)) Bad(at + ".clip_range", "expected a positive range (m)");
  if (n["behind"] && c->sort != Obstacles::Sort::kSurfaceDistance)
    Bad(at + ".behind", "only with sort: surface_distance");
  c->behind = Behind(n, at);
  const std::string tie = Text(n, "tie_order", "dynamic_first", at);
  if (tie == "scene_list")
    c->tie_order = Obstacles::TieOrder::kSceneList;
  else if (tie != "dynamic_first")
    Bad(at + ".tie_order", "expected dynamic_first or scene_list, found '" + tie + "'");
  const std::string beyond = Text(n, "beyond_range", "pad", at);
  if (beyond != "pad" && beyond != "true_value")
    Bad(at + ".beyond_range", "expected pad or true_value, found '" + beyond + "'");
  c->pad_beyond_range = beyond == "pad";
  const bool tracked =
      c->Has(ObstacleField::kEstimatedVelocityWorld) || c->Has(ObstacleField::kPreviousCentreWorld);
  if (n["velocity_interval"] && !tracked)
    Bad(at + ".velocity_interval",
        "only with the estimated_velocity_world or previous_centre_world field");
  c->velocity_interval = Number(n, "velocity_interval", c->velocity_interval, at);
  if (!(c->velocity_interval > 0)) Bad(at + ".velocity_interval", "expected a positive time (s)");
  c->padding = n["padding"] ? Doubles(n["padding"], at + ".padding")
                            : std::vector<double>(c->SlotSize(), 0.0);
  if (c->padding.size() != c->SlotSize())
    Bad(at + ".padding", "expected " + std::to_string(c->SlotSize()) +
                             " values (one slot), found " + std::to_string(c->padding.size()));
}
void Describe(const Obstacles& c, Lines& line) {
  std::string f;
  for (ObstacleField field : c.fields)
    f += std::string(f.empty() ? "" : ", ") + ToString(field) + " (" +
         std::to_string(FieldSize(field)) + ")";
  if (c.clamp_velocity_direction) f += " [velocity_direction: negative components clamped to 0]";
  if (c.Has(ObstacleField::kEstimatedVelocityWorld))
    f += " [estimated_velocity_world: from the centres " + FormatDouble(c.velocity_interval) +
         " s apart]";
  if (c.Has(ObstacleField::kPreviousCentreWorld))
    f += " [previous_centre_world: " + FormatDouble(c.velocity_interval) + " s before]";
  std::string sort = c.sort == Obstacles::Sort::kSurfaceDistance
                         ? "nearest by signed surface distance"
                         : "nearest by centre distance clipped at " + FormatDouble(c.clip_range) +
                               " m (stable sort)";
  if (std::isfinite(c.behind))
    sort += ", those more than " + FormatDouble(c.behind) + " m behind along x left out";
  std::string beyond = c.pad_beyond_range
                           ? "slots beyond " + FormatDouble(c.clip_range) + " m padded"
                           : "slots beyond the range keep true values";
  std::string pad;
  for (double v : c.padding) pad += (pad.empty() ? "" : ", ") + FormatDouble(v);
  line(c.Size(), std::to_string(c.count) + " obstacle slots, " + sort + ", each: " + f + "; " +
                     beyond + "; empty slots (" + pad + ")");
}
std::string Json(const Obstacles& c) {
  std::string e = ", \"count\": " + std::to_string(c.count) + ", \"fields\": [";
  for (size_t i = 0; i < c.fields.size(); ++i) {
    const std::string name = std::string("\"") + ToString(c.fields[i]) + "\"";
    const bool clamp =
        c.fields[i] == ObstacleField::kVelocityDirection && c.clamp_velocity_direction;
    e += (i ? ", " : "") + (clamp ? "{" + name + ": {\"clamp\": true}}" : name);
  }
  e += "], \"sort\": ";
  e += c.sort == Obstacles::Sort::kSurfaceDistance ? "\"surface_distance\""
                                                   : "\"clipped_centre_distance\"";
  e += ", \"clip_range\": " + FormatDouble(c.clip_range);
  if (std::isfinite(c.behind)) e += ", \"behind\": " + FormatDouble(c.behind);
  e += ", \"tie_order\": ";
  e += c.tie_order == Obstacles::TieOrder::kSceneList ? "\"scene_list\"" : "\"dynamic_first\"";
  e += std::string(", \"beyond_range\": ") + (c.pad_beyond_range ? "\"pad\"" : "\"true_value\"") +
       ", \"padding\": " + JsonNumbers(c.padding);
  if (c.Has(ObstacleField::kEstimatedVelocityWorld) || c.Has(ObstacleField::kPreviousCentreWorld))
    e += ", \"velocity_interval\": " + FormatDouble(c.velocity_interval);
  return e;
}
bool Privileged(const Obstacles& c) {
  return std::any_of(c.fields.begin(), c.fields.end(),
                     [](ObstacleField f) { return IsPrivileged(f); });
}

// ---------------------------------------------------------------------------------------------
// candidate_clearance (a feature component: no Put; its values are the policy's feature stage's)

void Parse(const YAML::Node& n, const std::string& at, CandidateClearance* c) {
  using V = CandidateClearance::Velocities;
  OnlyKeys(n,
           {"count", "speeds", "headings", "heading_step_deg", "climbs", "climb_step_deg", "clip",
            "obstacle_velocities", "velocity_interval", "model", "behind"},
           at);
  const std::string model = Text(n, "model", "reactive", at);
  if (model == "lookahead")
    c->model = CandidateClearance::Model::kLookahead;
  else if (model != "reactive")
    Bad(at + ".model", "expected reactive or lookahead, found '" + model + "'");
  c->behind = Behind(n, at);
  c->count = Whole(n, "count", 1, kMaxFeatureSlots, "obstacle slots", at);
  if (n["speeds"]) c->speeds = Doubles(n["speeds"], at + ".speeds");
  if (c->speeds.empty() || *std::min_element(c->speeds.begin(), c->speeds.end()) < 0)
    Bad(at + ".speeds", "expected a list of speeds >= 0 (m/s)");
  if (n["headings"]) c->headings = Whole(n, "headings", 1, 360, "headings", at);
  if (n["climbs"]) c->climbs = Whole(n, "climbs", 1, 181, "climb angles", at);
  c->heading_step_deg = Number(n, "heading_step_deg", c->heading_step_deg, at);
  c->climb_step_deg = Number(n, "climb_step_deg", c->climb_step_deg, at);
  if (!(std::abs(c->climb_step_deg) * (c->climbs - 1) / 2 <= 90))
    Bad(at + ".climb_step_deg", "expected climb angles within +-90 degrees");
  c->clip = Number(n, "clip", c->clip, at);
  if (!(c->clip > 0)) Bad(at + ".clip", "expected a positive clearance (m)");
  if (n["obstacle_velocities"]) {
    const std::string moving = n["obstacle_velocities"].Scalar();
    if (moving != "true" && moving != "false" && moving != "estimated")
      Bad(at + ".obstacle_velocities", "expected true, false or estimated, found '" + moving + "'");
    c->velocities = moving == "true" ? V::kTrue : moving == "false" ? V::kStill : V::kEstimated;
  }
  if (n["velocity_interval"] && c->velocities != V::kEstimated)
    Bad(at + ".velocity_interval", "only with obstacle_velocities: estimated");
  c->velocity_interval = Number(n, "velocity_interval", c->velocity_interval, at);
  if (!(c->velocity_interval > 0)) Bad(at + ".velocity_interval", "expected a positive time (s)");
}
std::string FanVelocitiesText(const CandidateClearance& c) {
  switch (c.velocities) {
    case CandidateClearance::Velocities::kTrue:
      return "moving at their velocities [privileged]";
    case CandidateClearance::Velocities::kStill:
      return "as if they stood still";
    case CandidateClearance::Velocities::kEstimated:
      return "moving at the velocities estimated from their centres " +
             FormatDouble(c.velocity_interval) + " s apart";
  }
  return "?";
}
void Describe(const CandidateClearance& c, Lines& line) {
  std::string speeds;
  for (double v : c.speeds) speeds += (speeds.empty() ? "" : ", ") + FormatDouble(v);
  line(c.Size(),
       "[feature, computed by the policy] clearance (m, at most " + FormatDouble(c.clip) +
           ") of each candidate velocity, speeds (" + speeds + ") m/s x " +
           std::to_string(c.headings) + " headings every " + FormatDouble(c.heading_step_deg) +
           " deg x " + std::to_string(c.climbs) + " climbs every " +
           FormatDouble(c.climb_step_deg) + " deg (innermost), from the " +
           std::to_string(c.count) + " nearest obstacles " +
           (std::isfinite(c.behind) ? "(none more than " + FormatDouble(c.behind) + " m behind) "
                                    : "") +
           FanVelocitiesText(c) +
           (c.model == CandidateClearance::Model::kLookahead
                ? "; builtin:lookahead's two-segment model"
                : ""));
}
std::string Json(const CandidateClearance& c) {
  std::string e =
      ", \"count\": " + std::to_string(c.count) + ", \"speeds\": " + JsonNumbers(c.speeds) +
      ", \"headings\": " + std::to_string(c.headings) +
      ", \"heading_step_deg\": " + FormatDouble(c.heading_step_deg) +
      ", \"climbs\": " + std::to_string(c.climbs) +
      ", \"climb_step_deg\": " + FormatDouble(c.climb_step_deg) +
      ", \"clip\": " + FormatDouble(c.clip) +
      (c.model == CandidateClearance::Model::kLookahead ? ", \"model\": \"lookahead\"" : "") +
      (std::isfinite(c.behind) ? ", \"behind\": " + FormatDouble(c.behind) : "") +
      ", \"obstacle_velocities\": ";
  switch (c.velocities) {
    case CandidateClearance::Velocities::kTrue:
      return e + "true";
    case CandidateClearance::Velocities::kStill:
      return e + "false";
    case CandidateClearance::Velocities::kEstimated:
      return e + "\"estimated\", \"velocity_interval\": " + FormatDouble(c.velocity_interval);
  }
  return e;
}
bool Privileged(const CandidateClearance& c) {
  return c.velocities == CandidateClearance::Velocities::kTrue;  // obstacle velocities
}

// ---------------------------------------------------------------------------------------------
// The variant's dispatch: by name, over the alternatives in their order.

template <size_t I = 0>
ObservationComponent ParseNamed(const std::string& name, const YAML::Node& n,
                                const std::string& at) {
  if constexpr (I < std::variant_size_v<ObservationComponent>) {
    using T = std::variant_alternative_t<I, ObservationComponent>;
    if (name != T::kName) return ParseNamed<I + 1>(name, n, at);
    T c;
    Parse(n, at, &c);
    return c;
  } else {
    std::string names;
    [&]<size_t... K>(std::index_sequence<K...>) {
      ((names +=
        std::string(K ? ", " : "") + std::variant_alternative_t<K, ObservationComponent>::kName),
       ...);
    }
    (std::make_index_sequence<std::variant_size_v<ObservationComponent>>{});
    Bad(at + ".component", "unknown component '" + name + "' (" + names + ")");
  }
}

Obstacles MakeObstacles(int count, std::vector<ObstacleField> fields, Obstacles::Sort sort,
                        double clip, bool pad, std::vector<double> padding) {
  Obstacles c;
  c.count = count;
  c.fields = std::move(fields);
  c.sort = sort;
  c.clip_range = clip;
  c.pad_beyond_range = pad;
  c.padding = std::move(padding);
  return c;
}

}  // namespace

size_t Size(const ObservationComponent& c) {
  return std::visit([](const auto& x) { return x.Size(); }, c);
}

const char* Name(const ObservationComponent& c) {
  return std::visit([](const auto& x) -> const char* { return x.kName; }, c);
}

bool IsSensed(const ObservationComponent& c) {
  return !std::holds_alternative<CandidateClearance>(c);
}

bool IsPrivileged(const ObservationComponent& c) {
  return std::visit([](const auto& x) { return Privileged(x); }, c);
}

size_t ObservationLayout::Size() const {
  size_t n = 0;
  for (const auto& c : components) n += dodge::Size(c);
  return n;
}

bool ObservationLayout::Privileged() const {
  return std::any_of(components.begin(), components.end(),
                     [](const ObservationComponent& c) { return IsPrivileged(c); });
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
  return !std::all_of(components.begin(), components.end(),
                      [](const ObservationComponent& c) { return IsSensed(c); });
}

std::string ObservationLayout::Describe() const {
  Lines lines;
  for (const auto& c : components) std::visit([&](const auto& x) { dodge::Describe(x, lines); }, c);
  return lines.str();
}

std::vector<std::string> ObservationPresetNames() {
  return {"dodgedrone-v1", "teacher-v1", "student-v1"};
}

ObservationLayout ObservationPreset(const std::string& name) {
  using F = ObstacleField;
  using S = Obstacles::Sort;
  ObservationLayout l;
  l.name = name;
  GoalVelocity goal;
  goal.value = Eigen::Vector3d(3, 0, 0);
  if (name == "dodgedrone-v1") {
    Obstacles obs = MakeObstacles(10, {F::kRelativePositionWorld, F::kRadius},
                                  S::kClippedCentreDistance, 10.0, false, {10, 10, 10, 0});
    obs.tie_order = Obstacles::TieOrder::kDynamicFirst;
    l.components = {goal, RotationMatrix{}, Velocity{}, obs};
    return l;
  }
  if (name == "teacher-v1" || name == "student-v1") {
    WorldBoxDistance box;
    box.faces = {2, 3, 4, 5};
    std::vector<F> fields = {F::kClosestPointBody, F::kSurfaceDistance, F::kRadius};
    std::vector<double> padding = {10, 0, 0, 10, 0};
    if (name == "teacher-v1") {
      fields.push_back(F::kRelativeVelocityBody);
      padding.insert(padding.end(), {0, 0, 0});
    }
    Obstacles obs = MakeObstacles(10, fields, S::kSurfaceDistance, 10.0, true, padding);
    l.components = {goal, RotationMatrix{}, Position{}, Velocity{}, BodyRates{}, box, obs};
    return l;
  }
  std::string names;
  for (const auto& n : ObservationPresetNames()) names += (names.empty() ? "" : ", ") + n;
  throw InputError("observation preset '" + name + "': expected one of " + names);
}

std::string ObservationLayoutJson(const ObservationLayout& layout) {
  const std::vector<std::string> presets = ObservationPresetNames();
  if (std::find(presets.begin(), presets.end(), layout.name) != presets.end())
    return JsonString(layout.name);
  std::string out = "[";
  for (size_t k = 0; k < layout.components.size(); ++k) {
    const ObservationComponent& c = layout.components[k];
    const std::string keys = std::visit([](const auto& x) { return Json(x); }, c);
    out += std::string(k ? ", " : "") + "{\"component\": \"" + Name(c) + "\"" + keys +
           ", \"size\": " + std::to_string(dodge::Size(c)) + "}";
  }
  return out + "]";
}

ObservationLayout ParseObservationLayout(const std::string& text, const std::string& where) {
  const YAML::Node node = YamlFields::ParseDocument(text, where);
  if (node.IsScalar()) {
    try {
      return ObservationPreset(node.Scalar());
    } catch (const InputError& e) {
      throw InputError(where + ": " + e.what());  // the preset's message does not know the file
    }
  }
  if (!node.IsSequence()) Bad(where, "expected a preset name or a list of components");
  ObservationLayout l;
  l.name = "custom";
  for (size_t i = 0; i < node.size(); ++i) {
    const YAML::Node n = node[i];
    const std::string at = where + "[" + std::to_string(i) + "]";
    if (!n.IsMap() || !n["component"]) Bad(at, "expected a mapping with a 'component'");
    ObservationComponent c = ParseNamed(n["component"].Scalar(), n, at);
    if (n["size"]) {
      const double size = n["size"].as<double>();
      if (size != static_cast<double>(dodge::Size(c)))
        Bad(at + ".size", "the component declares " + FormatDouble(size) +
                              " values; the benchmark computes " + std::to_string(dodge::Size(c)) +
                              " for it");
    }
    l.components.push_back(std::move(c));
  }
  return l;
}

// ---------------------------------------------------------------------------------------------
// The builder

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
    if (!IsSensed(c))
      throw InputError("observation '" + layout.name + "': " + Name(c) +
                       " is a feature component, computed by the policy "
                       "from what it senses (its feature stage), not by the evaluator");
}

void ObservationBuilder::Build(const QuadState<double>& s, double t, double* out,
                               const Command<double>* pending) {
  const Eigen::Matrix3d R = s.q_WB.toRotationMatrix();
  const Sensed in{s, R, scenario_.bounds, pending};
  for (const ObservationComponent& component : layout_.components) {
    out = std::visit(
        [&](const auto& c) -> double* {
          using T = std::decay_t<decltype(c)>;
          if constexpr (std::is_same_v<T, Obstacles>) {
            PutObstacles(c, s, R, t, out);
            return out + c.Size();
          } else if constexpr (std::is_same_v<T, CandidateClearance>) {
            DODGE_CHECK(false, "the constructor refuses feature components");
            return out;
          } else {
            return Put(c, in, out);
          }
        },
        component);
  }
}

void ObservationBuilder::PutObstacles(const component::Obstacles& c, const QuadState<double>& s,
                                      const Eigen::Matrix3d& R, double t, double* out) {
  const size_t slots = static_cast<size_t>(c.count);
  // The chosen objects, nearest first, with their surface distances when known.
  scratch_.clear();
  std::vector<ObjectDistance> nearest;
  if (c.sort == Obstacles::Sort::kSurfaceDistance) {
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
    const std::vector<size_t>* order =
        c.tie_order == Obstacles::TieOrder::kDynamicFirst ? &dynamic_first_ : &scene_order_;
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
    if (c.sort == Obstacles::Sort::kSurfaceDistance) surface = nearest[scratch_[slot].order];
    auto need_surface = [&]() -> const ObjectDistance& {
      if (!surface) surface = world_.Distance(i, s.p_WB, s.q_WB, t);
      return *surface;
    };
    // The bounding centre `velocity_interval` before, when the obstacle was there then.
    auto centre_before = [&]() -> std::optional<Eigen::Vector3d> {
      const double h = c.velocity_interval;
      if (t < h * (1 - 1e-9)) return std::nullopt;
      const ObstacleState past = o.motion->At(std::max(0.0, t - h));
      if (!past.present) return std::nullopt;
      return Eigen::Vector3d(past.p_WO + past.q_WO * o.shape.bounding_centre());
    };
    for (ObstacleField f : c.fields) {
      switch (f) {
        case ObstacleField::kRelativePositionWorld:
          out = Put3(centre - s.p_WB, out);
          break;
        case ObstacleField::kRelativePositionBody:
          out = Put3(Rt * (centre - s.p_WB), out);
          break;
        case ObstacleField::kClosestPointWorld:
          out = Put3(need_surface().point_on_object_W - s.p_WB, out);
          break;
        case ObstacleField::kClosestPointBody:
          out = Put3(Rt * (need_surface().point_on_object_W - s.p_WB), out);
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
          out = Put3(st.v_WO, out);
          break;
        case ObstacleField::kRelativeVelocityBody:
          out = Put3(Rt * (st.v_WO - s.v_WB), out);
          break;
        case ObstacleField::kEstimatedVelocityWorld: {
          // What a tracker sees: the centre's displacement over the last interval.
          const std::optional<Eigen::Vector3d> before = centre_before();
          out = Put3(before ? Eigen::Vector3d((centre - *before) / c.velocity_interval)
                            : Eigen::Vector3d::Zero(),
                     out);
          break;
        }
        case ObstacleField::kCentreWorld:
          out = Put3(centre, out);
          break;
        case ObstacleField::kPreviousCentreWorld:
          // As kEstimatedVelocityWorld reads it: (centre - this) / interval is that estimate.
          out = Put3(centre_before().value_or(centre), out);
          break;
        case ObstacleField::kVelocityDirection: {
          const double speed = st.v_WO.norm();
          Eigen::Vector3d d =
              speed > 1e-9 ? Eigen::Vector3d(st.v_WO / speed) : Eigen::Vector3d::Zero();
          if (c.clamp_velocity_direction) d = d.cwiseMax(0.0);
          out = Put3(d, out);
          break;
        }
      }
    }
  }
}

}  // namespace dodge
