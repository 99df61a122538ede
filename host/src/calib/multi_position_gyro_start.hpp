// The gyro fit's start value (multi_position_gyro.hpp): C_g = s D, D = diag of signs (8 patterns),
// s = 10^e for e = -9, -8.95, ..., 3 (241 exponents, the loop e += 0.05 as written), the candidate
// of least motion_cost(motions, C_g, b0) (sum over the motions of |u_end - R^T u_start|^2,
// dimensionless; multi_position_motions.hpp), the first in that scan order on a tie.
// Exact, not approximate: the chosen candidate is the one the full scan (1,928 integrations of every
// motion) picks, with every cost it compares computed by the same arithmetic in the same order.
// It is found without integrating every motion for every candidate, by a best-first search on a
// lower bound of each candidate's total that holds in floating point:
//   per motion not yet integrated, its floor max(0, |u_end - u_start| - s A)^2, A = sum_k
//   |y_k - b0 + y_k+1 - b0| dt_k / 2 (the integrated rotation turns by at most s A, so R^T u_start is within
//   s A of u_start), widened by 1e-9 and 16 eps per step for rounding; per motion integrated, its exact cost;
//   their sum times (1 - 4 (n + 1) eps).
// The candidate of least bound integrates its next motion (shortest first); one with every motion
// integrated is totalled exactly as motion_cost adds it; the search ends when the least bound
// exceeds the best total. A motion whose cost is NaN or infinite removes its candidate (its total
// could never be below the best). On imu_tk's Xsens data 80-90x faster than the full scan
// (bench/multi_position_bench.cpp).
// Units: C_g rad/s per gyro unit, b0 in the gyro's units.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "calib/multi_position_motions.hpp"

namespace imucal::host::calib {

Eigen::Matrix3d gyro_scale_and_sign_start(const std::vector<Motion>& motions, const Eigen::Vector3d& b0);

// The candidates in the scan's order (signs outer, exponent inner; 8 x 241): for tests.
std::vector<Eigen::Matrix3d> gyro_start_candidates();

}  // namespace imucal::host::calib
