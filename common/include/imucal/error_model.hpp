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

// y = M x (rolled: unrolled, the classical-only firmware's text grows 244 B, past its 4 KiB goal;
// on the M4F the usual case, sensor_inverse<float> without G below, is written out in assembly)
template <typename T>
inline void mat3_mul_vec(const T m[9], const T x[3], T y[3]) noexcept {
  for (int r = 0; r < 3; ++r) {
    y[r] = m[3 * r + 0] * x[0] + m[3 * r + 1] * x[1] + m[3 * r + 2] * x[2];
  }
}

// Inverse of a 3x3 matrix by the adjugate: inv = adj(M) / det, adj(M)_k = m[a] m[b] - m[c] m[d]
// with the indices of kAdjugateTerms. Returns false (and leaves inv untouched) when
// |det| <= tiny * (max |m_ij|)^3, i.e. when M is numerically singular for the scalar type. A
// table and one loop, not nine written-out cofactors: on a part without a double FPU each product
// is a call, and the loop is a fraction of the code. In double, out of line, once for the whole
// build: mat3_inverse_f64 (common/src/mat3_inverse.cpp).
struct Mat3AdjugateTerm {
  unsigned char a, b, c, d;
};
inline constexpr Mat3AdjugateTerm kAdjugateTerms[9] = {
    {4, 8, 5, 7}, {2, 7, 1, 8}, {1, 5, 2, 4},  // row 0 of adj(M)
    {5, 6, 3, 8}, {0, 8, 2, 6}, {2, 3, 0, 5},  // row 1
    {3, 7, 4, 6}, {1, 6, 0, 7}, {0, 4, 1, 3},  // row 2
};

template <typename T>
inline bool mat3_inverse(const T m[9], T inv[9], T tiny) noexcept {
  T adj[9];
  T scale = T(0);
  for (int k = 0; k < 9; ++k) {
    const Mat3AdjugateTerm& e = kAdjugateTerms[k];
    adj[k] = m[e.a] * m[e.b] - m[e.c] * m[e.d];
    const T a = m[k] < T(0) ? -m[k] : m[k];
    if (a > scale) scale = a;
  }
  const T det = m[0] * adj[0] + m[1] * adj[3] + m[2] * adj[6];
  const T abs_det = det < T(0) ? -det : det;
  if (!(abs_det > tiny * scale * scale * scale)) return false;
  const T r = T(1) / det;
  for (int k = 0; k < 9; ++k) inv[k] = adj[k] * r;
  return true;
}

// mat3_inverse<double>, compiled once (common/src/mat3_inverse.cpp): what the blob parser and
// the runtime's load use, so a firmware carries one copy.
bool mat3_inverse_f64(const double m[9], double inv[9], double tiny) noexcept;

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

#if defined(__arm__) && defined(__ARM_FP) && (__ARM_FP & 4) && defined(__ARM_ARCH_7EM__)
// The Cortex-M4F (float, FPv4), without G: the template above as GCC compiles it, operation for
// operation (d = y - b; x_r = fma(m_r2, d_2, fma(m_r0, d_0, m_r1 d_1)), GCC's contraction of
// m_r0 d_0 + m_r1 d_1 + m_r2 d_2: the same bits), with y, b and M^-1 loaded and x stored by
// VLDMIA / VSTMIA (GCC does not merge VFP loads) and the three rows side by side: 16
// instructions instead of ~40. s0-s14 only (caller-saved: nothing to push).
template <>
inline void sensor_inverse<float>(const float m_inv[9], const float b[3], const float y[3],
                                  float x[3], const float* g_sens, const float* f) noexcept {
  if (g_sens != nullptr && f != nullptr) {
    float d[3] = {y[0] - b[0], y[1] - b[1], y[2] - b[2]};
    float gf[3];
    mat3_mul_vec(g_sens, f, gf);
    for (int i = 0; i < 3; ++i) d[i] -= gf[i];
    mat3_mul_vec(m_inv, d, x);
    return;
  }
  __asm__ volatile(
      "vldmia %[y], {s9-s11}\n\t"
      "vldmia %[b], {s12-s14}\n\t"
      "vsub.f32 s9, s9, s12\n\t"
      "vsub.f32 s10, s10, s13\n\t"
      "vsub.f32 s11, s11, s14\n\t"
      "vldmia %[m], {s0-s8}\n\t"
      "vmul.f32 s12, s1, s10\n\t"
      "vmul.f32 s13, s4, s10\n\t"
      "vmul.f32 s14, s7, s10\n\t"
      "vfma.f32 s12, s0, s9\n\t"
      "vfma.f32 s13, s3, s9\n\t"
      "vfma.f32 s14, s6, s9\n\t"
      "vfma.f32 s12, s2, s11\n\t"
      "vfma.f32 s13, s5, s11\n\t"
      "vfma.f32 s14, s8, s11\n\t"
      "vstmia %[x], {s12-s14}"
      :
      : [m] "r"(m_inv), [b] "r"(b), [y] "r"(y), [x] "r"(x)
      : "s0", "s1", "s2", "s3", "s4", "s5", "s6", "s7", "s8", "s9", "s10", "s11", "s12", "s13",
        "s14", "memory");
}
#endif

}  // namespace imucal
