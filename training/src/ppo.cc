// PPO (clipped objective, GAE, value loss, entropy term, gradient clipping, running observation
// normalisation, linear learning-rate schedule, minibatches x epochs) for the teacher.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <stdexcept>

#include "data_parallel.h"
#include "dodge/evaluation/random.h"
#include "dodge/physics/errors.h"
#include "dodge/policies/load.h"
#include "dodge/policies/torch_runtime.h"
#include "dodge/training/archive_metadata.h"
#include "dodge/training/train.h"
#include "nets.h"
#include "torch_api.h"

namespace dodge {

namespace {

// The actor's output is a diagonal Gaussian's mean (ctbr, velocity actions; the state-independent
// log_std beside it) or one logit per candidate (candidates action: a categorical distribution).
// With a slot encoder (PpoConfig::slot_encoder) the actor MLP reads the pooled slot features in
// place of the slots. With a candidate head (PpoConfig::candidate_head) the actor MLP's last hidden
// layer is the state features that head reads: it reads the observation without the clearances,
// so that a candidate's logit depends on its own clearance only. The critic always reads the whole
// observation.
struct ActorCritic : torch::nn::Module {
  ActorCritic(int obs, const ActionMap& map, const PpoConfig& c, std::optional<SlotBlock> block,
              std::optional<size_t> clearance = {})
      : categorical(map.config.mode == ActionConfig::Mode::kCandidates),
        slots(block),
        clearance_at(clearance) {
    const int out = map.network_outputs();
    int head_in = obs;
    if (slots) {
      encoder = register_module("slot_encoder", nets::SlotEncoder(*slots, c.slot_encoder));
      head_in = nets::HeadWidth(obs, *slots, c.slot_encoder);
    }
    if (clearance_at) {
      head_in = obs - out;  // the state: the observation without the clearances
      actor = register_module("actor", nets::Mlp(head_in, c.hidden, 0, 0.0));
      head =
          register_module("candidate_head", nets::CandidateHead(c.hidden.back(), c.candidate_head));
      candidate_v = register_buffer("candidate_v", nets::CandidateVelocities(map));
    } else {
      actor = register_module("actor", nets::Mlp(head_in, c.hidden, out, 0.01));
    }
    critic = register_module("critic", nets::Mlp(obs, c.hidden, 1, 1.0));
    if (!categorical) log_std = register_parameter("log_std", torch::full({out}, c.init_log_std));
  }
  // The actor's output for normalised observations x [B, D].
  torch::Tensor Actor(const torch::Tensor& x) {
    if (clearance_at) {
      const torch::Tensor e =
          actor->forward(nets::WithoutClearances(x, *clearance_at, candidate_v));
      return nets::CandidateLogits(head, x, *clearance_at, candidate_v, e);
    }
    return actor->forward(slots ? nets::EncodeSlots(encoder, x, *slots) : x);
  }
  std::vector<torch::Tensor> ActorParameters() const {
    std::vector<torch::Tensor> p = actor->parameters();
    if (slots)
      for (const auto& t : encoder->parameters()) p.push_back(t);
    if (clearance_at)
      for (const auto& t : head->parameters()) p.push_back(t);
    return p;
  }
  // The log-probability of actions `a` ([B, size()]) under the actor's output `out`.
  torch::Tensor LogProb(const torch::Tensor& out, const torch::Tensor& a) const {
    if (categorical) return torch::log_softmax(out, -1).gather(1, a.to(torch::kInt64)).squeeze(-1);
    const torch::Tensor z = (a - out) / torch::exp(log_std);
    return (-0.5 * z * z - log_std - 0.5 * std::log(2.0 * M_PI)).sum(-1);
  }
  torch::Tensor Sample(const torch::Tensor& out) const {
    if (categorical) return torch::multinomial(torch::softmax(out, -1), 1).to(torch::kFloat32);
    return out + torch::exp(log_std) * torch::randn_like(out);
  }
  // The action the exported policy takes: the mean, or the most likely candidate.
  torch::Tensor Mode(const torch::Tensor& out) const {
    return categorical ? out.argmax(-1, true).to(torch::kFloat32) : out;
  }
  // Mean entropy per sample (a scalar).
  torch::Tensor Entropy(const torch::Tensor& out) const {
    if (categorical) {
      const torch::Tensor lp = torch::log_softmax(out, -1);
      return -(lp.exp() * lp).sum(-1).mean();
    }
    return (log_std + 0.5 * std::log(2.0 * M_PI * M_E)).sum();
  }
  bool categorical;
  std::optional<SlotBlock> slots;
  std::optional<size_t> clearance_at;  // the candidate head's clearances
  torch::nn::Sequential encoder{nullptr}, actor{nullptr}, critic{nullptr}, head{nullptr};
  torch::Tensor log_std, candidate_v;
};

// GAE(lambda) on [T, N] tensors (the one implementation; Gae() below wraps it for tests).
torch::Tensor GaeTensor(const torch::Tensor& rew, const torch::Tensor& val,
                        const torch::Tensor& done, const torch::Tensor& last_v, double gamma,
                        double lambda) {
  const int64_t T = rew.size(0);
  auto adv = torch::zeros_like(rew);
  torch::Tensor next_adv = torch::zeros_like(last_v), next_v = last_v;
  for (int64_t t = T - 1; t >= 0; --t) {
    const torch::Tensor alive = 1.0 - done[t];
    const torch::Tensor delta = rew[t] + gamma * next_v * alive - val[t];
    next_adv = delta + gamma * lambda * alive * next_adv;
    adv[t] = next_adv;
    next_v = val[t];
  }
  return adv;
}

void SaveTeacher(const ActorCritic& net, const nets::RunningNorm& norm, const ActionMap& map,
                 const ObservationLayout& layout, const std::string& metadata,
                 const std::string& file) {
  torch::jit::Module m("DodgebenchTeacher");
  nets::RegisterInputAndAction(m, norm, map, layout);
  std::string code = "\ndef forward(self, obs):\n";
  code += nets::kNormalise;
  if (net.slots) code += nets::RegisterSlotEncoder(m, net.encoder, *net.slots);
  if (net.clearance_at) {
    code += nets::WithoutClearancesCode(*net.clearance_at, net.candidate_v);
    code += nets::RegisterMlp(m, net.actor, "pi", "xs", "e", true);
    code += nets::RegisterCandidateHead(m, net.head, net.candidate_v, *net.clearance_at);
  } else {
    code += nets::RegisterMlp(m, net.actor, "pi", net.slots ? "z" : "x", "a", false);
  }
  code += nets::ToCommandCode(map, layout);
  code += "    return torch.cat([thrust, rates], 1)\n";
  m.define(code);
  torch::jit::ExtraFilesMap extra{{"dodgebench.json", metadata}};
  const std::string tmp = file + ".tmp";
  m.save(tmp, extra);
  std::filesystem::rename(tmp, file);
}

// Imitation of an expert into the actor's mean (see WarmStartConfig); updates `norm` with every
// observation it sees. Returns the number of environment steps it took.
double WarmStart(const TrainConfig& config, const VehicleParams& vehicle, ActorCritic& net,
                 nets::RunningNorm& norm, std::ostream* log) {
  const WarmStartConfig& w = config.ppo.warm_start;
  const auto t0 = std::chrono::steady_clock::now();
  const std::shared_ptr<const Policy> expert = LoadPolicy(w.expert, vehicle);
  EnvConfig ec = config.env;
  ec.label_layout = expert->spec().observation;
  ec.seed = DeriveSeed(config.env.seed, 99);  // other episodes than PPO's
  VecEnv env(ec, vehicle);
  const int64_t N = env.num_envs(), D = static_cast<int64_t>(env.obs_size());
  const int64_t A = env.action_map().size();
  const bool soft = w.label_temperature > 0;
  ExpertLabeler labeler(expert, env, w.label_temperature);
  const int64_t K = static_cast<int64_t>(env.action_map().candidates.size());
  if (log && net.categorical)
    *log << "warm start: " << K << " candidates, imitation by classification (cross-entropy"
         << (soft ? " to soft labels, temperature " + FormatDouble(w.label_temperature) : "")
         << ")\n";
  std::vector<float> obs_data, label_data, target_data;
  torch::optim::Adam opt(net.ActorParameters(), torch::optim::AdamOptions(w.learning_rate));
  double steps = 0;
  for (int it = 0; it < w.iterations; ++it) {
    int finished = 0, actor_success = 0;
    // How far the actor's own actions are from the expert's labels on the states it flew (the
    // DAgger error): the share of steps on another candidate, or the mean absolute difference.
    double miss_sum = 0, miss_n = 0;
    net.eval();
    SetBlasThreads(1);  // OpenBLAS's idle threads would spin against the environment threads
    while (finished < w.episodes) {
      torch::NoGradGuard no_grad;
      const torch::Tensor raw =
          torch::from_blob(const_cast<float*>(env.observations().data()), {N, D}).clone();
      if (it == 0) norm.Update(raw);
      const torch::Tensor mu = net.Mode(net.Actor(norm.Apply(raw))).contiguous();
      std::vector<float> actions(static_cast<size_t>(A * N));
      const std::vector<float>& labels = labeler.Label(env);
      for (int64_t i = 0; i < N; ++i) {
        obs_data.insert(obs_data.end(), raw.data_ptr<float>() + i * D,
                        raw.data_ptr<float>() + (i + 1) * D);
        label_data.insert(label_data.end(), labels.begin() + A * i, labels.begin() + A * (i + 1));
        if (soft)
          target_data.insert(target_data.end(), labeler.Targets().begin() + K * i,
                             labeler.Targets().begin() + K * (i + 1));
        for (int64_t k = 0; k < A; ++k) {
          const float label = labels[static_cast<size_t>(A * i + k)];
          const float own = mu.data_ptr<float>()[A * i + k];
          actions[static_cast<size_t>(A * i + k)] = it == 0 ? label : own;
          miss_sum += net.categorical ? (own != label ? 1.0 : 0.0)
                                      : std::abs(static_cast<double>(own - label));
          miss_n += 1;
        }
      }
      env.Step(actions.data(), 1e300);
      steps += static_cast<double>(N);
      for (const auto& f : env.TakeFinished()) {
        ++finished;
        actor_success += f.success ? 1 : 0;
      }
      for (int64_t i = 0; i < N; ++i)
        if (env.terminated()[static_cast<size_t>(i)] || env.truncated()[static_cast<size_t>(i)])
          labeler.EpisodeEnded(static_cast<size_t>(i));
    }
    // Regress the actor's mean on the labels, or classify them (all data so far).
    net.train();
    SetBlasThreads(config.ppo.blas_threads);
    const int64_t B = static_cast<int64_t>(label_data.size()) / A;
    const torch::Tensor X = norm.Apply(torch::from_blob(obs_data.data(), {B, D}));
    const torch::Tensor Y = torch::from_blob(label_data.data(), {B, A});
    const torch::Tensor P = soft ? torch::from_blob(target_data.data(), {B, K}) : torch::Tensor();
    double loss_sum = 0;
    int n = 0;
    for (int e = 0; e < w.epochs; ++e) {
      const torch::Tensor perm = torch::randperm(B, torch::kInt64);
      for (int64_t s = 0; s < B; s += w.minibatch) {
        const torch::Tensor idx = perm.slice(0, s, std::min(B, s + w.minibatch));
        const torch::Tensor out = net.Actor(X.index_select(0, idx));
        const torch::Tensor y = Y.index_select(0, idx);
        const torch::Tensor loss =
            soft ? -(P.index_select(0, idx) * torch::log_softmax(out, -1)).sum(-1).mean()
            : net.categorical
                ? torch::nll_loss(torch::log_softmax(out, -1), y.squeeze(-1).to(torch::kInt64))
                : (out - y).pow(2).mean();
        opt.zero_grad();
        loss.backward();
        opt.step();
        loss_sum += loss.item<double>();
        ++n;
      }
    }
    if (log)
      *log << "warm start it " << it << ": " << (it == 0 ? "expert" : "actor") << " flew "
           << finished << " episodes"
           << " (success " << actor_success << ")";
    if (log && it > 0)  // round 0: the expert flew, the actor was untrained
      *log << (net.categorical ? ", actor's choice differs from the expert's on "
                               : ", actor's mean |action - label| ")
           << (net.categorical ? 100.0 : 1.0) * miss_sum / std::max(1.0, miss_n)
           << (net.categorical ? " % of steps" : "");
    if (log)
      *log << ", " << B << " labelled steps, imitation loss " << loss_sum / std::max(1, n) << ", "
           << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s\n"
           << std::flush;
  }
  return steps;
}

}  // namespace

std::vector<float> torch_side::Gae(const std::vector<float>& rewards,
                                   const std::vector<float>& values, const std::vector<float>& done,
                                   const std::vector<float>& last_value, int n, double gamma,
                                   double lambda) {
  const size_t N = static_cast<size_t>(n);
  if (N == 0 || rewards.size() % N != 0 || values.size() != rewards.size() ||
      done.size() != rewards.size() || last_value.size() != N)
    throw std::invalid_argument("Gae: inconsistent sizes");
  const int64_t T = static_cast<int64_t>(rewards.size() / N), n64 = static_cast<int64_t>(N);
  auto tensor = [&](const std::vector<float>& v, std::vector<int64_t> shape) {
    return torch::from_blob(const_cast<float*>(v.data()), shape).clone();
  };
  const torch::Tensor adv =
      GaeTensor(tensor(rewards, {T, n64}), tensor(values, {T, n64}), tensor(done, {T, n64}),
                tensor(last_value, {n64}), gamma, lambda)
          .contiguous();
  return std::vector<float>(adv.data_ptr<float>(), adv.data_ptr<float>() + adv.numel());
}

void torch_side::TrainTeacher(const TrainConfig& config, const VehicleParams& vehicle,
                              const TrainRun& run) {
  const PpoConfig& c = config.ppo;
  const TrainRanks& ranks = run.ranks;
  DODGE_CHECK(ranks.count <= 1 || ranks.sum, "data-parallel training without a sum over ranks");
  std::ostream* log = ranks.rank == 0 ? run.progress : nullptr;
  const auto t0 = std::chrono::steady_clock::now();
  auto wall = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  torch::manual_seed(config.env.seed);
  SetTorchThreads(c.torch_threads);  // OpenBLAS's threads are set by each phase below
  std::optional<SlotBlock> slots;    // checked before the pool is built
  if (!c.slot_encoder.empty()) slots = FindSlotBlock(config.env.observation);
  std::optional<size_t> clearance;
  if (!c.candidate_head.empty())
    clearance = FindCandidateClearance(
        config.env.observation, ActionMap::ForVehicle(vehicle, config.env.action).candidates);
  // Rank 0's environments are those of one process; the others' episodes have seeds of their own.
  EnvConfig env_config = config.env;
  if (ranks.rank > 0)
    env_config.seed = DeriveSeed(config.env.seed,
                                 uint64_t{0x52414e4b00000000} + static_cast<uint64_t>(ranks.rank));
  VecEnv env(env_config, vehicle);
  const int64_t N = env.num_envs(), D = static_cast<int64_t>(env.obs_size()), T = c.n_steps;
  if (log)
    *log << "train teacher: " << N << " environments"
         << (ranks.count > 1 ? " on each of " + std::to_string(ranks.count) + " ranks" : "")
         << ", observation " << config.env.observation.name << " (" << D
         << " values), pool ready in " << wall() << " s\n";
  const int64_t A = env.action_map().size();
  ActorCritic net(static_cast<int>(D), env.action_map(), c, slots, clearance);
  torch::optim::Adam opt(net.parameters(), torch::optim::AdamOptions(c.learning_rate).eps(1e-5));
  nets::RunningNorm norm(D);
  if (slots) norm.Tie(*slots);
  if (clearance) norm.Tie(SlotBlock{*clearance, env.action_map().candidates.size(), 1, 0});
  double warm_steps = 0;
  if (!c.warm_start.expert.empty()) warm_steps = WarmStart(config, vehicle, net, norm, log);
  // Every rank starts from the same network (and warm start); their exploration noise and
  // minibatch draws are their own.
  if (ranks.rank > 0)
    torch::manual_seed(DeriveSeed(
        config.env.seed, uint64_t{0x4e4f495345000000} + static_cast<uint64_t>(ranks.rank)));

  std::ofstream curve;
  if (!run.curve_csv.empty() && ranks.rank == 0) {
    curve.open(run.curve_csv);
    if (!curve) throw InputError(run.curve_csv + ": cannot write the learning curve");
    curve << "iteration,steps,wall_s,steps_per_s,episodes,mean_return,train_success,"
             "goal,contact,out_of_bounds,timeout,mean_progress_m,approx_kl,clip_fraction,"
             "value_loss,std_or_entropy,env_s,net_s,update_s,validation_success,validation_speed\n";
  }
  auto obs_buf = torch::zeros({T, N, D});
  auto act_buf = torch::zeros({T, N, A});
  auto logp_buf = torch::zeros({T, N});
  auto val_buf = torch::zeros({T, N});
  auto rew_buf = torch::zeros({T, N});
  auto done_buf = torch::zeros({T, N});
  double steps = 0;
  int iteration = 0;
  int best_successes = -1;
  double best_speed = 0;
  int selected_iteration = -1;
  ValidationResult selected;
  const std::string tmp_policy = run.out + ".validating.pt";
  auto metadata = [&](int it, const ValidationResult& v) {
    ArchiveInfo info;
    info.name = "dodgebench teacher (PPO, " + config.env.observation.name + ")";
    info.observation = config.env.observation;
    info.obs_dim = D;
    info.action_delay_steps = config.env.action_delay_steps;
    std::ostringstream fields;
    fields.precision(10);
    fields << "\"method\": \"ppo\", \"network_action\": \"" << env.action_map().config.ModeName()
           << "\", \"warm_start_steps\": " << warm_steps;
    info.training_fields = fields.str();
    info.git_commit = run.git_commit;
    info.steps = steps;
    info.wall_time_s = wall();
    info.iteration = it;
    return ArchiveMetadata(info, vehicle, config, v);
  };

  double last_print = -1e9;
  // Asked once per iteration; rank 0's clock decides for every rank.
  auto stop = [&] {
    double out_of_time = ranks.rank == 0 && c.max_wall_s > 0 && wall() > c.max_wall_s ? 1 : 0;
    if (ranks.count > 1) ranks.sum(&out_of_time, 1);
    return steps >= c.total_steps || (c.stop_steps > 0 && steps >= c.stop_steps) || out_of_time > 0;
  };
  bool stopping = stop();
  while (!stopping) {
    const auto it_start = std::chrono::steady_clock::now();
    double env_s = 0;
    net.eval();
    SetBlasThreads(1);  // OpenBLAS's idle threads would spin against the environment threads
    {
      torch::NoGradGuard no_grad;
      for (int64_t t = 0; t < T; ++t) {
        const torch::Tensor raw =
            torch::from_blob(const_cast<float*>(env.observations().data()), {N, D}).clone();
        parallel::UpdateNorm(norm, raw, ranks);
        const torch::Tensor x = norm.Apply(raw);
        const torch::Tensor mu = net.Actor(x);
        const torch::Tensor v = net.critic->forward(x).squeeze(-1);
        const torch::Tensor a = net.Sample(mu).contiguous();
        obs_buf[t] = x;
        act_buf[t] = a;
        logp_buf[t] = net.LogProb(mu, a);
        val_buf[t] = v;
        const auto env_start = std::chrono::steady_clock::now();
        env.Step(a.data_ptr<float>(), steps);
        env_s +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - env_start).count();
        steps += static_cast<double>(N * ranks.count);
        torch::Tensor r = torch::from_blob(const_cast<float*>(env.rewards().data()), {N}).clone();
        torch::Tensor done = torch::zeros({N});
        std::vector<int64_t> trunc;
        for (int64_t i = 0; i < N; ++i) {
          if (env.terminated()[static_cast<size_t>(i)] || env.truncated()[static_cast<size_t>(i)])
            done[i] = 1.0f;
          if (env.truncated()[static_cast<size_t>(i)]) trunc.push_back(i);
        }
        if (!trunc.empty()) {
          // Time limits are not failures: bootstrap from the value of the state reached.
          const torch::Tensor all =
              torch::from_blob(const_cast<float*>(env.truncated_obs().data()), {N, D});
          const torch::Tensor idx = torch::tensor(trunc, torch::kInt64);
          const torch::Tensor vt =
              net.critic->forward(norm.Apply(all.index_select(0, idx))).squeeze(-1);
          r.index_add_(0, idx, static_cast<float>(c.gamma) * vt);
        }
        rew_buf[t] = r;
        done_buf[t] = done;
      }
    }
    torch::Tensor last_v;
    {
      torch::NoGradGuard no_grad;
      const torch::Tensor raw =
          torch::from_blob(const_cast<float*>(env.observations().data()), {N, D}).clone();
      last_v = net.critic->forward(norm.Apply(raw)).squeeze(-1);
    }
    const double rollout_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - it_start).count();
    const torch::Tensor adv = GaeTensor(rew_buf, val_buf, done_buf, last_v, c.gamma, c.gae_lambda);
    const torch::Tensor ret = (adv + val_buf).reshape({T * N});
    const torch::Tensor fx = obs_buf.reshape({T * N, D}), fa = act_buf.reshape({T * N, A});
    const torch::Tensor flp = logp_buf.reshape({T * N}), fadv = adv.reshape({T * N});
    const double lr = c.learning_rate * std::max(0.0, 1.0 - steps / c.total_steps);
    for (auto& g : opt.param_groups()) static_cast<torch::optim::AdamOptions&>(g.options()).lr(lr);
    net.train();
    SetBlasThreads(c.blas_threads);
    double kl_sum = 0, clip_sum = 0, vloss_sum = 0, entropy_sum = 0;
    int batches = 0;
    const int64_t B = T * N, M = std::min<int64_t>(c.minibatch, B);
    for (int e = 0; e < c.epochs; ++e) {
      const torch::Tensor perm = torch::randperm(B, torch::kInt64);
      for (int64_t s = 0; s + M <= B; s += M) {
        const torch::Tensor idx = perm.slice(0, s, s + M);
        const torch::Tensor x = fx.index_select(0, idx), a = fa.index_select(0, idx);
        torch::Tensor adv_b = fadv.index_select(0, idx);
        adv_b = parallel::NormaliseAdvantages(adv_b, ranks);
        const torch::Tensor mu = net.Actor(x);
        const torch::Tensor lp = net.LogProb(mu, a);
        const torch::Tensor log_ratio = lp - flp.index_select(0, idx);
        const torch::Tensor ratio = torch::exp(log_ratio);
        const torch::Tensor pg =
            -torch::min(ratio * adv_b,
                        torch::clamp(ratio, 1 - c.clip_range, 1 + c.clip_range) * adv_b)
                 .mean();
        const torch::Tensor v = net.critic->forward(x).squeeze(-1);
        const torch::Tensor vloss = (v - ret.index_select(0, idx)).pow(2).mean();
        const torch::Tensor entropy = net.Entropy(mu);
        // After a warm start the critic learns alone first (the actor keeps what it imitated).
        const bool critic_only =
            !c.warm_start.expert.empty() && iteration < c.warm_start.critic_iterations;
        const torch::Tensor loss =
            critic_only ? c.vf_coef * vloss : pg + c.vf_coef * vloss - c.ent_coef * entropy;
        opt.zero_grad();
        loss.backward();
        parallel::AverageGradients(net.parameters(), ranks);
        torch::nn::utils::clip_grad_norm_(net.parameters(), c.max_grad_norm);
        opt.step();
        {
          torch::NoGradGuard no_grad;
          kl_sum += ((ratio - 1) - log_ratio).mean().item<double>();
          clip_sum +=
              (torch::abs(ratio - 1) > c.clip_range).to(torch::kFloat32).mean().item<double>();
          vloss_sum += vloss.item<double>();
          entropy_sum += entropy.item<double>();
        }
        ++batches;
      }
    }
    ++iteration;
    const double it_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - it_start).count();
    const auto finished = env.TakeFinished();
    std::map<EpisodeEnd, int> ends;
    double ret_sum = 0, prog_sum = 0;
    int succ = 0;
    for (const auto& f : finished) {
      ++ends[f.end];
      ret_sum += f.reward;
      prog_sum += f.progress;
      succ += f.success ? 1 : 0;
    }
    size_t finished_count = finished.size();
    if (ranks.count > 1) {  // the log and the curve count every rank's episodes
      std::vector<double> totals = {static_cast<double>(finished_count), ret_sum, prog_sum,
                                    static_cast<double>(succ)};
      for (EpisodeEnd e : {EpisodeEnd::kGoal, EpisodeEnd::kContact, EpisodeEnd::kOutOfBounds,
                           EpisodeEnd::kTimeout})
        totals.push_back(ends[e]);
      ranks.sum(totals.data(), totals.size());
      finished_count = static_cast<size_t>(totals[0]);
      ret_sum = totals[1];
      prog_sum = totals[2];
      succ = static_cast<int>(totals[3]);
      int k = 4;
      for (EpisodeEnd e : {EpisodeEnd::kGoal, EpisodeEnd::kContact, EpisodeEnd::kOutOfBounds,
                           EpisodeEnd::kTimeout})
        ends[e] = static_cast<int>(totals[static_cast<size_t>(k++)]);
    }
    const double nf = static_cast<double>(std::max<size_t>(1, finished_count));
    stopping = stop();
    ValidationResult v;
    bool validated = false;
    if (iteration % config.validation.every == 0 || stopping)
      parallel::CheckSameParameters(net.parameters(), ranks);
    if (ranks.rank == 0 && (iteration % config.validation.every == 0 || stopping)) {
      SaveTeacher(net, norm, env.action_map(), env.layout(), metadata(iteration, v), tmp_policy);
      v = Validate(tmp_policy, config.validation, vehicle, config.env.threads);
      validated = true;
      if (v.successes > best_successes ||
          (v.successes == best_successes && v.average_speed > best_speed)) {
        best_successes = v.successes;
        best_speed = v.average_speed;
        selected_iteration = iteration;
        selected = v;
        SaveTeacher(net, norm, env.action_map(), env.layout(), metadata(iteration, v), run.out);
      }
      std::filesystem::remove(tmp_policy);
    }
    // The exploration: the Gaussian's mean std, or the categorical's mean entropy (nats) over
    // the update's minibatches.
    const double std_mean = net.categorical ? entropy_sum / std::max(1, batches)
                                            : torch::exp(net.log_std).mean().item<double>();
    char line[512];
    std::snprintf(line, sizeof line,
                  "it %4d  steps %9.0f  %6.0f steps/s  return %7.2f  train success %5.1f %%  "
                  "goal/contact/oob/timeout %d/%d/%d/%d  progress %5.1f m  kl %.4f  %s %.3f  "
                  "[env %.2f s, net %.2f s, update %.2f s]",
                  iteration, steps, static_cast<double>(T * N * ranks.count) / it_s, ret_sum / nf,
                  100.0 * succ / nf, ends[EpisodeEnd::kGoal], ends[EpisodeEnd::kContact],
                  ends[EpisodeEnd::kOutOfBounds], ends[EpisodeEnd::kTimeout], prog_sum / nf,
                  kl_sum / batches, net.categorical ? "entropy" : "std", std_mean, env_s,
                  rollout_s - env_s, it_s - rollout_s);
    if (log && (validated || wall() - last_print > 10.0)) {
      *log << line;
      if (validated)
        *log << "  | validation " << config.validation.Name() << ": "
             << ValidationSummary(config.validation, v) << " at " << v.average_speed
             << " m/s, reaches " << v.progress << " m";
      *log << "\n" << std::flush;
      last_print = wall();
    }
    if (curve.is_open()) {
      curve << iteration << "," << steps << "," << wall() << ","
            << static_cast<double>(T * N * ranks.count) / it_s << "," << finished_count << ","
            << ret_sum / nf << "," << succ / nf << "," << ends[EpisodeEnd::kGoal] << ","
            << ends[EpisodeEnd::kContact] << "," << ends[EpisodeEnd::kOutOfBounds] << ","
            << ends[EpisodeEnd::kTimeout] << "," << prog_sum / nf << "," << kl_sum / batches << ","
            << clip_sum / batches << "," << vloss_sum / batches << "," << std_mean << "," << env_s
            << "," << rollout_s - env_s << "," << it_s - rollout_s << ",";
      if (validated)
        curve << static_cast<double>(v.successes) / v.episodes << "," << v.average_speed;
      else
        curve << ",";
      curve << "\n" << std::flush;
    }
  }
  if (log)
    *log << "train teacher: " << steps << " steps in " << wall() << " s; " << run.out
         << " is iteration " << selected_iteration << " (validation "
         << ValidationSummary(config.validation, selected) << ")\n";
}

}  // namespace dodge
