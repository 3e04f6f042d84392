#include <algorithm>
#include <atomic>
#include <fstream>
#include <sstream>
#include <thread>

#include "dodge/evaluation/csv.h"
#include "dodge/evaluation/generator.h"
#include "dodge/evaluation/suite.h"
#include "dodge/physics/errors.h"
#include "dodge/policies/load.h"
#include "dodge/training/train.h"
#include "dodge/yaml/yaml_reader.h"
#include "env_yaml.h"

namespace dodge {

namespace {

std::vector<int> Layers(YamlFields& f, const std::string& key, std::vector<int> fallback) {
  if (!f.Has(key)) return fallback;
  std::vector<int> out;
  for (double v : f.Numbers(key)) {
    if (!(v >= 1 && v <= 4096 && v == static_cast<int>(v)))
      f.Fail(key, "layer widths between 1 and 4096", std::to_string(v));
    out.push_back(static_cast<int>(v));
  }
  if (out.empty()) f.Fail(key, "at least one layer", "an empty list");
  return out;
}

int Positive(YamlFields& f, const std::string& key, int fallback) {
  const double v = f.Number(key, fallback);
  if (!(v >= 1 && v == static_cast<int>(v))) f.Fail(key, "a positive integer", std::to_string(v));
  return static_cast<int>(v);
}

// ppo.candidate_head / dagger.candidate_head: the candidates action's, without a slot encoder.
std::vector<int> CandidateHead(YamlFields& f, const ActionConfig& action,
                               const std::vector<int>& slot_encoder) {
  const std::vector<int> widths = Layers(f, "candidate_head", {});
  if (!widths.empty() && action.mode != ActionConfig::Mode::kCandidates)
    f.Fail("candidate_head", "a setting of environment.action mode candidates", action.ModeName());
  if (!widths.empty() && !slot_encoder.empty())
    f.Fail("candidate_head", "either a candidate head or a slot encoder", "both");
  return widths;
}

}  // namespace

TrainConfig LoadTrainConfig(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open the training configuration");
  std::stringstream ss;
  ss << in.rdbuf();
  TrainConfig c;
  c.source = file;
  c.text = ss.str();
  YamlFields f(YamlFields::ParseDocument(c.text, file), file);
  f.RequireFormat("dodgebench-train/1");
  c.kind = f.String("kind");
  if (c.kind != "teacher" && c.kind != "student") f.Fail("kind", "teacher or student", c.kind);
  c.env = ParseEnvConfig(f.Raw("environment"), file);
  if (f.Has("ppo")) {
    YamlFields p = f.Map("ppo");
    PpoConfig& o = c.ppo;
    o.total_steps = p.Number("total_steps", o.total_steps);
    o.n_steps = Positive(p, "n_steps", o.n_steps);
    o.epochs = Positive(p, "epochs", o.epochs);
    o.minibatch = Positive(p, "minibatch", o.minibatch);
    o.learning_rate = p.Number("learning_rate", o.learning_rate);
    o.gamma = p.Number("gamma", o.gamma);
    o.gae_lambda = p.Number("gae_lambda", o.gae_lambda);
    o.clip_range = p.Number("clip_range", o.clip_range);
    o.ent_coef = p.Number("ent_coef", o.ent_coef);
    o.vf_coef = p.Number("vf_coef", o.vf_coef);
    o.max_grad_norm = p.Number("max_grad_norm", o.max_grad_norm);
    o.hidden = Layers(p, "hidden", o.hidden);
    o.slot_encoder = Layers(p, "slot_encoder", o.slot_encoder);
    o.candidate_head = CandidateHead(p, c.env.action, o.slot_encoder);
    o.init_log_std = p.Number("init_log_std", o.init_log_std);
    o.torch_threads = Positive(p, "torch_threads", o.torch_threads);
    o.blas_threads = Positive(p, "blas_threads", o.blas_threads);
    o.max_wall_s = p.Number("max_wall_s", o.max_wall_s);
    if (p.Has("warm_start")) {
      YamlFields w = p.Map("warm_start");
      WarmStartConfig& ws = o.warm_start;
      ws.expert = w.String("expert");
      ws.iterations = Positive(w, "iterations", ws.iterations);
      ws.episodes = Positive(w, "episodes", ws.episodes);
      ws.epochs = Positive(w, "epochs", ws.epochs);
      ws.minibatch = Positive(w, "minibatch", ws.minibatch);
      ws.learning_rate = w.Number("learning_rate", ws.learning_rate);
      ws.critic_iterations = static_cast<int>(w.Number("critic_iterations", ws.critic_iterations));
      ws.label_temperature = w.Number("label_temperature", ws.label_temperature);
      if (!(ws.label_temperature >= 0))
        w.Fail("label_temperature", "a temperature >= 0 (0: hard labels)",
               FormatDouble(ws.label_temperature));
      if (ws.label_temperature > 0 && c.env.action.mode != ActionConfig::Mode::kCandidates)
        w.Fail("label_temperature", "0 unless environment.action is candidates",
               FormatDouble(ws.label_temperature));
      w.Finish();
    }
    p.Finish();
  }
  if (f.Has("dagger")) {
    YamlFields p = f.Map("dagger");
    DaggerConfig& o = c.dagger;
    o.iterations = Positive(p, "iterations", o.iterations);
    o.episodes_per_iteration = Positive(p, "episodes_per_iteration", o.episodes_per_iteration);
    o.beta0 = p.Number("beta0", o.beta0);
    o.beta_decay = p.Number("beta_decay", o.beta_decay);
    o.epochs = Positive(p, "epochs", o.epochs);
    o.chunk = Positive(p, "chunk", o.chunk);
    o.batch = Positive(p, "batch", o.batch);
    o.packing = p.String("packing", o.packing);
    if (o.packing != "episodes" && o.packing != "streams")
      p.Fail("packing", "episodes or streams", o.packing);
    const double cap = p.Number("max_train_steps", static_cast<double>(o.max_train_steps));
    if (!(cap >= 0) || cap != std::floor(cap))
      p.Fail("max_train_steps", "a whole number of steps, 0 for all", std::to_string(cap));
    o.max_train_steps = static_cast<int64_t>(cap);
    o.learning_rate = p.Number("learning_rate", o.learning_rate);
    o.hidden = Layers(p, "hidden", o.hidden);
    o.slot_encoder = Layers(p, "slot_encoder", o.slot_encoder);
    o.candidate_head = CandidateHead(p, c.env.action, o.slot_encoder);
    o.lstm = Positive(p, "lstm", o.lstm);
    o.torch_threads = Positive(p, "torch_threads", o.torch_threads);
    o.max_wall_s = p.Number("max_wall_s", o.max_wall_s);
    o.privileged = p.Bool("privileged", o.privileged);
    o.skip = p.Bool("skip", o.skip);
    if (o.skip && o.candidate_head.empty())
      p.Fail("skip", "a setting of a student with a candidate_head", "no candidate_head");
    o.warm_start = p.String("warm_start", o.warm_start);
    if (o.warm_start != "none" && o.warm_start != "teacher")
      p.Fail("warm_start", "none or teacher", o.warm_start);
    if (o.warm_start == "teacher" && !o.skip)
      p.Fail("warm_start", "a setting of a student with skip: true", "skip: false");
    p.Finish();
  }
  if (f.Has("validation")) {
    YamlFields v = f.Map("validation");
    ValidationConfig& o = c.validation;
    // One suite's keys, from a `suites` entry or from `validation` itself; its level and
    // environment are resolved now (an unknown one would otherwise fail after an iteration).
    auto read_suite = [](YamlFields& y, ValidationSuite* s) {
      s->level = y.String("level", s->level);
      s->environment = y.String("environment", s->environment);
      s->episodes = Positive(y, "episodes", s->episodes);
      LoadLevelByName(s->level);  // throws InputError for an unknown level
      try {
        ResolveEnvironment(s->environment);
      } catch (const InputError&) {
        y.Fail("environment", "none, warehouse, street, forest, wasteland or a mesh file",
               "'" + s->environment + "'");
      }
    };
    if (v.Has("suites")) {
      for (const char* key : {"level", "environment", "episodes"})
        if (v.Has(key)) v.Fail(key, "either suites or level/environment/episodes", "both");
      o.suites.clear();
      for (YamlFields& y : v.MapList("suites")) {
        ValidationSuite s;
        read_suite(y, &s);
        y.Finish();
        o.suites.push_back(s);
      }
      if (o.suites.empty()) v.Fail("suites", "at least one suite", "an empty list");
    } else {
      read_suite(v, &o.suites.front());
    }
    o.first_seed = static_cast<uint64_t>(v.Number("first_seed", static_cast<double>(o.first_seed)));
    int most = 0;
    for (const ValidationSuite& s : o.suites) most = std::max(most, s.episodes);
    if (o.first_seed + static_cast<uint64_t>(most) > kFirstTestSeed)
      v.Fail("first_seed", "training-split seeds (below 1000000)", std::to_string(o.first_seed));
    o.every = Positive(v, "every", o.every);
    v.Finish();
  }
  // The student imitates its teacher's CTBR commands, or (candidates) the candidate nearest to
  // the velocity a tracked teacher flies toward.
  if (c.kind == "student" && c.env.action.mode == ActionConfig::Mode::kVelocity)
    throw InputError(file +
                     ": environment.action: the student learns ctbr or candidates actions (found " +
                     c.env.action.ModeName() + ")");
  if (c.kind == "student" && c.env.observation.Privileged() && !c.dagger.privileged)
    throw InputError(file +
                     ": environment.observation: a student reads no obstacle velocities, and this "
                     "layout ('" +
                     c.env.observation.name +
                     "') does; use obstacle_velocities: false, a non-privileged preset, or set "
                     "dagger.privileged: true for an ablation");
  f.Finish();
  return c;
}

std::string ValidationSuite::Name() const {
  return environment == "none" ? level : environment + "-" + level;
}

std::string ValidationConfig::Name() const {
  std::string name;
  for (const ValidationSuite& s : suites) name += (name.empty() ? "" : "+") + s.Name();
  return name;
}

ValidationResult Validate(const std::string& policy_file, const ValidationConfig& config,
                          const VehicleParams& vehicle, int threads) {
  // Validation flies from the level's own start (the test start: hover at (0, 0, 1)).
  const auto policy = LoadPolicy(policy_file, vehicle);
  std::vector<LevelConfig> levels;
  struct Job {
    size_t suite;
    uint64_t seed;
  };
  std::vector<Job> jobs;
  for (size_t k = 0; k < config.suites.size(); ++k) {
    levels.push_back(LoadLevelByName(config.suites[k].level));
    for (int i = 0; i < config.suites[k].episodes; ++i)
      jobs.push_back({k, config.first_seed + static_cast<uint64_t>(i)});
  }
  std::vector<EpisodeResult> results(jobs.size());
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t i = next++; i < jobs.size(); i = next++) {
      const ValidationSuite& suite = config.suites[jobs[i].suite];
      GenerateOptions g;
      g.seed = jobs[i].seed;
      g.environment = suite.environment;
      g.summarize = false;
      const Scenario s = GenerateScenario(levels[jobs[i].suite], g);
      const CollisionWorld world(WorldObjects(s), vehicle);
      EpisodeConfig ec;
      ec.action_delay_steps = policy->spec().action_delay_steps.value_or(1);
      results[i] = RunEpisode(s, world, vehicle, *policy, ec, 0);
    }
  };
  std::vector<std::thread> pool;
  for (int k = 1; k < threads; ++k) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  ValidationResult v;
  v.suite_successes.assign(config.suites.size(), 0);
  for (size_t i = 0; i < results.size(); ++i) {
    const EpisodeResult& r = results[i];
    ++v.episodes;
    double mark = 0.0;
    for (size_t k = 0; k < r.segment_times.size(); ++k)
      if (r.segment_times[k]) mark = 10.0 * static_cast<double>(k + 1);
    v.progress += mark;
    if (r.success) {
      ++v.successes;
      ++v.suite_successes[jobs[i].suite];
      v.average_speed += r.average_speed;
    }
  }
  if (v.episodes > 0) v.progress /= v.episodes;
  if (v.successes > 0) v.average_speed /= v.successes;
  return v;
}

std::string ValidationSummary(const ValidationConfig& config, const ValidationResult& v) {
  std::string out = std::to_string(v.successes) + "/" + std::to_string(v.episodes);
  if (config.suites.size() < 2 || v.suite_successes.size() != config.suites.size()) return out;
  out += " (";
  for (size_t k = 0; k < config.suites.size(); ++k)
    out += (k ? ", " : "") + config.suites[k].Name() + " " + std::to_string(v.suite_successes[k]) +
           "/" + std::to_string(config.suites[k].episodes);
  return out + ")";
}

}  // namespace dodge
