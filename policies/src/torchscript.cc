// TorchScript policies in the dodgebench-policy/1 format: a module saved with a
// `dodgebench.json` extra file; forward(obs[B, N]) -> [B, 4] (or, recurrent,
// forward(obs, state list) -> (command, state list), batch at index 1 of each state tensor).
#include <torch/script.h>

#include <stdexcept>

#include "builtin.h"
#include "dodge/physics/errors.h"
#include "dodge/policies/load.h"

namespace dodge {

namespace {

struct TorchEpisode final : PolicyState {
  std::vector<torch::Tensor> state;
  torch::Tensor input;
};

std::string Shape(const torch::Tensor& t) {
  std::string s = "[";
  for (int64_t i = 0; i < t.dim(); ++i) s += (i ? ", " : "") + std::to_string(t.size(i));
  return s + "]";
}

class TorchScriptPolicy final : public Policy {
 public:
  TorchScriptPolicy(torch::jit::Module module, PolicySpec spec,
                    std::vector<std::vector<int64_t>> state_shapes)
      : module_(std::move(module)), spec_(std::move(spec)), state_shapes_(std::move(state_shapes)) {
    module_.eval();
  }
  const PolicySpec& spec() const override { return spec_; }
  std::unique_ptr<PolicyState> NewEpisode() const override {
    auto e = std::make_unique<TorchEpisode>();
    for (const auto& shape : state_shapes_)
      e->state.push_back(torch::zeros(shape, torch::kFloat32));
    e->input = torch::zeros({1, static_cast<int64_t>(spec_.observation.Size())}, torch::kFloat32);
    return e;
  }
  Command<double> Act(const double* obs, PolicyState* state) const override {
    auto* e = static_cast<TorchEpisode*>(state);
    torch::NoGradGuard no_grad;
    float* in = e->input.data_ptr<float>();
    for (size_t i = 0; i < spec_.observation.Size(); ++i) in[i] = static_cast<float>(obs[i]);
    torch::Tensor out;
    if (spec_.recurrent) {
      const auto result = module_.forward({e->input, e->state}).toTuple();
      out = result->elements()[0].toTensor();
      const auto list = result->elements()[1].toTensorList();
      for (size_t k = 0; k < e->state.size(); ++k) e->state[k] = list.get(k);
    } else {
      out = module_.forward({e->input}).toTensor();
    }
    if (out.numel() != 4)
      throw std::runtime_error("forward returned shape " + Shape(out) + "; expected [1, 4]");
    out = out.to(torch::kFloat64).contiguous();
    const double* c = out.data_ptr<double>();
    return Command<double>::Ctbr(c[0], Eigen::Vector3d(c[1], c[2], c[3]));
  }

 private:
  // forward() is const in use: TorchScript modules can run from several threads at once.
  mutable torch::jit::Module module_;
  PolicySpec spec_;
  std::vector<std::vector<int64_t>> state_shapes_;
};

}  // namespace

std::shared_ptr<const Policy> LoadTorchScriptPolicy(const std::string& file) {
  torch::jit::ExtraFilesMap extra{{"dodgebench.json", ""}};
  torch::jit::Module module;
  try {
    module = torch::jit::load(file, torch::kCPU, extra);
  } catch (const std::exception& e) {
    throw InputError(file + ": not a TorchScript archive LibTorch can load: " +
                     std::string(e.what()).substr(0, 300));
  }
  if (extra["dodgebench.json"].empty())
    throw InputError(file +
                     ": no dodgebench.json inside (save it with torch.jit.save(m, path, "
                     "_extra_files={\"dodgebench.json\": ...}))");
  PolicySpec spec = ParsePolicyMetadata(extra["dodgebench.json"], file);
  std::vector<std::vector<int64_t>> shapes;
  if (spec.recurrent) {
    const YAML::Node m = YAML::Load(extra["dodgebench.json"]);
    if (!m["state_shapes"] || !m["state_shapes"].IsSequence())
      throw InputError(
          file +
          ": metadata: a recurrent policy needs 'state_shapes' (e.g. [[1, 1, 256], [1, 1, 256]])");
    for (const auto& s : m["state_shapes"]) {
      std::vector<int64_t> shape;
      for (const auto& d : s) shape.push_back(d.as<int64_t>());
      if (shape.size() < 2 || shape[1] != 1)
        throw InputError(
            file + ": metadata: state_shapes entries need the batch dimension (1) at index 1");
      shapes.push_back(shape);
    }
  }
  auto policy =
      std::make_shared<TorchScriptPolicy>(std::move(module), std::move(spec), std::move(shapes));
  // One call with zeros: the module must take the declared size and return 4 numbers.
  const std::vector<double> zeros(policy->spec().observation.Size(), 0.0);
  try {
    auto state = policy->NewEpisode();
    policy->Act(zeros.data(), state.get());
  } catch (const std::exception& e) {
    throw InputError(file + ": the module does not accept the observation its metadata declares (" +
                     std::to_string(zeros.size()) + " values, layout " +
                     policy->spec().observation.name +
                     "): " + std::string(e.what()).substr(0, 400));
  }
  return policy;
}

}  // namespace dodge
