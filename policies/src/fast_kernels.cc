#include "fast_kernels.h"

#include <cstdlib>

#include "dodge/physics/errors.h"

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

#pragma GCC push_options
#pragma GCC target("avx512f,avx512vl,avx512bw,avx512dq,prefer-vector-width=512")
namespace avx512 {
#include "fast_kernels_body.inc"
}  // namespace avx512
#pragma GCC pop_options

bool Supported(Isa isa) {
  switch (isa) {
    case Isa::kBaseline:
      return true;
    case Isa::kAvx2:
      return __builtin_cpu_supports("avx2");
    case Isa::kAvx512:
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
             __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq");
  }
  return false;
}

const char* Name(Isa isa) {
  switch (isa) {
    case Isa::kAvx512:
      return "avx512";
    case Isa::kAvx2:
      return "avx2";
    case Isa::kBaseline:
      return "baseline";
  }
  return "?";
}

Isa IsaByName(const std::string& name) {
  for (const Isa isa : {Isa::kBaseline, Isa::kAvx2, Isa::kAvx512})
    if (name == Name(isa)) return isa;
  throw InputError("DODGEBENCH_KERNELS: expected baseline, avx2 or avx512, found '" + name + "'");
}

Isa Selected() {
  // An exception leaves a static uninitialised, so a bad setting throws on every call.
  static const Isa isa = [] {
    const char* wanted = std::getenv("DODGEBENCH_KERNELS");
    if (wanted == nullptr || *wanted == '\0')
      return Supported(Isa::kAvx512) ? Isa::kAvx512
             : Supported(Isa::kAvx2) ? Isa::kAvx2
                                     : Isa::kBaseline;
    const Isa chosen = IsaByName(wanted);
    if (!Supported(chosen))
      throw InputError(std::string("DODGEBENCH_KERNELS=") + wanted +
                       ": this CPU cannot run those kernels");
    return chosen;
  }();
  return isa;
}

// Calls namespace isa's `fn` with the arguments.
#define DODGE_DISPATCH(isa, fn, ...)    \
  switch (isa) {                        \
    case Isa::kAvx512:                  \
      return avx512::fn(__VA_ARGS__);   \
    case Isa::kAvx2:                    \
      return avx2::fn(__VA_ARGS__);     \
    case Isa::kBaseline:                \
      return baseline::fn(__VA_ARGS__); \
  }

void Tanh(Isa isa, float* x, size_t n) { DODGE_DISPATCH(isa, Tanh, x, n) }

void CandidateFirstLayer(Isa isa, const float* wc, const float* v, const float* s, const float* c,
                         size_t H, size_t K, float* h) {
  DODGE_DISPATCH(isa, CandidateFirstLayer, wc, v, s, c, H, K, h)
}

void ColumnsAffine(Isa isa, const float* w, const float* b, const float* h, size_t n_out, size_t n,
                   size_t K, bool tanh_after, float* y) {
  DODGE_DISPATCH(isa, ColumnsAffine, w, b, h, n_out, n, K, tanh_after, y)
}

void PanelAffine(Isa isa, const float* panels, const float* bias, const float* u, size_t n,
                 size_t n_out, float* y) {
  DODGE_DISPATCH(isa, PanelAffine, panels, bias, u, n, n_out, y)
}

void LstmCell(Isa isa, const float* g, size_t H, float* h, float* c) {
  DODGE_DISPATCH(isa, LstmCell, g, H, h, c)
}

}  // namespace dodge::kernels
