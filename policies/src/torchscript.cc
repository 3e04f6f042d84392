// TorchScript policies in the dodgebench-policy/1 format: a module saved with a
// `dodgebench.json` extra file; forward(obs[B, N]) -> [B, 4] (or, recurrent,
// forward(obs, state list) -> (command, state list), batch at index 1 of each state tensor).
// Part of LibTorch's module (torch_api.h); LoadTorchScriptPolicy (torch_module.cc) calls it.
#include <torch/script.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "builtin.h"
#include "dodge/physics/errors.h"
#include "dodge/physics/tracking.h"
#include "dodge/policies/archive.h"
#include "dodge/policies/expert.h"
#include "dodge/policies/load.h"
#include "fast_kernels.h"
#include "torch_api.h"

namespace dodge {

namespace {

struct TorchEpisode final : PolicyState {
  std::vector<torch::Tensor> state;
  torch::Tensor input;
  Eigen::VectorXf h, c;  // the fast path's LSTM memory
};

// The archives `dodgebench train` writes (modules DodgebenchTeacher / DodgebenchStudent) are
// small MLPs (and an LSTM cell, a candidate head): the same arithmetic in Eigen and, for the LSTM
// and the head, fast_kernels.h, float32, without the TorchScript interpreter's ~50-100 us per
// call. Used only when, at load time, it agrees with forward().
class FastNet {
 public:
  static std::unique_ptr<FastNet> From(const torch::jit::Module& m) {
    const std::string type = m.type()->name() ? m.type()->name()->name() : "";
    if (type != "DodgebenchTeacher" && type != "DodgebenchStudent") return nullptr;
    auto f = std::make_unique<FastNet>();
    const std::string prefix = type == "DodgebenchTeacher" ? "pi" : "mlp";
    f->recurrent_ = type == "DodgebenchStudent";
    f->mean_ = Vec(m, "obs_mean");
    f->std_ = Vec(m, "obs_std");
    f->thrust_hover_ = Vec(m, "thrust_hover")(0);
    f->thrust_scale_ = Vec(m, "thrust_scale")(0);
    f->rate_scale_ = Vec(m, "rate_scale");
    if (m.hasattr("velocity_gain")) {  // a velocity or candidates action flown by the tracker
      using G = TrackingGains;
      const Eigen::VectorXf gains = Vec(m, "tracker_gains");
      const Eigen::VectorXf inputs = Vec(m, "tracker_inputs");
      if (m.hasattr("candidates")) {
        f->candidates_ = Mat(m, "candidates");
        if (f->candidates_.cols() != 3 || f->candidates_.rows() < 1) return nullptr;
      } else {
        f->velocity_centre_ = Vec(m, "velocity_centre");
        f->velocity_scale_ = Vec(m, "velocity_scale");
        if (f->velocity_centre_.size() != 3 || f->velocity_scale_.size() != 3) return nullptr;
      }
      if (gains.size() != 4 || inputs.size() != 2 || f->rate_scale_.size() != 3) return nullptr;
      // The tracker here is this build's: use it only for archives made with the same gains.
      const float ours[4] = {static_cast<float>(G::kThrustFraction),
                             static_cast<float>(G::kMinUpward), static_cast<float>(G::kAttitude),
                             static_cast<float>(G::kYaw)};
      for (int k = 0; k < 4; ++k)
        if (gains(k) != ours[k]) return nullptr;
      f->velocity_ = true;
      f->velocity_gain_ = Vec(m, "velocity_gain")(0);
      f->tracker_.gravity = Vec(m, "gravity")(0);
      f->tracker_.collective_thrust_max = Vec(m, "thrust_max")(0);
      f->tracker_.body_rate_limit = f->rate_scale_.cast<double>();
      f->rotation_ = static_cast<Eigen::Index>(inputs(0));
      f->velocity_at_ = static_cast<Eigen::Index>(inputs(1));
    }
    if (m.hasattr("slot_block")) {  // a slot encoder before the MLP
      const Eigen::VectorXf b = Vec(m, "slot_block");
      if (b.size() != 4 || b.minCoeff() < 0) return nullptr;
      f->slot_offset_ = static_cast<Eigen::Index>(b(0));
      f->slot_count_ = static_cast<Eigen::Index>(b(1));
      f->slot_size_ = static_cast<Eigen::Index>(b(2));
      f->slot_velocity_ = static_cast<Eigen::Index>(b(3));
      for (int k = 0; m.hasattr("sl" + std::to_string(k) + "_w"); ++k) {
        f->enc_w_.push_back(Mat(m, "sl" + std::to_string(k) + "_w"));
        f->enc_b_.push_back(Vec(m, "sl" + std::to_string(k) + "_b"));
      }
      if (f->enc_w_.empty() || f->slot_count_ < 1) return nullptr;
    }
    for (int k = 0; m.hasattr(prefix + std::to_string(k) + "_w"); ++k) {
      f->w_.push_back(Mat(m, prefix + std::to_string(k) + "_w"));
      f->b_.push_back(Vec(m, prefix + std::to_string(k) + "_b"));
    }
    if (m.hasattr("candidate_head")) {  // one scorer shared by the candidates after the MLP
      const Eigen::VectorXf h = Vec(m, "candidate_head");
      if (h.size() != 2 || h.minCoeff() < 0) return nullptr;
      f->head_at_ = static_cast<Eigen::Index>(h(0));
      f->head_count_ = static_cast<Eigen::Index>(h(1));
      f->ch_wc_ = Vec(m, "ch_wc");
      const RowMat v = Mat(m, "ch_v").transpose();  // [H, K]
      if (v.cols() != f->head_count_) return nullptr;
      f->ch_v_ = RowMat::Zero(v.rows(), PaddedCandidates(v.cols()));  // one row per unit
      f->ch_v_.leftCols(v.cols()) = v;
      f->ch_we_ = Mat(m, "ch_we");
      for (int k = 1; m.hasattr("ch" + std::to_string(k) + "_w"); ++k) {
        f->ch_w_.push_back(Mat(m, "ch" + std::to_string(k) + "_w"));
        f->ch_b_.push_back(Vec(m, "ch" + std::to_string(k) + "_b"));
      }
      if (f->ch_w_.empty()) return nullptr;
    }
    if (f->recurrent_) {
      f->w_ih_ = Mat(m, "w_ih");
      f->w_hh_ = Mat(m, "w_hh");
      f->b_ih_ = Vec(m, "b_ih");
      f->b_hh_ = Vec(m, "b_hh");
      f->skip_ = m.hasattr("lstm_skip");  // the head reads the MLP's output beside the LSTM's
      if (f->skip_ && f->ch_w_.empty()) return nullptr;
      if (f->ch_w_.empty()) {  // else the candidate head reads the LSTM's output
        f->head_w_ = Mat(m, "head_w");
        f->head_b_ = Vec(m, "head_b");
      }
    }
    if (!f->ShapesFit()) return nullptr;
    f->PackLayers();
    return f;
  }
  // Every product is defined and the output has 4 values (3 for a velocity action, one per
  // candidate for a candidates action), and the tracker's inputs lie in the observation (Eigen
  // does not check in release).
  bool ShapesFit() const {
    if (w_.empty() || mean_.size() != std_.size() || rate_scale_.size() != 3) return false;
    if (velocity_ && (rotation_ < 0 || rotation_ + 9 > mean_.size() || velocity_at_ < 0 ||
                      velocity_at_ + 3 > mean_.size()))
      return false;
    Eigen::Index width = mean_.size();
    if (!ch_w_.empty()) {
      if (!enc_w_.empty() || head_at_ + head_count_ > width) return false;
      width -= head_count_;
    }
    if (!enc_w_.empty()) {
      const Eigen::Index end = slot_offset_ + slot_count_ * slot_size_;
      if (end > width || slot_velocity_ + 3 > width) return false;
      Eigen::Index e = slot_size_ + 3;
      for (size_t k = 0; k < enc_w_.size(); ++k) {
        if (enc_w_[k].cols() != e || enc_b_[k].size() != enc_w_[k].rows()) return false;
        e = enc_w_[k].rows();
      }
      width = width - slot_count_ * slot_size_ + e;
    }
    for (size_t k = 0; k < w_.size(); ++k) {
      if (w_[k].cols() != width || b_[k].size() != w_[k].rows()) return false;
      width = w_[k].rows();
    }
    if (recurrent_) {
      const Eigen::Index H = w_hh_.cols();
      if (w_ih_.cols() != width || w_ih_.rows() != 4 * H || w_hh_.rows() != 4 * H ||
          b_ih_.size() != 4 * H || b_hh_.size() != 4 * H)
        return false;
      width = H + (skip_ ? width : 0);
      if (ch_w_.empty()) {
        if (head_w_.cols() != H || head_b_.size() != head_w_.rows()) return false;
        width = head_w_.rows();
      }
    }
    if (!ch_w_.empty()) {
      const Eigen::Index H = ch_wc_.size();
      if (head_at_ + head_count_ > mean_.size() || ch_v_.rows() != H ||
          ch_v_.cols() != PaddedCandidates(head_count_) || ch_we_.rows() != H ||
          ch_we_.cols() != width)
        return false;
      Eigen::Index e = H;
      for (size_t k = 0; k < ch_w_.size(); ++k) {
        if (ch_w_[k].cols() != e || ch_b_[k].size() != ch_w_[k].rows()) return false;
        e = ch_w_[k].rows();
      }
      if (e != 1) return false;
      width = head_count_;
    }
    return width == (!velocity_ ? 4 : candidates_.rows() > 0 ? candidates_.rows() : 3);
  }
  int hidden() const { return static_cast<int>(w_hh_.cols()); }
  // An affine layer as fast_kernels.h's panels: its outputs padded with zero weights to a
  // multiple of kernels::kPanel (the padding's values are computed and dropped).
  struct Panels {
    std::vector<float> weights, bias;
    size_t inputs = 0, outputs = 0, padded = 0;
  };
  // `weight(o, i)` of `rows` outputs and `cols` inputs; `bias(o)`.
  template <typename W, typename B>
  static Panels Pack(Eigen::Index rows, Eigen::Index cols, W weight, B bias) {
    const Eigen::Index P = kernels::kPanel;
    Panels p;
    p.inputs = static_cast<size_t>(cols);
    p.outputs = static_cast<size_t>(rows);
    p.padded = static_cast<size_t>((rows + P - 1) / P * P);
    p.weights.assign(p.padded * p.inputs, 0.0f);
    p.bias.assign(p.padded, 0.0f);
    for (Eigen::Index o = 0; o < rows; ++o) {
      for (Eigen::Index i = 0; i < cols; ++i)
        p.weights[static_cast<size_t>(((o / P) * cols + i) * P + o % P)] = weight(o, i);
      p.bias[static_cast<size_t>(o)] = bias(o);
    }
    return p;
  }
  // y = the layer at u (y: p.padded values).
  static void Apply(kernels::Isa isa, const Panels& p, const float* u, float* y) {
    kernels::PanelAffine(isa, p.weights.data(), p.bias.data(), u, p.inputs, p.padded, y);
  }
  // The MLP's layers, and the LSTM's weights [w_ih w_hh] with the bias b_ih + b_hh.
  void PackLayers() {
    for (size_t k = 0; k < w_.size(); ++k)
      mlp_.push_back(Pack(
          w_[k].rows(), w_[k].cols(), [&](Eigen::Index o, Eigen::Index i) { return w_[k](o, i); },
          [&](Eigen::Index o) { return b_[k](o); }));
    if (!recurrent_) return;
    const Eigen::Index n_x = w_ih_.cols(), H = w_hh_.cols();
    lstm_ = Pack(
        4 * H, n_x + H,
        [&](Eigen::Index o, Eigen::Index i) { return i < n_x ? w_ih_(o, i) : w_hh_(o, i - n_x); },
        [&](Eigen::Index o) { return b_ih_(o) + b_hh_(o); });
  }
  Eigen::Index inputs() const { return mean_.size(); }
  // Whether the network's output is a wanted velocity flown by the tracker.
  bool tracked() const { return velocity_; }
  // obs (N) -> command (4); h, c updated when recurrent; `v_des` (tracked archives): the wanted
  // velocity the command flies toward.
  Eigen::Vector4f Forward(const double* obs, Eigen::VectorXf* h, Eigen::VectorXf* c,
                          Eigen::Vector3f* v_des_out = nullptr) const {
    Eigen::VectorXf x(mean_.size());
    for (Eigen::Index i = 0; i < x.size(); ++i)
      x(i) = std::clamp((static_cast<float>(obs[i]) - mean_(i)) / std_(i), -10.0f, 10.0f);
    const Eigen::VectorXf normalised = ch_w_.empty() ? Eigen::VectorXf() : x;
    if (!ch_w_.empty()) {  // the MLP reads the state: all but the clearances
      Eigen::VectorXf state(x.size() - head_count_);
      state << x.head(head_at_), x.tail(x.size() - head_at_ - head_count_);
      x = std::move(state);
    }
    if (!enc_w_.empty()) x = EncodeSlots(x);
    const kernels::Isa isa = kernels::Selected();
    for (size_t k = 0; k < mlp_.size(); ++k) {  // in fast_kernels.h's arithmetic
      thread_local std::vector<float> y;
      const Panels& layer = mlp_[k];
      y.resize(layer.padded);
      Apply(isa, layer, x.data(), y.data());
      if (k + 1 < mlp_.size() || recurrent_ || !ch_w_.empty())
        kernels::Tanh(isa, y.data(), layer.outputs);
      x = Eigen::Map<const Eigen::VectorXf>(y.data(), static_cast<Eigen::Index>(layer.outputs));
    }
    if (!ch_w_.empty() && !recurrent_) x = CandidateLogits(normalised, x);
    if (recurrent_) {  // in fast_kernels.h's arithmetic
      const size_t H = static_cast<size_t>(hidden());
      thread_local std::vector<float> u, g;
      u.resize(static_cast<size_t>(x.size()) + H);
      std::copy_n(x.data(), x.size(), u.begin());
      std::copy_n(h->data(), H, u.begin() + x.size());
      g.resize(lstm_.padded);
      Apply(isa, lstm_, u.data(), g.data());
      kernels::LstmCell(isa, g.data(), H, h->data(), c->data());
      if (!ch_w_.empty() && skip_) {
        Eigen::VectorXf e(x.size() + h->size());
        e << x, *h;
        x = CandidateLogits(normalised, e);
      } else {
        x = ch_w_.empty() ? Eigen::VectorXf(head_w_ * *h + head_b_)
                          : CandidateLogits(normalised, *h);
      }
    }
    Eigen::Vector4f out;
    if (velocity_) {
      Eigen::Vector3f v_des;
      if (candidates_.rows() > 0) {
        Eigen::Index best = 0;  // the first of equal logits, as torch.argmax
        for (Eigen::Index k = 1; k < x.size(); ++k)
          if (x(k) > x(best)) best = k;
        v_des = candidates_.row(best).transpose();
      } else {
        for (int k = 0; k < 3; ++k)
          v_des(k) = velocity_centre_(k) + std::clamp(x(k), -1.0f, 1.0f) * velocity_scale_(k);
      }
      if (v_des_out != nullptr) *v_des_out = v_des;
      Eigen::Vector3d acc;
      Eigen::Matrix3d R_WB;
      for (int k = 0; k < 3; ++k)
        acc(k) = velocity_gain_ * (v_des(k) - static_cast<float>(obs[velocity_at_ + k]));
      for (int k = 0; k < 9; ++k) R_WB(k % 3, k / 3) = obs[rotation_ + k];
      const Command<double> cmd = TrackAcceleration(tracker_, R_WB, acc, 0.0);
      out << static_cast<float>(cmd.collective_thrust), cmd.w_cmd_B.cast<float>();
      return out;
    }
    const float a0 = std::clamp(x(0), -1.0f, 1.0f);
    out(0) = std::max(a0 * thrust_scale_ + thrust_hover_, 0.0f);
    for (int k = 0; k < 3; ++k) out(k + 1) = std::clamp(x(k + 1), -1.0f, 1.0f) * rate_scale_(k);
    return out;
  }

 private:
  using RowMat = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  // The candidate head's columns: K padded to a multiple of 32 (the kernels' fastest width; their
  // blocks of 8 and single columns cost far more per column).
  static Eigen::Index PaddedCandidates(Eigen::Index K) { return (K + 31) / 32 * 32; }
  static Eigen::VectorXf Vec(const torch::jit::Module& m, const std::string& name) {
    const torch::Tensor t = m.attr(name).toTensor().to(torch::kFloat32).contiguous();
    return Eigen::Map<const Eigen::VectorXf>(t.data_ptr<float>(), t.numel());
  }
  static RowMat Mat(const torch::jit::Module& m, const std::string& name) {
    const torch::Tensor t = m.attr(name).toTensor().to(torch::kFloat32).contiguous();
    return Eigen::Map<const RowMat>(t.data_ptr<float>(), t.size(0), t.size(1));
  }
  // The slot encoder: every slot with the world velocity through the encoder (tanh after each
  // layer), the max over the slots, after the rest of the observation.
  Eigen::VectorXf EncodeSlots(const Eigen::VectorXf& x) const {
    const Eigen::Index end = slot_offset_ + slot_count_ * slot_size_;
    Eigen::VectorXf pooled;
    Eigen::VectorXf s(slot_size_ + 3);
    for (Eigen::Index j = 0; j < slot_count_; ++j) {
      s << x.segment(slot_offset_ + j * slot_size_, slot_size_), x.segment(slot_velocity_, 3);
      Eigen::VectorXf y = s;
      for (size_t k = 0; k < enc_w_.size(); ++k) y = (enc_w_[k] * y + enc_b_[k]).array().tanh();
      pooled = j == 0 ? y : Eigen::VectorXf(pooled.cwiseMax(y));
    }
    Eigen::VectorXf z(x.size() - (end - slot_offset_) + pooled.size());
    z << x.head(slot_offset_), x.tail(x.size() - end), pooled;
    return z;
  }
  // The candidate head: every candidate's column (its clearance times ch_wc, its constant column
  // of ch_v, the state features through ch_we), then the later layers over all columns at once,
  // in fast_kernels.h's arithmetic (the same bits on every x86-64 CPU, AVX2 where it has it).
  Eigen::VectorXf CandidateLogits(const Eigen::VectorXf& x, const Eigen::VectorXf& e) const {
    const Eigen::VectorXf state = ch_we_ * e;
    // K padded to a multiple of 32 columns (the padding's logits are computed and dropped).
    const size_t H = static_cast<size_t>(ch_v_.rows()), K = static_cast<size_t>(ch_v_.cols());
    thread_local std::vector<float> a, b, c;  // a, b: [units, K], one row per unit
    c.assign(K, 0.0f);
    std::copy_n(x.data() + head_at_, head_count_, c.begin());
    a.resize(H * K);
    const kernels::Isa isa = kernels::Selected();
    kernels::CandidateFirstLayer(isa, ch_wc_.data(), ch_v_.data(), state.data(), c.data(), H, K,
                                 a.data());
    size_t width = H;
    for (size_t k = 0; k < ch_w_.size(); ++k) {
      const size_t out = static_cast<size_t>(ch_w_[k].rows());
      b.resize(out * K);
      kernels::ColumnsAffine(isa, ch_w_[k].data(), ch_b_[k].data(), a.data(), out, width, K,
                             k + 1 < ch_w_.size(), b.data());
      std::swap(a, b);
      width = out;
    }
    return Eigen::Map<const Eigen::VectorXf>(a.data(), head_count_);  // width 1: the logits
  }
  bool recurrent_ = false;
  bool skip_ = false;  // recurrent with a candidate head: it reads [MLP output, LSTM output]
  Eigen::Index head_at_ = 0, head_count_ = 0;
  Eigen::VectorXf ch_wc_;
  RowMat ch_v_;
  RowMat ch_we_;
  std::vector<RowMat> ch_w_;
  std::vector<Eigen::VectorXf> ch_b_;
  Eigen::Index slot_offset_ = 0, slot_count_ = 0, slot_size_ = 0, slot_velocity_ = 0;
  std::vector<RowMat> enc_w_;
  std::vector<Eigen::VectorXf> enc_b_;
  Eigen::VectorXf mean_, std_, rate_scale_, b_ih_, b_hh_, head_b_;
  bool velocity_ = false;  // velocity or candidates action: the tracker after the network
  Eigen::VectorXf velocity_centre_, velocity_scale_;
  RowMat candidates_;  // candidates action: v* per logit
  float velocity_gain_ = 0;
  DynamicsParams<double> tracker_;  // gravity, thrust limit and rate limits: all it reads
  Eigen::Index rotation_ = 0, velocity_at_ = 0;
  float thrust_hover_ = 0, thrust_scale_ = 0;
  std::vector<RowMat> w_;
  std::vector<Eigen::VectorXf> b_;
  RowMat w_ih_, w_hh_, head_w_;
  std::vector<Panels> mlp_;  // PackLayers: w_ and b_
  Panels lstm_;              // PackLayers: w_ih_, w_hh_, b_ih_ + b_hh_
};

std::string Shape(const torch::Tensor& t) {
  std::string s = "[";
  for (int64_t i = 0; i < t.dim(); ++i) s += (i ? ", " : "") + std::to_string(t.size(i));
  return s + "]";
}

class TorchScriptPolicy final : public Policy, public Expert {
 public:
  TorchScriptPolicy(torch::jit::Module module, PolicySpec spec,
                    std::vector<std::vector<int64_t>> state_shapes)
      : module_(std::move(module)), spec_(std::move(spec)), state_shapes_(std::move(state_shapes)) {
    module_.eval();
  }
  // Turns the fast path on when it reproduces forward() on test inputs (a few steps, so that a
  // recurrent state is exercised too); returns whether it did.
  bool EnableFastPath() {
    std::unique_ptr<FastNet> fast = FastNet::From(module_);
    if (!fast) return false;
    if (spec_.recurrent && (state_shapes_.size() != 2 || state_shapes_[0].back() != fast->hidden()))
      return false;
    if (static_cast<size_t>(fast->inputs()) != spec_.observation.Size()) return false;
    auto slow_state = NewEpisode();
    Eigen::VectorXf h = Eigen::VectorXf::Zero(fast->hidden()), c = h;
    std::vector<double> obs(spec_.observation.Size());
    for (int step = 0; step < 4; ++step) {
      for (size_t i = 0; i < obs.size(); ++i)
        obs[i] = 3.0 * std::sin(0.7 * static_cast<double>(i) + 1.3 * step);
      const Command<double> slow = Act(obs.data(), slow_state.get());
      const Eigen::Vector4f quick = fast->Forward(obs.data(), &h, &c);
      const double tol = 1e-4;
      if (std::abs(slow.collective_thrust - static_cast<double>(quick(0))) >
              tol * (1 + std::abs(slow.collective_thrust)) ||
          (slow.w_cmd_B - quick.tail<3>().cast<double>()).cwiseAbs().maxCoeff() >
              tol * (1 + slow.w_cmd_B.norm()))
        return false;
    }
    fast_ = std::move(fast);
    spec_.runtime = "eigen fast path";
    return true;
  }
  const PolicySpec& spec() const override { return spec_; }
  std::unique_ptr<PolicyState> NewEpisode() const override {
    auto e = std::make_unique<TorchEpisode>();
    for (const auto& shape : state_shapes_)
      e->state.push_back(torch::zeros(shape, torch::kFloat32));
    e->input = torch::zeros({1, static_cast<int64_t>(spec_.observation.Size())}, torch::kFloat32);
    return e;
  }
  // Archives with a velocity or candidates action on the fast path say the velocity they fly
  // toward (so a trained teacher can label a tracked action); the interpreter does not.
  std::optional<Eigen::Vector3d> WantedVelocity(const double* obs,
                                                PolicyState* state) const override {
    if (fast_ == nullptr || !fast_->tracked()) return std::nullopt;
    auto* e = static_cast<TorchEpisode*>(state);
    Eigen::Vector3f v;
    FastForward(obs, e, &v);
    return v.cast<double>();
  }
  Command<double> Act(const double* obs, PolicyState* state) const override {
    auto* e = static_cast<TorchEpisode*>(state);
    if (fast_ != nullptr) {
      const Eigen::Vector4f out = FastForward(obs, e, nullptr);
      return Command<double>::Ctbr(out(0), Eigen::Vector3d(out(1), out(2), out(3)));
    }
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
    // The contract is [B, 4]: one command per batch row, so [1, 4] here; a flat [4] would
    // mean a module that ignores the batch dimension.
    if (out.dim() != 2 || out.size(0) != 1 || out.size(1) != 4)
      throw std::runtime_error("forward returned shape " + Shape(out) +
                               "; expected [1, 4] (commands [B, 4] for observations [B, N])");
    out = out.to(torch::kFloat64).contiguous();
    const double* c = out.data_ptr<double>();
    return Command<double>::Ctbr(c[0], Eigen::Vector3d(c[1], c[2], c[3]));
  }

 private:
  Eigen::Vector4f FastForward(const double* obs, TorchEpisode* e, Eigen::Vector3f* v_des) const {
    if (spec_.recurrent && e->h.size() == 0) {
      e->h = Eigen::VectorXf::Zero(fast_->hidden());
      e->c = Eigen::VectorXf::Zero(fast_->hidden());
    }
    return fast_->Forward(obs, &e->h, &e->c, v_des);
  }
  // forward() is const in use: TorchScript modules can run from several threads at once.
  mutable torch::jit::Module module_;
  PolicySpec spec_;
  std::vector<std::vector<int64_t>> state_shapes_;
  std::unique_ptr<const FastNet> fast_;  // the Eigen fast path, when it matched forward()
};

// Bounds on what state_shapes may declare (the zeros are allocated at every episode's start).
constexpr size_t kMaxStateTensors = 16;
constexpr int64_t kMaxStateSize = 1 << 20;

std::string FirstLine(const std::string& text) { return text.substr(0, text.find('\n')); }

// A LibTorch error's text without the C++ backtrace LibTorch appends: for an error inside
// forward(), the interpreter's own error lines ("RuntimeError: mat1 and mat2 shapes cannot be
// multiplied (1x6 and 5x4)"), whole, after the TorchScript traceback; else its first line.
std::string TorchMessage(const std::exception& e) {
  const auto* c10 = dynamic_cast<const c10::Error*>(&e);
  const std::string text = c10 != nullptr ? c10->what_without_backtrace() : e.what();
  std::vector<std::string> lines;
  for (size_t at = 0; at <= text.size();) {
    const size_t end = std::min(text.find('\n', at), text.size());
    lines.push_back(text.substr(at, end - at));
    at = end + 1;
  }
  for (size_t i = lines.size(); i-- > 0;) {
    const size_t colon = lines[i].find("Error: ");
    const bool named =
        colon != std::string::npos && colon > 0 &&
        std::all_of(lines[i].begin(), lines[i].begin() + static_cast<long>(colon), [](char ch) {
          return std::isalnum(static_cast<unsigned char>(ch)) || ch == '.';
        });
    if (!named) continue;
    std::string out;
    for (size_t k = i; k < lines.size(); ++k) {
      if (lines[k].empty() || lines[k].rfind("Exception raised from ", 0) == 0) break;
      out += (out.empty() ? "" : " ") + lines[k];
    }
    return out;
  }
  for (const std::string& line : lines)
    if (!line.empty()) return line;
  return text;
}

// forward()'s arguments against `recurrent`: forward(obs) or forward(obs, state).
void CheckForwardTakesWhatMetadataSays(const torch::jit::Module& module, const PolicySpec& spec,
                                       const std::string& file) {
  const auto forward = module.find_method("forward");
  if (!forward) throw InputError(file + ": the module has no forward() method");
  const auto& arguments = forward->function().getSchema().arguments();
  std::vector<std::string> names;  // without self
  size_t required = 0;
  for (size_t k = 1; k < arguments.size(); ++k) {
    names.push_back(arguments[k].name());
    if (!arguments[k].default_value()) ++required;
  }
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  if (!spec.recurrent && required > 1)
    throw InputError(file +
                     ": metadata says recurrent: false but forward() takes a state (forward(" +
                     list + ")): a recurrent network needs recurrent: true and state_shapes");
  if (spec.recurrent && names.size() < 2)
    throw InputError(file +
                     ": metadata says recurrent: true but forward() takes no state (forward(" +
                     list + ")): a feed-forward network needs recurrent: false");
}

}  // namespace

std::shared_ptr<const Policy> torch_side::LoadTorchScriptPolicy(const std::string& file) {
  // Before LibTorch reads it: LibTorch does not check its members' CRC-32.
  const std::string sha256 = CheckZipArchive(file);
  torch::jit::ExtraFilesMap extra{{"dodgebench.json", ""}};
  torch::jit::Module module;
  try {
    module = torch::jit::load(file, torch::kCPU, extra);
  } catch (const std::exception& e) {
    throw InputError(
        file + ": not a TorchScript archive LibTorch can load: " + FirstLine(TorchMessage(e)));
  }
  if (extra["dodgebench.json"].empty())
    throw InputError(file +
                     ": no dodgebench.json inside (save it with torch.jit.save(m, path, "
                     "_extra_files={\"dodgebench.json\": ...}))");
  PolicySpec spec = ParsePolicyMetadata(extra["dodgebench.json"], file);
  spec.sha256 = sha256;
  if (spec.static_map)
    throw InputError(file +
                     ": metadata: static_map is true, but a TorchScript network cannot query the "
                     "static map (it sees only its observation tensor); a policy that reads the "
                     "map is a C-ABI plug-in (dodgebench_policy_act_map) or a C++ policy");
  std::vector<std::vector<int64_t>> shapes;
  if (spec.recurrent) {
    const YAML::Node m = YAML::Load(extra["dodgebench.json"]);
    if (!m["state_shapes"] || !m["state_shapes"].IsSequence() || m["state_shapes"].size() < 1)
      throw InputError(
          file +
          ": metadata: a recurrent policy needs 'state_shapes' (e.g. [[1, 1, 256], [1, 1, 256]])");
    if (m["state_shapes"].size() > kMaxStateTensors)
      throw InputError(file + ": metadata: state_shapes has " +
                       std::to_string(m["state_shapes"].size()) + " entries; allowed 1.." +
                       std::to_string(kMaxStateTensors));
    for (const auto& s : m["state_shapes"]) {
      if (!s.IsSequence())
        throw InputError(file + ": metadata: state_shapes entries must be lists of sizes");
      std::vector<int64_t> shape;
      int64_t elements = 1;
      for (const auto& d : s) {
        const std::string text = d.IsScalar() ? d.Scalar() : YAML::Dump(d);
        char* rest = nullptr;
        const double v = std::strtod(text.c_str(), &rest);
        if (text.empty() || *rest != '\0' || !(v >= 1 && v <= kMaxStateSize) || v != std::floor(v))
          throw InputError(file + ": metadata: state_shapes: size '" + text +
                           "' out of range: expected a whole number in 1.." +
                           std::to_string(kMaxStateSize));
        shape.push_back(static_cast<int64_t>(v));
        elements *= shape.back();
        if (elements > kMaxStateSize)
          throw InputError(file + ": metadata: state_shapes: a state tensor of more than " +
                           std::to_string(kMaxStateSize) + " values");
      }
      if (shape.size() < 2 || shape[1] != 1)
        throw InputError(
            file + ": metadata: state_shapes entries need the batch dimension (1) at index 1");
      shapes.push_back(shape);
    }
    spec.state_shapes = shapes;
  }
  CheckForwardTakesWhatMetadataSays(module, spec, file);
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
                     policy->spec().observation.name + "): " + TorchMessage(e));
  }
  const char* only = std::getenv("DODGEBENCH_TORCHSCRIPT_ONLY");
  if (only == nullptr || std::string(only) != "1") {
    kernels::Selected();  // throws for a bad DODGEBENCH_KERNELS: the user's error, not the module's
    try {
      policy->EnableFastPath();
    } catch (const std::exception&) {
      // A module named like ours without our buffers: the interpreter runs it.
    }
  }
  return policy;
}

}  // namespace dodge
