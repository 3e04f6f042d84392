#include "dodge/training/env.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <sstream>
#include <thread>

#include "dodge/evaluation/csv.h"
#include "dodge/evaluation/generator.h"
#include "dodge/evaluation/observation.h"
#include "dodge/evaluation/random.h"
#include "dodge/evaluation/suite.h"
#include "dodge/physics/check.h"
#include "dodge/physics/errors.h"
#include "dodge/physics/tracking.h"
#include "dodge/policies/expert.h"
#include "dodge/policies/planning/candidate_fan.h"
#include "dodge/yaml/yaml_reader.h"
#include "env_yaml.h"

namespace dodge {

ActionConfig ParseActionConfig(const YAML::Node& node, const std::string& where) {
  using Mode = ActionConfig::Mode;
  YamlFields f(node, where, "environment.action");
  ActionConfig c;
  const std::string mode = f.String("mode", c.ModeName());
  if (mode == "velocity")
    c.mode = Mode::kVelocity;
  else if (mode == "candidates")
    c.mode = Mode::kCandidates;
  else if (mode != "ctbr")
    f.Fail("mode", "ctbr, velocity or candidates", mode);
  // Settings of another mode are refused rather than ignored.
  const std::vector<std::pair<const char*, std::vector<Mode>>> owners = {
      {"velocity_centre", {Mode::kVelocity}},
      {"velocity_scale", {Mode::kVelocity}},
      {"velocity_gain", {Mode::kVelocity, Mode::kCandidates}},
      {"candidate_speeds", {Mode::kCandidates}},
      {"candidate_headings", {Mode::kCandidates}},
      {"candidate_heading_step_deg", {Mode::kCandidates}},
      {"candidate_climbs", {Mode::kCandidates}},
      {"candidate_climb_step_deg", {Mode::kCandidates}}};
  for (const auto& [key, modes] : owners) {
    if (f.Has(key) && std::find(modes.begin(), modes.end(), c.mode) == modes.end())
      f.Fail(key,
             std::string("a setting of mode ") + (modes.size() > 1 ? "velocity or candidates"
                                                  : modes[0] == Mode::kVelocity ? "velocity"
                                                                                : "candidates"),
             std::string("mode ") + c.ModeName());
  }
  c.velocity_centre = f.Vector<3>("velocity_centre", c.velocity_centre);
  c.velocity_scale = f.Vector<3>("velocity_scale", c.velocity_scale);
  c.velocity_gain = f.Number("velocity_gain", c.velocity_gain);
  if (!(c.velocity_scale.minCoeff() > 0))
    f.Fail("velocity_scale", "three positive speeds (m/s)", "a value <= 0");
  if (!(c.velocity_gain > 0)) f.Fail("velocity_gain", "a positive gain (1/s)", "<= 0");
  if (f.Has("candidate_speeds")) c.candidate_speeds = f.Numbers("candidate_speeds");
  if (c.candidate_speeds.empty() ||
      *std::min_element(c.candidate_speeds.begin(), c.candidate_speeds.end()) < 0)
    f.Fail("candidate_speeds", "a list of speeds >= 0 (m/s)", "an empty list or a negative speed");
  auto count = [&](const char* key, int fallback) {
    const double v = f.Number(key, fallback);
    if (!(v >= 1 && v <= 99 && v == std::floor(v)))
      f.Fail(key, "a whole number from 1 to 99", FormatDouble(v));
    return static_cast<int>(v);
  };
  c.candidate_headings = count("candidate_headings", c.candidate_headings);
  c.candidate_climbs = count("candidate_climbs", c.candidate_climbs);
  c.candidate_heading_step_deg =
      f.Number("candidate_heading_step_deg", c.candidate_heading_step_deg);
  c.candidate_climb_step_deg = f.Number("candidate_climb_step_deg", c.candidate_climb_step_deg);
  if (!(std::abs(c.candidate_climb_step_deg) * (c.candidate_climbs - 1) / 2 <= 90))
    f.Fail("candidate_climb_step_deg", "climb angles within +-90 degrees",
           FormatDouble(c.candidate_climb_step_deg));
  f.Finish();
  return c;
}

TrackerInputs FindTrackerInputs(const ObservationLayout& layout) {
  std::optional<size_t> rotation, velocity;
  size_t at = 0;
  for (const auto& c : layout.components) {
    const auto* r = std::get_if<component::RotationMatrix>(&c);
    const auto* v = std::get_if<component::Velocity>(&c);
    if (r && r->column_major && !rotation) rotation = at;
    if (v && !v->body_frame && !velocity) velocity = at;
    at += Size(c);
  }
  if (!rotation || !velocity)
    throw InputError("observation '" + layout.name +
                     "': the velocity action needs rotation_matrix (column-major) and velocity "
                     "(world axes) in the observation");
  return {*rotation, *velocity};
}

SlotBlock FindSlotBlock(const ObservationLayout& layout) {
  std::optional<SlotBlock> block;
  std::optional<size_t> velocity;
  size_t at = 0;
  for (const auto& c : layout.components) {
    const auto* o = std::get_if<component::Obstacles>(&c);
    const auto* v = std::get_if<component::Velocity>(&c);
    if (o && !block) block = SlotBlock{at, static_cast<size_t>(o->count), o->SlotSize(), 0};
    if (v && !v->body_frame && !velocity) velocity = at;
    at += Size(c);
  }
  if (!block || !velocity || block->count == 0)
    throw InputError("observation '" + layout.name +
                     "': the slot encoder needs an obstacles component and velocity (world axes) "
                     "in the observation");
  block->velocity = *velocity;
  return *block;
}

size_t FindCandidateClearance(const ObservationLayout& layout,
                              const std::vector<Eigen::Vector3d>& candidates) {
  size_t at = 0;
  for (const auto& c : layout.components) {
    if (const auto* cc = std::get_if<component::CandidateClearance>(&c)) {
      const std::vector<Eigen::Vector3d> fan = CandidateFan(
          cc->speeds, cc->headings, cc->heading_step_deg, cc->climbs, cc->climb_step_deg);
      bool same = fan.size() == candidates.size();
      for (size_t k = 0; same && k < fan.size(); ++k)
        same = (fan[k] - candidates[k]).norm() <= 1e-9;
      if (same) return at;
    }
    at += Size(c);
  }
  throw InputError("observation '" + layout.name +
                   "': the candidate head needs a candidate_clearance component with the "
                   "action's own fan (the same speeds, headings, climbs and steps)");
}

ActionMap ActionMap::ForVehicle(const VehicleParams& vehicle, const ActionConfig& config) {
  const DynamicsParams<double>& d = vehicle.dynamics();
  ActionMap m;
  m.config = config;
  m.thrust_hover = d.gravity;
  m.thrust_scale = d.collective_thrust_max - d.gravity;
  DODGE_CHECK(m.thrust_scale > 0, "the vehicle cannot lift itself");
  m.rate_scale = d.body_rate_limit;
  m.dynamics = d;
  if (config.mode == ActionConfig::Mode::kCandidates)
    m.candidates = CandidateFan(config.candidate_speeds, config.candidate_headings,
                                config.candidate_heading_step_deg, config.candidate_climbs,
                                config.candidate_climb_step_deg);
  return m;
}

Command<double> ActionMap::ToCommand(const float* a) const {
  DODGE_CHECK(config.mode == ActionConfig::Mode::kCtbr, "a tracked action needs the state");
  auto clip = [](float v) { return std::clamp(static_cast<double>(v), -1.0, 1.0); };
  const double thrust = std::max(0.0, thrust_hover + clip(a[0]) * thrust_scale);
  return Command<double>::Ctbr(
      thrust, Eigen::Vector3d(clip(a[1]) * rate_scale.x(), clip(a[2]) * rate_scale.y(),
                              clip(a[3]) * rate_scale.z()));
}

Command<double> ActionMap::ToCommand(const float* a, const QuadState<double>& s) const {
  if (config.mode == ActionConfig::Mode::kCtbr) return ToCommand(a);
  Eigen::Vector3d v_des;
  if (config.mode == ActionConfig::Mode::kCandidates) {
    const long k = std::lround(a[0]);
    DODGE_CHECK(k >= 0 && k < static_cast<long>(candidates.size()), "candidate index out of range");
    v_des = candidates[static_cast<size_t>(k)];
  } else {
    for (int k = 0; k < 3; ++k)
      v_des(k) = config.velocity_centre(k) +
                 std::clamp(static_cast<double>(a[k]), -1.0, 1.0) * config.velocity_scale(k);
  }
  return TrackAcceleration(dynamics, s.q_WB.toRotationMatrix(),
                           config.velocity_gain * (v_des - s.v_WB), 0.0);
}

std::array<float, 3> ActionMap::FromWantedVelocity(const Eigen::Vector3d& v) const {
  DODGE_CHECK(config.mode == ActionConfig::Mode::kVelocity, "FromWantedVelocity: velocity mode");
  std::array<float, 3> a{};
  for (int k = 0; k < 3; ++k)
    a[static_cast<size_t>(k)] = static_cast<float>(
        std::clamp((v(k) - config.velocity_centre(k)) / config.velocity_scale(k), -1.0, 1.0));
  return a;
}

int ActionMap::NearestCandidate(const Eigen::Vector3d& v) const {
  DODGE_CHECK(!candidates.empty(), "NearestCandidate: candidates mode");
  int best = 0;
  double best_d = (candidates[0] - v).squaredNorm();
  for (size_t k = 1; k < candidates.size(); ++k) {
    const double d = (candidates[k] - v).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = static_cast<int>(k);
    }
  }
  return best;
}

std::array<float, 4> ActionMap::FromCommand(const Command<double>& c) const {
  DODGE_CHECK(config.mode == ActionConfig::Mode::kCtbr, "FromCommand is for ctbr actions");
  auto clip = [](double v) { return static_cast<float>(std::clamp(v, -1.0, 1.0)); };
  return {clip((c.collective_thrust - thrust_hover) / thrust_scale),
          clip(c.w_cmd_B.x() / rate_scale.x()), clip(c.w_cmd_B.y() / rate_scale.y()),
          clip(c.w_cmd_B.z() / rate_scale.z())};
}

RewardConfig ParseRewardConfig(const YAML::Node& node, const std::string& where) {
  YamlFields f(node, where, "reward");
  RewardConfig c;
  c.progress = f.Number("progress", c.progress);
  c.position = f.Number("position", c.position);
  c.velocity = f.Number("velocity", c.velocity);
  const std::string form = f.String("velocity_form", "speed");
  if (form == "goal_error")
    c.velocity_form = RewardConfig::VelocityForm::kGoalError;
  else if (form != "speed")
    f.Fail("velocity_form", "speed or goal_error", form);
  c.goal_velocity = f.Vector<3>("goal_velocity", c.goal_velocity);
  c.velocity_mask = f.Vector<3>("velocity_mask", c.velocity_mask);
  c.velocity_cap = f.Number("velocity_cap", c.velocity_cap);
  c.acceleration = f.Number("acceleration", c.acceleration);
  c.jerk = f.Number("jerk", c.jerk);
  c.body_rate = f.Number("body_rate", c.body_rate);
  c.proximity = f.Number("proximity", c.proximity);
  c.proximity_count = static_cast<int>(f.Number("proximity_count", c.proximity_count));
  c.proximity_margin = f.Number("proximity_margin", c.proximity_margin);
  c.proximity_scale = f.Number("proximity_scale", c.proximity_scale);
  if (c.proximity_scale <= 0) f.Fail("proximity_scale", "a positive length (m)", "<= 0");
  if (c.proximity_count < 0) f.Fail("proximity_count", "a count >= 0", "a negative number");
  c.proximity_ahead_only = f.Bool("proximity_ahead_only", c.proximity_ahead_only);
  c.course = f.Number("course", c.course);
  c.course_horizon = f.Number("course_horizon", c.course_horizon);
  c.course_scale = f.Number("course_scale", c.course_scale);
  if (!(c.course_horizon > 0)) f.Fail("course_horizon", "a positive time (s)", "<= 0");
  if (!(c.course_scale > 0)) f.Fail("course_scale", "a positive length (m)", "<= 0");
  c.survive = f.Number("survive", c.survive);
  c.goal = f.Number("goal", c.goal);
  c.crash = f.Number("crash", c.crash);
  c.out_of_bounds = f.Number("out_of_bounds", c.out_of_bounds);
  f.Finish();
  return c;
}

std::string RewardConfig::ToYaml() const {
  std::ostringstream o;
  o.precision(17);
  o << "{progress: " << progress << ", position: " << position << ", velocity: " << velocity
    << ", velocity_form: " << (velocity_form == VelocityForm::kGoalError ? "goal_error" : "speed")
    << ", goal_velocity: [" << goal_velocity.x() << ", " << goal_velocity.y() << ", "
    << goal_velocity.z() << "]"
    << ", velocity_mask: [" << velocity_mask.x() << ", " << velocity_mask.y() << ", "
    << velocity_mask.z() << "], velocity_cap: " << velocity_cap
    << ", acceleration: " << acceleration << ", jerk: " << jerk << ", body_rate: " << body_rate
    << ", proximity: " << proximity << ", proximity_count: " << proximity_count
    << ", proximity_margin: " << proximity_margin << ", proximity_scale: " << proximity_scale
    << ", proximity_ahead_only: " << (proximity_ahead_only ? "true" : "false")
    << ", course: " << course << ", course_horizon: " << course_horizon
    << ", course_scale: " << course_scale << ", survive: " << survive << ", goal: " << goal
    << ", crash: " << crash << ", out_of_bounds: " << out_of_bounds << "}";
  return o.str();
}

RewardTerms StepReward(const RewardConfig& c, const EpisodeStepper& ep, double x_before,
                       Eigen::Vector3d* accel_prev) {
  RewardTerms r;
  const QuadState<double>& s = ep.state();
  r.progress = c.progress * (s.p_WB.x() - x_before);
  r.position = c.position * s.p_WB.x();
  const Eigen::Vector3d speed =
      c.velocity_form == RewardConfig::VelocityForm::kGoalError
          ? Eigen::Vector3d((s.v_WB - c.goal_velocity).cwiseAbs())
          : Eigen::Vector3d(std::max(s.v_WB.x(), 0.0), std::abs(s.v_WB.y()), std::abs(s.v_WB.z()));
  Eigen::Vector3d v_rew;
  for (int i = 0; i < 3; ++i) v_rew(i) = std::log1p(std::min(c.velocity_cap, speed(i)));
  r.velocity = c.velocity * v_rew.cwiseProduct(c.velocity_mask).norm();
  const Eigen::Vector3d accel = (s.v_WB - ep.previous_velocity()) / ep.dt();
  const Eigen::Vector3d jerk = (accel - *accel_prev) / ep.dt();
  *accel_prev = accel;
  r.acceleration = c.acceleration * std::log1p(accel.norm());
  r.jerk = c.jerk * std::log1p(jerk.norm());
  r.body_rate = c.body_rate * s.w_WB_B.norm();
  if ((c.proximity != 0.0 || c.course != 0.0) && c.proximity_count > 0) {
    double sum = 0.0, course_sum = 0.0;
    for (const ObjectDistance& o :
         ep.world().Nearest(s.p_WB, s.q_WB, ep.time(), static_cast<size_t>(c.proximity_count))) {
      // Only obstacles the drone is closing in on (the thesis: "on the direction of motion").
      const Eigen::Vector3d toward = o.point_on_object_W - o.point_on_drone_W;
      const Eigen::Vector3d closing = s.v_WB - o.v_object_W;
      const double approach = toward.dot(closing);
      if (c.course != 0.0 && approach > 0.0 && closing.squaredNorm() > 0.0) {
        // The drone's nearest point flies along `closing` relative to the obstacle. A sphere is
        // passed at the distance from its centre less its radius; other shapes are reduced to
        // their nearest surface point.
        const Shape& shape = ep.world().object(o.object).shape;
        const bool sphere = shape.type() == Shape::Type::kSphere && o.distance > 1e-9;
        const double radius = sphere ? shape.bounding_radius() : 0.0;
        const Eigen::Vector3d aim =
            sphere ? Eigen::Vector3d(toward * (1.0 + radius / toward.norm())) : toward;
        const double t =
            std::clamp(aim.dot(closing) / closing.squaredNorm(), 0.0, c.course_horizon);
        const double miss = std::max(0.0, (aim - closing * t).norm() - radius);
        course_sum += std::exp(-miss / c.course_scale);
      }
      if (c.proximity_ahead_only && approach <= 0.0) continue;
      sum += std::exp(-(o.distance - c.proximity_margin) / c.proximity_scale);
    }
    r.proximity = c.proximity * sum;
    r.course = c.course * course_sum;
  }
  r.survive = c.survive;
  if (ep.done()) {
    switch (ep.result().end) {
      case EpisodeEnd::kGoal:
        r.terminal = c.goal;
        break;
      case EpisodeEnd::kOutOfBounds:
        r.terminal = c.out_of_bounds;
        break;
      case EpisodeEnd::kTimeout:
        break;
      default:  // contact, a non-finite command, divergence
        r.terminal = c.crash;
    }
  }
  r.total = r.progress + r.position + r.velocity + r.acceleration + r.jerk + r.body_rate +
            r.proximity + r.course + r.survive + r.terminal;
  return r;
}

namespace {

std::string Key(const std::string& level, const std::string& env) { return level + "@" + env; }

}  // namespace

ScenarioPool::ScenarioPool(const std::vector<LevelWeight>& levels, size_t per_level,
                           const StartSpec& start, const VehicleParams& vehicle,
                           uint64_t first_seed, int threads) {
  DODGE_CHECK(first_seed + per_level <= kFirstTestSeed, "training scenarios use training seeds");
  for (const LevelWeight& lw : levels) {
    const std::string key = Key(lw.level, lw.environment);
    if (std::any_of(by_key_.begin(), by_key_.end(), [&](const auto& k) { return k.first == key; }))
      continue;
    // "suite:NAME": every scenario of a suite, in order, with its own start (for evaluation and
    // replays from Python; training uses levels).
    const bool whole_suite = lw.level.rfind("suite:", 0) == 0;
    std::optional<Suite> suite;
    std::optional<LevelConfig> level;
    if (whole_suite)
      suite = LoadSuiteByName(lw.level.substr(6));
    else
      level = LoadLevelByName(lw.level);
    const size_t count = whole_suite ? suite->size() : per_level;
    std::vector<std::unique_ptr<Entry>> made(count);
    // Generated in parallel; each entry depends on its seed only.
    std::atomic<size_t> next{0};
    auto work = [&] {
      for (size_t i = next++; i < count; i = next++) {
        auto e = std::make_unique<Entry>();
        e->level = lw.level;
        e->environment = lw.environment;
        if (whole_suite) {
          SuiteItem item = SuiteScenario(*suite, i);
          e->seed = item.seed;
          e->scenario = std::move(item.scenario);
        } else {
          e->seed = first_seed + i;
          GenerateOptions g;
          g.seed = e->seed;
          g.environment = lw.environment;
          g.summarize = false;
          e->scenario = GenerateScenario(*level, g);
          e->scenario.start = start;
        }
        e->world = std::make_unique<CollisionWorld>(WorldObjects(e->scenario), vehicle);
        made[i] = std::move(e);
      }
    };
    std::vector<std::thread> pool;
    for (int k = 1; k < threads; ++k) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
    std::vector<const Entry*> list;
    for (auto& e : made) {
      list.push_back(e.get());
      entries_.push_back(std::move(e));
    }
    by_key_.emplace_back(key, std::move(list));
  }
}

const std::vector<const ScenarioPool::Entry*>& ScenarioPool::Of(const std::string& level,
                                                                const std::string& env) const {
  const std::string key = Key(level, env);
  for (const auto& k : by_key_)
    if (k.first == key) return k.second;
  throw InputError("no training scenarios for level '" + level + "' in '" + env + "'");
}

struct VecEnv::Slot {
  explicit Slot(uint64_t seed) : rng(seed) {}
  Rng rng;
  uint64_t episodes = 0;
  const ScenarioPool::Entry* entry = nullptr;
  std::unique_ptr<EpisodeStepper> episode;
  Eigen::Vector3d accel_prev = Eigen::Vector3d::Zero();
  double reward = 0.0;
  double x_start = 0.0;
  std::vector<double> obs, label, sensed;
  std::unique_ptr<FeatureStage::Scratch> scratch;  // the feature stage's, when there is one
  std::unique_ptr<ObservationBuilder> label_builder;
  NearestMemo memo;  // the observation's and the labels' shared nearest-obstacle query
};

VecEnv::VecEnv(const EnvConfig& config, const VehicleParams& vehicle)
    : config_(config), vehicle_(vehicle), map_(ActionMap::ForVehicle(vehicle, config.action)) {
  if (config_.num_envs <= 0) throw InputError("num_envs must be positive");
  if (config_.curriculum.empty()) throw InputError("the curriculum lists no stage");
  layout_ = config_.observation;
  obs_size_ = layout_.Size();
  if (layout_.HasFeatures()) stage_ = std::make_unique<FeatureStage>(layout_, vehicle_);
  if (map_.config.Tracked()) FindTrackerInputs(layout_);
  if (config_.label_layout) {
    label_layout_ = *config_.label_layout;
    label_size_ = label_layout_.Size();
  }
  std::vector<LevelWeight> all;
  for (const auto& stage : config_.curriculum) {
    if (stage.levels.empty()) throw InputError("a curriculum stage lists no level");
    all.insert(all.end(), stage.levels.begin(), stage.levels.end());
  }
  pool_ = std::make_unique<ScenarioPool>(all, config_.scenarios_per_level, config_.start, vehicle,
                                         0, config_.threads);
  const size_t n = static_cast<size_t>(config_.num_envs);
  obs_.assign(n * obs_size_, 0.0f);
  label_obs_.assign(n * label_size_, 0.0f);
  truncated_obs_.assign(n * obs_size_, 0.0f);
  rewards_.assign(n, 0.0f);
  terminated_.assign(n, 0);
  truncated_.assign(n, 0);
  successes_.assign(n, 0);
  end_codes_.assign(n, -1);
  progress_.assign(n, 0.0f);
  contact_objects_.assign(n, "");
  scenario_names_.assign(n, "");
  states_.assign(n * kStateValues, 0.0);
  finished_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    slots_.push_back(std::make_unique<Slot>(DeriveSeed(config_.seed, i)));
    slots_.back()->obs.resize(obs_size_);
    if (stage_) {
      slots_.back()->sensed.resize(stage_->sensing().Size());
      slots_.back()->scratch = stage_->NewScratch();
    }
    slots_.back()->label.resize(label_size_);
    Reset(static_cast<int>(i), 0.0);
  }
}

VecEnv::~VecEnv() = default;

void VecEnv::Reset(int i, double total_steps) {
  Slot& s = *slots_[static_cast<size_t>(i)];
  const CurriculumStage* stage = &config_.curriculum.back();
  for (const auto& st : config_.curriculum) {
    if (total_steps < st.until_steps) {
      stage = &st;
      break;
    }
  }
  double sum = 0.0;
  for (const auto& l : stage->levels) sum += l.weight;
  double u = s.rng.Uniform(0.0, sum);
  const LevelWeight* pick = &stage->levels.back();
  for (const auto& l : stage->levels) {
    if (u < l.weight) {
      pick = &l;
      break;
    }
    u -= l.weight;
  }
  const auto& list = pool_->Of(pick->level, pick->environment);
  s.entry = list[s.rng.Below(list.size())];
  scenario_names_[static_cast<size_t>(i)] = s.entry->scenario.name;
  EpisodeConfig ec;
  ec.mode = CollisionMode::kSwept;
  ec.action_delay_steps = config_.action_delay_steps;
  s.episode = std::make_unique<EpisodeStepper>(
      s.entry->scenario, *s.entry->world, vehicle_, stage_ ? stage_->sensing() : layout_,
      kTrainingControlHz, ec,
      DeriveSeed(DeriveSeed(config_.seed, (uint64_t{1} << 20) + static_cast<uint64_t>(i)),
                 s.episodes++));
  s.accel_prev.setZero();
  s.reward = 0.0;
  s.x_start = s.episode->state().p_WB.x();
  ShareLabels(s);
  Observe(i);
}

void VecEnv::ShareLabels(Slot& s) {
  if (label_size_ == 0) return;
  s.label_builder =
      std::make_unique<ObservationBuilder>(label_layout_, s.entry->scenario, *s.entry->world);
  s.memo = NearestMemo();
  s.episode->ShareNearest(&s.memo);
  s.label_builder->ShareNearest(&s.memo);
}

void VecEnv::ResetAll(std::optional<uint64_t> seed) {
  if (seed) config_.seed = *seed;
  for (size_t i = 0; i < slots_.size(); ++i) {
    Slot& s = *slots_[i];
    if (seed) {
      s.rng = Rng(DeriveSeed(config_.seed, i));
      s.episodes = 0;
    }
    finished_[i].clear();
    terminated_[i] = truncated_[i] = successes_[i] = 0;
    end_codes_[i] = -1;
    rewards_[i] = 0.0f;
    progress_[i] = 0.0f;
    contact_objects_[i].clear();
    Reset(static_cast<int>(i), 0.0);
  }
}

void VecEnv::SetLabelLayout(const ObservationLayout& layout) {
  label_layout_ = layout;
  label_size_ = layout.Size();
  label_obs_.assign(slots_.size() * label_size_, 0.0f);
  for (size_t i = 0; i < slots_.size(); ++i) {
    Slot& s = *slots_[i];
    s.label.assign(label_size_, 0.0);
    ShareLabels(s);
    Observe(static_cast<int>(i));
  }
}

void VecEnv::ObserveInto(Slot& s) const {
  if (!stage_) {
    s.episode->Observe(s.obs.data());
    return;
  }
  s.episode->Observe(s.sensed.data());
  stage_->Compute(s.sensed.data(), s.obs.data(), s.scratch.get());
}

void VecEnv::Observe(int i) {
  Slot& s = *slots_[static_cast<size_t>(i)];
  const QuadState<double>& q = s.episode->state();
  double* st = states_.data() + static_cast<size_t>(i) * kStateValues;
  for (int k = 0; k < 3; ++k) st[k] = q.p_WB(k);
  st[3] = q.q_WB.w();
  st[4] = q.q_WB.x();
  st[5] = q.q_WB.y();
  st[6] = q.q_WB.z();
  for (int k = 0; k < 3; ++k) st[7 + k] = q.v_WB(k);
  for (int k = 0; k < 3; ++k) st[10 + k] = q.w_WB_B(k);
  for (int k = 0; k < 4; ++k) st[13 + k] = q.motor_speeds(k);
  ObserveInto(s);
  std::copy(s.obs.begin(), s.obs.end(),
            obs_.begin() + static_cast<long>(static_cast<size_t>(i) * obs_size_));
  if (label_size_ > 0) {
    s.label_builder->Build(s.episode->state(), s.episode->time(), s.label.data(),
                           s.episode->pending());
    std::copy(s.label.begin(), s.label.end(),
              label_obs_.begin() + static_cast<long>(static_cast<size_t>(i) * label_size_));
  }
}

void VecEnv::StepRange(int begin, int end, const float* actions, const double* commands,
                       double total_steps) {
  for (int i = begin; i < end; ++i) {
    Slot& s = *slots_[static_cast<size_t>(i)];
    const size_t row = static_cast<size_t>(i) * obs_size_;
    const double x_before = s.episode->state().p_WB.x();
    const double* c = commands ? commands + 4 * static_cast<size_t>(i) : nullptr;
    s.episode->Step(c ? Command<double>::Ctbr(c[0], Eigen::Vector3d(c[1], c[2], c[3]))
                      : map_.ToCommand(actions + map_.size() * i, s.episode->state()));
    const RewardTerms r = StepReward(config_.reward, *s.episode, x_before, &s.accel_prev);
    rewards_[static_cast<size_t>(i)] = static_cast<float>(r.total);
    s.reward += r.total;
    const size_t k = static_cast<size_t>(i);
    terminated_[k] = 0;
    truncated_[k] = 0;
    successes_[k] = 0;
    end_codes_[k] = -1;
    progress_[k] = static_cast<float>(s.episode->state().p_WB.x() - s.x_start);
    contact_objects_[k].clear();
    if (s.episode->done()) {
      const EpisodeResult& res = s.episode->result();
      ObserveInto(s);
      std::copy(s.obs.begin(), s.obs.end(), truncated_obs_.begin() + static_cast<long>(row));
      if (res.end == EpisodeEnd::kTimeout)
        truncated_[k] = 1;
      else
        terminated_[k] = 1;
      end_codes_[k] = static_cast<int8_t>(res.end);
      successes_[k] = res.success ? 1 : 0;
      contact_objects_[k] = res.contact_object;
      EpisodeStats st;
      st.level = s.entry->level;
      st.environment = s.entry->environment;
      st.end = res.end;
      st.success = res.success;
      st.duration = res.duration;
      st.average_speed = res.average_speed;
      st.progress = s.episode->state().p_WB.x() - s.x_start;
      st.reward = s.reward;
      finished_[static_cast<size_t>(i)].push_back(st);
      Reset(i, total_steps);
    } else {
      Observe(i);
    }
  }
}

void VecEnv::Step(const float* actions, double total_steps) {
  StepAll(actions, nullptr, total_steps);
}

void VecEnv::StepCommands(const double* commands, double total_steps) {
  StepAll(nullptr, commands, total_steps);
}

void VecEnv::StepAll(const float* actions, const double* commands, double total_steps) {
  const int n = config_.num_envs;
  const int threads = std::max(1, std::min(config_.threads, n));
  if (threads == 1) {
    StepRange(0, n, actions, commands, total_steps);
    return;
  }
  std::vector<std::thread> workers;
  for (int k = 1; k < threads; ++k) {
    workers.emplace_back([this, k, n, threads, actions, commands, total_steps] {
      StepRange(k * n / threads, (k + 1) * n / threads, actions, commands, total_steps);
    });
  }
  StepRange(0, n / threads, actions, commands, total_steps);
  for (auto& w : workers) w.join();
}

std::vector<EpisodeStats> VecEnv::TakeFinished() {
  std::vector<EpisodeStats> out;
  for (auto& f : finished_) {
    out.insert(out.end(), f.begin(), f.end());
    f.clear();
  }
  return out;
}

EnvConfig ParseEnvConfig(const YAML::Node& node, const std::string& where) {
  YamlFields f(node, where, "environment");
  EnvConfig c;
  c.num_envs = static_cast<int>(f.Number("num_envs", c.num_envs));
  c.threads = static_cast<int>(f.Number("threads", c.threads));
  c.seed = static_cast<uint64_t>(f.Number("seed", static_cast<double>(c.seed)));
  if (f.Has("observation"))
    c.observation = ParseObservationLayout(YAML::Dump(f.Raw("observation")),
                                           where + ": environment.observation");
  c.scenarios_per_level = static_cast<size_t>(
      f.Number("scenarios_per_level", static_cast<double>(c.scenarios_per_level)));
  c.action_delay_steps = static_cast<int>(f.Number("action_delay_steps", c.action_delay_steps));
  c.start = DodgeDroneEvaluationStart();
  if (f.Has("start"))
    c.start = ReadStart(&f, AxisBox{Eigen::Vector3d(-5, -10, 0), Eigen::Vector3d(65, 10, 10)});
  for (YamlFields& st : f.MapList("curriculum")) {
    CurriculumStage stage;
    stage.until_steps = st.Number("until_steps", 1e300);
    for (YamlFields& l : st.MapList("levels")) {
      LevelWeight w;
      w.level = l.String("level");
      w.environment = l.String("environment", "none");
      w.weight = l.Number("weight", 1.0);
      if (!(w.weight > 0)) l.Fail("weight", "a positive share", "<= 0");
      l.Finish();
      stage.levels.push_back(w);
    }
    st.Finish();
    c.curriculum.push_back(stage);
  }
  if (f.Has("action")) c.action = ParseActionConfig(f.Raw("action"), where);
  if (f.Has("reward")) c.reward = ParseRewardConfig(f.Raw("reward"), where);
  f.Finish();
  return c;
}

ActionConfig ActionConfig::FromYaml(const std::string& text, const std::string& where) {
  return ParseActionConfig(YamlFields::ParseDocument(text, where), where);
}

RewardConfig RewardConfig::FromYaml(const std::string& text, const std::string& where) {
  return ParseRewardConfig(YamlFields::ParseDocument(text, where), where);
}

EnvConfig ParseEnvConfig(const std::string& text, const std::string& where) {
  return ParseEnvConfig(YamlFields::ParseDocument(text, where), where);
}

ExpertLabeler::ExpertLabeler(std::shared_ptr<const Policy> expert, const VecEnv& env,
                             double temperature)
    : expert_(std::move(expert)),
      temperature_(temperature),
      obs_(env.label_obs_size()),
      labels_(static_cast<size_t>(env.action_map().size() * env.num_envs())) {
  DODGE_CHECK(env.label_obs_size() == expert_->spec().observation.Size(),
              "the VecEnv's label layout is the expert's observation");
  if (temperature_ > 0) {
    if (env.action_map().config.mode != ActionConfig::Mode::kCandidates)
      throw InputError(
          std::string("soft labels (a label temperature) need the candidates action (found ") +
          env.action_map().config.ModeName() + ")");
    const size_t K = env.action_map().candidates.size();
    preference_.resize(K);
    targets_.resize(K * static_cast<size_t>(env.num_envs()));
  }
  for (int i = 0; i < env.num_envs(); ++i) states_.push_back(expert_->NewEpisode());
}

const std::vector<float>& ExpertLabeler::Label(const VecEnv& env) {
  const size_t DL = env.label_obs_size();
  const float* lp = env.label_observations().data();
  const ActionMap& map = env.action_map();
  const size_t A = static_cast<size_t>(map.size());
  for (size_t i = 0; i < states_.size(); ++i) {
    std::copy(lp + i * DL, lp + (i + 1) * DL, obs_.begin());
    float* out = labels_.data() + A * i;
    if (temperature_ > 0) {
      const std::vector<Expert::VelocityOption> options =
          (AsExpert(*expert_)
               ? AsExpert(*expert_)->VelocityPreferences(obs_.data(), states_[i].get())
               : std::vector<Expert::VelocityOption>{});
      if (options.empty())
        throw InputError("expert " + expert_->spec().source +
                         " gives no preferences over velocities: soft labels learn from experts "
                         "that do (builtin:reactive)");
      const double none = -std::numeric_limits<double>::infinity();
      std::fill(preference_.begin(), preference_.end(), none);
      double top = none;
      int top_k = 0;
      for (const Expert::VelocityOption& option : options) {
        const int k = map.NearestCandidate(option.velocity);
        double& p = preference_[static_cast<size_t>(k)];
        p = std::max(p, option.preference);
        if (option.preference > top) {  // the first of the largest, as WantedVelocity
          top = option.preference;
          top_k = k;
        }
      }
      *out = static_cast<float>(top_k);
      double sum = 0;
      for (double& p : preference_) {
        p = p == none ? 0.0 : std::exp((p - top) / temperature_);
        sum += p;
      }
      float* t = targets_.data() + preference_.size() * i;
      for (size_t k = 0; k < preference_.size(); ++k)
        t[k] = static_cast<float>(preference_[k] / sum);
      continue;
    }
    if (map.config.mode == ActionConfig::Mode::kCtbr) {
      const auto label = map.FromCommand(expert_->Act(obs_.data(), states_[i].get()));
      std::copy(label.begin(), label.end(), out);
      continue;
    }
    const Expert* e = AsExpert(*expert_);
    const std::optional<Eigen::Vector3d> v =
        e ? e->WantedVelocity(obs_.data(), states_[i].get()) : std::nullopt;
    if (!v)
      throw InputError("expert " + expert_->spec().source +
                       " does not say which velocity it steers toward: the " +
                       map.config.ModeName() +
                       " action learns from experts that do (builtin:reactive, or an archive with "
                       "a velocity or candidates action on the fast path)");
    if (map.config.mode == ActionConfig::Mode::kCandidates) {
      *out = static_cast<float>(map.NearestCandidate(*v));
      continue;
    }
    const auto label = map.FromWantedVelocity(*v);
    std::copy(label.begin(), label.end(), out);
  }
  return labels_;
}

void ExpertLabeler::EpisodeEnded(size_t env_index) {
  states_.at(env_index) = expert_->NewEpisode();
}

}  // namespace dodge
