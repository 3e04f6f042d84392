// Data-parallel PPO's pieces (training/src/data_parallel.h) against one process on the ranks'
// batches put together: two ranks, simulated by two threads whose sum meets at a barrier (the
// same rank-order sum `mpirun dodgebench train` uses), end a PPO step with the parameters that
// one rank gets from the whole batch.
#include "data_parallel.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <barrier>
#include <mutex>
#include <thread>
#include <vector>

namespace dodge {
namespace {

// `count` ranks in one process: each thread's sum waits for the others at a barrier.
class ThreadRanks {
 public:
  explicit ThreadRanks(int count)
      : count_(count), slots_(static_cast<size_t>(count)), meet_(count) {}
  TrainRanks Rank(int r) {
    TrainRanks t;
    t.rank = r;
    t.count = count_;
    t.sum = [this, r](double* values, size_t n) {
      slots_[static_cast<size_t>(r)].assign(values, values + n);
      meet_.arrive_and_wait();
      for (size_t i = 0; i < n; ++i) {
        double s = slots_[0][i];
        for (size_t k = 1; k < slots_.size(); ++k) s += slots_[k][i];
        values[i] = s;
      }
      meet_.arrive_and_wait();
    };
    return t;
  }

 private:
  int count_;
  std::vector<std::vector<double>> slots_;
  std::barrier<> meet_;
};

struct Batch {
  torch::Tensor x, a, old_logp, adv, ret;
  Batch Rows(int64_t from, int64_t to) const {
    return {x.slice(0, from, to), a.slice(0, from, to), old_logp.slice(0, from, to),
            adv.slice(0, from, to), ret.slice(0, from, to)};
  }
};

struct Net : torch::nn::Module {
  Net() {
    actor =
        register_module("actor", torch::nn::Sequential(torch::nn::Linear(6, 16), torch::nn::Tanh(),
                                                       torch::nn::Linear(16, 3)));
    critic = register_module("critic", torch::nn::Linear(6, 1));
    log_std = register_parameter("log_std", torch::full({3}, -0.5));
  }
  torch::nn::Sequential actor{nullptr};
  torch::nn::Linear critic{nullptr};
  torch::Tensor log_std;
};

// Two minibatch steps of PPO's clipped objective (as TrainTeacher does them) on `batch`.
// LibTorch's generator is one for the process: the threads that play ranks seed it and build
// their networks one at a time, so that every rank starts from the same network.
std::mutex seed_mutex;

std::vector<torch::Tensor> PpoSteps(const Batch& batch, const TrainRanks& ranks) {
  std::unique_lock<std::mutex> seeding(seed_mutex);
  torch::manual_seed(11);
  Net net;
  seeding.unlock();
  torch::optim::Adam opt(net.parameters(), torch::optim::AdamOptions(3e-3).eps(1e-5));
  const int64_t half = batch.x.size(0) / 2;
  for (int k = 0; k < 2; ++k) {
    const Batch b = batch.Rows(k * half, (k + 1) * half);
    const torch::Tensor adv = parallel::NormaliseAdvantages(b.adv, ranks);
    const torch::Tensor mu = net.actor->forward(b.x);
    const torch::Tensor z = (b.a - mu) / torch::exp(net.log_std);
    const torch::Tensor lp = (-0.5 * z * z - net.log_std).sum(-1);
    const torch::Tensor ratio = torch::exp(lp - b.old_logp);
    const torch::Tensor pg = -torch::min(ratio * adv, torch::clamp(ratio, 0.8, 1.2) * adv).mean();
    const torch::Tensor vloss = (net.critic->forward(b.x).squeeze(-1) - b.ret).pow(2).mean();
    const torch::Tensor loss = pg + 0.5 * vloss - 0.01 * net.log_std.sum();
    opt.zero_grad();
    loss.backward();
    parallel::AverageGradients(net.parameters(), ranks);
    torch::nn::utils::clip_grad_norm_(net.parameters(), 0.5);
    opt.step();
  }
  std::vector<torch::Tensor> out;
  for (const torch::Tensor& p : net.parameters()) out.push_back(p.detach().clone());
  return out;
}

Batch RandomBatch(int64_t rows) {
  torch::manual_seed(3);
  return {torch::randn({rows, 6}), torch::randn({rows, 3}), torch::randn({rows}) - 2.0,
          torch::randn({rows}) * 3.0 + 1.0, torch::randn({rows})};
}

TEST(DataParallel, TwoRanksStepLikeOneRankOnTheWholeBatch) {
  torch::set_num_threads(1);
  // Rank r's rollout: rows [r * 64, (r + 1) * 64); each minibatch takes 32 rows of each rank,
  // so the one-rank minibatch k is rank 0's rows k and rank 1's rows k.
  const Batch all = RandomBatch(128);
  Batch whole;  // minibatch k = [rank 0's k-th 32 rows, rank 1's k-th 32 rows]
  std::vector<torch::Tensor> parts[5];
  for (int k = 0; k < 2; ++k)
    for (int r = 0; r < 2; ++r) {
      const Batch b = all.Rows(r * 64 + k * 32, r * 64 + (k + 1) * 32);
      parts[0].push_back(b.x), parts[1].push_back(b.a), parts[2].push_back(b.old_logp);
      parts[3].push_back(b.adv), parts[4].push_back(b.ret);
    }
  whole = {torch::cat(parts[0]), torch::cat(parts[1]), torch::cat(parts[2]), torch::cat(parts[3]),
           torch::cat(parts[4])};
  const std::vector<torch::Tensor> one = PpoSteps(whole, TrainRanks{});

  ThreadRanks ranks(2);
  std::vector<torch::Tensor> two[2];
  std::vector<std::thread> threads;
  for (int r = 0; r < 2; ++r)
    threads.emplace_back(
        [&, r] { two[r] = PpoSteps(all.Rows(r * 64, (r + 1) * 64), ranks.Rank(r)); });
  for (auto& t : threads) t.join();

  ASSERT_EQ(one.size(), two[0].size());
  const std::vector<torch::Tensor> again = PpoSteps(whole, TrainRanks{});
  // Rank 0 alone, on its own rows without the others' gradients: the check below can fail.
  const std::vector<torch::Tensor> alone = PpoSteps(all.Rows(0, 64), TrainRanks{});
  double apart = 0;
  for (size_t i = 0; i < one.size(); ++i) {
    EXPECT_TRUE(torch::equal(one[i], again[i])) << "parameter " << i;
    // Both ranks hold the same bits...
    EXPECT_TRUE(torch::equal(two[0][i], two[1][i])) << "parameter " << i;
    // ...those of one rank on the whole batch, to float rounding (the sums run in another order).
    EXPECT_LT((two[0][i] - one[i]).abs().max().item<double>(), 2e-6) << "parameter " << i;
    apart = std::max(apart, (alone[i] - one[i]).abs().max().item<double>());
  }
  EXPECT_GT(apart, 1e-3);
}

TEST(DataParallel, PooledNormalisationIsThatOfTheWholeBatch) {
  torch::set_num_threads(1);
  const torch::Tensor all = torch::randn({96, 5}, torch::kFloat32) * 4.0 + 2.0;
  nets::RunningNorm one(5);
  one.Update(all.slice(0, 0, 48));
  one.Update(all.slice(0, 48, 96));
  // Two ranks, each step's 48 rows split between them.
  ThreadRanks ranks(2);
  nets::RunningNorm norms[2] = {nets::RunningNorm(5), nets::RunningNorm(5)};
  std::vector<std::thread> threads;
  for (int r = 0; r < 2; ++r)
    threads.emplace_back([&, r] {
      const TrainRanks t = ranks.Rank(r);
      for (int step = 0; step < 2; ++step)
        parallel::UpdateNorm(norms[r], all.slice(0, step * 48 + r * 24, step * 48 + (r + 1) * 24),
                             t);
    });
  for (auto& t : threads) t.join();
  EXPECT_TRUE(torch::equal(norms[0].mean, norms[1].mean));
  EXPECT_TRUE(torch::equal(norms[0].var, norms[1].var));
  EXPECT_EQ(norms[0].count, one.count);
  EXPECT_LT((norms[0].mean - one.mean).abs().max().item<double>(), 1e-12);
  EXPECT_LT((norms[0].var - one.var).abs().max().item<double>(), 1e-12);
  // Advantages: the mean and unbiased std of both ranks' rows.
  const torch::Tensor adv = torch::randn({40}) * 2.0 + 0.5;
  const torch::Tensor expect = (adv - adv.mean()) / (adv.std() + 1e-8);
  ThreadRanks adv_ranks(2);
  torch::Tensor got[2];
  std::vector<std::thread> adv_threads;
  for (int r = 0; r < 2; ++r)
    adv_threads.emplace_back([&, r] {
      got[r] = parallel::NormaliseAdvantages(adv.slice(0, r * 20, (r + 1) * 20), adv_ranks.Rank(r));
    });
  for (auto& t : adv_threads) t.join();
  EXPECT_LT((torch::cat({got[0], got[1]}) - expect).abs().max().item<double>(), 1e-6);
}

// The student's way: each rank divides its loss by the rows of all ranks, and the gradients
// are summed (a rank with no rows left adds zeros).
TEST(DataParallel, SummedGradientsOfLossesOverAllRowsAreThoseOfTheWholeBatch) {
  torch::set_num_threads(1);
  torch::manual_seed(5);
  const torch::Tensor x = torch::randn({30, 4}), y = torch::randn({30, 2});
  auto step = [&](const torch::Tensor& xs, const torch::Tensor& ys, const TrainRanks& ranks,
                  bool empty) {
    std::unique_lock<std::mutex> seeding(seed_mutex);
    torch::manual_seed(9);
    torch::nn::Linear net(4, 2);
    seeding.unlock();
    torch::optim::Adam opt(net->parameters(), torch::optim::AdamOptions(1e-2));
    const torch::Tensor rows =
        parallel::Sum(torch::tensor(empty ? 0.0 : double(xs.size(0))), ranks);
    opt.zero_grad();
    if (!empty) {
      const torch::Tensor loss = (net->forward(xs) - ys).pow(2).sum() / (rows * 2.0 + 1e-8);
      loss.backward();
    }
    parallel::SumGradients(net->parameters(), ranks);
    torch::nn::utils::clip_grad_norm_(net->parameters(), 1.0);
    opt.step();
    return torch::cat({net->weight.detach().reshape({-1}), net->bias.detach()});
  };
  const torch::Tensor one = step(x, y, TrainRanks{}, false);
  // Rank 0: 18 rows, rank 1: 12, rank 2: none this update.
  ThreadRanks ranks(3);
  torch::Tensor got[3];
  std::vector<std::thread> threads;
  const int64_t from[3] = {0, 18, 30}, to[3] = {18, 30, 30};
  for (int r = 0; r < 3; ++r)
    threads.emplace_back([&, r] {
      got[r] = step(x.slice(0, from[r], to[r]), y.slice(0, from[r], to[r]), ranks.Rank(r), r == 2);
    });
  for (auto& t : threads) t.join();
  EXPECT_TRUE(torch::equal(got[0], got[1]));
  EXPECT_TRUE(torch::equal(got[0], got[2]));
  EXPECT_LT((got[0] - one).abs().max().item<double>(), 1e-6);
  EXPECT_GT((got[0] - step(x.slice(0, 0, 18), y.slice(0, 0, 18), TrainRanks{}, false))
                .abs()
                .max()
                .item<double>(),
            1e-4);
}

}  // namespace
}  // namespace dodge
