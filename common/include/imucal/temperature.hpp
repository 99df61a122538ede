// Temperature terms of the classical model: bias and scale polynomials in dT = T - T_ref, of a
// degree N in 1..3 chosen at calibration (as PX4's and ArduPilot's thermal calibrations fit
// offset polynomials in T - T_ref, clipped to the calibrated range). Per sensor and axis i:
//   dT          = clamp(T, t_min, t_max) - t_ref                    (deg C = K; T the sample's
//   temp) beta_i(dT)  = sum_{n=1..N} bias[i][n-1]  dT^n                   (sensor units)
//   kappa_i(dT) = sum_{n=1..N} scale[i][n-1] dT^n                   (dimensionless)
// and a quadratic scale term q_i per axis (1 per sensor unit; fitted with the temperature terms):
// forward, true -> measured:  y_i = b_i + beta_i(dT) + (u_i + q_i u_i^2) / (1 + kappa_i(dT)),
//                             u = M x + G f
// correction (correction.hpp, per sample), d = (y - b - beta(dT)) .* (1 + kappa(dT)) = u + q u^2:
//   u_i ~ quad_inverse(q_i, d_i): two fixed-point steps u <- d - q u^2 from u = d, i.e.
//         u2 = d - q (d - q d^2)^2 = d - q d^2 + 2 q^2 d^3 - q^3 d^4; the exact root is
//         d - q d^2 + 2 q^2 d^3 - 5 q^3 d^4 + ..., so the truncation error is 4 q^3 d^4 + O(q^4
//         d^5)
//         (|q d| <= 1e-2: relative error <= 4e-6; q = 0: u = d exactly)
//   x = M^-1 ( u - G f )                                          (G f: gyro with g-sensitivity)
// so kappa is a scale *correction* (about minus the datasheet scale tempco: 1/(1 + kappa) - 1 is
// the scale change), applied with a multiply, no division. M, b (and G) are the values at t_ref.
// degree 0: no terms, and the correction is Eq. 2.14 exactly (the same operations, bit for bit).
// Outside [t_min, t_max] the terms are held at the range's end (IMUCAL_SAMPLE_TEMP_CLIPPED); a
// non-finite T is taken as t_ref, i.e. dT = 0 (IMUCAL_SAMPLE_TEMP_NON_FINITE). Horner, at most
// 3 multiply-adds per polynomial. Units: M, b, beta in the calibration's units, T in deg C.
#pragma once

#include <cmath>
#include <cstdint>

#include "imucal/status.h"

namespace imucal {

inline constexpr std::uint32_t kMaxTempDegree = 3;

template <typename T>
struct TemperatureTerms {
  std::uint32_t degree = 0;  // N; 0: none
  T t_ref = T(0);            // deg C
  T t_min = T(0);            // fitted range, deg C
  T t_max = T(0);
  // [axis][n - 1]: the coefficient of dT^n; entries n > degree are zero.
  T gyro_bias[3][kMaxTempDegree] = {};    // gyro units per K^n
  T gyro_scale[3][kMaxTempDegree] = {};   // 1 per K^n
  T accel_bias[3][kMaxTempDegree] = {};   // accel units per K^n
  T accel_scale[3][kMaxTempDegree] = {};  // 1 per K^n
  T gyro_quad[3] = {};                    // q_i, 1 per gyro unit (0: none)
  T accel_quad[3] = {};                   // q_i, 1 per accel unit
};

// sum_{n=1..3} c[n-1] dT^n by Horner, branch-free: the coefficients beyond the degree are zero
// (the blob loader and the JSON reader enforce it), so this is the degree-N polynomial exactly
// (0 * dT + 0 = 0 for every finite dT, bit for bit, fused or not).
template <typename T>
inline T temp_poly(const T c[kMaxTempDegree], T dT) noexcept {
  static_assert(kMaxTempDegree == 3, "temp_poly is written out for degree 3");
  return ((c[2] * dT + c[1]) * dT + c[0]) * dT;
}

// dT of a sample (clipped) and its flags: IMUCAL_SAMPLE_TEMP_CLIPPED when temp is outside
// [t_min, t_max], IMUCAL_SAMPLE_TEMP_NON_FINITE (dT = 0) when it is NaN/inf.
template <typename T>
inline std::uint32_t temp_offset(const TemperatureTerms<T>& t, T temp, T& dT) noexcept {
  using std::isfinite;
  if (!isfinite(temp)) {
    dT = T(0);
    return IMUCAL_SAMPLE_TEMP_NON_FINITE;
  }
  if (temp < t.t_min) {
    dT = t.t_min - t.t_ref;
    return IMUCAL_SAMPLE_TEMP_CLIPPED;
  }
  if (temp > t.t_max) {
    dT = t.t_max - t.t_ref;
    return IMUCAL_SAMPLE_TEMP_CLIPPED;
  }
  dT = temp - t.t_ref;
  return IMUCAL_SAMPLE_OK;
}

// (y - b - beta(dT)) .* (1 + kappa(dT)) of one sensor: the vector M^-1 is applied to.
template <typename T>
inline void temp_compensate(const T bias_coef[3][kMaxTempDegree],
                            const T scale_coef[3][kMaxTempDegree], T dT, const T b[3], const T y[3],
                            T d[3]) noexcept {
  for (int i = 0; i < 3; ++i) {
    d[i] = (y[i] - b[i] - temp_poly(bias_coef[i], dT)) * (T(1) + temp_poly(scale_coef[i], dT));
  }
}

// The inverse of d = u + q u^2 (header): two fixed-point steps, branch-free, bounded (4
// multiply-adds). q = 0 gives d exactly. Error 4 q^3 d^4 + O(q^4 d^5) (the root is d - q d^2 + 2
// q^2 d^3 - 5 q^3 d^4 ...).
template <typename T>
inline T quad_inverse(T q, T d) noexcept {
  const T u1 = d - q * d * d;
  return d - q * u1 * u1;
}

// The forward term: u + q u^2.
template <typename T>
inline T quad_forward(T q, T u) noexcept {
  return u + q * u * u;
}

// The same terms in another scalar type (double -> float at load, float -> double on the host).
template <typename T, typename S>
inline void convert_temperature_terms(const TemperatureTerms<S>& in,
                                      TemperatureTerms<T>& out) noexcept {
  out.degree = in.degree;
  out.t_ref = static_cast<T>(in.t_ref);
  out.t_min = static_cast<T>(in.t_min);
  out.t_max = static_cast<T>(in.t_max);
  for (int i = 0; i < 3; ++i) {
    for (std::uint32_t n = 0; n < kMaxTempDegree; ++n) {
      out.gyro_bias[i][n] = static_cast<T>(in.gyro_bias[i][n]);
      out.gyro_scale[i][n] = static_cast<T>(in.gyro_scale[i][n]);
      out.accel_bias[i][n] = static_cast<T>(in.accel_bias[i][n]);
      out.accel_scale[i][n] = static_cast<T>(in.accel_scale[i][n]);
    }
    out.gyro_quad[i] = static_cast<T>(in.gyro_quad[i]);
    out.accel_quad[i] = static_cast<T>(in.accel_quad[i]);
  }
}

}  // namespace imucal
