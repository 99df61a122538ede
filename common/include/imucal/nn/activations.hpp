// Activation functions of the network kernels, written once for every scalar type (double on the
// host's reference path, float on the target). Two policies, chosen at compile time:
//
//   FastActivations (the target runtime's default, on the Cortex-M4F and on x86)
//                                            tanh: a [9/6] rational, x P(x^2) / Q(x^2), +-1
//                                            from |x| = 7.75; sigmoid(x) = 1/2 + tanh(x/2) / 2
//                                            with the 1/2 folded into the coefficients
//   ExactActivations (-DIMUCAL_FAST_ACTIVATIONS=0; always the host's double reference path)
//                                            tanh(x) = std::tanh(x)               (tanhf)
//                                            sigmoid(x) = 1 / (1 + std::exp(-x))  (expf)
//
// Error bound of FastActivations in float against libm (std::tanh / 1/(1+std::exp(-x)) in
// double, rounded to float), over the whole float range, evaluated with or without fused
// multiply-adds (tests/unit/nn_activation_test.cpp on a strided sweep plus the worst intervals;
// `nn_bench --activations` on all 2^32 patterns: tanh 4.17e-7 absolute, 4.8e-7 relative,
// sigmoid 2.38e-7, both with x86 mul+add and with -mfma):
//   tanh:    |fast - libm| <= 5e-7 absolute for every float x, and <= 5e-7 relative for |x| <= 7.9
//   sigmoid: |fast - libm| <= 2.5e-7 absolute for every float x
// NaN in gives NaN out for both policies, +-inf gives the limits, and the results never leave
// [-1, 1] / [0, 1]. Cost on the Cortex-M4F: ~18 instructions for tanh, ~19 for sigmoid (one
// compare, 11 arithmetic instructions for P and Q in power form with the coefficients in registers,
// one VDIV), against ~60-90 for newlib's tanhf / expf. In the LSTM cell (kernels.hpp lstm_cell)
// the sigmoids run as (1 + tanh(z/2)) / 2 on tanh's coefficients, four gates per range check.
#pragma once

#include <cmath>

#define IMUCAL_ACT_INLINE inline __attribute__((always_inline))

namespace imucal::nn {

struct ExactActivations {
  static constexpr bool kRationalTanh =
      false;  // kernels.hpp lstm_cell: sigmoid and tanh as written
  template <typename T>
  static T tanh(T x) noexcept {
    return std::tanh(x);
  }
  template <typename T>
  static T sigmoid(T x) noexcept {
    return T(1) / (T(1) + std::exp(-x));
  }
};

namespace detail {
// tanh(x) ~ x P(x^2) / Q(x^2), P of degree 4, Q of degree 3 (a [9/6] rational), P(0) = Q(0) = 1 so
// that tanh'(0) = 1 exactly: a near-minimax fit of the absolute error on [0, 7.75] (Lawson-
// weighted least squares on 4000 Chebyshev nodes, long double: 1.62e-7 before rounding to float).
// From |x| = 7.75 on the result is +-1 (1 - tanh(7.75) = 3.7e-7); the cut is where the float
// evaluation, fused or not, stays inside [-1, 1] (at 8 it rounds to 1 + 2^-23 at a few x).
inline constexpr double kTanhP[5] = {1.0, 1.27330178397979050e-01, 2.71760279820545037e-03,
                                     7.32418035761034412e-06, -6.43974872813752875e-09};
inline constexpr double kTanhQ[4] = {1.0, 4.60662326738424823e-01, 2.29401561049239146e-02,
                                     1.99485878669200706e-04};
// Evaluated with Q monic (P and Q divided by Q's leading coefficient): Q's leading term is t^3.
// For the sigmoid, 1/2 tanh(x/2) = x Ps(x^2) / Qs(x^2) with Ps(t) = 16 P(t/4) / q3,
// Qs(t) = 64 Q(t/4) / q3 (monic again): the same rational, the argument's scaling folded in.
inline constexpr double kTanhScale = 1.0 / kTanhQ[3];
inline constexpr double kSigScale = 64.0 / kTanhQ[3];
// fast_tanh's rational holds for t = x^2 below this (|x| < 7.75), +-1 from there.
inline constexpr double kTanhLimitSquared = 60.0625;

// Both: t = x^2; if !(t >= bound) the rational (NaN goes this way and stays NaN), else the limit.
// One comparison on t (no clamping of x), one division. P and Q are evaluated in power form on the
// shared powers t^2, t^3, t^4, not by Horner: with the coefficients held in registers every term is
// one multiply-add that leaves its coefficient intact (a Horner step overwrites its accumulator, so
// on the Cortex-M4F each costs a copy of the coefficient and a VFMA): 3 + 5 + 3 arithmetic
// instructions for P and Q against 14. Q is monic, so its leading term is the power t^3 itself.
// T may be a vector of the compiler's vector extension (kernels.hpp lstm_cell_vector).
template <typename T, typename C>
IMUCAL_ACT_INLINE T tanh_rational(T x, T t, const C (&c)[8]) noexcept {
  const T t2 = t * t;
  const T t3 = t2 * t;
  const T t4 = t2 * t2;
  T p = t4 * c[4];
  p = t3 * c[3] + p;
  p = t2 * c[2] + p;
  p = t * c[1] + p;
  p = p + c[0];
  T q = t2 * c[7] + t3;
  q = t * c[6] + q;
  q = q + c[5];
  return x * (p / q);  // p / q == 1 exactly at t == 0: tiny and subnormal x come back as x
}

// The coefficients of fast_tanh (P then Q's three lower ones) and of fast_sigmoid, in T.
template <typename T>
struct RationalCoefficients {
  static constexpr double s = kTanhScale;
  static constexpr double g = kSigScale;
  static constexpr T tanh_c[8] = {T(kTanhP[0] * s), T(kTanhP[1] * s), T(kTanhP[2] * s),
                                  T(kTanhP[3] * s), T(kTanhP[4] * s), T(kTanhQ[0] * s),
                                  T(kTanhQ[1] * s), T(kTanhQ[2] * s)};
  static constexpr T sigmoid_c[8] = {T(kTanhP[0] * g / 4.0),    T(kTanhP[1] * g / 16.0),
                                     T(kTanhP[2] * g / 64.0),   T(kTanhP[3] * g / 256.0),
                                     T(kTanhP[4] * g / 1024.0), T(kTanhQ[0] * g),
                                     T(kTanhQ[1] * g / 4.0),    T(kTanhQ[2] * g / 16.0)};
};
}  // namespace detail

template <typename T>
IMUCAL_ACT_INLINE T fast_tanh(T x) noexcept {
  const T t = x * x;
  if (__builtin_expect(!(t >= T(detail::kTanhLimitSquared)),
                       1)) {  // |x| < 7.75: the usual case, laid out first
    return detail::tanh_rational(x, t, detail::RationalCoefficients<T>::tanh_c);
  }
  return x > T(0) ? T(1) : T(-1);
}

// sigmoid(x) = 1/2 + tanh(x/2) / 2, the same rational as fast_tanh with x/2 folded into it.
template <typename T>
IMUCAL_ACT_INLINE T fast_sigmoid(T x) noexcept {
  const T t = x * x;
  if (__builtin_expect(!(t >= T(240.25)), 1)) {  // |x| < 15.5
    return T(0.5) + detail::tanh_rational(x, t, detail::RationalCoefficients<T>::sigmoid_c);
  }
  return x > T(0) ? T(1) : T(0);
}

struct FastActivations {
  static constexpr bool kRationalTanh = true;  // kernels.hpp lstm_cell: every gate on tanh_rational
  template <typename T>
  static T tanh(T x) noexcept {
    return fast_tanh(x);
  }
  template <typename T>
  static T sigmoid(T x) noexcept {
    return fast_sigmoid(x);
  }
};

// The target runtime's policy (the host's reference path always uses ExactActivations): fast
// everywhere, so x86 (`imucal apply`, the hardware-in-loop tests) runs the firmware's arithmetic;
// -DIMUCAL_FAST_ACTIVATIONS=0 chooses libm. The golden test
// (tests/functional/nn_golden_cli_test.cpp) measures an output against the size of its summands
// (corrected + network residual): at step 1728 an output is a -7e-5 difference of ~1e-3 terms,
// where a plain relative error would ask for libm-level (< 1 ulp) activations, not for a correct
// network.
#if defined(IMUCAL_FAST_ACTIVATIONS) && !IMUCAL_FAST_ACTIVATIONS
#define IMUCAL_NN_FAST_ACTIVATIONS 0
#else
#define IMUCAL_NN_FAST_ACTIVATIONS 1
#endif
#if IMUCAL_NN_FAST_ACTIVATIONS
using TargetActivations = FastActivations;
inline constexpr bool kFastActivations = true;
#else
using TargetActivations = ExactActivations;
inline constexpr bool kFastActivations = false;
#endif

}  // namespace imucal::nn
