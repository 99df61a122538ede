// The Ferraris closed form (calib/ferraris.hpp) as a function of the nine sections' means alone,
// so that its 1-sigma can be propagated from theirs (calib/ferraris_sigma.hpp). Sections j:
//   0..5  static x_p x_a y_p y_a z_p z_a (axis a along +g / -g)      6..8  rotations x_rot y_rot z_rot
// mean(c, j): channel c (0..2 ax ay az, 3..5 gx gy gz) over section j, n_j its samples:
//   M_a     = (U_p - U_a) / (2 g)                  U_p, U_a: the +-g accel means as columns
//   b_a,i   = (U_p + U_a)_ii / 2
//   b_g     = sum_j n_j V_j / sum_j n_j            over the six static sections (V: gyro means)
//   G       = (V_p - V_a) / (2 g)
//   W_:,a   = (n_rot / rate) (ybar - b_g - G M_a^-1 (ubar - b_a))   (the per-sample sum of the
//             gyro over the rotation, f_k = M_a^-1 (u_k - b_a), is n times its value at the means)
//   M_g     = W / theta
// Units: the recording's (m/s^2 or counts, rad/s or counts), g m/s^2, rate Hz, theta rad.
#pragma once

#include <Eigen/Core>
#include <array>

namespace imucal::host::calib {

inline constexpr int kFerrarisSections = 9;  // 6 static + 3 rotations
inline constexpr int kFerrarisParams = 33;   // M_a 9, b_a 3, b_g 3, G 9, M_g 9 (see ferraris_param_vector)

struct FerrarisSections {
  Eigen::Matrix<double, 6, kFerrarisSections> mean = Eigen::Matrix<double, 6, kFerrarisSections>::Zero();
  std::array<double, kFerrarisSections> samples{};           // n_j
  std::array<double, kFerrarisSections> t_start{}, t_end{};  // s from the recording's first sample
};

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
