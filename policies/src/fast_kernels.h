// The candidate head's and the LSTM's arithmetic on the Eigen fast path (torchscript.cc), written
// so that every output is computed by the same sequence of IEEE float operations whatever the
// vector width: the loops vectorise across independent outputs, each sum runs in index order, no
// fused multiply-add is formed (fast_kernels.cc builds with -ffp-contract=off) and tanh is a
// fixed rational function. The AVX-512 and AVX2 builds, chosen at run time where the CPU has
// them, therefore give the same bits as the baseline x86-64 one; fast_kernels_test checks that.
#pragma once

#include <cstddef>
#include <string>

namespace dodge::kernels {

enum class Isa { kBaseline, kAvx2, kAvx512 };
// What the kernels run: the environment variable DODGEBENCH_KERNELS (baseline, avx2 or avx512)
// where it is set, else the best this CPU runs (kAvx512 where it has AVX-512 F, VL, BW and DQ,
// else kAvx2 where it has AVX2). Read once; a name it does not know, or one this CPU cannot run,
// throws InputError (on every call, so that the loader reports it).
Isa Selected();
bool Supported(Isa isa);
// "baseline", "avx2" or "avx512"; and back (InputError for any other name).
const char* Name(Isa isa);
Isa IsaByName(const std::string& name);

// tanh of each x[i] in place: the [11/10] Pade approximant of tanh's continued fraction with its
// argument clamped to [-9, 9] and its value to [-1, 1]; within 6.2e-7 of tanh everywhere.
void Tanh(Isa isa, float* x, size_t n);

// The head's first layer: h[j*K + k] = tanh(wc[j] * c[k] + v[j*K + k] + s[j]) for the H units j
// and the K candidates k (c: the candidates' clearances; v: each candidate's constant term; s:
// the state features' term).
void CandidateFirstLayer(Isa isa, const float* wc, const float* v, const float* s, const float* c,
                         size_t H, size_t K, float* h);

// A later layer over all K candidate columns at once (fastest for K a multiple of 32): y[o*K + k] =
// b[o] + sum over j < n, in order, of w[o*n + j] * h[j*K + k] (w row-major [n_out, n]); tanh after
// it when `tanh_after`.
void ColumnsAffine(Isa isa, const float* w, const float* b, const float* h, size_t n_out, size_t n,
                   size_t K, bool tanh_after, float* y);

// An LSTM cell's step. Its weights as panels of kPanel outputs: panels[(o*n + i)*kPanel + k] is
// the weight of input i in output o*kPanel + k (n inputs: the cell's input, then its memory h).
constexpr size_t kPanel = 64;
// y[o] = bias[o] + sum over i < n, in order, of u[i] * (weight of input i in output o); n_out a
// multiple of kPanel.
void PanelAffine(Isa isa, const float* panels, const float* bias, const float* u, size_t n,
                 size_t n_out, float* y);
// From the gates g [4H] (input, forget, cell, output, as torch's LSTMCell): c = sigmoid(f) c +
// sigmoid(i) tanh(cell), h = sigmoid(o) tanh(c), with sigmoid(z) = (1 + tanh(z / 2)) / 2 and
// tanh as above.
void LstmCell(Isa isa, const float* g, size_t H, float* h, float* c);

}  // namespace dodge::kernels
