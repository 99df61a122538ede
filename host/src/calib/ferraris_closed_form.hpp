// The Ferraris closed form (calib/ferraris.hpp) as a function of the nine sections' means alone,
// so that its 1-sigma can be propagated from theirs (calib/ferraris_sigma.hpp). Sections j:
//   0..5  static x_p x_a y_p y_a z_p z_a (axis a along +g / -g)      6..8  rotations x_rot y_rot z_rot
// mean(c, j): channel c (0..2 ax ay az, 3..5 gx gy gz) over section j, n_j its samples:
//   M_a     = (U_p - U_a) / (2 g)                  U_p, U_a: the +-g accel means as columns
//   b_a,i   = (U_p + U_a)_ii / 2
//   b_g     = sum_j n_j V_j / sum_j n_j            over the six static sections (V: gyro means)
//   G       = (V_p - V_a) / (2 g)
//   W_:,a   = D_rot (ybar - b_g - G M_a^-1 (ubar - b_a))   (the integral of the gyro over the
//             rotation, f_k = M_a^-1 (u_k - b_a), is D times its value at the means)
//             D_rot the rotation's duration: `duration` when set (> 0), else n_rot / rate; a
//             rotation with gaps in t has time-weighted means (trapezoid weights) and D the weights'
//             sum (calib/ferraris.cpp)
//   M_g     = W / theta
// Units: the recording's (m/s^2 or counts, rad/s or counts), g m/s^2, rate Hz, theta rad.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>

namespace imucal::host::calib {

inline constexpr int kFerrarisSections = 9;  // 6 static + 3 rotations
inline constexpr int kFerrarisParams = 33;   // M_a 9, b_a 3, b_g 3, G 9, M_g 9 (see ferraris_param_vector)

struct FerrarisSections {
  Eigen::Matrix<double, 6, kFerrarisSections> mean = Eigen::Matrix<double, 6, kFerrarisSections>::Zero();
  std::array<double, kFerrarisSections> samples{};           // n_j
  std::array<double, kFerrarisSections> t_start{}, t_end{};  // s from the recording's first sample
  std::array<double, kFerrarisSections> duration{};          // s the section spans (0: n / rate)
};

// D of section j: its duration when set, else n_j / rate, s.
inline double section_duration(const FerrarisSections& s, int j, double rate_hz) {
  const auto k = static_cast<std::size_t>(j);
  return s.duration[k] > 0.0 ? s.duration[k] : s.samples[k] / rate_hz;
}

struct FerrarisParams {
  Eigen::Matrix3d accel_matrix, g_sensitivity, gyro_matrix;
  Eigen::Vector3d accel_bias, gyro_bias;
};

// The closed form; `singular` set (and the gyro matrix left zero) when M_a has determinant 0.
FerrarisParams ferraris_closed_form(const FerrarisSections& s, double rate_hz, double gravity,
                                    double rotation_rad, bool* singular = nullptr);

// The parameters as one vector: M_a row-major (0..8), b_a (9..11), b_g (12..14), G row-major
// (15..23), M_g row-major (24..32).
Eigen::Matrix<double, kFerrarisParams, 1> ferraris_param_vector(const FerrarisParams& p);

}  // namespace imucal::host::calib
