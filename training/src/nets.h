// Networks and TorchScript export shared by the PPO teacher and the DAgger student (private).
// The exported modules compute exactly what the training networks compute (float32), then map
// the normalised action to a command with ActionMap's constants.
#pragma once

#include <torch/script.h>
#include <torch/torch.h>

#include <sstream>
#include <string>
#include <vector>

#include "dodge/evaluation/csv.h"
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
    const double n = static_cast<double>(b.size(0));
    const torch::Tensor bm = b.mean(0), bv = b.var(0, /*unbiased=*/false);
    const torch::Tensor delta = bm - mean;
    const double total = count + n;
    mean = mean + delta * (n / total);
    var = (var * count + bv * n + delta * delta * (count * n / total)) / total;
    count = total;
  }
  torch::Tensor Std() const { return torch::sqrt(var + 1e-8).to(torch::kFloat32); }
  torch::Tensor Apply(const torch::Tensor& x) const {
    return torch::clamp((x - mean.to(torch::kFloat32)) / Std(), -10.0, 10.0);
  }
  torch::Tensor mean, var;
  double count = 1e-4;
};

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

inline void RegisterInputAndAction(torch::jit::Module& m, const RunningNorm& norm,
                                   const ActionMap& map) {
  m.register_buffer("obs_mean", norm.mean.to(torch::kFloat32).clone());
  m.register_buffer("obs_std", norm.Std().clone());
  m.register_buffer("thrust_hover", torch::tensor({static_cast<float>(map.thrust_hover)}));
  m.register_buffer("thrust_scale", torch::tensor({static_cast<float>(map.thrust_scale)}));
  m.register_buffer("rate_scale", torch::tensor({static_cast<float>(map.rate_scale.x()),
                                                 static_cast<float>(map.rate_scale.y()),
                                                 static_cast<float>(map.rate_scale.z())}));
}

inline const char* kNormalise =
    "    x = torch.clamp((obs - self.obs_mean) / self.obs_std, -10.0, 10.0)\n";
inline const char* kToCommand =
    "    a = torch.clamp(a, -1.0, 1.0)\n"
    "    thrust = torch.clamp(a[:, 0:1] * self.thrust_scale + self.thrust_hover, min=0.0)\n"
    "    rates = a[:, 1:4] * self.rate_scale\n";

// The dodgebench-policy/1 metadata of an archive written by training. `lstm` > 0 makes it
// recurrent with state shapes [[1, 1, lstm], [1, 1, lstm]]; `training_fields` are the
// method's own fields of the "training" object (`"method": ..., ...`), written first.
struct ArchiveInfo {
  std::string name, observation;
  int64_t obs_dim = 0;
  int lstm = 0;
  int action_delay_steps = 1;
  std::string training_fields;
  std::string git_commit;
  double steps = 0, wall_time_s = 0;
  int iteration = 0;
};
inline std::string ArchiveMetadata(const ArchiveInfo& a, const VehicleParams& vehicle,
                                   const TrainConfig& config, const ValidationResult& v) {
  std::ostringstream m;
  m.precision(10);
  m << "{\"format\": \"dodgebench-policy/1\", \"name\": " << JsonString(a.name)
    << ", \"action\": \"ctbr\", \"control_hz\": 50, \"recurrent\": "
    << (a.lstm > 0 ? "true" : "false");
  if (a.lstm > 0) m << ", \"state_shapes\": [[1, 1, " << a.lstm << "], [1, 1, " << a.lstm << "]]";
  m << ", \"observation\": " << JsonString(a.observation) << ", \"obs_dim\": " << a.obs_dim
    << ", \"action_delay_steps\": " << a.action_delay_steps
    << ", \"vehicle_assumed\": {\"name\": " << JsonString(vehicle.name())
    << ", \"mass_kg\": " << vehicle.dynamics().mass << "}, \"training\": {" << a.training_fields
    << ", \"git_commit\": " << JsonString(a.git_commit) << ", \"steps\": " << a.steps
    << ", \"wall_time_s\": " << a.wall_time_s << ", \"iteration\": " << a.iteration
    << ", \"validation\": {\"level\": " << JsonString(config.validation.level)
    << ", \"environment\": " << JsonString(config.validation.environment)
    << ", \"episodes\": " << v.episodes << ", \"successes\": " << v.successes
    << ", \"average_speed\": " << v.average_speed
    << "}, \"config_file\": " << JsonString(config.source)
    << ", \"config\": " << JsonString(config.text) << "}}";
  return m.str();
}

}  // namespace dodge::nets
