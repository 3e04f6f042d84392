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

// Each parameter's gradient replaced by its mean over the ranks (call after backward(), before
// clipping: the clip then sees the gradient of the whole batch).
inline void AverageGradients(const std::vector<torch::Tensor>& parameters,
                             const TrainRanks& ranks) {
  if (ranks.count <= 1) return;
  std::vector<torch::Tensor> grads;
  for (const torch::Tensor& p : parameters)
    if (p.grad().defined()) grads.push_back(p.grad().reshape({-1}).to(torch::kFloat64));
  if (grads.empty()) return;
  torch::Tensor flat = torch::cat(grads).contiguous();
  ranks.sum(flat.data_ptr<double>(), static_cast<size_t>(flat.numel()));
  flat /= static_cast<double>(ranks.count);
  int64_t at = 0;
  for (const torch::Tensor& p : parameters) {
    if (!p.grad().defined()) continue;
    const int64_t n = p.grad().numel();
    p.mutable_grad().copy_(flat.slice(0, at, at + n).reshape(p.grad().sizes()));
    at += n;
  }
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

// The running normalisation updated with every rank's batch [n, D]: the batches' counts, means
// and variances gathered (rank r's in its own block), then combined in rank order: the same
// statistics on every rank.
inline void UpdateNorm(nets::RunningNorm& norm, const torch::Tensor& batch,
                       const TrainRanks& ranks) {
  if (ranks.count <= 1) {
    norm.Update(batch);
    return;
  }
  const torch::Tensor b = batch.to(torch::kFloat64);
  const int64_t D = b.size(1), R = ranks.count;
  torch::Tensor all = torch::zeros({R, 2 * D + 1}, torch::kFloat64);
  all[ranks.rank][0] = static_cast<double>(b.size(0));
  all[ranks.rank].slice(0, 1, 1 + D).copy_(b.mean(0));
  all[ranks.rank].slice(0, 1 + D, 1 + 2 * D).copy_(b.var(0, /*unbiased=*/false));
  all = Sum(all, ranks);
  // Chan et al.'s pairwise combination, rank after rank.
  double n = all[0][0].item<double>();
  torch::Tensor mean = all[0].slice(0, 1, 1 + D), var = all[0].slice(0, 1 + D, 1 + 2 * D);
  for (int64_t r = 1; r < R; ++r) {
    const double m = all[r][0].item<double>();
    const torch::Tensor delta = all[r].slice(0, 1, 1 + D) - mean;
    const double total = n + m;
    var =
        (var * n + all[r].slice(0, 1 + D, 1 + 2 * D) * m + delta * delta * (n * m / total)) / total;
    mean = mean + delta * (m / total);
    n = total;
  }
  norm.Merge(n, mean, var);
}

// Every rank's running normalisation replaced by all of them pooled (rank order): for the
// student, whose ranks see different numbers of steps before they train.
inline void PoolNorm(nets::RunningNorm& norm, const TrainRanks& ranks) {
  if (ranks.count <= 1) return;
  const int64_t D = norm.mean.size(0), R = ranks.count;
  torch::Tensor all = torch::zeros({R, 2 * D + 1}, torch::kFloat64);
  all[ranks.rank][0] = norm.count;
  all[ranks.rank].slice(0, 1, 1 + D).copy_(norm.mean);
  all[ranks.rank].slice(0, 1 + D, 1 + 2 * D).copy_(norm.var);
  all = Sum(all, ranks);
  nets::RunningNorm pooled = norm;
  pooled.count = all[0][0].item<double>();
  pooled.mean = all[0].slice(0, 1, 1 + D).clone();
  pooled.var = all[0].slice(0, 1 + D, 1 + 2 * D).clone();
  for (int64_t r = 1; r < R; ++r)
    pooled.Merge(all[r][0].item<double>(), all[r].slice(0, 1, 1 + D),
                 all[r].slice(0, 1 + D, 1 + 2 * D));
  norm = pooled;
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
  if (ranks.count <= 1) return;
  std::vector<torch::Tensor> grads;
  for (const torch::Tensor& p : parameters)
    grads.push_back(p.grad().defined() ? p.grad().reshape({-1}).to(torch::kFloat64)
                                       : torch::zeros({p.numel()}, torch::kFloat64));
  torch::Tensor flat = torch::cat(grads).contiguous();
  ranks.sum(flat.data_ptr<double>(), static_cast<size_t>(flat.numel()));
  int64_t at = 0;
  for (const torch::Tensor& p : parameters) {
    const int64_t n = p.numel();
    const torch::Tensor g = flat.slice(0, at, at + n).reshape(p.sizes()).to(p.scalar_type());
    if (p.grad().defined())
      p.mutable_grad().copy_(g);
    else
      p.mutable_grad() = g.clone();
    at += n;
  }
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
