// The bodies of fast_kernels.h, compiled once per instruction set by fast_kernels.cc (inside a
// namespace, and for AVX2 under `#pragma GCC target`). Plain loops that GCC vectorises.

inline float TanhOne(float x) {
  // tanh(x) = x P(x^2) / Q(x^2), P and Q from the continued fraction x / (1 + x^2 / (3 + x^2 /
  // (5 + ...))) cut after 21, divided through by their constant term 13749310575.
  const float a = x < -9.0f ? -9.0f : (x > 9.0f ? 9.0f : x);
  const float y = a * a;
  const float p =
      ((((7.27309185e-11f * y + 1.56007829e-07f) * y + 4.91424653e-05f) * y + 0.00467836251f) * y +
       0.142857149f) * y + 1.0f;
  const float q =
      ((((4.80024065e-09f * y + 3.27616431e-06f) * y + 0.000550395576f) * y + 0.0300751887f) * y +
       0.476190478f) * y + 1.0f;
  const float t = a * p / q;
  return t < -1.0f ? -1.0f : (t > 1.0f ? 1.0f : t);
}

void Tanh(float* __restrict x, size_t n) {
  for (size_t i = 0; i < n; ++i) x[i] = TanhOne(x[i]);
}

void CandidateFirstLayer(const float* __restrict wc, const float* __restrict v,
                         const float* __restrict s, const float* __restrict c, size_t H, size_t K,
                         float* __restrict h) {
  for (size_t j = 0; j < H; ++j) {
    const float w = wc[j], sj = s[j];
    const float* vj = v + j * K;
    float* hj = h + j * K;
    for (size_t k = 0; k < K; ++k) hj[k] = TanhOne(w * c[k] + vj[k] + sj);
  }
}

// One output's kWidth columns at once, so that their sums stay in registers over the whole of j.
template <size_t kWidth>
inline void AffineColumns(const float* __restrict w, float bias, const float* __restrict h,
                          size_t n, size_t K, float* __restrict y) {
  float acc[kWidth];
  for (size_t k = 0; k < kWidth; ++k) acc[k] = bias;
  for (size_t j = 0; j < n; ++j) {
    const float wj = w[j];
    const float* hj = h + j * K;
    for (size_t k = 0; k < kWidth; ++k) acc[k] += wj * hj[k];
  }
  for (size_t k = 0; k < kWidth; ++k) y[k] = acc[k];
}

// kOut outputs' kWidth columns at once: each row of h is loaded once for all kOut outputs (8 x 32
// sums fill 16 AVX-512 registers). Each sum is still b[o], then + w[o*n + j] * h[j*K + k] for j
// in order: the same operations, so the same bits, as AffineColumns.
template <size_t kOut, size_t kWidth>
inline void AffineBlock(const float* __restrict w, const float* __restrict b,
                        const float* __restrict h, size_t n, size_t K, float* __restrict y) {
  float acc[kOut][kWidth];
  for (size_t q = 0; q < kOut; ++q)
    for (size_t k = 0; k < kWidth; ++k) acc[q][k] = b[q];
  for (size_t j = 0; j < n; ++j) {
    const float* hj = h + j * K;
    for (size_t q = 0; q < kOut; ++q) {
      const float wq = w[q * n + j];
      for (size_t k = 0; k < kWidth; ++k) acc[q][k] += wq * hj[k];
    }
  }
  for (size_t q = 0; q < kOut; ++q)
    for (size_t k = 0; k < kWidth; ++k) y[q * K + k] = acc[q][k];
}

// Outputs in groups of 8 (blocks of 32 columns, then 8, then single ones), the rest one at a time
// (by AffineColumns: AffineBlock<1, ...> measured slower).
void ColumnsAffine(const float* __restrict w, const float* __restrict b, const float* __restrict h,
                   size_t n_out, size_t n, size_t K, bool tanh_after, float* __restrict y) {
  constexpr size_t kOut = 8;
  size_t o = 0;
  for (; o + kOut <= n_out; o += kOut) {
    size_t k = 0;
    for (; k + 32 <= K; k += 32)
      AffineBlock<kOut, 32>(w + o * n, b + o, h + k, n, K, y + o * K + k);
    for (; k + 8 <= K; k += 8) AffineBlock<kOut, 8>(w + o * n, b + o, h + k, n, K, y + o * K + k);
    for (; k < K; ++k) AffineBlock<kOut, 1>(w + o * n, b + o, h + k, n, K, y + o * K + k);
  }
  for (; o < n_out; ++o) {
    size_t k = 0;
    for (; k + 32 <= K; k += 32) AffineColumns<32>(w + o * n, b[o], h + k, n, K, y + o * K + k);
    for (; k + 8 <= K; k += 8) AffineColumns<8>(w + o * n, b[o], h + k, n, K, y + o * K + k);
    for (; k < K; ++k) AffineColumns<1>(w + o * n, b[o], h + k, n, K, y + o * K + k);
  }
  if (tanh_after) Tanh(y, n_out * K);
}

// kWidth outputs of a panel at once: y[k] = bias[k] + sum over i < n, in order, of
// u[i] * panel[i*kWidth + k].
template <size_t kWidth>
inline void PanelOutputs(const float* __restrict panel, const float* __restrict bias,
                         const float* __restrict u, size_t n, float* __restrict y) {
  float acc[kWidth];
  for (size_t k = 0; k < kWidth; ++k) acc[k] = bias[k];
  for (size_t i = 0; i < n; ++i) {
    const float ui = u[i];
    const float* p = panel + i * kWidth;
    for (size_t k = 0; k < kWidth; ++k) acc[k] += ui * p[k];
  }
  for (size_t k = 0; k < kWidth; ++k) y[k] = acc[k];
}

void PanelAffine(const float* __restrict panels, const float* __restrict bias,
                 const float* __restrict u, size_t n, size_t n_out, float* __restrict y) {
  for (size_t o = 0; o < n_out; o += kPanel)
    PanelOutputs<kPanel>(panels + o * n, bias + o, u, n, y + o);
}

void LstmCell(const float* __restrict g, size_t H, float* __restrict h, float* __restrict c) {
  // Gates in LSTMCell's order (input, forget, cell, output); sigmoid(z) = (1 + tanh(z / 2)) / 2.
  for (size_t k = 0; k < H; ++k) {
    const float i = 0.5f * TanhOne(0.5f * g[k]) + 0.5f;
    const float f = 0.5f * TanhOne(0.5f * g[H + k]) + 0.5f;
    const float o = 0.5f * TanhOne(0.5f * g[3 * H + k]) + 0.5f;
    const float c2 = f * c[k] + i * TanhOne(g[2 * H + k]);
    c[k] = c2;
    h[k] = o * TanhOne(c2);
  }
}
