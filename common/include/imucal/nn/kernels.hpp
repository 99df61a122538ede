// Dense and LSTM forward kernels, written once for every scalar type (double on the host, float on
// the target): fixed capacity, no heap, loops bounded by dimensions that load() has checked
// against capacity.hpp, noexcept. Weights are PyTorch's row-major layouts as stored in the blob.
//
//   dense (nn.Linear):  y = act(W x + b)                        W: out x in
//   lstm  (nn.LSTM, one layer, one step, gate rows i, f, g, o):
//     z = W_ih x + W_hh h + (b_ih + b_hh)                       W_ih: 4H x I, W_hh: 4H x H
//     i = sigmoid(z_i)  f = sigmoid(z_f)  g = tanh(z_g)  o = sigmoid(z_o)
//     c' = f * c + i * g       h' = o * tanh(c')
//   (b_ih + b_hh is summed once at load: the caller passes the combined bias.)
//
// Two weight layouts, the same arithmetic:
//   row-major (the blob's, PyTorch's): gemv_acc, dense_forward, lstm_forward. The host's double
//     reference path (host/src/reference/forward_pass) runs these.
//   panels (pack_panels, done once at load by the target runtime in its own copy of the weights,
//     network.hpp pack_network): the rows of every matrix are cut into blocks of 8, then 4, then
//     one block of the last 1-3 rows; each block of B rows x n columns is stored column-major
//     ("k-major"), p[k * B + j] = W[r0 + j][k], at the offset r0 * n its rows had, so a block's
//     weights are read front to back, B consecutive floats per column. An LSTM layer's two
//     matrices are packed as the one matrix [W_ih | W_hh] (pack_lstm_panels), multiplied by
//     [x; h]. panel_gemv_block, dense_forward_panels, lstm_forward_panels.
// Both accumulate every row from its bias, one multiply-add per weight, in the same order: rows in
// blocks of 8 or 4 in column order k = 0, 1, ...; the last 1-3 rows in four partial sums (k mod 4)
// added pairwise. The same sums bit for bit wherever the compiler fuses, or does not fuse, both the
// same way (tests/unit/nn_kernels_test.cpp); on x86 the target runtime's results are those of the
// row-major kernels the blob layout had before packing.
//
// Speed (Cortex-M4F): a panel block keeps its B accumulators in registers for the whole row
// block; on the M4F (float, FPv4) the 8- and 4-row blocks are a few lines of inline assembly
// (GCC does not merge VFP loads into VLDM): one VLDMIA loads 16 weights (two columns of 8 rows or
// four of 4), one VLDMIA the matching x values, then 16 VFMA: 1.25 instructions per multiply-add,
// 1.11 for the 8-row block's eight-column turn (eight x in s24-s31), against 2.4 for the row-major
// blocks (one VLDR per weight). The LSTM runs a row block of [W_ih | W_hh] over [x; h] in one pass
// (x's columns then h's), starting from the folded bias (no separate bias copy).
#pragma once

#include <cstdint>
#include <type_traits>

#include "imucal/blob_layout.hpp"
#include "imucal/capacity.hpp"
#include "imucal/nn/activations.hpp"

// Which block kernels this target gets (below): the M4F's inline assembly, the compiler's vector
// extension elsewhere (GCC, clang), else the plain templates.
#if defined(__arm__) && defined(__ARM_FP) && (__ARM_FP & 4) && defined(__ARM_ARCH_7EM__)
#define IMUCAL_NN_PANEL_ASM 1
#else
#define IMUCAL_NN_PANEL_ASM 0
#endif
#if !IMUCAL_NN_PANEL_ASM && (defined(__GNUC__) || defined(__clang__))
#define IMUCAL_NN_VECTOR_EXT 1
#else
#define IMUCAL_NN_VECTOR_EXT 0
#endif

namespace imucal::nn {

// y[r] += sum_k w[r * n + k] * x[k] for r < rows. w, x and y must not overlap.
template <typename T>
inline void gemv_acc(const T* __restrict w, std::uint32_t n, std::uint32_t rows,
                     const T* __restrict x, T* __restrict y) noexcept {
  std::uint32_t r = 0;
  for (; r + 8 <= rows; r += 8) {
    const T* p = w + r * n;
    T a0 = y[r], a1 = y[r + 1], a2 = y[r + 2], a3 = y[r + 3];
    T a4 = y[r + 4], a5 = y[r + 5], a6 = y[r + 6], a7 = y[r + 7];
    for (std::uint32_t k = 0; k < n; ++k, ++p) {
      const T xk = x[k];
      a0 += p[0] * xk;
      a1 += p[n] * xk;
      a2 += p[2 * n] * xk;
      a3 += p[3 * n] * xk;
      a4 += p[4 * n] * xk;
      a5 += p[5 * n] * xk;
      a6 += p[6 * n] * xk;
      a7 += p[7 * n] * xk;
    }
    y[r] = a0;
    y[r + 1] = a1;
    y[r + 2] = a2;
    y[r + 3] = a3;
    y[r + 4] = a4;
    y[r + 5] = a5;
    y[r + 6] = a6;
    y[r + 7] = a7;
  }
  for (; r + 4 <= rows; r += 4) {
    const T* p = w + r * n;
    T a0 = y[r], a1 = y[r + 1], a2 = y[r + 2], a3 = y[r + 3];
    for (std::uint32_t k = 0; k < n; ++k, ++p) {
      const T xk = x[k];
      a0 += p[0] * xk;
      a1 += p[n] * xk;
      a2 += p[2 * n] * xk;
      a3 += p[3 * n] * xk;
    }
    y[r] = a0;
    y[r + 1] = a1;
    y[r + 2] = a2;
    y[r + 3] = a3;
  }
  for (; r < rows; ++r) {  // a single row: 4-way unrolled dot product, independent accumulators
    const T* p = w + r * n;
    T a0 = y[r], a1 = T(0), a2 = T(0), a3 = T(0);
    std::uint32_t k = 0;
    for (; k + 4 <= n; k += 4) {
      a0 += p[k] * x[k];
      a1 += p[k + 1] * x[k + 1];
      a2 += p[k + 2] * x[k + 2];
      a3 += p[k + 3] * x[k + 3];
    }
    for (; k < n; ++k) a0 += p[k] * x[k];
    y[r] = (a0 + a1) + (a2 + a3);
  }
}

// Shared by the row-major and the panel paths below. Forced inline: as calls they cost the M4F
// reference model 7 instructions per sample (GCC 12 -O2 does not inline the second user).
#define IMUCAL_NN_INLINE inline __attribute__((always_inline))
// On x86 network_forward takes every kernel inline, and its LSTM and dense layers of the widths
// models use most (8, 16, 32) run kernels with the width as a compile-time constant
// (with_width): -march=native, LSTM 6->16 + dense
// 16->3, 0.93-0.98x RTNeural's time against 1.04-1.06x before in the same runs (one scratch
// program, alternated rounds, issue #14). The microcontroller builds, whose code size and
// instruction counts have budgets, keep one copy of each kernel and GCC's own inlining.
#if IMUCAL_NN_VECTOR_EXT && (defined(__x86_64__) || defined(__i386__))
#define IMUCAL_NN_WIDTH_KERNELS 1
#define IMUCAL_NN_FLATTEN __attribute__((flatten))
#else
#define IMUCAL_NN_WIDTH_KERNELS 0
#define IMUCAL_NN_FLATTEN
#endif

// y[r] = act(y[r]) for r < out, the switch hoisted out of the loop.
template <typename T, typename Act>
IMUCAL_NN_INLINE void activate_all(Activation act, T* y, std::uint32_t out) noexcept {
  switch (act) {
    case Activation::kNone: break;
    case Activation::kTanh:
      for (std::uint32_t r = 0; r < out; ++r) y[r] = Act::tanh(y[r]);
      break;
    case Activation::kSigmoid:
      for (std::uint32_t r = 0; r < out; ++r) y[r] = Act::sigmoid(y[r]);
      break;
    case Activation::kRelu:
      for (std::uint32_t r = 0; r < out; ++r) y[r] = y[r] > T(0) ? y[r] : T(0);
      break;
  }
}

#if IMUCAL_NN_VECTOR_EXT
namespace detail {
// B floats in one vector of the compiler's vector extension, loaded and stored unaligned.
template <std::uint32_t B>
struct PanelVector {
  typedef float type __attribute__((vector_size(B * sizeof(float)), aligned(alignof(float))));
  typedef std::int32_t mask
      __attribute__((vector_size(B * sizeof(float)), aligned(alignof(float))));
};
// fast_tanh on every lane without branches: the rational everywhere, +-1 (u's sign) selected
// where t = u^2 >= the limit (NaN compares false and keeps the rational's NaN): per lane the
// value fast_tanh gives.
template <typename V, typename M>
IMUCAL_NN_INLINE V tanh_lanes(V u, V t) noexcept {
  const auto& k = RationalCoefficients<float>::tanh_c;
  const V r = tanh_rational(u, t, k);
  const M sign = reinterpret_cast<M>(u) & (M{} + std::int32_t(0x80000000u));
  const V lim = reinterpret_cast<V>(sign | (M{} + std::int32_t(0x3f800000)));
  return t >= float(kTanhLimitSquared) ? lim : r;
}
}  // namespace detail

// lstm_cell's FastActivations update (below) on L units at a time from unit j, while L more are
// left: returns the units done. L = 4 (16-byte vectors: SSE, NEON) everywhere; L = 8 only where
// the build has AVX, since 32-byte vectors passed between functions without AVX change the ABI.
template <bool kHalved, std::uint32_t L>
IMUCAL_NN_INLINE std::uint32_t lstm_cell_vector(const float* gates, const float* c,
                                                std::uint32_t hidden, float* h_out, float* c_out,
                                                std::uint32_t j = 0) noexcept {
  using V = typename detail::PanelVector<L>::type;
  using M = typename detail::PanelVector<L>::mask;
  constexpr float kHalf = kHalved ? 1.0f : 0.5f;  // z/2 of the sigmoid gates (see lstm_cell)
  for (; j + L <= hidden; j += L) {
    const auto at = [&](const float* p) { return *reinterpret_cast<const V*>(p + j); };
    const V ui = kHalf * at(gates), uf = kHalf * at(gates + hidden);
    const V g = at(gates + 2 * hidden), uo = kHalf * at(gates + 3 * hidden), cj0 = at(c);
    const V ri = detail::tanh_lanes<V, M>(ui, ui * ui), rf = detail::tanh_lanes<V, M>(uf, uf * uf);
    const V rg = detail::tanh_lanes<V, M>(g, g * g), ro = detail::tanh_lanes<V, M>(uo, uo * uo);
    const V cj = 0.5f * ((cj0 + rf * cj0) + (rg + ri * rg));
    *reinterpret_cast<V*>(c_out + j) = cj;
    const V tc = detail::tanh_lanes<V, M>(cj, cj * cj);
    if constexpr (kHalved) {
      *reinterpret_cast<V*>(h_out + j) = tc + ro * tc;  // 2 h (see lstm_cell)
    } else {
      *reinterpret_cast<V*>(h_out + j) = 0.5f * (tc + ro * tc);
    }
  }
  return j;
}
#endif

// a * b + c, rounded once where the target has a fast fused multiply-add (__FP_FAST_FMAF /
// __FP_FAST_FMA: the M4F's VFMA, x86 with FMA), else rounded twice: what the compiler's
// contraction makes of the expression inside one basic block, kept where it is not (lstm_cell's
// products of the two range-check branches' results, which GCC would multiply before the join).
template <typename T>
IMUCAL_NN_INLINE T mul_add(T a, T b, T c) noexcept {
#if defined(__FP_FAST_FMAF)
  if constexpr (std::is_same_v<T, float>) return __builtin_fmaf(a, b, c);
#endif
#if defined(__FP_FAST_FMA)
  if constexpr (std::is_same_v<T, double>) return __builtin_fma(a, b, c);
#endif
  return a * b + c;
}

namespace detail {
// a, b, c, d = p[0..3]; returns p + 4: one unit's four gate sums in the interleaved layout
// (lstm_cell).
template <typename T>
IMUCAL_NN_INLINE const T* load_gates(const T* p, T& a, T& b, T& c, T& d) noexcept {
  a = p[0];
  b = p[1];
  c = p[2];
  d = p[3];
  return p + 4;
}
#if IMUCAL_NN_PANEL_ASM
// On the M4F one VLDMIA (GCC does not merge VFP loads): three instructions a unit fewer.
IMUCAL_NN_INLINE const float* load_gates(const float* p, float& a, float& b, float& c,
                                         float& d) noexcept {
  register float r0 __asm__("s16");
  register float r1 __asm__("s17");
  register float r2 __asm__("s18");
  register float r3 __asm__("s19");
  __asm__("vldmia %[p]!, {s16-s19}"
          : "=t"(r0), "=t"(r1), "=t"(r2), "=t"(r3), [p] "+l"(p)
          :
          : "memory");
  a = r0;
  b = r1;
  c = r2;
  d = r3;
  return p;
}
#endif
}  // namespace detail

// The LSTM cell update from the 4H gate pre-activations z (rows i, f, g, o):
//   c' = sigmoid(z_f) c + sigmoid(z_i) tanh(z_g),   h' = sigmoid(z_o) tanh(c')
// A policy with a tanh_rational (FastActivations) runs every gate through the one tanh rational,
// sigmoid(z) = (1 + tanh(z/2)) / 2 (activations.hpp), so that its eight coefficients stay in
// registers for the whole loop, and checks the four gates' range at once (the loop below); with
// the compiler's vector extension (x86, the host) four units at a time (lstm_cell_vector above).
// kHalved (the panel path): the i, f and o rows of `gates` hold z/2 already
// (halve_sigmoid_gate_rows at pack time), so the cell reads u = z/2 as it is (the libm policy
// doubles it back, exact), and h_out gets 2 h' = tc + ro tc without the last halving (pack_network
// halves the weights that read h instead, and the output scale of a network that ends in an LSTM:
// the same bits). kInterleaved: `gates` holds unit j's four sums at 4 j .. 4 j + 3
// (interleave_gate_rows), else gate q's H sums from q H on.
template <typename T, typename Act, bool kHalved = false, bool kInterleaved = false>
IMUCAL_NN_INLINE void lstm_cell(const T* gates, const T* c, std::uint32_t hidden, T* h_out,
                                T* c_out) noexcept {
  constexpr std::uint32_t kStride = kInterleaved ? 4u : 1u;  // from unit j to unit j + 1
  const std::uint32_t gate = kInterleaved ? 1u : hidden;     // from gate q to gate q + 1
  const T* zi = gates;
  const T* zf = gates + gate;
  const T* zg = gates + 2 * gate;
  const T* zo = gates + 3 * gate;
  constexpr T kHalf = kHalved ? T(1) : T(0.5);  // u = kHalf * gates[] = z/2 (sigmoid gates)
  if constexpr (Act::kRationalTanh) {
    const T* unit = gates;  // kInterleaved: unit j's four sums
    using detail::RationalCoefficients;
    using detail::tanh_rational;
    constexpr T kLimit = T(detail::kTanhLimitSquared);
#if IMUCAL_NN_VECTOR_EXT
    std::uint32_t j0 = 0;
    if constexpr (std::is_same_v<T, float> && !kInterleaved) {
#if defined(__AVX__)
      j0 = lstm_cell_vector<kHalved, 8>(gates, c, hidden, h_out, c_out);
#endif
      j0 = lstm_cell_vector<kHalved, 4>(gates, c, hidden, h_out, c_out, j0);
    }
    for (std::uint32_t j = j0; j < hidden; ++j) {
#else
    for (std::uint32_t j = 0; j < hidden; ++j) {
#endif
      T ui, uf, g, uo;
      if constexpr (kInterleaved) {
        unit = detail::load_gates(unit, ui, uf, g, uo);
        ui *= kHalf;
        uf *= kHalf;
        uo *= kHalf;
      } else {
        ui = kHalf * zi[j];
        uf = kHalf * zf[j];
        g = zg[j];
        uo = kHalf * zo[j];
      }
      const T ti = ui * ui, tf = uf * uf, tg = g * g, to = uo * uo;
      T ri, rf, rg, ro;
      // Every t >= 0 and a rounded sum of non-negative terms is >= each of them, so a sum below
      // the limit puts each gate on the rational; NaN or any gate beyond it takes fast_tanh's
      // branch, gate by gate (the same result the gate would get alone).
      if (__builtin_expect(((ti + tf) + (tg + to)) < kLimit, 1)) {
        const auto& k = RationalCoefficients<T>::tanh_c;
        ri = tanh_rational(ui, ti, k);
        rf = tanh_rational(uf, tf, k);
        rg = tanh_rational(g, tg, k);
        ro = tanh_rational(uo, to, k);
      } else {
        ri = fast_tanh(ui);
        rf = fast_tanh(uf);
        rg = fast_tanh(g);
        ro = fast_tanh(uo);
      }
      // c' = (1 + rf)/2 c + (1 + ri)/2 rg = ((c + rf c) + (rg + ri rg)) / 2, h' = (tc + ro tc) / 2
      const T cj = T(0.5) * (mul_add(rf, c[j], c[j]) + mul_add(ri, rg, rg));
      c_out[j] = cj;
      const T tc = fast_tanh(cj);
      if constexpr (kHalved) {
        h_out[j] = mul_add(ro, tc, tc);  // 2 h'
      } else {
        h_out[j] = T(0.5) * mul_add(ro, tc, tc);
      }
    }
  } else {
    constexpr T kUnhalve = kHalved ? T(2) : T(1);  // z back from z/2, and 2 h': exact
    for (std::uint32_t j = 0; j < hidden; ++j) {
      const std::uint32_t at = kStride * j;
      const T cj = Act::sigmoid(kUnhalve * zf[at]) * c[j] +
                   Act::sigmoid(kUnhalve * zi[at]) * Act::tanh(zg[at]);
      c_out[j] = cj;
      h_out[j] = kUnhalve * (Act::sigmoid(kUnhalve * zo[at]) * Act::tanh(cj));
    }
  }
}

// Dense layer: y = act(W x + b). w: out x in row-major, b: out. y must not overlap x.
template <typename T, typename Act>
inline void dense_forward(const T* w, const T* b, std::uint32_t in, std::uint32_t out,
                          Activation act, const T* x, T* y) noexcept {
  for (std::uint32_t r = 0; r < out; ++r) y[r] = b[r];
  gemv_acc(w, in, out, x, y);
  activate_all<T, Act>(act, y, out);
}

// One LSTM step. w_ih: 4H x in, w_hh: 4H x H (rows i, f, g, o), bias: 4H (b_ih + b_hh).
// Reads x, h, c; writes h_out, c_out (must not overlap h, c or x); gates: 4H scratch.
template <typename T, typename Act>
inline void lstm_forward(const T* w_ih, const T* w_hh, const T* bias, std::uint32_t in,
                         std::uint32_t hidden, const T* x, const T* h, const T* c, T* h_out,
                         T* c_out, T* gates) noexcept {
  const std::uint32_t rows = 4 * hidden;
  for (std::uint32_t r = 0; r < rows; ++r) gates[r] = bias[r];
  gemv_acc(w_ih, in, rows, x, gates);
  gemv_acc(w_hh, hidden, rows, h, gates);
  lstm_cell<T, Act>(gates, c, hidden, h_out, c_out);
}

// --- Panel layout -------------------------------------------------------------------------------

// Rows of the panel block that starts with `rows_left` rows still to go: 8, then 4, then the rest.
constexpr std::uint32_t panel_rows(std::uint32_t rows_left) noexcept {
  return rows_left >= 8 ? 8u : (rows_left >= 4 ? 4u : rows_left);
}

// Scratch pack_panels needs: one block, 8 rows of at most kMaxNnWidth columns.
inline constexpr std::uint32_t kPanelScratch = 8u * static_cast<std::uint32_t>(kMaxNnWidth);

// In place: the row-major rows x n matrix w becomes panels (above). scratch: B * n <= kPanelScratch
// elements, must not overlap w. Applying it twice is not the identity: call once per matrix.
template <typename T>
inline void pack_panels(T* w, std::uint32_t rows, std::uint32_t n, T* scratch) noexcept {
  for (std::uint32_t r = 0; r < rows;) {
    const std::uint32_t b = panel_rows(rows - r);
    T* blk = w + r * n;
    for (std::uint32_t i = 0; i < b * n; ++i) scratch[i] = blk[i];
    for (std::uint32_t j = 0; j < b; ++j) {
      for (std::uint32_t k = 0; k < n; ++k) blk[k * b + j] = scratch[j * n + k];
    }
    r += b;
  }
}

// y_out[j] = y_in[j] + sum_k p[k * B + j] * x[k], j < B, in column order. y_in may be y_out.
template <std::uint32_t B, typename T>
inline void panel_gemv_block(const T* __restrict p, std::uint32_t n, const T* __restrict x,
                             const T* y_in, T* y_out) noexcept {
  T a[B];
#pragma GCC unroll 8
  for (std::uint32_t j = 0; j < B; ++j) a[j] = y_in[j];
  for (std::uint32_t k = 0; k < n; ++k, p += B) {
    const T xk = x[k];
#pragma GCC unroll 8
    for (std::uint32_t j = 0; j < B; ++j) a[j] += p[j] * xk;
  }
#pragma GCC unroll 8
  for (std::uint32_t j = 0; j < B; ++j) y_out[j] = a[j];
}

#if IMUCAL_NN_PANEL_ASM
// One column of an 8-row block: s0-s7 += (s8-s15 or s16-s23) * x, x the register named by the
// string argument ("s24" ...): eight VFMA, as text for the assembly below.
// clang-format off
#define IMUCAL_M4F_VFMA8(w0, w1, w2, w3, w4, w5, w6, w7, x) \
  "vfma.f32 s0, " w0 ", " x "\n\t" "vfma.f32 s1, " w1 ", " x "\n\t" \
  "vfma.f32 s2, " w2 ", " x "\n\t" "vfma.f32 s3, " w3 ", " x "\n\t" \
  "vfma.f32 s4, " w4 ", " x "\n\t" "vfma.f32 s5, " w5 ", " x "\n\t" \
  "vfma.f32 s6, " w6 ", " x "\n\t" "vfma.f32 s7, " w7 ", " x "\n\t"
#define IMUCAL_M4F_VFMA8_LO(x) IMUCAL_M4F_VFMA8("s8", "s9", "s10", "s11", "s12", "s13", "s14", "s15", x)
#define IMUCAL_M4F_VFMA8_HI(x) IMUCAL_M4F_VFMA8("s16", "s17", "s18", "s19", "s20", "s21", "s22", "s23", x)
// clang-format on
// `blocks` consecutive 8-row blocks (block q's panel at p + 8 q n, its sums y_in + 8 q -> y_out +
// 8 q): the template panel_gemv_block<8> on each, as VLDMIA / VFMA column by column (the same
// bits), with the block loop inside the assembly (weights, y_in and y_out run on through VLDMIA /
// VSTMIA write-back: 7 instructions a block for it instead of 12) and the last n mod 8 columns one
// straight piece per count, picked once a block by a TBH on n mod 8 (two instructions instead of
// 4-2-1 tests' six, and one VLDMIA of their x). One copy, the routine imucal_m4f_panel_gemv8
// (common/src/m4f_panel_gemv8.cpp, its own calling convention: it saves nothing; this statement
// tells the compiler what it uses). blocks >= 1.
IMUCAL_NN_INLINE void panel_gemv_blocks8(const float* __restrict p, std::uint32_t n,
                                         const float* __restrict x, const float* y_in, float* y_out,
                                         std::uint32_t blocks) noexcept {
  register const float* r0 __asm__("r0") = p;
  register const float* r1 __asm__("r1") = x;
  register const float* r2 __asm__("r2") = y_in;
  register float* r3 __asm__("r3") = y_out;
  register std::uint32_t r4 __asm__("r4") = blocks;
  register std::uint32_t r5 __asm__("r5") = n >> 3;
  register std::uint32_t r6 __asm__("r6") = n & 7u;
  register std::uint32_t r8 __asm__("r8");
  register std::uint32_t r12 __asm__("ip");
  __asm__ volatile("bl imucal_m4f_panel_gemv8"
                   : "+r"(r0), "+r"(r2), "+r"(r3), "+r"(r4), "=r"(r8), "=r"(r12)
                   : "r"(r1), "r"(r5), "r"(r6)
                   : "lr", "s0", "s1", "s2", "s3", "s4", "s5", "s6", "s7", "s8", "s9", "s10", "s11",
                     "s12", "s13", "s14", "s15", "s16", "s17", "s18", "s19", "s20", "s21", "s22",
                     "s23", "s24", "s25", "s26", "s27", "s28", "s29", "s30", "s31", "cc", "memory");
}

// Cortex-M4F (FPv4-SP): the same sums as panel_gemv_block<4, float> (VFMA, column order), with
// VLDMIA for the weights and x. s0-s27 are clobbered (the compiler saves s16 and up as the ABI
// wants).
template <>
inline void panel_gemv_block<4, float>(const float* __restrict p, std::uint32_t n,
                                       const float* __restrict x, const float* y_in,
                                       float* y_out) noexcept {
  std::uint32_t m;
  __asm__ volatile(
      "vldmia %[yi], {s0-s3}\n\t"
      "lsrs %[m], %[n], #2\n\t"
      "beq 2f\n"
      "1:\n\t"
      "vldmia %[p]!, {s8-s23}\n\t"
      "vldmia %[x]!, {s24-s27}\n\t"
      "vfma.f32 s0, s8, s24\n\t"
      "vfma.f32 s1, s9, s24\n\t"
      "vfma.f32 s2, s10, s24\n\t"
      "vfma.f32 s3, s11, s24\n\t"
      "vfma.f32 s0, s12, s25\n\t"
      "vfma.f32 s1, s13, s25\n\t"
      "vfma.f32 s2, s14, s25\n\t"
      "vfma.f32 s3, s15, s25\n\t"
      "vfma.f32 s0, s16, s26\n\t"
      "vfma.f32 s1, s17, s26\n\t"
      "vfma.f32 s2, s18, s26\n\t"
      "vfma.f32 s3, s19, s26\n\t"
      "vfma.f32 s0, s20, s27\n\t"
      "vfma.f32 s1, s21, s27\n\t"
      "vfma.f32 s2, s22, s27\n\t"
      "vfma.f32 s3, s23, s27\n\t"
      "subs %[m], %[m], #1\n\t"
      "bne 1b\n"
      "2:\n\t"
      "ands %[m], %[n], #3\n\t"
      "beq 4f\n"
      "3:\n\t"
      "vldmia %[p]!, {s8-s11}\n\t"
      "vldmia %[x]!, {s24}\n\t"
      "vfma.f32 s0, s8, s24\n\t"
      "vfma.f32 s1, s9, s24\n\t"
      "vfma.f32 s2, s10, s24\n\t"
      "vfma.f32 s3, s11, s24\n\t"
      "subs %[m], %[m], #1\n\t"
      "bne 3b\n"
      "4:\n\t"
      "vstmia %[yo], {s0-s3}"
      : [p] "+r"(p), [x] "+r"(x), [m] "=&r"(m)
      : [n] "r"(n), [yi] "r"(y_in), [yo] "r"(y_out)
      : "s0", "s1", "s2", "s3", "s8", "s9", "s10", "s11", "s12", "s13", "s14", "s15", "s16", "s17",
        "s18", "s19", "s20", "s21", "s22", "s23", "s24", "s25", "s26", "s27", "cc", "memory");
}
#endif

#if IMUCAL_NN_VECTOR_EXT
// Elsewhere (x86, the host tests): the 8- and 4-row blocks in the compiler's vector extension
// (GCC, clang; SSE, AVX or NEON as the target has them, no intrinsics): one vector of B lanes
// holds the B accumulators, and each column is one vector multiply-add, lane j computing exactly
// the scalar a[j] += p[j] * x[k] of the template above (same order; fused where the scalar code
// is).
// G consecutive B-row blocks (block q at p + B q n), one vector of B accumulators each: G = 1 is
// panel_gemv_block<B> below. G > 1 (AVX builds only, for 8 rows: lstm_forward_panels and
// panel_gemv) gives G independent accumulator chains, so that a column's multiply-adds overlap
// instead of each waiting for the one before: one chain of n dependent multiply-adds per block is
// what bounds a block when one vector holds all 8 rows, as with AVX. Without AVX four 32-byte
// chains spill (6x slower), and the 8-row block's two 16-byte halves are two chains already.
// Every lane's sum is the same operations in the same order whatever G: the same bits.
template <std::uint32_t B, std::uint32_t G>
IMUCAL_NN_INLINE void panel_gemv_blocks(const float* __restrict p, std::uint32_t n,
                                        const float* __restrict x, const float* y_in,
                                        float* y_out) noexcept {
  using V = typename detail::PanelVector<B>::type;
  const V* v = reinterpret_cast<const V*>(p);  // block q's column k: v[q n + k]
  const std::size_t nn = n;                    // size_t: no 32-bit wrap to keep per column
  V a[G];
#pragma GCC unroll 8
  for (std::uint32_t q = 0; q < G; ++q) a[q] = reinterpret_cast<const V*>(y_in)[q];
  for (std::size_t k = 0; k < nn; ++k) {
    const float xk = x[k];
#pragma GCC unroll 8
    for (std::size_t q = 0; q < G; ++q) a[q] += v[q * nn + k] * xk;
  }
#pragma GCC unroll 8
  for (std::uint32_t q = 0; q < G; ++q) reinterpret_cast<V*>(y_out)[q] = a[q];
}
// G consecutive 8-row blocks (block q at p + 8 q n) as 2 G chains of four lanes, rows 0-3 and 4-7
// of each block: the 8-row block where a vector holds four floats (builds without AVX; with G = 2
// in lstm_forward_panels, four independent chains that overlap). Per lane the same operations as
// the template above, in the same order.
template <std::uint32_t G>
IMUCAL_NN_INLINE void panel_gemv_halves(const float* __restrict p, std::uint32_t n,
                                        const float* __restrict x, const float* y_in,
                                        float* y_out) noexcept {
  using V = typename detail::PanelVector<4>::type;
  const V* v[G];
  V a[2 * G];
#pragma GCC unroll 8
  for (std::uint32_t q = 0; q < G; ++q) {
    v[q] = reinterpret_cast<const V*>(p + 8 * q * n);
    a[2 * q] = reinterpret_cast<const V*>(y_in)[2 * q];
    a[2 * q + 1] = reinterpret_cast<const V*>(y_in)[2 * q + 1];
  }
  for (const float* const end = x + n; x != end; ++x) {
    const float xk = *x;
#pragma GCC unroll 8
    for (std::uint32_t q = 0; q < G; ++q) {
      a[2 * q] += v[q][0] * xk;
      a[2 * q + 1] += v[q][1] * xk;
      v[q] += 2;
    }
  }
#pragma GCC unroll 8
  for (std::uint32_t q = 0; q < 2 * G; ++q) reinterpret_cast<V*>(y_out)[q] = a[q];
}
template <>
IMUCAL_NN_INLINE void panel_gemv_block<8, float>(const float* __restrict p, std::uint32_t n,
                                                 const float* __restrict x, const float* y_in,
                                                 float* y_out) noexcept {
#if defined(__AVX__)
  panel_gemv_blocks<8, 1>(p, n, x, y_in, y_out);
#else
  panel_gemv_halves<1>(p, n, x, y_in, y_out);
#endif
}
template <>
IMUCAL_NN_INLINE void panel_gemv_block<4, float>(const float* __restrict p, std::uint32_t n,
                                                 const float* __restrict x, const float* y_in,
                                                 float* y_out) noexcept {
  panel_gemv_blocks<4, 1>(p, n, x, y_in, y_out);
}
#endif

// The last 1-3 rows of a panel-packed matrix (a B-row block, B < 4), summed like gemv_acc's single
// rows: per row four partial sums over the columns k = 0, 1, 2, 3 (mod 4) up to the last multiple
// of 4, the rest into the first, then (a0 + a1) + (a2 + a3).
template <std::uint32_t B, typename T>
inline void panel_gemv_tail(const T* __restrict p, std::uint32_t n, const T* __restrict x,
                            const T* y_in, T* y_out) noexcept {
  T a0[B], a1[B], a2[B], a3[B];
  for (std::uint32_t j = 0; j < B; ++j) {
    a0[j] = y_in[j];
    a1[j] = a2[j] = a3[j] = T(0);
  }
  std::uint32_t k = 0;
  for (; k + 4 <= n; k += 4, p += 4 * B) {
    const T x0 = x[k], x1 = x[k + 1], x2 = x[k + 2], x3 = x[k + 3];
#pragma GCC unroll 4
    for (std::uint32_t j = 0; j < B; ++j) {
      a0[j] += p[j] * x0;
      a1[j] += p[B + j] * x1;
      a2[j] += p[2 * B + j] * x2;
      a3[j] += p[3 * B + j] * x3;
    }
  }
  for (; k < n; ++k, p += B) {
    const T xk = x[k];
#pragma GCC unroll 4
    for (std::uint32_t j = 0; j < B; ++j) a0[j] += p[j] * xk;
  }
  for (std::uint32_t j = 0; j < B; ++j) y_out[j] = (a0[j] + a1[j]) + (a2[j] + a3[j]);
}

#if IMUCAL_NN_PANEL_ASM
// Three rows (a sensor's three axes: the usual output layer), as panel_gemv_tail<3, float>: the
// 12 partial sums in s0-s11 (s3-s11 zeroed by one VLDMIA from kPanelZeros), 4 columns per VLDMIA.
inline constexpr float kPanelZeros[9] = {};
template <>
inline void panel_gemv_tail<3, float>(const float* __restrict p, std::uint32_t n,
                                      const float* __restrict x, const float* y_in,
                                      float* y_out) noexcept {
  std::uint32_t m;
  __asm__ volatile(
      "vldmia %[yi], {s0-s2}\n\t"
      "vldmia %[z], {s3-s11}\n\t"
      "lsrs %[m], %[n], #2\n\t"
      "beq 2f\n"
      "1:\n\t"
      "vldmia %[p]!, {s12-s23}\n\t"
      "vldmia %[x]!, {s24-s27}\n\t"
      "vfma.f32 s0, s12, s24\n\t"
      "vfma.f32 s1, s13, s24\n\t"
      "vfma.f32 s2, s14, s24\n\t"
      "vfma.f32 s3, s15, s25\n\t"
      "vfma.f32 s4, s16, s25\n\t"
      "vfma.f32 s5, s17, s25\n\t"
      "vfma.f32 s6, s18, s26\n\t"
      "vfma.f32 s7, s19, s26\n\t"
      "vfma.f32 s8, s20, s26\n\t"
      "vfma.f32 s9, s21, s27\n\t"
      "vfma.f32 s10, s22, s27\n\t"
      "vfma.f32 s11, s23, s27\n\t"
      "subs %[m], %[m], #1\n\t"
      "bne 1b\n"
      "2:\n\t"
      "ands %[m], %[n], #3\n\t"
      "beq 4f\n"
      "3:\n\t"
      "vldmia %[p]!, {s12-s14}\n\t"
      "vldmia %[x]!, {s24}\n\t"
      "vfma.f32 s0, s12, s24\n\t"
      "vfma.f32 s1, s13, s24\n\t"
      "vfma.f32 s2, s14, s24\n\t"
      "subs %[m], %[m], #1\n\t"
      "bne 3b\n"
      "4:\n\t"
      "vadd.f32 s0, s0, s3\n\t"
      "vadd.f32 s1, s1, s4\n\t"
      "vadd.f32 s2, s2, s5\n\t"
      "vadd.f32 s6, s6, s9\n\t"
      "vadd.f32 s7, s7, s10\n\t"
      "vadd.f32 s8, s8, s11\n\t"
      "vadd.f32 s0, s0, s6\n\t"
      "vadd.f32 s1, s1, s7\n\t"
      "vadd.f32 s2, s2, s8\n\t"
      "vstmia %[yo], {s0-s2}"
      : [p] "+r"(p), [x] "+r"(x), [m] "=&r"(m)
      : [n] "r"(n), [yi] "r"(y_in), [yo] "r"(y_out), [z] "r"(kPanelZeros)
      : "s0", "s1", "s2", "s3", "s4", "s5", "s6", "s7", "s8", "s9", "s10", "s11", "s12", "s13",
        "s14", "s15", "s16", "s17", "s18", "s19", "s20", "s21", "s22", "s23", "s24", "s25", "s26",
        "s27", "cc", "memory");
}
#endif

// The 8-row blocks of a panel-packed matrix from row r on (r a multiple of 8): the M4F's one
// routine for them all (float), else panel_gemv_block<8> each. Returns the first row after them.
template <typename T>
IMUCAL_NN_INLINE std::uint32_t panel_gemv_rows8(const T* w, std::uint32_t n, const T* x,
                                                const T* y_in, T* y_out, std::uint32_t rows,
                                                std::uint32_t r) noexcept {
#if IMUCAL_NN_PANEL_ASM
  if constexpr (std::is_same_v<T, float>) {
    if (r + 8 <= rows) panel_gemv_blocks8(w + r * n, n, x, y_in + r, y_out + r, (rows - r) / 8);
    return r + (rows - r) / 8 * 8;
  }
#endif
  for (; r + 8 <= rows; r += 8) panel_gemv_block<8>(w + r * n, n, x, y_in + r, y_out + r);
  return r;
}

// y_out = y_in + W x over a whole panel-packed rows x n matrix (y_in may be y_out).
template <typename T>
inline void panel_gemv(const T* w, std::uint32_t n, std::uint32_t rows, const T* x, const T* y_in,
                       T* y_out) noexcept {
  std::uint32_t r = 0;
#if IMUCAL_NN_VECTOR_EXT && defined(__AVX__)
  if constexpr (std::is_same_v<T, float>) {
    for (; r + 32 <= rows; r += 32) panel_gemv_blocks<8, 4>(w + r * n, n, x, y_in + r, y_out + r);
  }
#endif
  r = panel_gemv_rows8(w, n, x, y_in, y_out, rows, r);
  if (r + 4 <= rows) {
    panel_gemv_block<4>(w + r * n, n, x, y_in + r, y_out + r);
    r += 4;
  }
  switch (rows - r) {
    case 3: panel_gemv_tail<3>(w + r * n, n, x, y_in + r, y_out + r); break;
    case 2: panel_gemv_tail<2>(w + r * n, n, x, y_in + r, y_out + r); break;
    case 1: panel_gemv_tail<1>(w + r * n, n, x, y_in + r, y_out + r); break;
    default: break;
  }
}

// dense_forward on panel-packed weights.
template <typename T, typename Act>
inline void dense_forward_panels(const T* w, const T* b, std::uint32_t in, std::uint32_t out,
                                 Activation act, const T* x, T* y) noexcept {
  panel_gemv(w, in, out, x, b, y);
  activate_all<T, Act>(act, y, out);
}

// In place, before packing: rows i, f and o (the sigmoid gates: rows [0, 2H) and [3H, 4H)) of a
// row-major 4H x n LSTM matrix, or of its 4H bias (n = 1), times 1/2. The panel kernels then sum
// z/2 = W/2 x + W_hh/2 h + b/2 for those gates, which is z/2 bit for bit (a power of two commutes
// with every rounding; only subnormal weights, below 1.2e-38, lose their last bit), and the cell
// skips three multiplications per unit (lstm_cell kHalved). Call once per matrix.
template <typename T>
inline void halve_sigmoid_gate_rows(T* w, std::uint32_t hidden, std::uint32_t n) noexcept {
  for (std::uint32_t r = 0; r < 4 * hidden; ++r) {
    if (r >= 2 * hidden && r < 3 * hidden) continue;  // g: tanh(z_g) takes z itself
    for (std::uint32_t k = 0; k < n; ++k) w[r * n + k] *= T(0.5);
  }
}

// In place: w[i] times 1/2 for i < count, exact (but for subnormal weights, below 1.2e-38, which
// lose their last bit): in the panel path the weights that read an LSTM's h, which holds 2 h
// there (lstm_cell kHalved): its own W_hh and the next layer's input weights (pack_network).
template <typename T>
inline void halve_all(T* w, std::uint32_t count) noexcept {
  for (std::uint32_t i = 0; i < count; ++i) w[i] *= T(0.5);
}

// The order of an LSTM layer's gate rows in the panel path: unit-interleaved (i, f, g, o of unit 0,
// then of unit 1, ...: interleave_gate_rows) where kInterleavedGates, the M4F, whose cell then
// loads a unit's four sums with one VLDMIA; else the blob's gate blocks i, f, g, o of H rows each,
// whose consecutive units the cell's vectors take (x86). A permutation of rows: every sum is
// the same bit for bit.
inline constexpr bool kInterleavedGates = IMUCAL_NN_PANEL_ASM != 0;

// In place: the rows of a row-major 4H x n LSTM matrix (or of its bias, n = 1), gate blocks i, f,
// g, o of H rows each, become unit-interleaved: row 4 j + q takes row q H + j. Each cycle of the
// permutation is moved once, from its smallest row, through one row of scratch (n elements, not
// overlapping w). Call once per matrix, after halve_sigmoid_gate_rows, before packing.
template <typename T>
inline void interleave_gate_rows(T* w, std::uint32_t hidden, std::uint32_t n, T* scratch) noexcept {
  const std::uint32_t rows = 4 * hidden;
  const auto src = [hidden](std::uint32_t d) { return (d % 4) * hidden + d / 4; };
  const auto copy_row = [n](const T* from, T* to) {
    for (std::uint32_t k = 0; k < n; ++k) to[k] = from[k];
  };
  for (std::uint32_t s = 0; s < rows; ++s) {
    std::uint32_t d = src(s);
    while (d > s) d = src(d);
    if (d != s) continue;  // a smaller row leads this cycle: moved already
    copy_row(w + s * n, scratch);
    std::uint32_t cur = s;
    for (std::uint32_t next = src(cur); next != s; next = src(cur)) {
      copy_row(w + next * n, w + cur * n);
      cur = next;
    }
    copy_row(scratch, w + cur * n);
  }
}

// In place: an LSTM layer's W_ih (rows x n1, row-major) and, right after it, its W_hh (rows x n2,
// row-major) become the panels of the one matrix [W_ih | W_hh] (rows x (n1 + n2)): block r at
// r (n1 + n2), its n1 columns of W_ih first, then the n2 of W_hh, each B floats (pack_panels'
// layout with n = n1 + n2). lstm_forward_panels multiplies it by [x; h] held contiguous: one block
// pass over both matrices, in the order the row-major kernels sum (x's columns, then h's). Block by
// block: W_hh's b rows to scratch, the rest of W_ih b n2 floats to the right (into the space they
// leave), both blocks' columns into place; O(rows^2 n1 / 16) moves in all. scratch:
// panel_rows(rows) x max(n1, n2) elements, not overlapping w. Call once per layer.
template <typename T>
inline void pack_lstm_panels(T* w, std::uint32_t rows, std::uint32_t n1, std::uint32_t n2,
                             T* scratch) noexcept {
  const std::uint32_t n = n1 + n2;
  for (std::uint32_t r = 0; r < rows;) {
    const std::uint32_t b = panel_rows(rows - r);
    // Here: blocks before r done; W_ih rows r.. from w + r n, W_hh rows r.. right after them.
    T* const blk = w + r * n;
    const T* const hh = w + rows * n1 + r * n2;
    for (std::uint32_t i = 0; i < b * n2; ++i) scratch[i] = hh[i];
    T* const src = blk + b * n1;
    T* const dst = src + b * n2;
    for (std::uint32_t i = (rows - r - b) * n1; i-- > 0;)
      dst[i] = src[i];  // overlap: from the back
    for (std::uint32_t j = 0; j < b; ++j) {
      for (std::uint32_t k = 0; k < n2; ++k) src[k * b + j] = scratch[j * n2 + k];
    }
    for (std::uint32_t i = 0; i < b * n1; ++i) scratch[i] = blk[i];
    for (std::uint32_t j = 0; j < b; ++j) {
      for (std::uint32_t k = 0; k < n1; ++k) blk[k * b + j] = scratch[j * n1 + k];
    }
    r += b;
  }
}

// lstm_forward on the panels of [W_ih | W_hh] (pack_lstm_panels; 4H rows: blocks of 8, and one of 4
// when H is odd) whose sigmoid-gate rows, and those of the bias, were halved
// (halve_sigmoid_gate_rows). xh: x (in floats) then h (hidden floats), contiguous; h_out and c_out
// must not overlap xh or c.
template <typename T, typename Act, bool kInterleaved = kInterleavedGates>
inline void lstm_forward_panels(const T* w, const T* bias, std::uint32_t in, std::uint32_t hidden,
                                const T* xh, const T* c, T* h_out, T* c_out, T* gates) noexcept {
  const std::uint32_t rows = 4 * hidden, n = in + hidden;
  std::uint32_t r = 0;
#if IMUCAL_NN_VECTOR_EXT && defined(__AVX__)
  if constexpr (std::is_same_v<T, float>) {
    for (; r + 64 <= rows; r += 64) panel_gemv_blocks<8, 8>(w + r * n, n, xh, bias + r, gates + r);
    for (; r + 32 <= rows; r += 32) panel_gemv_blocks<8, 4>(w + r * n, n, xh, bias + r, gates + r);
  }
#endif
#if IMUCAL_NN_VECTOR_EXT && !defined(__AVX__)
  if constexpr (std::is_same_v<T, float>) {
    for (; r + 16 <= rows; r += 16) panel_gemv_halves<2>(w + r * n, n, xh, bias + r, gates + r);
  }
#endif
  r = panel_gemv_rows8(w, n, xh, bias, gates, rows, r);
  if (r < rows) panel_gemv_block<4>(w + r * n, n, xh, bias + r, gates + r);  // rows: 4 H
  lstm_cell<T, Act, true, kInterleaved>(gates, c, hidden, h_out, c_out);
}

// f(width) with the width as a compile-time constant (std::integral_constant, which converts to
// std::uint32_t) for the widths models use most, 8, 16 and 32, where IMUCAL_NN_WIDTH_KERNELS, so a
// kernel inlined into f has its row-block and vector loops unrolled; else (and for other widths)
// f(n) at run time. The kernels run the same operations in the same order either way: the same
// bits.
// The lambdas given to with_width are forced inline too (as calls the M4F paid 2 instructions a
// sample and 8 bytes of stack for their captures).
#define IMUCAL_NN_LAMBDA_INLINE __attribute__((always_inline))
template <typename F>
IMUCAL_NN_INLINE void with_width(std::uint32_t n, F&& f) noexcept {
#if IMUCAL_NN_WIDTH_KERNELS
  switch (n) {
    case 8: return f(std::integral_constant<std::uint32_t, 8>{});
    case 16: return f(std::integral_constant<std::uint32_t, 16>{});
    case 32: return f(std::integral_constant<std::uint32_t, 32>{});
    default: break;
  }
#endif
  f(n);
}

}  // namespace imucal::nn
