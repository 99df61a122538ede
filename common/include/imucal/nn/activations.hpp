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
// [-1, 1] / [0, 1]. Cost on the Cortex-M4F: ~19 instructions for tanh, ~20 for sigmoid (one
// compare, 7 Horner steps, one VDIV), against ~60-90 for newlib's tanhf / expf.
#pragma once

#include <cmath>

namespace imucal::nn {

struct ExactActivations {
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
// Evaluated with Q monic (P and Q divided by Q's leading coefficient): Q's first Horner step is
// an addition. For the sigmoid, 1/2 tanh(x/2) = x Ps(x^2) / Qs(x^2) with Ps(t) = 16 P(t/4) / q3,
// Qs(t) = 64 Q(t/4) / q3 (monic again): the same rational, the argument's scaling folded in.
inline constexpr double kTanhScale = 1.0 / kTanhQ[3];
inline constexpr double kSigScale = 64.0 / kTanhQ[3];
}  // namespace detail

// Both: t = x^2; if !(t >= bound) the rational (NaN goes this way and stays NaN), else the limit.
// One comparison on t (no clamping of x), 4 + 3 Horner steps, one division.
template <typename T>
inline T fast_tanh(T x) noexcept {
  using namespace detail;
  constexpr double s = kTanhScale;
  const T t = x * x;
  if (__builtin_expect(!(t >= T(60.0625)), 1)) {  // |x| < 7.75: the usual case, laid out first
    T p = t * T(kTanhP[4] * s) + T(kTanhP[3] * s);
    p = t * p + T(kTanhP[2] * s);
    p = t * p + T(kTanhP[1] * s);
    p = t * p + T(kTanhP[0] * s);
    T q = t + T(kTanhQ[2] * s);
    q = t * q + T(kTanhQ[1] * s);
    q = t * q + T(kTanhQ[0] * s);
    return x * (p / q);  // p / q == 1 exactly at t == 0: tiny and subnormal x come back as x
  }
  return x > T(0) ? T(1) : T(-1);
}

// sigmoid(x) = 1/2 + tanh(x/2) / 2, the same rational as fast_tanh with x/2 folded into it.
template <typename T>
inline T fast_sigmoid(T x) noexcept {
  using namespace detail;
  constexpr double s = kSigScale;
  const T t = x * x;
  if (__builtin_expect(!(t >= T(240.25)), 1)) {  // |x| < 15.5
    T p = t * T(kTanhP[4] * s / 1024.0) + T(kTanhP[3] * s / 256.0);
    p = t * p + T(kTanhP[2] * s / 64.0);
    p = t * p + T(kTanhP[1] * s / 16.0);
    p = t * p + T(kTanhP[0] * s / 4.0);
    T q = t + T(kTanhQ[2] * s / 16.0);
    q = t * q + T(kTanhQ[1] * s / 4.0);
    q = t * q + T(kTanhQ[0] * s);
    return T(0.5) + x * (p / q);
  }
  return x > T(0) ? T(1) : T(0);
}

struct FastActivations {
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
