#include "fast_kernels.h"

namespace dodge::kernels {

namespace baseline {
#include "fast_kernels_body.inc"
}  // namespace baseline

#pragma GCC push_options
#pragma GCC target("avx2")
namespace avx2 {
#include "fast_kernels_body.inc"
}  // namespace avx2
#pragma GCC pop_options

bool Supported(Isa isa) { return isa == Isa::kBaseline || __builtin_cpu_supports("avx2"); }

Isa Selected() {
  static const Isa isa = Supported(Isa::kAvx2) ? Isa::kAvx2 : Isa::kBaseline;
  return isa;
}

void Tanh(Isa isa, float* x, size_t n) {
  isa == Isa::kAvx2 ? avx2::Tanh(x, n) : baseline::Tanh(x, n);
}

void CandidateFirstLayer(Isa isa, const float* wc, const float* v, const float* s, const float* c,
                         size_t H, size_t K, float* h) {
  isa == Isa::kAvx2 ? avx2::CandidateFirstLayer(wc, v, s, c, H, K, h)
                    : baseline::CandidateFirstLayer(wc, v, s, c, H, K, h);
}

void ColumnsAffine(Isa isa, const float* w, const float* b, const float* h, size_t n_out, size_t n,
                   size_t K, bool tanh_after, float* y) {
  isa == Isa::kAvx2 ? avx2::ColumnsAffine(w, b, h, n_out, n, K, tanh_after, y)
                    : baseline::ColumnsAffine(w, b, h, n_out, n, K, tanh_after, y);
}

void PanelAffine(Isa isa, const float* panels, const float* bias, const float* u, size_t n,
                 size_t n_out, float* y) {
  isa == Isa::kAvx2 ? avx2::PanelAffine(panels, bias, u, n, n_out, y)
                    : baseline::PanelAffine(panels, bias, u, n, n_out, y);
}

void LstmCell(Isa isa, const float* g, size_t H, float* h, float* c) {
  isa == Isa::kAvx2 ? avx2::LstmCell(g, H, h, c) : baseline::LstmCell(g, H, h, c);
}

}  // namespace dodge::kernels
