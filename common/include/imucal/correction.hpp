// The per-sample order of operations, defined and numbered once (DESIGN note 2; docs/nn-runtime.md
// lists the same steps), and the classical model's forward direction beside its inverse:
//   1. classical correction, Eq. 2.13 then 2.14 (the inverse of Eq. 2.11/2.12, error_model.hpp):
//        f = M_a^-1 (f_hat - b_a),   w = M_g^-1 (w_hat - b_g - G f)   (G f only with g-sensitivity)
//      with temperature terms of degree N >= 1 (temperature.hpp; dT = clamp(T) - T_ref, deg C):
//        f = M_a^-1 Q_a((f_hat - b_a - beta_a(dT)) .* (1 + kappa_a(dT)))
//        w = M_g^-1 (Q_g((w_hat - b_g - beta_g(dT)) .* (1 + kappa_g(dT))) - G f)
//      Q per axis the inverse of d = u + q u^2 (quad_inverse: two fixed-point steps, error
//      4 q^3 d^4; the identity when q = 0)
//      which is the line above, bit for bit, when N = 0
//   when the model has a network (nn/network.hpp, nn/kernels.hpp):
//   2. pick `inputs` from the corrected sample (gx gy gz ax ay az temp), u = (x - mean) / std
//   3. the layers in list order, LSTM state (h, c) carried from sample to sample until reset
//   4. y = v * output_std + output_mean
//   5. residual: named outputs = corrected + y; replace: = y
// correct_sample() below is the whole per-sample path, flags included; the target runtime calls it
// in float, the host's reference forward pass (host/src/reference/forward_pass.hpp) in double. The
// host's other users of step 1 call correct_classical() in double, and the simulator's linear part
// is forward_classical() (true -> measured, Eq. 2.11/2.12), on the same M, b, G (ClassicalModel;
// host/src/model/classical_params.hpp fills it from a host Calibration). Units: the calibration's.
// The matrix inverses, 1/std and b_ih + b_hh are computed once at load, never per sample.
//
// Flags and state: a sample with non-finite gyro or accel input, or non-finite temp while the
// network reads temp, skips the network: its outputs are NaN and the state is untouched. A
// saturated sample runs the network on the current state (outputs as usual) but, like every
// flagged sample (status.h), does not advance the state. Temperature terms: a temp outside the
// fitted range is clipped to it (IMUCAL_SAMPLE_TEMP_CLIPPED, advisory: alone it still advances the
// state); a non-finite temp is taken as T_ref (IMUCAL_SAMPLE_TEMP_NON_FINITE, state not advanced).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

#include "imucal/error_model.hpp"
#include "imucal/nn/network.hpp"
#include "imucal/status.h"
#include "imucal/temperature.hpp"

namespace imucal {

// The classical model as a calibration states it (Eq. 2.11/2.12): M and b of each sensor and the
// gyro's g-sensitivity G (rad/s per m/s^2), 3x3 row-major. use_g_sens: G is not all zero.
template <typename T>
struct ClassicalModel {
  T accel_bias[3];
  T accel_matrix[9];  // M_a
  T gyro_bias[3];
  T gyro_matrix[9];  // M_g
  T gyro_g_sens[9];
  bool use_g_sens;
};

// Step 1 prepared: the same layout with M^-1 in place of M (ClassicalParams), and with the
// temperature terms (CorrectionParams; temperature.hpp, degree 0 unless set after
// make_correction_params). The target runtime keeps the temperature terms apart (in its arena,
// only when the blob has them) and calls the overloads that take them separately.
template <typename T>
struct ClassicalParams {
  T accel_bias[3];
  T accel_inv[9];  // M_a^-1
  T gyro_bias[3];
  T gyro_inv[9];  // M_g^-1
  T gyro_g_sens[9];
  bool use_g_sens;
};

template <typename T>
struct CorrectionParams : ClassicalParams<T> {
  TemperatureTerms<T> temp;
};

// Fills the inverses from M; false when either M is singular.
template <typename T, typename S>
inline bool make_classical_params(const S accel_m[9], const S accel_b[3], const S gyro_m[9],
                                  const S gyro_b[3], const S g_sens[9],
                                  ClassicalParams<T>& p) noexcept {
  double am[9], gm[9], ai[9], gi[9];
  bool any_g = false;
  for (int i = 0; i < 9; ++i) {
    am[i] = static_cast<double>(accel_m[i]);
    gm[i] = static_cast<double>(gyro_m[i]);
    p.gyro_g_sens[i] = static_cast<T>(g_sens[i]);
    any_g = any_g || g_sens[i] != S(0);
  }
  // Inverses in double whatever T is, then rounded once: the best T-precision M^-1.
  if (!mat3_inverse_f64(am, ai, 1e-12) || !mat3_inverse_f64(gm, gi, 1e-12)) return false;
  for (int i = 0; i < 9; ++i) {
    p.accel_inv[i] = static_cast<T>(ai[i]);
    p.gyro_inv[i] = static_cast<T>(gi[i]);
  }
  for (int i = 0; i < 3; ++i) {
    p.accel_bias[i] = static_cast<T>(accel_b[i]);
    p.gyro_bias[i] = static_cast<T>(gyro_b[i]);
  }
  p.use_g_sens = any_g;
  return true;
}

// The same, and no temperature terms.
template <typename T, typename S>
inline bool make_correction_params(const S accel_m[9], const S accel_b[3], const S gyro_m[9],
                                   const S gyro_b[3], const S g_sens[9],
                                   CorrectionParams<T>& p) noexcept {
  p.temp = TemperatureTerms<T>{};
  return make_classical_params(accel_m, accel_b, gyro_m, gyro_b, g_sens, p);
}

// The same from a ClassicalModel.
template <typename T, typename S>
inline bool make_correction_params(const ClassicalModel<S>& m, CorrectionParams<T>& p) noexcept {
  return make_correction_params(m.accel_matrix, m.accel_bias, m.gyro_matrix, m.gyro_bias,
                                m.gyro_g_sens, p);
}

// Step 1 without temperature terms (Eq. 2.13/2.14): measured gyro/accel in, corrected out (units
// of the calibration). Each output may be its own input (in place). Ignores p.temp: for a
// calibration with temperature terms it is the correction at T_ref; use the overload with temp.
template <typename T>
inline void correct_classical(const ClassicalParams<T>& p, const T gyro_meas[3],
                              const T accel_meas[3], T gyro_out[3], T accel_out[3]) noexcept {
  sensor_inverse(p.accel_inv, p.accel_bias, accel_meas, accel_out);
  sensor_inverse(p.gyro_inv, p.gyro_bias, gyro_meas, gyro_out,
                 p.use_g_sens ? p.gyro_g_sens : nullptr, accel_out);
}

// Step 1 with the sample's temperature (deg C): the overload above when t is null or its degree
// is 0 (flags 0, temp unread), else the temperature-compensated form of the header. Returns
// IMUCAL_SAMPLE_TEMP_CLIPPED / IMUCAL_SAMPLE_TEMP_NON_FINITE (temperature.hpp) or 0. In place as
// above.
template <typename T>
inline std::uint32_t correct_classical(const ClassicalParams<T>& p, const TemperatureTerms<T>* tp,
                                       const T gyro_meas[3], const T accel_meas[3], T temp,
                                       T gyro_out[3], T accel_out[3]) noexcept {
  if (tp == nullptr || tp->degree == 0) {
    correct_classical(p, gyro_meas, accel_meas, gyro_out, accel_out);
    return IMUCAL_SAMPLE_OK;
  }
  const TemperatureTerms<T>& t = *tp;
  T dT;
  const std::uint32_t flags = temp_offset(t, temp, dT);
  T da[3], dg[3];
  temp_compensate(t.accel_bias, t.accel_scale, dT, p.accel_bias, accel_meas, da);
  temp_compensate(t.gyro_bias, t.gyro_scale, dT, p.gyro_bias, gyro_meas, dg);
  for (int i = 0; i < 3; ++i) {
    da[i] = quad_inverse(t.accel_quad[i], da[i]);
    dg[i] = quad_inverse(t.gyro_quad[i], dg[i]);
  }
  mat3_mul_vec(p.accel_inv, da, accel_out);
  if (p.use_g_sens) {
    T gf[3];
    mat3_mul_vec(p.gyro_g_sens, accel_out, gf);
    for (int i = 0; i < 3; ++i) dg[i] -= gf[i];
  }
  mat3_mul_vec(p.gyro_inv, dg, gyro_out);
  return flags;
}

// The same with the terms of p.temp.
template <typename T>
inline std::uint32_t correct_classical(const CorrectionParams<T>& p, const T gyro_meas[3],
                                       const T accel_meas[3], T temp, T gyro_out[3],
                                       T accel_out[3]) noexcept {
  return correct_classical(static_cast<const ClassicalParams<T>&>(p), &p.temp, gyro_meas,
                           accel_meas, temp, gyro_out, accel_out);
}

// The forward model step 1 inverts, true -> measured: f_hat = M_a f + b_a, w_hat = M_g w + G f +
// b_g (G f only when use_g_sens). Outputs must not alias the inputs.
template <typename T>
inline void forward_classical(const ClassicalModel<T>& m, const T gyro_true[3],
                              const T accel_true[3], T gyro_out[3], T accel_out[3]) noexcept {
  sensor_forward(m.gyro_matrix, m.gyro_bias, gyro_true, gyro_out,
                 m.use_g_sens ? m.gyro_g_sens : nullptr, accel_true);
  sensor_forward(m.accel_matrix, m.accel_bias, accel_true, accel_out);
}

// Steps 2-5 on a corrected sample s (gx gy gz ax ay az temp, in place): the network's named
// outputs replaced by corrected + y (residual) or y (replace). commit: advance the LSTM state.
// Plan, State: nn::NetworkParams / nn::NetworkState or the target runtime's arena forms (the same
// members, network.hpp).
template <typename T, typename Act, typename Plan, typename State>
inline void correct_network(const Plan& p, const T* weights, State& st, T s[nn::kSampleChannels],
                            bool commit) noexcept {
  const T* v = nn::network_forward<T, Act>(p, weights, st, s);
  // Steps 4 and 5 in one pass: y = v * output_std + output_mean, then corrected + y or y.
  if (p.mode == NnMode::kResidual) {
    for (std::uint32_t o = 0; o < p.n_outputs; ++o) {
      T& out = s[p.output_channel[o]];
      out = out + (v[o] * p.output_std[o] + p.output_mean[o]);
    }
  } else {
    for (std::uint32_t o = 0; o < p.n_outputs; ++o) {
      s[p.output_channel[o]] = v[o] * p.output_std[o] + p.output_mean[o];
    }
  }
  if (commit) st.commit();
}

template <typename T>
struct SampleLimits {
  T gyro_range = T(0);  // 0: no saturation check
  T accel_range = T(0);
};

// isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]) in one comparison: x * 0 is +-0 for every
// finite x and NaN for +-inf and NaN, so the sum is (+-)0 exactly when all three are finite
// (IEEE 754 arithmetic: the build never uses -ffast-math / -ffinite-math-only, under which the
// compiler could fold x * 0). On the Cortex-M4F 6 instructions for the three, against 15.
template <typename T>
inline bool all_finite3(const T v[3]) noexcept {
  const T zero = T(0);
  return (v[0] * zero + v[1] * zero) + v[2] * zero == zero;
}
#if defined(__arm__) && defined(__ARM_FP) && (__ARM_FP & 4) && defined(__ARM_ARCH_7EM__)
// The Cortex-M4F (float): the same sum as GCC compiles the template (fma(v0, 0, v1 0) + v2 0,
// fused), with the three components loaded by one VLDMIA: 4 instructions a sensor instead of 6.
template <>
inline bool all_finite3<float>(const float v[3]) noexcept {
  const float zero = 0.0f;
  float sum;
  __asm__(
      "vldmia %[v], {s13-s15}\n\t"
      "vmul.f32 %[s], s14, %[z]\n\t"
      "vfma.f32 %[s], s13, %[z]\n\t"
      "vfma.f32 %[s], s15, %[z]"
      : [s] "=&t"(sum)
      : [v] "r"(v), [z] "t"(zero), "m"(*reinterpret_cast<const float(*)[3]>(v))
      : "s13", "s14", "s15");
  return sum == zero;
}
#endif

// One sensor's input flags: non_finite when a component is NaN/inf, else saturated when range > 0
// and some |component| >= range, else 0.
template <typename T>
inline std::uint32_t input_flags(const T v[3], T range, std::uint32_t non_finite,
                                 std::uint32_t saturated) noexcept {
  using std::fabs;
  if (!all_finite3(v)) return non_finite;
  if (range > T(0) && (fabs(v[0]) >= range || fabs(v[1]) >= range || fabs(v[2]) >= range)) {
    return saturated;
  }
  return IMUCAL_SAMPLE_OK;
}

// The whole per-sample path: flags, step 1 (temperature terms t, nullptr: none), then 2-5 when
// net.mode != kNone. Returns the IMUCAL_SAMPLE_* flags. Runs blind: everything was validated when
// p, t and net were made. Plan, State as correct_network. The input flags and step 1 of
// correct_sample (all of it for a model without a network).
template <typename T>
inline std::uint32_t correct_sample_classical(const ClassicalParams<T>& p,
                                              const TemperatureTerms<T>* t,
                                              const SampleLimits<T>& lim, const T gyro_in[3],
                                              const T accel_in[3], T temp, T gyro_out[3],
                                              T accel_out[3]) noexcept {
  const T nan = std::numeric_limits<T>::quiet_NaN();
  std::uint32_t flags = input_flags(gyro_in, lim.gyro_range, IMUCAL_SAMPLE_GYRO_NON_FINITE,
                                    IMUCAL_SAMPLE_GYRO_SATURATED) |
                        input_flags(accel_in, lim.accel_range, IMUCAL_SAMPLE_ACCEL_NON_FINITE,
                                    IMUCAL_SAMPLE_ACCEL_SATURATED);
  const bool gyro_ok = (flags & IMUCAL_SAMPLE_GYRO_NON_FINITE) == 0;
  const bool accel_ok = (flags & IMUCAL_SAMPLE_ACCEL_NON_FINITE) == 0;
  flags |= correct_classical(p, t, gyro_in, accel_in, temp, gyro_out, accel_out);
  if (!accel_ok) {
    for (int i = 0; i < 3; ++i) accel_out[i] = nan;
    if (p.use_g_sens) {
      for (int i = 0; i < 3; ++i) gyro_out[i] = nan;
    }
  }
  if (!gyro_ok) {
    for (int i = 0; i < 3; ++i) gyro_out[i] = nan;
  }
  return flags;
}

template <typename T, typename Act, typename Plan, typename State>
inline std::uint32_t correct_sample(const ClassicalParams<T>& p, const TemperatureTerms<T>* t,
                                    const SampleLimits<T>& lim, const Plan& net, const T* weights,
                                    State& st, const T gyro_in[3], const T accel_in[3], T temp,
                                    T gyro_out[3], T accel_out[3]) noexcept {
  using std::isfinite;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  if (net.mode == NnMode::kNone) {
    return correct_sample_classical(p, t, lim, gyro_in, accel_in, temp, gyro_out, accel_out);
  }
  // Step 1 straight into the network's sample (gx gy gz ax ay az temp), copied out at the end.
  T s[nn::kSampleChannels];
  std::uint32_t flags = correct_sample_classical(p, t, lim, gyro_in, accel_in, temp, s, s + 3);
  s[6] = temp;
  const bool gyro_ok = (flags & IMUCAL_SAMPLE_GYRO_NON_FINITE) == 0;
  const bool accel_ok = (flags & IMUCAL_SAMPLE_ACCEL_NON_FINITE) == 0;
  const bool net_temp_bad = net.uses_temp && !isfinite(temp);
  if (net_temp_bad) flags |= IMUCAL_SAMPLE_TEMP_NON_FINITE;
  if (!gyro_ok || !accel_ok || net_temp_bad) {
    for (std::uint32_t o = 0; o < net.n_outputs; ++o) s[net.output_channel[o]] = nan;
  } else {
    correct_network<T, Act>(net, weights, st, s,
                            (flags & ~IMUCAL_SAMPLE_TEMP_CLIPPED) == IMUCAL_SAMPLE_OK);
  }
  for (int i = 0; i < 3; ++i) {
    gyro_out[i] = s[i];
    accel_out[i] = s[3 + i];
  }
  return flags;
}

// The same with p.temp, a NetworkParams and a NetworkState (the host's and the benches' form).
template <typename T, typename Act>
inline std::uint32_t correct_sample(const CorrectionParams<T>& p, const SampleLimits<T>& lim,
                                    const nn::NetworkParams<T>& net, const T* weights,
                                    nn::NetworkState<T>& st, const T gyro_in[3],
                                    const T accel_in[3], T temp, T gyro_out[3],
                                    T accel_out[3]) noexcept {
  return correct_sample<T, Act>(static_cast<const ClassicalParams<T>&>(p), &p.temp, lim, net,
                                weights, st, gyro_in, accel_in, temp, gyro_out, accel_out);
}

}  // namespace imucal
