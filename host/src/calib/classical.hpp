// The closed-form classical calibrations, from pooled poses (observations.hpp).
// Six-position static test (thesis 3.1), per axis a, from the a_up / a_down poses (true inputs
// x_up, x_down; readings l_up, l_down of axis a):
//   b_a    = (l_up + l_down) / 2                               Eq. 3.1 (x_up = -x_down)
//   1+sf_a = (l_up - l_down) / (x_up - x_down)                 Eq. 3.2, = (l_up - l_down)/(2K) + ...
//   accel: K = g (x = +-g).  gyro bias: the static poses (the vertical Earth rate cancels).
//   gyro scale: the rot_a_ccw / rot_a_cw pair (K = rate reference, x = +-K + Omega_v u), when
//   present; else sf = 0 and a note. Off-diagonals zero.
// Angle rate test (thesis 3.2) adds the off-diagonals N_ij (output i, input axis j):
//   gyro:  N_ij = (l_i(rot_j_ccw) - l_i(rot_j_cw)) / (x_ccw - x_cw)   Eq. 3.3 (= /(2K)); ccw = +K
//   accel: N_ij = (l_i(j_up) - l_i(j_down)) / (x_up - x_down)         the same form with K = g
// Uncertainty: each reading l is a pose mean with variance sigma^2 / n (white noise) + c (its
// correlated excess, correlated_noise.hpp), propagated through the linear formulas above
// (matrix_sigma / bias_sigma; without c: matrix_sigma_white / bias_sigma_white). A slope (the
// difference l1 - l2 of two poses of one recording) takes the excess as flicker from where the
// poses' segments lie, c F (flicker_kernel.hpp): F = 2 for two adjacent holds (as two independent
// excesses), less for the rate test's interleaved reversals, whose shared slow wander cancels
// (counted as independent before: the mpu6050 class's gyro scale sigma too wide, 80 % / 99.4 %
// within 1 / 2 sigma over 60 seeds); poses of different recordings add their excesses. A bias (the sum
// of the up and down means) takes the larger of c independent and c common to the two poses
// (adjacent holds share the slow flicker: var = (v_up + v_down + (sqrt c_up + sqrt c_down)^2) / 4). Units: b
// in rad/s or m/s^2, M dimensionless.
#pragma once

#include <string>
#include <vector>

#include "calib/linear_fit.hpp"
#include "calib/observations.hpp"

namespace imucal::host::calib {

struct ClassicalResult {
  SensorEstimate gyro, accel;
  std::vector<std::string> notes;
};

// Throws InputError(files + ": " + missing labels) when a required pose is absent.
ClassicalResult six_position(const std::vector<Pose>& poses, const std::string& files);
ClassicalResult rate_test(const std::vector<Pose>& poses, const std::string& files);

}  // namespace imucal::host::calib
