// Flicker (1/f) bias offsets of windows against a reference window (flicker_kernel.hpp):
//   G_pq = (k(p, q) - k(p, R) - k(R, q) + k(R, R)),  cov(m_p - m_R, m_q - m_R) = h G_pq,
// m the process's mean over a window, k the window kernel of -ln|t - s| (h = 1), h = c / (2 ln 2)
// for a flat Allan variance c. Exact for 1/f: each offset's weights sum to zero. The multi-position
// gyro fit (multi_position_gyro.hpp) takes the windows as its motions and R as the initial rest.
// Units: s for the times, G dimensionless.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace imucal::host::calib {

// G for windows [a[p], b[p]] (s, a[p] < b[p]) against [r0, r1].
Eigen::MatrixXd flicker_offset_factors(const std::vector<double>& a, const std::vector<double>& b, double r0,
                                       double r1);

}  // namespace imucal::host::calib
