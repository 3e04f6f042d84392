// The fast path's kernels (policies/src/fast_kernels.h): tanh against the C library's, the
// products and the LSTM step against double-precision formulas, and the AVX2 build against the
// baseline one bit for bit (the claim that a result does not depend on which x86-64 CPU ran it).
#include "fast_kernels.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "dodge/physics/errors.h"

namespace dodge::kernels {
namespace {

std::vector<float> Random(size_t n, float scale, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-scale, scale);
  std::vector<float> v(n);
  for (float& x : v) x = u(rng);
  return v;
}

double D(float x) { return static_cast<double>(x); }

bool SameBits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

TEST(FastKernels, TanhIsWithinItsStatedErrorOfTheLibrarys) {
  std::vector<float> x;
  for (int i = -200000; i <= 200000; ++i) x.push_back(static_cast<float>(i) * 1e-4f);  // [-20, 20]
  x.push_back(1e-30f);
  x.push_back(-0.0f);
  x.push_back(1e30f);
  x.push_back(-INFINITY);
  std::vector<float> t = x;
  Tanh(Isa::kBaseline, t.data(), t.size());
  double worst = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    worst =
        std::max(worst, std::abs(static_cast<double>(t[i]) - std::tanh(static_cast<double>(x[i]))));
    EXPECT_LE(std::abs(t[i]), 1.0f);
    EXPECT_EQ(
        t[i], -[&] {  // odd
          float m = -x[i];
          Tanh(Isa::kBaseline, &m, 1);
          return m;
        }());
  }
  EXPECT_LT(worst, 6.2e-7);
  EXPECT_GT(worst, 1e-8);  // an approximation, not the library's own tanh
  float one[2] = {9.5f, -50.0f};
  Tanh(Isa::kBaseline, one, 2);
  EXPECT_EQ(one[0], 1.0f);
  EXPECT_EQ(one[1], -1.0f);
}

TEST(FastKernels, ProductsMatchDoublePrecisionSums) {
  const size_t H = 32, K = 135, O = 32;
  const auto wc = Random(H, 1, 1), v = Random(H * K, 1, 2), s = Random(H, 1, 3),
             c = Random(K, 3, 4);
  const auto w = Random(O * H, 0.5f, 5), b = Random(O, 0.5f, 6);
  std::vector<float> h(H * K), y(O * K), z(O * K);
  CandidateFirstLayer(Isa::kBaseline, wc.data(), v.data(), s.data(), c.data(), H, K, h.data());
  ColumnsAffine(Isa::kBaseline, w.data(), b.data(), h.data(), O, H, K, false, y.data());
  ColumnsAffine(Isa::kBaseline, w.data(), b.data(), h.data(), O, H, K, true, z.data());
  for (size_t j = 0; j < H; ++j)
    for (size_t k = 0; k < K; ++k)
      EXPECT_NEAR(h[j * K + k], std::tanh(D(wc[j]) * D(c[k]) + D(v[j * K + k]) + D(s[j])), 2e-6);
  for (size_t o = 0; o < O; ++o)
    for (size_t k = 0; k < K; ++k) {
      double sum = D(b[o]);
      for (size_t j = 0; j < H; ++j) sum += D(w[o * H + j]) * D(h[j * K + k]);
      EXPECT_NEAR(y[o * K + k], sum, 1e-5);
      EXPECT_NEAR(z[o * K + k], std::tanh(sum), 1e-5);
    }
}

// The blocked product (8 outputs x 32 columns at a time) against one output and one column at a
// time, bit for bit: each sum is the bias, then every product added in index order, whichever
// block it falls in. (This file builds with -ffp-contract=off, as the kernels do.)
TEST(FastKernels, BlockedProductIsTheColumnByColumnSum) {
  for (const size_t O : {size_t{1}, size_t{8}, size_t{17}, size_t{32}})
    for (const size_t K : {size_t{7}, size_t{40}, size_t{135}, size_t{272}}) {
      const size_t n = 32;
      const auto w = Random(O * n, 0.7f, 31), b = Random(O, 0.5f, 32), h = Random(n * K, 1, 33);
      std::vector<float> reference(O * K);
      for (size_t o = 0; o < O; ++o)
        for (size_t k = 0; k < K; ++k) {
          float sum = b[o];
          for (size_t j = 0; j < n; ++j) sum += w[o * n + j] * h[j * K + k];
          reference[o * K + k] = sum;
        }
      for (const Isa isa : {Isa::kBaseline, Isa::kAvx2, Isa::kAvx512}) {
        if (!Supported(isa)) continue;
        std::vector<float> y(O * K);
        ColumnsAffine(isa, w.data(), b.data(), h.data(), O, n, K, false, y.data());
        EXPECT_TRUE(SameBits(y, reference)) << O << " x " << K << ", isa " << static_cast<int>(isa);
      }
    }
}

TEST(FastKernels, InstructionSetsAreNamed) {
  for (const Isa isa : {Isa::kBaseline, Isa::kAvx2, Isa::kAvx512})
    EXPECT_EQ(IsaByName(Name(isa)), isa) << Name(isa);
  EXPECT_STREQ(Name(Isa::kAvx512), "avx512");
  try {
    IsaByName("sse9");
    ADD_FAILURE() << "no exception";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "DODGEBENCH_KERNELS: expected baseline, avx2 or avx512, found 'sse9'");
  }
  EXPECT_TRUE(Supported(Isa::kBaseline));
}

// Every vector build against the baseline one.
void ExpectTheBaselinesBits(Isa isa) {
  // Odd sizes, so that the vector loops' remainders run too.
  for (const size_t K :
       {size_t{135}, size_t{136}, size_t{7}, size_t{15}, size_t{64}, size_t{225}}) {
    const size_t H = 32, O = 17;
    const auto wc = Random(H, 1, 11), v = Random(H * K, 2, 12), s = Random(H, 2, 13),
               c = Random(K, 3, 14), w = Random(O * H, 0.7f, 15), b = Random(O, 0.5f, 16);
    std::vector<float> h0(H * K), h1(H * K), y0(O * K), y1(O * K);
    CandidateFirstLayer(Isa::kBaseline, wc.data(), v.data(), s.data(), c.data(), H, K, h0.data());
    CandidateFirstLayer(isa, wc.data(), v.data(), s.data(), c.data(), H, K, h1.data());
    EXPECT_TRUE(SameBits(h0, h1)) << K;
    for (const bool act : {false, true}) {
      ColumnsAffine(Isa::kBaseline, w.data(), b.data(), h0.data(), O, H, K, act, y0.data());
      ColumnsAffine(isa, w.data(), b.data(), h0.data(), O, H, K, act, y1.data());
      EXPECT_TRUE(SameBits(y0, y1)) << K << " " << act;
    }
  }
  auto x0 = Random(1001, 12, 21), x1 = x0;
  Tanh(Isa::kBaseline, x0.data(), x0.size());
  Tanh(isa, x1.data(), x1.size());
  EXPECT_TRUE(SameBits(x0, x1));
}

TEST(FastKernels, Avx2GivesTheBaselinesBits) {
  if (!Supported(Isa::kAvx2)) GTEST_SKIP() << "this CPU has no AVX2";
  ExpectTheBaselinesBits(Isa::kAvx2);
}

TEST(FastKernels, Avx512GivesTheBaselinesBits) {
  if (!Supported(Isa::kAvx512)) GTEST_SKIP() << "this CPU has no AVX-512";
  ExpectTheBaselinesBits(Isa::kAvx512);
}

// The LSTM's step against torch's LSTMCell formulas in double precision, and the same bits from
// every build.
TEST(FastKernels, LstmStepMatchesTheCellsFormulas) {
  const size_t n_x = 40, H = 48, n = n_x + H, O = 4 * H;  // O a multiple of kPanel
  ASSERT_EQ(O % kPanel, 0u);
  const auto W = Random(O * n, 0.3f, 31), bias = Random(O, 0.5f, 32), u = Random(n, 1.5f, 33),
             c0 = Random(H, 2, 34);
  std::vector<float> panels(O * n);
  for (size_t o = 0; o < O; ++o)
    for (size_t i = 0; i < n; ++i)
      panels[((o / kPanel) * n + i) * kPanel + o % kPanel] = W[o * n + i];
  auto sigmoid = [](double z) { return 1.0 / (1.0 + std::exp(-z)); };
  std::vector<float> g[3], h[3], c[3];
  const Isa isas[3] = {Isa::kBaseline, Supported(Isa::kAvx2) ? Isa::kAvx2 : Isa::kBaseline,
                       Supported(Isa::kAvx512) ? Isa::kAvx512 : Isa::kBaseline};
  for (int r = 0; r < 3; ++r) {
    g[r].resize(O);
    h[r].resize(H);
    c[r] = c0;
    PanelAffine(isas[r], panels.data(), bias.data(), u.data(), n, O, g[r].data());
    LstmCell(isas[r], g[r].data(), H, h[r].data(), c[r].data());
  }
  for (size_t o = 0; o < O; ++o) {
    double sum = D(bias[o]);
    for (size_t i = 0; i < n; ++i) sum += D(W[o * n + i]) * D(u[i]);
    EXPECT_NEAR(g[0][o], sum, 1e-5);
  }
  for (size_t k = 0; k < H; ++k) {
    const double gi = D(g[0][k]), gf = D(g[0][H + k]), gg = D(g[0][2 * H + k]),
                 go = D(g[0][3 * H + k]);
    const double c2 = sigmoid(gf) * D(c0[k]) + sigmoid(gi) * std::tanh(gg);
    EXPECT_NEAR(c[0][k], c2, 2e-6);
    EXPECT_NEAR(h[0][k], sigmoid(go) * std::tanh(c2), 2e-6);
  }
  for (int r = 1; r < 3; ++r) {
    EXPECT_TRUE(SameBits(g[0], g[r])) << r;
    EXPECT_TRUE(SameBits(h[0], h[r])) << r;
    EXPECT_TRUE(SameBits(c[0], c[r])) << r;
  }
}

}  // namespace
}  // namespace dodge::kernels
