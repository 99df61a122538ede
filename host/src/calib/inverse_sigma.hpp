// 1-sigma of M = C^-1 from the covariance of C's entries (9 x 9, row-major index 3 i + j), by
// first-order propagation
//   dM = -M dC M,   J_lk = dM_l / dC_k,   cov(M) = J cov(C) J^T,   sigma(M_l) = sqrt(max(0, cov(M)_ll))
// Units: M's (the recording's units per m/s^2 or per rad/s, or dimensionless).
#pragma once

#include <Eigen/Core>

namespace imucal::host::calib {

Eigen::Matrix3d inverse_sigma(const Eigen::Matrix3d& c, const Eigen::Matrix<double, 9, 9>& cov_c);

}  // namespace imucal::host::calib
