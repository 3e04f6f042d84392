// Data-parallel training over ranks (TrainRanks, `mpirun dodgebench train teacher`): what
// PPO's update needs so that every rank holds the same parameters and they are those of one
// process updating on the ranks' minibatches put together. Each rank's minibatch has the same
// number of rows, so the mean over the ranks of each rank's mean is the mean over them all.
#pragma once

#include <torch/torch.h>

#include <algorithm>
#include <vector>

#include "dodge/physics/check.h"
#include "dodge/training/train.h"
#include "nets.h"

namespace dodge::parallel {

// Sums `t` (any shape) element-wise over the ranks; `t` itself on one rank.
inline torch::Tensor Sum(const torch::Tensor& t, const TrainRanks& ranks) {
  if (ranks.count <= 1) return t;
  torch::Tensor d = t.to(torch::kFloat64).contiguous().clone();
  ranks.sum(d.data_ptr<double>(), static_cast<size_t>(d.numel()));
  return d.to(t.scalar_type());
}

// Each parameter's gradient replaced by its sum over the ranks divided by `divisor`. With
// `missing_as_zeros` a parameter without a gradient takes part with zeros (and gets the sum);
// without, only the parameters with one take part (the same ones on every rank).
inline void CombineGradients(const std::vector<torch::Tensor>& parameters, const TrainRanks& ranks,
                             double divisor, bool missing_as_zeros) {
  if (ranks.count <= 1) return;
  std::vector<torch::Tensor> grads;
  for (const torch::Tensor& p : parameters) {
    if (p.grad().defined())
      grads.push_back(p.grad().reshape({-1}).to(torch::kFloat64));
    else if (missing_as_zeros)
      grads.push_back(torch::zeros({p.numel()}, torch::kFloat64));
  }
  if (grads.empty()) return;
  torch::Tensor flat = torch::cat(grads).contiguous();
  ranks.sum(flat.data_ptr<double>(), static_cast<size_t>(flat.numel()));
  if (divisor != 1.0) flat /= divisor;
  int64_t at = 0;
  for (const torch::Tensor& p : parameters) {
    if (!p.grad().defined() && !missing_as_zeros) continue;
    const int64_t n = p.numel();
    const torch::Tensor g = flat.slice(0, at, at + n).reshape(p.sizes()).to(p.scalar_type());
    if (p.grad().defined())
      p.mutable_grad().copy_(g);
    else
      p.mutable_grad() = g.clone();
    at += n;
  }
}

// Each parameter's gradient replaced by its mean over the ranks (call after backward(), before
// clipping: the clip then sees the gradient of the whole batch).
inline void AverageGradients(const std::vector<torch::Tensor>& parameters,
                             const TrainRanks& ranks) {
  CombineGradients(parameters, ranks, static_cast<double>(ranks.count), false);
}

// (adv - mean) / (std + 1e-8), the mean and the (unbiased) std of all the ranks' minibatches.
inline torch::Tensor NormaliseAdvantages(const torch::Tensor& adv, const TrainRanks& ranks) {
  if (ranks.count <= 1) return (adv - adv.mean()) / (adv.std() + 1e-8);
  const torch::Tensor a = adv.to(torch::kFloat64);
  const double n = static_cast<double>(a.numel()) * ranks.count;
  const double mean = Sum(a.sum(), ranks).item<double>() / n;
  const double squares = Sum((a - mean).pow(2).sum(), ranks).item<double>();
  const double std = std::sqrt(squares / (n - 1));
  return ((a - mean) / (std + 1e-8)).to(adv.scalar_type());
}

// Observation statistics: a count, per-value means and (population) variances.
struct Stats {
  double n = 0;
  torch::Tensor mean, var;
};

// Chan et al.'s combination of two sets of statistics (RunningNorm::Merge's arithmetic).
inline Stats Combine(const Stats& a, const Stats& b) {
  const torch::Tensor delta = b.mean - a.mean;
  const double total = a.n + b.n;
  return {total, a.mean + delta * (b.n / total),
          (a.var * a.n + b.var * b.n + delta * delta * (a.n * b.n / total)) / total};
}

// Every rank's statistics (rank r's sent in its own block), combined in rank order: the same
// result on every rank.
inline Stats PooledOverRanks(const Stats& mine, const TrainRanks& ranks) {
  const int64_t D = mine.mean.size(0), R = ranks.count;
  torch::Tensor all = torch::zeros({R, 2 * D + 1}, torch::kFloat64);
  all[ranks.rank][0] = mine.n;
  all[ranks.rank].slice(0, 1, 1 + D).copy_(mine.mean);
  all[ranks.rank].slice(0, 1 + D, 1 + 2 * D).copy_(mine.var);
  all = Sum(all, ranks);
  auto row = [&](int64_t r) {
    return Stats{all[r][0].item<double>(), all[r].slice(0, 1, 1 + D).clone(),
                 all[r].slice(0, 1 + D, 1 + 2 * D).clone()};
  };
  Stats pooled = row(0);
  for (int64_t r = 1; r < R; ++r) pooled = Combine(pooled, row(r));
  return pooled;
}

// The running normalisation updated with every rank's batch [n, D], the same on every rank.
inline void UpdateNorm(nets::RunningNorm& norm, const torch::Tensor& batch,
                       const TrainRanks& ranks) {
  if (ranks.count <= 1) {
    norm.Update(batch);
    return;
  }
  const torch::Tensor b = batch.to(torch::kFloat64);
  const Stats all = PooledOverRanks(
      {static_cast<double>(b.size(0)), b.mean(0), b.var(0, /*unbiased=*/false)}, ranks);
  norm.Merge(all.n, all.mean, all.var);
}

// Every rank's running normalisation replaced by all of them pooled: for the student, whose
// ranks see different numbers of steps before they train. (Each rank's statistics are already
// pooled over their tied slots, so the combination is too.)
inline void PoolNorm(nets::RunningNorm& norm, const TrainRanks& ranks) {
  if (ranks.count <= 1) return;
  const Stats all = PooledOverRanks({norm.count, norm.mean, norm.var}, ranks);
  norm.count = all.n;
  norm.mean = all.mean;
  norm.var = all.var;
}

// The largest of every rank's `value`.
inline double Max(double value, const TrainRanks& ranks) {
  if (ranks.count <= 1) return value;
  std::vector<double> all(static_cast<size_t>(ranks.count), 0.0);
  all[static_cast<size_t>(ranks.rank)] = value;
  ranks.sum(all.data(), all.size());
  return *std::max_element(all.begin(), all.end());
}

// Each parameter's gradient replaced by its sum over the ranks (a rank without a gradient adds
// zeros): for losses each rank has already divided by the whole batch's size.
inline void SumGradients(const std::vector<torch::Tensor>& parameters, const TrainRanks& ranks) {
  CombineGradients(parameters, ranks, 1.0, true);
}

// Every rank's checksum of its parameters, gathered: they must be the same bits, or the ranks
// have drifted apart.
inline void CheckSameParameters(const std::vector<torch::Tensor>& parameters,
                                const TrainRanks& ranks) {
  if (ranks.count <= 1) return;
  double mine = 0;
  for (const torch::Tensor& p : parameters)
    mine += p.to(torch::kFloat64).abs().sum().item<double>();
  std::vector<double> all(static_cast<size_t>(ranks.count), 0.0);
  all[static_cast<size_t>(ranks.rank)] = mine;
  ranks.sum(all.data(), all.size());
  for (double other : all)
    DODGE_CHECK(other == mine, "the ranks' networks differ: data-parallel training went wrong");
}

}  // namespace dodge::parallel
