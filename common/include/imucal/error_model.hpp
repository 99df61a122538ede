// The deterministic IMU error model, written once for every scalar type (double on the host,
// ceres::Jet for autodiff in the fitters, float on the target).
//
// Forward, true -> measured (thesis Eq. 2.11 for the accelerometer, Eq. 2.12 for the gyro):
//     f_hat = M_a f + b_a                       M = I + S + N
//     w_hat = M_g w + G f + b_g                 (G: gyro g-sensitivity, zero unless fitted)
//   S = diag(s_x, s_y, s_z) holds the scale-factor errors (dimensionless, 0.01 = 1 %), N the
//   off-diagonal non-orthogonality / misalignment / cross-coupling terms (dimensionless, ~rad for
//   small angles): N_ij is the sensitivity of output axis i to true input along axis j.
// Inverse, measured -> true (Eq. 2.13 / 2.14), what the runtime applies:
//     f = M_a^-1 (f_hat - b_a)
//     w = M_g^-1 (w_hat - b_g - G f)
// Units: whatever the recording's units are (rad/s and m/s^2 in SI; with raw counts b is in counts
// and M in counts per SI unit). Matrices are 3x3 row-major arrays: m[3 * row + col].
// Both directions for both sensors at once, on a calibration's M, b, G: correction.hpp
// (forward_classical, correct_classical).
#pragma once

namespace imucal {

// y = M x
template <typename T>
inline void mat3_mul_vec(const T m[9], const T x[3], T y[3]) noexcept {
  for (int r = 0; r < 3; ++r) {
    y[r] = m[3 * r + 0] * x[0] + m[3 * r + 1] * x[1] + m[3 * r + 2] * x[2];
  }
}

// Inverse of a 3x3 matrix by the adjugate. Returns false (and leaves inv untouched) when
// |det| <= tiny * (max |m_ij|)^3, i.e. when M is numerically singular for the scalar type.
template <typename T>
inline bool mat3_inverse(const T m[9], T inv[9], T tiny) noexcept {
  const T c00 = m[4] * m[8] - m[5] * m[7];
  const T c01 = m[5] * m[6] - m[3] * m[8];
  const T c02 = m[3] * m[7] - m[4] * m[6];
  const T det = m[0] * c00 + m[1] * c01 + m[2] * c02;
  T scale = T(0);
  for (int i = 0; i < 9; ++i) {
    const T a = m[i] < T(0) ? -m[i] : m[i];
    if (a > scale) scale = a;
  }
  const T abs_det = det < T(0) ? -det : det;
  if (!(abs_det > tiny * scale * scale * scale)) return false;
  const T r = T(1) / det;
  inv[0] = c00 * r;
  inv[1] = (m[2] * m[7] - m[1] * m[8]) * r;
  inv[2] = (m[1] * m[5] - m[2] * m[4]) * r;
  inv[3] = c01 * r;
  inv[4] = (m[0] * m[8] - m[2] * m[6]) * r;
  inv[5] = (m[2] * m[3] - m[0] * m[5]) * r;
  inv[6] = c02 * r;
  inv[7] = (m[1] * m[6] - m[0] * m[7]) * r;
  inv[8] = (m[0] * m[4] - m[1] * m[3]) * r;
  return true;
}

// Forward model of one sensor, true -> measured: y = M x + b (+ G f when g is non-null).
template <typename T>
inline void sensor_forward(const T m[9], const T b[3], const T x[3], T y[3],
                           const T* g_sens = nullptr, const T* f = nullptr) noexcept {
  mat3_mul_vec(m, x, y);
  for (int i = 0; i < 3; ++i) y[i] += b[i];
  if (g_sens != nullptr && f != nullptr) {
    T gf[3];
    mat3_mul_vec(g_sens, f, gf);
    for (int i = 0; i < 3; ++i) y[i] += gf[i];
  }
}

// Inverse model of one sensor, measured -> true: x = M^-1 (y - b [- G f]), given M^-1.
template <typename T>
inline void sensor_inverse(const T m_inv[9], const T b[3], const T y[3], T x[3],
                           const T* g_sens = nullptr, const T* f = nullptr) noexcept {
  T d[3] = {y[0] - b[0], y[1] - b[1], y[2] - b[2]};
  if (g_sens != nullptr && f != nullptr) {
    T gf[3];
    mat3_mul_vec(g_sens, f, gf);
    for (int i = 0; i < 3; ++i) d[i] -= gf[i];
  }
  mat3_mul_vec(m_inv, d, x);
}

}  // namespace imucal
