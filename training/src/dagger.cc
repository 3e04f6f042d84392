// DAgger for the recurrent student: the student (or, with probability beta, the teacher) flies
// whole episodes; the teacher labels every state visited with the action it would take; the
// student (MLP -> LSTM -> linear) is trained on the aggregate by truncated back-propagation
// through time over consecutive chunks of each episode, its memory carried between the chunks of
// one episode and reset at every episode's start.
#include <Eigen/QR>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>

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

// MLP -> LSTM -> linear head (4 CTBR values, or one logit per candidate); with a slot encoder
// (DaggerConfig::slot_encoder, as the teacher's) the MLP reads the pooled slots in their place.
// With a candidate head (DaggerConfig::candidate_head) the MLP reads the observation without the
// clearances and the shared scorer reads the LSTM's output in place of the linear head; with
// DaggerConfig::skip it reads the MLP's output beside it.
struct Student : torch::nn::Module {
  Student(int obs, const DaggerConfig& c, const ActionMap& map, std::optional<SlotBlock> block,
          std::optional<size_t> clearance)
      : hidden(c.lstm),
        categorical(map.config.mode == ActionConfig::Mode::kCandidates),
        skip(c.skip),
        mlp_width(c.hidden.back()),
        slots(block),
        clearance_at(clearance) {
    int in = obs;
    if (slots) {
      encoder = register_module("slot_encoder", nets::SlotEncoder(*slots, c.slot_encoder));
      in = nets::HeadWidth(obs, *slots, c.slot_encoder);
    }
    if (clearance_at) in = obs - map.network_outputs();
    mlp = register_module("mlp", nets::Mlp(in, c.hidden, 0, 1.0));
    cell = register_module("cell", torch::nn::LSTMCell(c.hidden.back(), c.lstm));
    if (clearance_at) {
      const int features = c.lstm + (skip ? c.hidden.back() : 0);
      scorer = register_module("candidate_head", nets::CandidateHead(features, c.candidate_head));
      candidate_v = register_buffer("candidate_v", nets::CandidateVelocities(map));
    } else {
      head = register_module("head", torch::nn::Linear(c.lstm, map.network_outputs()));
      torch::nn::init::orthogonal_(head->weight, 0.01);
      torch::nn::init::zeros_(head->bias);
    }
  }
  // x: [B, D] normalised; h, c: [B, H] (updated).
  torch::Tensor Step(const torch::Tensor& x, torch::Tensor* h, torch::Tensor* c) {
    return Steps(x.unsqueeze(0), h, c, torch::Tensor()).squeeze(0);
  }
  // x: [L, B, D] normalised, L consecutive steps; h, c: [B, H] (updated) -> [L, B, outputs], with
  // the MLP and the head over all L x B rows at once. `keep` ([L, B, 1], or undefined): 0 where a
  // row's episode starts, which clears its memory first.
  torch::Tensor Steps(const torch::Tensor& x, torch::Tensor* h, torch::Tensor* c,
                      const torch::Tensor& keep) {
    const int64_t L = x.size(0), B = x.size(1);
    const torch::Tensor flat = x.reshape({L * B, x.size(2)});
    const torch::Tensor in = slots ? nets::EncodeSlots(encoder, flat, *slots)
                             : clearance_at
                                 ? nets::WithoutClearances(flat, *clearance_at, candidate_v)
                                 : flat;
    const torch::Tensor z = mlp->forward(in).reshape({L, B, -1});
    std::vector<torch::Tensor> hs;
    hs.reserve(static_cast<size_t>(L));
    for (int64_t t = 0; t < L; ++t) {
      if (keep.defined()) {
        *h = *h * keep[t];
        *c = *c * keep[t];
      }
      auto hc = cell->forward(z[t], std::make_tuple(*h, *c));
      *h = std::get<0>(hc);
      *c = std::get<1>(hc);
      hs.push_back(*h);
    }
    torch::Tensor e = torch::stack(hs).reshape({L * B, hidden});
    if (skip) e = torch::cat({z.reshape({L * B, -1}), e}, 1);
    const torch::Tensor out =
        clearance_at ? nets::CandidateLogits(scorer, flat, *clearance_at, candidate_v, e)
                     : head->forward(e);
    return out.reshape({L, B, -1});
  }
  int hidden;
  bool categorical;
  bool skip;
  int mlp_width;
  std::optional<SlotBlock> slots;
  std::optional<size_t> clearance_at;
  torch::Tensor candidate_v;
  torch::nn::Sequential encoder{nullptr}, mlp{nullptr}, scorer{nullptr};
  torch::nn::LSTMCell cell{nullptr};
  torch::nn::Linear head{nullptr};
};

void SaveStudent(Student& net, const nets::RunningNorm& norm, const ActionMap& map,
                 const ObservationLayout& layout, const std::string& metadata,
                 const std::string& file) {
  torch::jit::Module m("DodgebenchStudent");
  nets::RegisterInputAndAction(m, norm, map, layout);
  m.register_buffer("w_ih", net.cell->weight_ih.detach().clone());
  m.register_buffer("w_hh", net.cell->weight_hh.detach().clone());
  m.register_buffer("b_ih", net.cell->bias_ih.detach().clone());
  m.register_buffer("b_hh", net.cell->bias_hh.detach().clone());
  if (!net.clearance_at) {
    m.register_buffer("head_w", net.head->weight.detach().clone());
    m.register_buffer("head_b", net.head->bias.detach().clone());
  }
  const std::string H = std::to_string(net.hidden), H2 = std::to_string(2 * net.hidden),
                    H3 = std::to_string(3 * net.hidden), H4 = std::to_string(4 * net.hidden);
  std::string code = "\ndef forward(self, obs, state: List[Tensor]):\n";
  code += nets::kNormalise;
  if (net.slots) {
    code += nets::RegisterSlotEncoder(m, net.encoder, *net.slots);
    code += nets::RegisterMlp(m, net.mlp, "mlp", "z", "z", true);
  } else if (net.clearance_at) {
    code += nets::WithoutClearancesCode(*net.clearance_at, net.candidate_v);
    code += nets::RegisterMlp(m, net.mlp, "mlp", "xs", "z", true);
  } else {
    code += nets::RegisterMlp(m, net.mlp, "mlp", "x", "z", true);
  }
  code += "    h = state[0][0]\n    c = state[1][0]\n";
  code +=
      "    g = torch.matmul(z, self.w_ih.t()) + self.b_ih + torch.matmul(h, self.w_hh.t()) + "
      "self.b_hh\n";
  code += "    c2 = torch.sigmoid(g[:, " + H + ":" + H2 + "]) * c + torch.sigmoid(g[:, 0:" + H +
          "]) * torch.tanh(g[:, " + H2 + ":" + H3 + "])\n";
  code += "    h2 = torch.sigmoid(g[:, " + H3 + ":" + H4 + "]) * torch.tanh(c2)\n";
  if (net.clearance_at) {
    if (net.skip) m.register_buffer("lstm_skip", torch::ones({1}));
    code += net.skip ? "    e = torch.cat([z, h2], 1)\n" : "    e = h2\n";
    code += nets::RegisterCandidateHead(m, net.scorer, net.candidate_v, *net.clearance_at);
  } else {
    code += "    a = torch.matmul(h2, self.head_w.t()) + self.head_b\n";
  }
  code += nets::ToCommandCode(map, layout);
  code += "    return torch.cat([thrust, rates], 1), [h2.unsqueeze(0), c2.unsqueeze(0)]\n";
  m.define(code);
  torch::jit::ExtraFilesMap extra{{"dodgebench.json", metadata}};
  const std::string tmp = file + ".tmp";
  m.save(tmp, extra);
  std::filesystem::rename(tmp, file);
}

// DaggerConfig::warm_start "teacher": the MLP and the candidate head from the teacher archive's
// buffers, the head's weights on the LSTM's output zero, and the teacher's normalisation. The
// archive keeps the head's first layer as ch_wc (the clearance's column), ch_we (the state
// features') and ch_v = vk W_v^T + b (one row per candidate): W_v and b are recovered from ch_v
// by least squares over the candidates.
void WarmStartFromTeacher(Student& net, nets::RunningNorm& norm, const std::string& file,
                          int64_t obs_size, const ActionMap& map) {
  torch::NoGradGuard no_grad;
  auto fail = [&](const std::string& what) {
    throw InputError(file + ": dagger.warm_start: teacher needs " + what);
  };
  torch::jit::Module m;
  try {
    m = torch::jit::load(file);
  } catch (const std::exception& e) {
    fail("the teacher to be a dodgebench archive (TorchScript; loading it said: " +
         std::string(e.what()).substr(0, 200) + ")");
  }
  if (!m.hasattr("candidate_head") || m.hasattr("w_ih") || m.hasattr("slot_block"))
    fail("a teacher with an MLP and a candidate head (no LSTM, no slot encoder)");
  auto buffer = [&](const std::string& name) {
    if (!m.hasattr(name)) fail("the buffer " + name);
    return m.attr(name).toTensor().to(torch::kFloat32).contiguous();
  };
  auto same = [&](const torch::Tensor& ours, const torch::Tensor& theirs, const std::string& name) {
    if (!ours.sizes().equals(theirs.sizes())) {
      std::ostringstream what;
      what << name << " of the student's shape " << ours.sizes() << " (found " << theirs.sizes()
           << ")";
      fail(what.str());
    }
  };
  const torch::Tensor head = buffer("candidate_head");
  const int64_t K = net.candidate_v.size(0);
  if (head.numel() != 2 || head[0].item<float>() != static_cast<float>(*net.clearance_at) ||
      head[1].item<float>() != static_cast<float>(K))
    fail("its clearances where the student's are, " + std::to_string(K) + " of them");
  const torch::Tensor mean = buffer("obs_mean"), std = buffer("obs_std");
  if (mean.numel() != obs_size)
    fail("an observation of " + std::to_string(obs_size) + " values (found " +
         std::to_string(mean.numel()) + ")");
  const torch::Tensor candidates = buffer("candidates");
  const torch::Tensor ours = nets::CandidateTable(map);
  if (!candidates.sizes().equals(ours.sizes()) || !torch::equal(candidates, ours))
    fail("the student's candidates action (the same fan of wanted velocities)");
  // Layers `first`.. of `s` from the buffers <prefix><k>_w / _b, and no more of them there.
  auto copy_layers = [&](const torch::nn::Sequential& s, const std::string& prefix, size_t first,
                         const std::string& setting) {
    const auto layers = nets::Linears(s);
    for (size_t k = first; k < layers.size(); ++k) {
      const std::string n = prefix + std::to_string(k);
      const torch::Tensor w = buffer(n + "_w"), b = buffer(n + "_b");
      same(layers[k]->weight, w, n + "_w");
      same(layers[k]->bias, b, n + "_b");
      layers[k]->weight.copy_(w);
      layers[k]->bias.copy_(b);
    }
    if (m.hasattr(prefix + std::to_string(layers.size()) + "_w"))
      fail("as many layers as " + setting + " (it has more)");
  };
  copy_layers(net.mlp, "pi", 0, "dagger.hidden");
  const auto layers = nets::Linears(net.scorer);
  const torch::Tensor wc = buffer("ch_wc"), we = buffer("ch_we"), cv = buffer("ch_v");
  const torch::Tensor& w0 = layers[0]->weight;  // [H, 4 + E + LSTM]
  const int64_t H = w0.size(0), E = net.mlp_width;
  same(w0.select(1, 0), wc, "ch_wc");
  same(w0.slice(1, 4, 4 + E), we, "ch_we");
  same(torch::zeros({K, H}), cv, "ch_v");
  // ch_v = [vk 1] [W_v b]^T: solved in double, and the fit checked.
  Eigen::MatrixXd a(K, 4), y(K, H);
  for (int64_t k = 0; k < K; ++k) {
    for (int i = 0; i < 3; ++i) a(k, i) = net.candidate_v[k][i].item<double>();
    a(k, 3) = 1.0;
    for (int64_t j = 0; j < H; ++j) y(k, j) = cv[k][j].item<double>();
  }
  const Eigen::MatrixXd x = a.colPivHouseholderQr().solve(y);  // [4, H]
  if (!((a * x - y).cwiseAbs().maxCoeff() <= 1e-4 * (1.0 + y.cwiseAbs().maxCoeff())))
    fail("a candidate head whose first layer is affine in the candidates' velocities");
  w0.zero_();
  w0.select(1, 0).copy_(wc);
  for (int64_t j = 0; j < H; ++j) {
    for (int i = 0; i < 3; ++i) w0[j][1 + i] = static_cast<float>(x(i, j));
    layers[0]->bias[j] = static_cast<float>(x(3, j));
  }
  w0.slice(1, 4, 4 + E).copy_(we);
  copy_layers(net.scorer, "ch", 1, "dagger.candidate_head");
  // Std() = sqrt(var + 1e-8) gives the teacher's obs_std back.
  norm.mean = mean.to(torch::kFloat64);
  norm.var = std.to(torch::kFloat64).pow(2) - 1e-8;
}

struct Sequence {
  std::vector<float> obs;     // steps x D (raw)
  std::vector<float> labels;  // steps x A (the teacher's actions in the student's action space)
};

}  // namespace

void torch_side::TrainStudent(const TrainConfig& config, const VehicleParams& vehicle,
                              const TrainRun& run) {
  const DaggerConfig& c = config.dagger;
  const TrainRanks& ranks = run.ranks;
  DODGE_CHECK(ranks.count <= 1 || ranks.sum, "data-parallel training without a sum over ranks");
  std::ostream* log = ranks.rank == 0 ? run.progress : nullptr;
  const auto t0 = std::chrono::steady_clock::now();
  auto wall = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  torch::manual_seed(config.env.seed);
  SetTorchThreads(c.torch_threads);
  // The teacher: any policy the evaluator can load (a trained archive, a built-in planner),
  // asked for its command on every state visited, in its own observation layout.
  const std::shared_ptr<const Policy> teacher = LoadPolicy(run.teacher, vehicle);
  const PolicySpec& tspec = teacher->spec();
  if (std::abs(tspec.control_hz - kTrainingControlHz) > 1e-9)
    throw InputError(run.teacher + ": the teacher runs at " + std::to_string(tspec.control_hz) +
                     " Hz; training runs at " + std::to_string(kTrainingControlHz) + " Hz");
  std::optional<SlotBlock> slots;  // checked before the pool is built
  if (!c.slot_encoder.empty()) slots = FindSlotBlock(config.env.observation);
  std::optional<size_t> clearance;
  if (!c.candidate_head.empty())
    clearance = FindCandidateClearance(
        config.env.observation, ActionMap::ForVehicle(vehicle, config.env.action).candidates);
  EnvConfig ec = config.env;
  ec.label_layout = tspec.observation;
  // Rank 0's environments are those of one process; the others' episodes have seeds of their own.
  if (ranks.rank > 0)
    ec.seed = DeriveSeed(config.env.seed,
                         uint64_t{0x52414e4b00000000} + static_cast<uint64_t>(ranks.rank));
  VecEnv env(ec, vehicle);
  const int64_t N = env.num_envs(), D = static_cast<int64_t>(env.obs_size());
  const ActionMap& map = env.action_map();
  if (log)
    *log << "train student: " << N << " environments"
         << (ranks.count > 1 ? " on each of " + std::to_string(ranks.count) + " ranks" : "")
         << ", observation " << config.env.observation.name << " (" << D << "), teacher "
         << run.teacher << " (" << tspec.name << ", " << tspec.observation.name << ")\n";
  const int64_t A = map.size();
  Student net(static_cast<int>(D), c, map, slots, clearance);
  torch::optim::Adam opt(net.parameters(), torch::optim::AdamOptions(c.learning_rate));
  nets::RunningNorm norm(D);
  if (slots) norm.Tie(*slots);
  if (clearance) norm.Tie(SlotBlock{*clearance, map.candidates.size(), 1, 0});
  const bool warm = c.warm_start == "teacher";
  if (warm) WarmStartFromTeacher(net, norm, run.teacher, D, map);
  auto steps_of = [&](const Sequence& s) { return s.labels.size() / static_cast<size_t>(A); };
  std::ofstream curve;
  if (!run.curve_csv.empty() && ranks.rank == 0) {
    curve.open(run.curve_csv);
    if (!curve) throw InputError(run.curve_csv + ": cannot write the learning curve");
    curve << "iteration,beta,episodes,dataset_steps,wall_s,loss,student_flown_success,"
             "validation_success,validation_speed\n";
  }
  Rng rng(DeriveSeed(ranks.rank > 0 ? ec.seed : config.env.seed, 77));
  std::vector<Sequence> data;
  std::vector<Sequence> current(static_cast<size_t>(N));
  std::vector<uint8_t> teacher_flies(static_cast<size_t>(N), 1);
  ExpertLabeler labeler(teacher, env);
  torch::Tensor h = torch::zeros({N, net.hidden}), cs = torch::zeros({N, net.hidden});
  double env_steps = 0;
  int best = -1;
  double best_speed = 0;
  int selected_iteration = -1;
  const std::string tmp_policy = run.out + ".validating.pt";
  auto metadata = [&](int it, const ValidationResult& v) {
    ArchiveInfo info;
    info.name = "dodgebench student (DAgger LSTM, " + config.env.observation.name + ")";
    info.observation = config.env.observation;
    info.obs_dim = D;
    info.lstm = net.hidden;
    info.action_delay_steps = config.env.action_delay_steps;
    info.training_fields = "\"method\": \"dagger\", \"network_action\": \"" +
                           std::string(map.config.ModeName()) +
                           "\", \"teacher\": " + nets::JsonString(run.teacher);
    info.git_commit = run.git_commit;
    info.steps = env_steps;
    info.wall_time_s = wall();
    info.iteration = it;
    return ArchiveMetadata(info, vehicle, config, v);
  };

  // Rank 0's clock decides for every rank.
  auto out_of_time = [&] {
    return parallel::Max(ranks.rank == 0 && c.max_wall_s > 0 && wall() > c.max_wall_s ? 1 : 0,
                         ranks) > 0;
  };
  for (int it = 0; it < c.iterations && !out_of_time(); ++it) {
    const double beta = c.beta0 * std::pow(c.beta_decay, it);
    const double t_collect = wall();
    const size_t first_new = data.size();  // this iteration's episodes come after
    // Collect: whole episodes, flown by the teacher (probability beta) or the student.
    int finished = 0, student_episodes = 0, student_successes = 0;
    net.eval();
    SetBlasThreads(1);  // OpenBLAS's idle threads would spin against the environment threads
    while (finished < c.episodes_per_iteration) {
      torch::NoGradGuard no_grad;
      const torch::Tensor raw =
          torch::from_blob(const_cast<float*>(env.observations().data()), {N, D}).clone();
      if (it == 0 && !warm) norm.Update(raw);  // warm: the teacher's, frozen
      torch::Tensor sa = net.Step(norm.Apply(raw), &h, &cs);
      if (net.categorical) sa = sa.argmax(-1, true).to(torch::kFloat32);
      sa = sa.contiguous();
      const float* sp = sa.data_ptr<float>();
      std::vector<float> actions(static_cast<size_t>(A * N));
      const float* rp = raw.data_ptr<float>();
      const std::vector<float>& labels = labeler.Label(env);
      for (int64_t i = 0; i < N; ++i) {
        Sequence& seq = current[static_cast<size_t>(i)];
        seq.obs.insert(seq.obs.end(), rp + i * D, rp + (i + 1) * D);
        seq.labels.insert(seq.labels.end(), labels.begin() + A * i, labels.begin() + A * (i + 1));
        for (int64_t k = 0; k < A; ++k)
          actions[static_cast<size_t>(A * i + k)] = teacher_flies[static_cast<size_t>(i)]
                                                        ? labels[static_cast<size_t>(A * i + k)]
                                                        : sp[A * i + k];
      }
      env.Step(actions.data(), 1e300);
      env_steps += static_cast<double>(N);
      const auto stats = env.TakeFinished();
      size_t next_stat = 0;
      for (int64_t i = 0; i < N; ++i) {
        if (!env.terminated()[static_cast<size_t>(i)] && !env.truncated()[static_cast<size_t>(i)])
          continue;
        // Finished episodes come out of TakeFinished in environment order.
        const EpisodeStats& st = stats.at(next_stat++);
        if (!teacher_flies[static_cast<size_t>(i)]) {
          ++student_episodes;
          student_successes += st.success ? 1 : 0;
        }
        data.push_back(std::move(current[static_cast<size_t>(i)]));
        current[static_cast<size_t>(i)] = Sequence();
        teacher_flies[static_cast<size_t>(i)] = rng.Uniform01() < beta ? 1 : 0;
        h[i].zero_();
        cs[i].zero_();
        labeler.EpisodeEnded(static_cast<size_t>(i));
        ++finished;
      }
    }
    // The ranks' first statistics pooled (each saw its own steps).
    if (it == 0 && !warm) parallel::PoolNorm(norm, ranks);
    // Train on the aggregate (or, with max_train_steps, the newest episodes and a random draw of
    // the older ones): batches of rows, chunk by chunk, memory carried across chunks.
    const double t_train = wall();
    net.train();
    SetBlasThreads(2);
    size_t total_steps = 0;
    for (const auto& s : data) total_steps += steps_of(s);
    std::vector<size_t> chosen;
    size_t chosen_steps = 0;
    if (c.max_train_steps <= 0 || total_steps <= static_cast<size_t>(c.max_train_steps)) {
      for (size_t k = 0; k < data.size(); ++k) chosen.push_back(k);
      chosen_steps = total_steps;
    } else {
      for (size_t k = first_new; k < data.size(); ++k) {
        chosen.push_back(k);
        chosen_steps += steps_of(data[k]);
      }
      std::vector<size_t> older(first_new);
      for (size_t k = 0; k < older.size(); ++k) older[k] = k;
      for (size_t k = older.size(); k > 1; --k) std::swap(older[k - 1], older[rng.Below(k)]);
      for (const size_t k : older) {
        if (chosen_steps + steps_of(data[k]) > static_cast<size_t>(c.max_train_steps)) continue;
        chosen.push_back(k);
        chosen_steps += steps_of(data[k]);
      }
    }
    double loss_sum = 0;
    int loss_n = 0;
    const bool streams = c.packing == "streams";
    struct Row {
      std::vector<size_t> episodes;  // indices into data, flown one after the other
      size_t length = 0;
    };
    // With several ranks, each update's loss is divided by the masked rows of all of them (so
    // that the summed gradients are those of their rows together), and every rank makes as many
    // updates as the busiest.
    auto Rows = [&](const torch::Tensor& mine) {
      return ranks.count <= 1 ? mine : parallel::Sum(mine.detach(), ranks);
    };
    for (int e = 0; e < c.epochs; ++e) {
      int updates = 0;
      std::vector<size_t> order = chosen;
      for (size_t k = order.size(); k > 1; --k) std::swap(order[k - 1], order[rng.Below(k)]);
      std::vector<std::vector<Row>> batches;
      if (streams) {
        std::vector<Row> rows(std::min(order.size(), static_cast<size_t>(c.batch)));
        for (const size_t k : order) {
          Row& r = *std::min_element(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
            return a.length < b.length;
          });
          r.episodes.push_back(k);
          r.length += steps_of(data[k]);
        }
        batches.push_back(std::move(rows));
      } else {
        for (size_t b0 = 0; b0 < order.size(); b0 += static_cast<size_t>(c.batch)) {
          std::vector<Row> rows;
          for (size_t k = b0; k < std::min(order.size(), b0 + static_cast<size_t>(c.batch)); ++k)
            rows.push_back({{order[k]}, steps_of(data[order[k]])});
          batches.push_back(std::move(rows));
        }
      }
      // Every rank makes as many updates as the busiest (asked before any, so that the ranks'
      // sums pair up).
      int planned = 0;
      for (const std::vector<Row>& rows : batches) {
        size_t longest = 0;
        for (const Row& r : rows) longest = std::max(longest, r.length);
        planned += static_cast<int>((longest + static_cast<size_t>(c.chunk) - 1) /
                                    static_cast<size_t>(c.chunk));
      }
      const int most = ranks.count > 1 ? static_cast<int>(parallel::Max(planned, ranks)) : planned;
      for (const std::vector<Row>& rows : batches) {
        const size_t B = rows.size();
        size_t longest = 0;
        for (const Row& r : rows) longest = std::max(longest, r.length);
        torch::Tensor bh = torch::zeros({static_cast<int64_t>(B), net.hidden});
        torch::Tensor bc = torch::zeros({static_cast<int64_t>(B), net.hidden});
        std::vector<size_t> at_episode(B, 0), at_step(B, 0);  // each row's position
        for (size_t t0c = 0; t0c < longest; t0c += static_cast<size_t>(c.chunk)) {
          const size_t L = std::min(static_cast<size_t>(c.chunk), longest - t0c);
          const auto l = static_cast<int64_t>(L), b = static_cast<int64_t>(B);
          torch::Tensor x = torch::zeros({l, b, D});
          torch::Tensor y = torch::zeros({l, b, A});
          torch::Tensor mask = torch::zeros({l, b, 1});
          torch::Tensor keep = streams ? torch::ones({l, b, 1}) : torch::Tensor();
          float* xp = x.data_ptr<float>();
          float* yp = y.data_ptr<float>();
          float* mp = mask.data_ptr<float>();
          float* kp = streams ? keep.data_ptr<float>() : nullptr;
          for (size_t k = 0; k < B; ++k) {
            const size_t a = static_cast<size_t>(A);
            for (size_t t = 0; t < L && at_episode[k] < rows[k].episodes.size(); ++t) {
              const Sequence& s = data[rows[k].episodes[at_episode[k]]];
              const size_t step = at_step[k];
              std::copy_n(s.obs.data() + step * static_cast<size_t>(D), D,
                          xp + (t * B + k) * static_cast<size_t>(D));
              std::copy_n(s.labels.data() + step * a, a, yp + (t * B + k) * a);
              mp[t * B + k] = 1.0f;
              if (kp != nullptr && step == 0) kp[t * B + k] = 0.0f;
              if (++at_step[k] == steps_of(s)) {
                ++at_episode[k];
                at_step[k] = 0;
              }
            }
          }
          x = norm.Apply(x);
          const torch::Tensor out = net.Steps(x, &bh, &bc, keep);
          // Regression on CTBR labels; cross-entropy on candidate labels (masked steps only).
          const torch::Tensor error =
              net.categorical
                  ? (-torch::log_softmax(out, -1).gather(2, y.to(torch::kInt64)) * mask).sum()
                  : ((out - y).pow(2) * mask).sum();
          const torch::Tensor loss =
              error / (Rows(mask.sum()) * (net.categorical ? 1.0 : 4.0) + 1e-8);
          opt.zero_grad();
          loss.backward();
          parallel::SumGradients(net.parameters(), ranks);
          torch::nn::utils::clip_grad_norm_(net.parameters(), 1.0);
          opt.step();
          loss_sum += loss.item<double>();
          ++loss_n;
          ++updates;
          bh = bh.detach();
          bc = bc.detach();
        }
      }
      DODGE_CHECK(updates == planned, "the student made other updates than it planned");
      // A rank with fewer updates this epoch than another adds nothing to the rest of them.
      for (int k = updates; k < most; ++k) {
        Rows(torch::zeros({}));
        opt.zero_grad();
        parallel::SumGradients(net.parameters(), ranks);
        torch::nn::utils::clip_grad_norm_(net.parameters(), 1.0);
        opt.step();
      }
    }
    // Validate with the evaluator, keep the best.
    const double t_validate = wall();
    ValidationResult v;
    parallel::CheckSameParameters(net.parameters(), ranks);
    if (ranks.rank != 0) continue;  // rank 0 validates, keeps the best and logs
    SaveStudent(net, norm, map, env.layout(), metadata(it, v), tmp_policy);
    v = Validate(tmp_policy, config.validation, vehicle, config.env.threads);
    std::filesystem::remove(tmp_policy);
    if (v.successes > best || (v.successes == best && v.average_speed > best_speed)) {
      best = v.successes;
      best_speed = v.average_speed;
      selected_iteration = it;
      SaveStudent(net, norm, map, env.layout(), metadata(it, v), run.out);
    }
    const double sflown =
        student_episodes ? static_cast<double>(student_successes) / student_episodes : 0.0;
    if (log) {
      char line[800];
      std::snprintf(line, sizeof line,
                    "dagger it %2d  beta %.3f  %zu episodes / %zu steps  loss %.5f  "
                    "student-flown success %.1f %% (%d)  validation %s %s at %.2f m/s  %.0f s "
                    "(collect %.0f, train %.0f on %zu steps, validate %.0f)\n",
                    it, beta, data.size(), total_steps, loss_sum / std::max(1, loss_n),
                    100.0 * sflown, student_episodes, config.validation.Name().c_str(),
                    ValidationSummary(config.validation, v).c_str(), v.average_speed, wall(),
                    t_train - t_collect, t_validate - t_train, chosen_steps, wall() - t_validate);
      *log << line << std::flush;
    }
    if (curve.is_open())
      curve << it << "," << beta << "," << data.size() << "," << total_steps << "," << wall() << ","
            << loss_sum / std::max(1, loss_n) << "," << sflown << ","
            << static_cast<double>(v.successes) / v.episodes << "," << v.average_speed << "\n"
            << std::flush;
  }
  if (log)
    *log << "train student: " << wall() << " s; " << run.out << " is iteration "
         << selected_iteration << "\n";
}

}  // namespace dodge
