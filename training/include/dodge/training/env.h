// Training environments: many evaluator episodes (EpisodeStepper) stepped in lockstep on
// training-split scenarios, with the thesis' reward. There is no second simulator: dynamics,
// observation, contact (swept, first contact ends the episode), goal and bounds are the
// evaluator's own code.
//
// Actions map to a CTBR command by ActionMap, in one of three modes (`environment.action.mode`):
// - ctbr (the thesis'): a in [-1, 1]^4 (clipped), collective thrust = max(0, g + a0 * (T_max -
//   g)), body rates = a1..3 * the rate limits;
// - velocity (ours): a in [-1, 1]^3 (clipped) is a wanted world velocity v* = centre + a (.)
//   scale, flown by the acceleration tracker (physics/tracking.h) with a_cmd = gain * (v* - v)
//   and heading 0;
// - candidates (ours): a is the index k of one of a fixed fan of wanted velocities (speeds x
//   headings x climb angles, builtin:reactive's by default), v* = candidate k, flown as above.
//   The network gives one logit per candidate: PPO samples a categorical distribution, the
//   exported policy takes the largest logit, and imitation is a classification.
// The exported module runs the same tracker, so the archive still emits CTBR.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dodge/evaluation/episode.h"
#include "dodge/evaluation/policy.h"
#include "dodge/evaluation/scenario.h"
#include "dodge/physics/vehicle.h"
#include "dodge/policies/planning/feature_stage.h"

namespace dodge {

// Training runs at the evaluation's control rate (every policy so far declares 50 Hz).
constexpr double kTrainingControlHz = 50.0;

struct ActionConfig {
  enum class Mode { kCtbr, kVelocity, kCandidates } mode = Mode::kCtbr;
  Eigen::Vector3d velocity_centre{6.0, 0.0, 0.0};  // m/s, v* at a = 0
  Eigen::Vector3d velocity_scale{6.0, 6.0, 3.0};   // m/s per unit of a
  double velocity_gain = 3.0;                      // 1/s (velocity and candidates)
  // candidates: every speed x heading x climb angle, speeds outermost, then headings (from
  // -step * (headings - 1) / 2 to +), then climbs (likewise); heading 0 is +x, climb 0 level.
  std::vector<double> candidate_speeds{6.0, 3.6, 1.8};  // m/s
  int candidate_headings = 9;
  double candidate_heading_step_deg = 15.0;
  int candidate_climbs = 5;
  double candidate_climb_step_deg = 15.0;

  // `environment.action`, from its YAML text; errors name `where`.
  static ActionConfig FromYaml(const std::string& text, const std::string& where);
  const char* ModeName() const {
    return mode == Mode::kCtbr ? "ctbr" : mode == Mode::kVelocity ? "velocity" : "candidates";
  }
  // Whether v* comes from the network and the tracker flies it.
  bool Tracked() const { return mode != Mode::kCtbr; }
};

struct ActionMap {
  ActionConfig config;
  double thrust_hover = 9.80665;                         // m/s^2, a0 = 0
  double thrust_scale = 1.0;                             // m/s^2 per unit of a0
  Eigen::Vector3d rate_scale = Eigen::Vector3d::Ones();  // rad/s per unit
  DynamicsParams<double> dynamics;                       // the tracker's vehicle (tracked modes)
  std::vector<Eigen::Vector3d> candidates;               // candidates mode: v* of each index

  static ActionMap ForVehicle(const VehicleParams& vehicle, const ActionConfig& config = {});
  // Values per action: 4 (ctbr), 3 (velocity) or 1 (candidates: the index, as a float).
  int size() const {
    return config.mode == ActionConfig::Mode::kCtbr       ? 4
           : config.mode == ActionConfig::Mode::kVelocity ? 3
                                                          : 1;
  }
  // The network's outputs per action: size(), or one logit per candidate.
  int network_outputs() const {
    return config.mode == ActionConfig::Mode::kCandidates ? static_cast<int>(candidates.size())
                                                          : size();
  }
  // The command for action `a` (size() values) in `state` (tracked modes track from it).
  Command<double> ToCommand(const float* a, const QuadState<double>& state) const;
  // ctbr mode only: the command does not depend on the state.
  Command<double> ToCommand(const float* a) const;
  // ctbr mode only: the normalised action that ToCommand maps to `command` (a0 may lie below -1
  // when the thrust is 0; it is clipped to [-1, 1]).
  std::array<float, 4> FromCommand(const Command<double>& command) const;
  // velocity mode only: the action whose v* is `v_W` (clipped to [-1, 1]).
  std::array<float, 3> FromWantedVelocity(const Eigen::Vector3d& v_W) const;
  // candidates mode only: the index of the candidate nearest to `v_W` (the first of equals).
  int NearestCandidate(const Eigen::Vector3d& v_W) const;
};

// Where the velocity action's tracker reads its inputs in an observation of `layout`: R_WB (9
// values, column-major) and the world velocity (3). Throws InputError when the layout lacks them.
struct TrackerInputs {
  size_t rotation = 0, velocity = 0;
};
TrackerInputs FindTrackerInputs(const ObservationLayout& layout);

// Where the first obstacles component lies in an observation of `layout` (`count` slots of `size`
// values from `offset`), and the world velocity (3 values at `velocity`): what a slot encoder
// reads. Throws InputError when the layout lacks either.
struct SlotBlock {
  size_t offset = 0, count = 0, size = 0, velocity = 0;
};
SlotBlock FindSlotBlock(const ObservationLayout& layout);

// Where the candidate_clearance component of `layout` whose fan is `candidates` (the candidates
// action's, in its order) lies: its offset; one clearance per candidate follows. Throws
// InputError when no component's fan is that one.
size_t FindCandidateClearance(const ObservationLayout& layout,
                              const std::vector<Eigen::Vector3d>& candidates);

// The thesis' reward (its equations 2-15), every coefficient a field; `docs/training.md`-style
// notes are in docs/reference/train.md. Per control step:
//   progress * dx  +  position * p_x
//   + velocity * || mask (.) log(1 + min(cap, |v_i|)) ||   (x: forward speed only, max(v_x, 0);
//     with velocity_form goal_error: |v_i - goal_velocity_i| instead)
//   + acceleration * log(1 + |a|) + jerk * log(1 + |j|) + body_rate * |w|
//   + proximity * sum over the nearest `proximity_count` obstacles that the drone is closing
//     in on of exp(-(d - proximity_margin) / proximity_scale), d = body-to-surface distance
//   + course * sum over the same obstacles of exp(-m / course_scale), m = how close the drone's
//     nearest point passes the obstacle's surface (a sphere's exactly; other shapes': their
//     nearest point's) within course_horizon if both keep their velocities (0 when they would
//     meet); receding obstacles count not (ours: it tells a collision course from a near pass,
//     which the proximity term does not)
//   + survive
// and once at the end: goal, crash (contact) or out_of_bounds. Timeouts are truncations (the
// learner bootstraps them).
struct RewardConfig {
  double progress = 0.1;
  double position = 0.0;
  double velocity = 0.02;
  // speed: the thesis' eq. 5 (reward the speed); goal_error: its eq. 4 (the error to
  // goal_velocity, with a negative coefficient a penalty), per component, log-scaled as eq. 6.
  enum class VelocityForm { kSpeed, kGoalError } velocity_form = VelocityForm::kSpeed;
  Eigen::Vector3d goal_velocity{5.0, 0.0, 0.0};
  Eigen::Vector3d velocity_mask{0.95, 0.35, 0.35};
  double velocity_cap = 10.0;  // m/s
  double acceleration = 0.0;
  double jerk = 0.0;
  double body_rate = -0.002;
  double proximity = -0.05;
  int proximity_count = 10;
  double proximity_margin = 0.1;  // m
  double proximity_scale = 1.0;   // m
  bool proximity_ahead_only = true;
  double course = 0.0;
  double course_horizon = 1.0;  // s
  double course_scale = 0.5;    // m
  double survive = 0.0;
  double goal = 5.0;
  double crash = -5.0;
  double out_of_bounds = -5.0;

  // `environment.reward`, from its YAML text; errors name `where`.
  static RewardConfig FromYaml(const std::string& text, const std::string& where);
  std::string ToYaml() const;
};

// One step's reward terms (for logging, tests and ablations): the weighted sum is `total`.
struct RewardTerms {
  double progress = 0, position = 0, velocity = 0, acceleration = 0, jerk = 0, body_rate = 0,
         proximity = 0, course = 0, survive = 0, terminal = 0, total = 0;
};

// The reward of the step that `episode` just took; `accel_prev` is the acceleration of the step
// before (updated in place), `x_before` the position x before the step.
RewardTerms StepReward(const RewardConfig& config, const EpisodeStepper& episode, double x_before,
                       Eigen::Vector3d* accel_prev);

// One training level with its share of episodes.
struct LevelWeight {
  std::string level;  // easy | medium | hard | a level file
  std::string environment = "none";
  double weight = 1.0;
};
// Curriculum stage: used until `until_steps` environment steps (the last stage: forever).
struct CurriculumStage {
  double until_steps = 0.0;
  std::vector<LevelWeight> levels;
};

struct EnvConfig {
  int num_envs = 64;
  int threads = 2;
  uint64_t seed = 1;
  // A preset name or a component list (`observation:` takes what a policy's metadata takes).
  ObservationLayout observation = ObservationPreset("teacher-v1");
  // A second observation of the same states (a teacher's, to label a student's), if any.
  std::optional<ObservationLayout> label_layout;
  std::vector<CurriculumStage> curriculum;
  size_t scenarios_per_level = 200;  // a pool of training-seed scenarios per level x environment
  StartSpec start;                   // replaces the scenarios' start
  int action_delay_steps = 1;
  ActionConfig action;
  RewardConfig reward;
};

struct EpisodeStats {
  std::string level, environment;
  EpisodeEnd end = EpisodeEnd::kTimeout;
  bool success = false;
  double duration = 0, average_speed = 0, progress = 0, reward = 0;
};

// A pool of training scenarios with their worlds, shared read-only by every environment.
class ScenarioPool {
 public:
  ScenarioPool(const std::vector<LevelWeight>& levels, size_t per_level, const StartSpec& start,
               const VehicleParams& vehicle, uint64_t first_seed = 0, int threads = 1);
  struct Entry {
    std::string level, environment;
    uint64_t seed = 0;
    Scenario scenario;
    std::unique_ptr<CollisionWorld> world;
  };
  // The pool's entries for one level x environment.
  const std::vector<const Entry*>& Of(const std::string& level, const std::string& env) const;

 private:
  std::vector<std::unique_ptr<Entry>> entries_;
  std::vector<std::pair<std::string, std::vector<const Entry*>>> by_key_;
};

class VecEnv {
 public:
  VecEnv(const EnvConfig& config, const VehicleParams& vehicle);
  ~VecEnv();
  int num_envs() const { return config_.num_envs; }
  size_t obs_size() const { return obs_size_; }
  const ActionMap& action_map() const { return map_; }
  const ObservationLayout& layout() const { return layout_; }

  // Observations of the current states, num_envs x obs_size (row-major).
  const std::vector<float>& observations() const { return obs_; }
  // The label observation of the same states, num_envs x label_obs_size() (when configured).
  const std::vector<float>& label_observations() const { return label_obs_; }
  size_t label_obs_size() const { return label_size_; }
  // Steps every environment with its action (num_envs x action_map().size()); ended episodes
  // restart at once.
  // `total_steps` (so far) selects the curriculum stage for new episodes.
  void Step(const float* actions, double total_steps);
  // The same with each environment's command given as is (num_envs x 4: collective thrust
  // m/s^2, body rates rad/s), bypassing the action map: for replaying recorded commands.
  void StepCommands(const double* commands, double total_steps);
  // Each environment's drone state now, num_envs x 17 (row-major): p_WB (3), q_WB as w, x, y, z
  // (4), v_WB (3), w_WB_B (3), the motor speeds (4).
  const std::vector<double>& states() const { return states_; }
  static constexpr size_t kStateValues = 17;
  // The name of each environment's current scenario.
  const std::vector<std::string>& scenario_names() const { return scenario_names_; }
  const std::vector<float>& rewards() const { return rewards_; }
  // 1 when the step ended an episode by goal, contact or leaving the bounds (no bootstrap).
  const std::vector<uint8_t>& terminated() const { return terminated_; }
  // 1 when the step hit the time limit (bootstrap from truncated_obs()).
  const std::vector<uint8_t>& truncated() const { return truncated_; }
  // The last observation of each episode that ended in this step, terminated or truncated (the
  // rows of the others hold older values); observations() then holds the next episode's first.
  const std::vector<float>& truncated_obs() const { return truncated_obs_; }
  // Per environment, for the step just taken: how its episode ended (an EpisodeEnd as a number,
  // -1 while it goes on), whether that was a success, the progress along x since its start (m;
  // of the episode that ended, else of the current one) and the object it touched ("" for none).
  const std::vector<int8_t>& end_codes() const { return end_codes_; }
  const std::vector<uint8_t>& successes() const { return successes_; }
  const std::vector<float>& progress() const { return progress_; }
  const std::vector<std::string>& contact_objects() const { return contact_objects_; }

  // Starts a new episode in every environment, as the first ones: with `seed`, the environments'
  // generators start again from it (the same seed gives the same episodes); without, they go on.
  void ResetAll(std::optional<uint64_t> seed);
  // From now on, label_observations() holds `layout` for every environment (an expert's
  // observation, for ExpertLabeler); the current states are observed again.
  void SetLabelLayout(const ObservationLayout& layout);
  // Episodes finished since the last call.
  std::vector<EpisodeStats> TakeFinished();

 private:
  struct Slot;
  void Reset(int i, double total_steps);
  void Observe(int i);
  void ShareLabels(Slot& s);  // a label builder for the slot's episode, when labels are on
  void ObserveInto(Slot& s) const;  // the slot's observation (layout_) into its obs
  void StepRange(int begin, int end, const float* actions, const double* commands,
                 double total_steps);
  void StepAll(const float* actions, const double* commands, double total_steps);

  EnvConfig config_;
  const VehicleParams& vehicle_;
  ActionMap map_;
  ObservationLayout layout_, label_layout_;
  // With feature components in layout_: the episodes sense stage_->sensing() and the stage
  // computes layout_ from it, as a policy's feature stage does in its decision.
  std::unique_ptr<FeatureStage> stage_;
  size_t obs_size_ = 0, label_size_ = 0;
  std::unique_ptr<ScenarioPool> pool_;
  std::vector<std::unique_ptr<Slot>> slots_;
  std::vector<float> obs_, label_obs_, rewards_, truncated_obs_;
  std::vector<uint8_t> terminated_, truncated_, successes_;
  std::vector<int8_t> end_codes_;
  std::vector<float> progress_;
  std::vector<std::string> contact_objects_, scenario_names_;
  std::vector<double> states_;
  std::vector<std::vector<EpisodeStats>> finished_;  // per slot
};

// The `environment` mapping of a training configuration, from its YAML text.
EnvConfig ParseEnvConfig(const std::string& text, const std::string& where);

// An expert policy's actions for every environment of a VecEnv (configured with the expert's
// observation as its label layout), in the VecEnv's normalised action space; it keeps the
// expert's per-episode state. Imitation (PPO's warm start, DAgger) labels every visited state
// with it: Label() before each Step(), EpisodeEnded(i) for every environment that finished.
// ctbr action: the expert's command; velocity action: its WantedVelocity, candidates action: the
// candidate nearest to it (InputError for an expert that has none).
// Soft labels (candidates action, `temperature` > 0): also, per environment, a distribution over
// the candidates, softmax(preference / temperature) of the expert's VelocityPreferences (each
// mapped to its nearest candidate, the largest where several meet; candidates it did not weigh
// get 0); the hard label is then the candidate of the largest preference.
class ExpertLabeler {
 public:
  ExpertLabeler(std::shared_ptr<const Policy> expert, const VecEnv& env, double temperature = 0.0);
  // action_map().size() values per environment, in environment order (the expert is asked in
  // that order).
  const std::vector<float>& Label(const VecEnv& env);
  // With soft labels: candidates.size() values per environment, from the last Label().
  const std::vector<float>& Targets() const { return targets_; }
  void EpisodeEnded(size_t env_index);

 private:
  std::shared_ptr<const Policy> expert_;
  double temperature_;
  std::vector<std::unique_ptr<PolicyState>> states_;
  std::vector<double> obs_, preference_;
  std::vector<float> labels_, targets_;
};

}  // namespace dodge
