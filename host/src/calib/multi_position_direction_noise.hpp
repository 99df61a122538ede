// How the accelerometer's noise moves the poses' gravity directions (multi_position_accel.hpp),
// for the gyro fit's residual covariance (multi_position_gyro.hpp). Each pose mean ybar_p carries
// white noise of 1-sigma s_p,k = sqrt(var_k / n_p) per axis k; it moves u_p = f_p / |f_p|,
// f_p = C_a (ybar_p - b_a), directly and, through the accel fit (theta = C_a's 6 entries and b_a,
// refitted from every pose mean), every pose's direction. With z the 3P pose-mean components in
// units of that 1-sigma (ybar_p,k = ybar_p,k + s_p,k z_3p+k):
//   D_p = d u_p / d z = (I - u_p u_p^T) / |f_p| (C_a S_p E_p + F_p dtheta/dz)     (3 x 3P)
//   dtheta/dz = -(J^T J)^-1 J^T J_z   (the fit's first-order response: r_p = g - |f_p|,
//                                      J = dr/dtheta, rows -u_p^T F_p; J_z = dr/dz, -u_p^T C_a S_p E_p)
// F_p = df_p / dtheta (3 x 9: d_j along C_a's entries, d = ybar_p - b_a; -C_a along b_a), S_p =
// diag(s_p), E_p picks pose p's 3 of z. cov(u_p, u_q) = D_p D_q^T, so the direction residual of
// motion p, r_p = u_p+1 - R_p^T u_p, has cov(r_p, r_q) = (D_p+1 - R_p^T D_p)(D_q+1 - R_q^T D_q)^T:
// consecutive motions share a pose and every motion shares the accel fit. Checked against central
// differences of the refitted directions (tests/unit/multi_position_direction_noise_test.cpp).
// Units: u dimensionless; ybar in the recording's accel units, g in m/s^2.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "calib/multi_position_accel.hpp"
#include "calib/static_detector.hpp"

namespace imucal::host::calib {

// D_p for every pose at the accel fit `fit` (converged on these poses); empty when the normal
// matrix is singular.
std::vector<Eigen::MatrixXd> direction_sensitivity(const std::vector<StaticPose>& poses, const AccelFit& fit);

}  // namespace imucal::host::calib
