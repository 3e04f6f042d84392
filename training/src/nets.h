// Networks and TorchScript export shared by the PPO teacher and the DAgger student (private).
// The exported modules compute exactly what the training networks compute (float32), then map
// the normalised action to a command as ActionMap does (its constants are buffers).
#pragma once

#include <torch/script.h>
#include <torch/torch.h>

#include <sstream>
#include <string>
#include <vector>

#include "dodge/evaluation/csv.h"
#include "dodge/physics/tracking.h"
#include "dodge/training/env.h"
#include "dodge/training/train.h"

namespace dodge::nets {

// Linear layers with tanh between them (none after the last), orthogonal initialisation as in
// Stable-Baselines3: gain sqrt(2) for hidden layers, `out_gain` for the last.
inline torch::nn::Sequential Mlp(int in, const std::vector<int>& hidden, int out, double out_gain,
                                 bool tanh_last = false) {
  torch::nn::Sequential s;
  int width = in;
  for (int h : hidden) {
    auto l = torch::nn::Linear(width, h);
    torch::nn::init::orthogonal_(l->weight, std::sqrt(2.0));
    torch::nn::init::zeros_(l->bias);
    s->push_back(l);
    s->push_back(torch::nn::Tanh());
    width = h;
  }
  if (out > 0) {
    auto l = torch::nn::Linear(width, out);
    torch::nn::init::orthogonal_(l->weight, out_gain);
    torch::nn::init::zeros_(l->bias);
    s->push_back(l);
    if (tanh_last) s->push_back(torch::nn::Tanh());
  }
  return s;
}

// Running mean and variance of the observations (Chan's parallel update), frozen into exports.
struct RunningNorm {
  explicit RunningNorm(int64_t size)
      : mean(torch::zeros({size}, torch::kFloat64)), var(torch::ones({size}, torch::kFloat64)) {}
  void Update(const torch::Tensor& batch) {
    const torch::Tensor b = batch.to(torch::kFloat64);
    Merge(static_cast<double>(b.size(0)), b.mean(0), b.var(0, /*unbiased=*/false));
  }
  // Adds the statistics of n observations of mean bm and (population) variance bv.
  void Merge(double n, const torch::Tensor& bm, const torch::Tensor& bv) {
    const torch::Tensor delta = bm - mean;
    const double total = count + n;
    mean = mean + delta * (n / total);
    var = (var * count + bv * n + delta * delta * (count * n / total)) / total;
    count = total;
    for (const SlotBlock& t : tied) {
      // One mean and variance per field, pooled over the slots (equal counts: the mean of the
      // means, the mean of the variances plus the variance of the means).
      for (size_t f = 0; f < t.size; ++f) {
        const torch::Tensor idx = torch::arange(static_cast<int64_t>(t.offset + f),
                                                static_cast<int64_t>(t.offset + t.count * t.size),
                                                static_cast<int64_t>(t.size), torch::kInt64);
        const torch::Tensor m = mean.index_select(0, idx), v = var.index_select(0, idx);
        const torch::Tensor pooled_mean = m.mean();
        const torch::Tensor pooled_var = (v + (m - pooled_mean).pow(2)).mean();
        mean.index_fill_(0, idx, pooled_mean);
        var.index_fill_(0, idx, pooled_var);
      }
    }
  }
  // The slots of `block` share one normalisation per field from now on.
  void Tie(const SlotBlock& block) { tied.push_back(block); }
  torch::Tensor Std() const { return torch::sqrt(var + 1e-8).to(torch::kFloat32); }
  torch::Tensor Apply(const torch::Tensor& x) const {
    return torch::clamp((x - mean.to(torch::kFloat32)) / Std(), -10.0, 10.0);
  }
  torch::Tensor mean, var;
  double count = 1e-4;
  std::vector<SlotBlock> tied;
};

// The slot encoder's input: every slot of `block` with the drone's world velocity, [B, count,
// size + 3], from normalised observations x [B, D].
inline torch::Tensor SlotInputs(const torch::Tensor& x, const SlotBlock& b) {
  const int64_t B = x.size(0), n = static_cast<int64_t>(b.count), m = static_cast<int64_t>(b.size);
  const int64_t off = static_cast<int64_t>(b.offset), v = static_cast<int64_t>(b.velocity);
  const torch::Tensor slots = x.slice(1, off, off + n * m).reshape({B, n, m});
  const torch::Tensor own = x.slice(1, v, v + 3).unsqueeze(1).expand({B, n, 3});
  return torch::cat({slots, own}, 2);
}
// The head's input: the observation without the slots, then the pooled features.
inline torch::Tensor HeadInputs(const torch::Tensor& x, const SlotBlock& b,
                                const torch::Tensor& pooled) {
  const int64_t off = static_cast<int64_t>(b.offset);
  const int64_t end = off + static_cast<int64_t>(b.count * b.size);
  return torch::cat({x.slice(1, 0, off), x.slice(1, end, x.size(1)), pooled}, 1);
}

// A slot encoder for the slots of `b` (`widths`: its layers, the last the pooled width; tanh
// after each), and the width of the head's input it leaves from `obs` values.
inline torch::nn::Sequential SlotEncoder(const SlotBlock& b, const std::vector<int>& widths) {
  const std::vector<int> inner(widths.begin(), widths.end() - 1);
  return Mlp(static_cast<int>(b.size) + 3, inner, widths.back(), std::sqrt(2.0), true);
}
inline int HeadWidth(int obs, const SlotBlock& b, const std::vector<int>& widths) {
  return obs - static_cast<int>(b.count * b.size) + widths.back();
}
// The head's input for normalised observations x [B, D]: the slots through the encoder,
// max-pooled over the slots, in place of the slots.
inline torch::Tensor EncodeSlots(torch::nn::Sequential& encoder, const torch::Tensor& x,
                                 const SlotBlock& b) {
  return HeadInputs(x, b, std::get<0>(encoder->forward(SlotInputs(x, b)).max(1)));
}

// The candidate head (PpoConfig::candidate_head): one small MLP, shared by every candidate, from
// (its clearance, its velocity / the fastest candidate's speed, the state features e: the actor
// MLP's last hidden layer on the observation without the clearances) to its logit. Its first layer
// is applied in three parts, the velocity's with the bias (a constant per candidate, exported as
// such), so that training and export group the sums alike.
inline torch::nn::Sequential CandidateHead(int state_features, const std::vector<int>& widths) {
  return Mlp(4 + state_features, widths, 1, 0.01);
}
// The candidates' wanted velocities [K, 3] (m/s), as an archive's `candidates` buffer holds them.
inline torch::Tensor CandidateTable(const ActionMap& map) {
  torch::Tensor t = torch::zeros({static_cast<int64_t>(map.candidates.size()), 3});
  for (size_t k = 0; k < map.candidates.size(); ++k)
    for (int i = 0; i < 3; ++i)
      t[static_cast<int64_t>(k)][i] = static_cast<float>(map.candidates[k](i));
  return t;
}
inline torch::Tensor CandidateVelocities(const ActionMap& map) {
  double top = 0;
  for (const Eigen::Vector3d& v : map.candidates) top = std::max(top, v.norm());
  torch::Tensor t = torch::zeros({static_cast<int64_t>(map.candidates.size()), 3});
  for (size_t k = 0; k < map.candidates.size(); ++k)
    for (int i = 0; i < 3; ++i)
      t[static_cast<int64_t>(k)][i] =
          static_cast<float>(map.candidates[k](i) / (top > 0 ? top : 1));
  return t;
}
// The state part of x [B, D]: all but the K clearances from `at` (vk: [K, 3]).
inline torch::Tensor WithoutClearances(const torch::Tensor& x, size_t at, const torch::Tensor& vk) {
  const int64_t a = static_cast<int64_t>(at);
  return torch::cat({x.slice(1, 0, a), x.slice(1, a + vk.size(0), x.size(1))}, 1);
}
inline std::string WithoutClearancesCode(size_t at, const torch::Tensor& vk) {
  return "    xs = torch.cat([x[:, 0:" + std::to_string(at) + "], x[:, " +
         std::to_string(at + static_cast<size_t>(vk.size(0))) + ":]], 1)\n";
}
// The logits [B, K] for normalised observations x [B, D] (K clearances from `at`) and state
// features e [B, E]; vk: CandidateVelocities [K, 3].
inline torch::Tensor CandidateLogits(const torch::nn::Sequential& head, const torch::Tensor& x,
                                     size_t at, const torch::Tensor& vk, const torch::Tensor& e);

// JSON text for a string (one definition, with the other file formats).
using dodge::JsonString;

// The Linear layers of a Sequential, in order.
inline std::vector<torch::nn::Linear> Linears(const torch::nn::Sequential& s) {
  std::vector<torch::nn::Linear> out;
  for (const auto& m : s->children()) {
    if (auto l = std::dynamic_pointer_cast<torch::nn::LinearImpl>(m))
      out.push_back(torch::nn::Linear(l));
  }
  return out;
}

// Registers the layers as buffers l<k>_w / l<k>_b of `m` and returns TorchScript lines computing
// `out` from `in` (tanh between layers; `tanh_last` after the last).
inline std::string RegisterMlp(torch::jit::Module& m, const torch::nn::Sequential& s,
                               const std::string& prefix, const std::string& in,
                               const std::string& out, bool tanh_last) {
  std::string code;
  const auto layers = Linears(s);
  std::string x = in;
  for (size_t k = 0; k < layers.size(); ++k) {
    const std::string w = prefix + std::to_string(k) + "_w", b = prefix + std::to_string(k) + "_b";
    m.register_buffer(w, layers[k]->weight.detach().clone());
    m.register_buffer(b, layers[k]->bias.detach().clone());
    const bool act = k + 1 < layers.size() || tanh_last;
    const std::string y = k + 1 < layers.size() ? prefix + "_h" + std::to_string(k) : out;
    code += "    " + y + " = " + (act ? "torch.tanh(" : "(") + "torch.matmul(" + x + ", self." + w +
            ".t()) + self." + b + ")\n";
    x = y;
  }
  return code;
}

inline torch::Tensor CandidateLogits(const torch::nn::Sequential& head, const torch::Tensor& x,
                                     size_t at, const torch::Tensor& vk, const torch::Tensor& e) {
  const auto layers = Linears(head);
  const torch::Tensor& w = layers[0]->weight;  // [H, 4 + E]
  const int64_t K = vk.size(0), a = static_cast<int64_t>(at);
  const torch::Tensor c = x.slice(1, a, a + K).unsqueeze(2);  // [B, K, 1]
  const torch::Tensor per_candidate = torch::matmul(vk, w.slice(1, 1, 4).t()) + layers[0]->bias;
  torch::Tensor h = torch::tanh(c * w.select(1, 0) + per_candidate +
                                torch::matmul(e, w.slice(1, 4, w.size(1)).t()).unsqueeze(1));
  for (size_t k = 1; k < layers.size(); ++k) {
    h = torch::matmul(h, layers[k]->weight.t()) + layers[k]->bias;
    if (k + 1 < layers.size()) h = torch::tanh(h);
  }
  return h.squeeze(2);
}

// Registers the candidate head (buffers candidate_head = [offset, K], ch_wc [H], ch_v [K, H],
// ch_we [H, E], ch<k>_w / ch<k>_b for the later layers) and returns TorchScript lines computing
// the logits `a` from `x` and the state features `e`, as CandidateLogits does.
inline std::string RegisterCandidateHead(torch::jit::Module& m, const torch::nn::Sequential& head,
                                         const torch::Tensor& vk, size_t at) {
  torch::NoGradGuard no_grad;
  const auto layers = Linears(head);
  const torch::Tensor w = layers[0]->weight.detach();
  const int64_t K = vk.size(0);
  m.register_buffer("candidate_head",
                    torch::tensor({static_cast<float>(at), static_cast<float>(K)}));
  m.register_buffer("ch_wc", w.select(1, 0).clone().contiguous());
  m.register_buffer(
      "ch_v", (torch::matmul(vk, w.slice(1, 1, 4).t()) + layers[0]->bias.detach()).contiguous());
  m.register_buffer("ch_we", w.slice(1, 4, w.size(1)).clone().contiguous());
  std::string c;
  c += "    cl = x[:, " + std::to_string(at) + ":" + std::to_string(at + static_cast<size_t>(K)) +
       "].unsqueeze(2)\n";
  c += "    ch = torch.tanh(cl * self.ch_wc + self.ch_v + torch.matmul(e, self.ch_we.t())"
       ".unsqueeze(1))\n";
  for (size_t k = 1; k < layers.size(); ++k) {
    const std::string n = std::to_string(k);
    m.register_buffer("ch" + n + "_w", layers[k]->weight.detach().clone());
    m.register_buffer("ch" + n + "_b", layers[k]->bias.detach().clone());
    const bool act = k + 1 < layers.size();
    c += std::string("    ch = ") + (act ? "torch.tanh(" : "(") + "torch.matmul(ch, self.ch" + n +
         "_w.t()) + self.ch" + n + "_b)\n";
  }
  c += "    a = ch.squeeze(2)\n";
  return c;
}

// Registers the observation normalisation and the action's constants as buffers of `m`
// (`layout` locates a velocity action's tracker inputs).
inline void RegisterInputAndAction(torch::jit::Module& m, const RunningNorm& norm,
                                   const ActionMap& map, const ObservationLayout& layout) {
  auto vec3 = [](const Eigen::Vector3d& v) {
    return torch::tensor(
        {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())});
  };
  auto scalar = [](double v) { return torch::tensor({static_cast<float>(v)}); };
  m.register_buffer("obs_mean", norm.mean.to(torch::kFloat32).clone());
  m.register_buffer("obs_std", norm.Std().clone());
  m.register_buffer("thrust_hover", scalar(map.thrust_hover));
  m.register_buffer("thrust_scale", scalar(map.thrust_scale));
  m.register_buffer("rate_scale", vec3(map.rate_scale));
  if (map.config.Tracked()) {
    const DynamicsParams<double>& d = map.dynamics;
    using G = TrackingGains;
    const TrackerInputs in = FindTrackerInputs(layout);
    m.register_buffer("tracker_inputs", torch::tensor({static_cast<float>(in.rotation),
                                                       static_cast<float>(in.velocity)}));
    if (map.config.mode == ActionConfig::Mode::kCandidates) {
      m.register_buffer("candidates", CandidateTable(map));
    } else {
      m.register_buffer("velocity_centre", vec3(map.config.velocity_centre));
      m.register_buffer("velocity_scale", vec3(map.config.velocity_scale));
    }
    m.register_buffer("velocity_gain", scalar(map.config.velocity_gain));
    m.register_buffer("gravity", scalar(d.gravity));
    m.register_buffer("thrust_max", scalar(d.collective_thrust_max));
    m.register_buffer(
        "tracker_gains",
        torch::tensor({static_cast<float>(G::kThrustFraction), static_cast<float>(G::kMinUpward),
                       static_cast<float>(G::kAttitude), static_cast<float>(G::kYaw)}));
  }
}

inline const char* kNormalise =
    "    x = torch.clamp((obs - self.obs_mean) / self.obs_std, -10.0, 10.0)\n";

// Registers a slot encoder (buffers slot_block = [offset, count, size, velocity] and sl<k>_w /
// sl<k>_b) and returns TorchScript lines computing the head's input `z` from `x`, as SlotInputs,
// the encoder (tanh after every layer), the max over the slots and HeadInputs do.
inline std::string RegisterSlotEncoder(torch::jit::Module& m, const torch::nn::Sequential& encoder,
                                       const SlotBlock& b) {
  m.register_buffer("slot_block",
                    torch::tensor({static_cast<float>(b.offset), static_cast<float>(b.count),
                                   static_cast<float>(b.size), static_cast<float>(b.velocity)}));
  const std::string off = std::to_string(b.offset),
                    end = std::to_string(b.offset + b.count * b.size);
  const std::string n = std::to_string(b.count), size = std::to_string(b.size);
  const std::string v = std::to_string(b.velocity), v3 = std::to_string(b.velocity + 3);
  std::string c;
  c += "    slots = x[:, " + off + ":" + end + "].reshape([-1, " + n + ", " + size + "])\n";
  c += "    own = x[:, " + v + ":" + v3 + "].unsqueeze(1).expand([-1, " + n + ", 3])\n";
  c += "    s = torch.cat([slots, own], 2)\n";
  c += RegisterMlp(m, encoder, "sl", "s", "sf", true);
  c += "    pooled = torch.amax(sf, 1)\n";
  c += "    z = torch.cat([x[:, 0:" + off + "], x[:, " + end + ":], pooled], 1)\n";
  return c;
}

// TorchScript lines mapping the network's output `a` (raw observation `obs`) to `thrust` [B, 1]
// and `rates` [B, 3]: ActionMap::ToCommand, and in the tracked modes TrackAcceleration
// (physics/tracking.cc) step by step, in float32. Candidates: the largest logit's (the first of
// equals, as torch.argmax).
inline std::string ToCommandCode(const ActionMap& map, const ObservationLayout& layout) {
  if (map.config.mode == ActionConfig::Mode::kCtbr)
    return "    a = torch.clamp(a, -1.0, 1.0)\n"
           "    thrust = torch.clamp(a[:, 0:1] * self.thrust_scale + self.thrust_hover, "
           "min=0.0)\n"
           "    rates = a[:, 1:4] * self.rate_scale\n";
  const TrackerInputs in = FindTrackerInputs(layout);
  auto cols = [](size_t from, size_t n) {
    return "obs[:, " + std::to_string(from) + ":" + std::to_string(from + n) + "]";
  };
  std::string c;
  if (map.config.mode == ActionConfig::Mode::kCandidates)
    c += "    v_des = self.candidates.index_select(0, torch.argmax(a, 1))\n";
  else
    c += "    v_des = self.velocity_centre + torch.clamp(a, -1.0, 1.0) * self.velocity_scale\n";
  c += "    v = " + cols(in.velocity, 3) + "\n";
  c += "    bx = " + cols(in.rotation, 3) + "\n";  // body axes in W: R_WB's columns
  c += "    by = " + cols(in.rotation + 3, 3) + "\n";
  c += "    bz = " + cols(in.rotation + 6, 3) + "\n";
  c += "    g = self.gravity\n";
  c += "    k = self.tracker_gains\n";
  c += "    acc = self.velocity_gain * (v_des - v)\n";
  c += "    ad = torch.cat([acc[:, 0:2], torch.max(acc[:, 2:3] + g, k[1] * g)], 1)\n";
  c += "    a_max = k[0] * self.thrust_max\n";
  c += "    n = torch.sqrt((ad * ad).sum(1, keepdim=True))\n";
  c += "    ad = torch.where(n > a_max, ad * (a_max / n), ad)\n";
  c += "    zd = ad / torch.sqrt((ad * ad).sum(1, keepdim=True))\n";
  c += "    thrust = torch.min(torch.clamp((ad * bz).sum(1, keepdim=True), min=0.0), "
       "self.thrust_max)\n";
  c += "    e = torch.cross(bz, zd, dim=1)\n";
  c += "    yaw = torch.atan2(bx[:, 1:2], bx[:, 0:1])\n";
  c += "    yaw_err = torch.remainder(3.141592653589793 - yaw, 6.283185307179586) - "
       "3.141592653589793\n";
  c += "    rates = torch.cat([k[2] * (bx * e).sum(1, keepdim=True), k[2] * (by * e).sum(1, "
       "keepdim=True), k[3] * yaw_err], 1)\n";
  c += "    rates = torch.max(torch.min(rates, self.rate_scale), -self.rate_scale)\n";
  return c;
}

}  // namespace dodge::nets
