// The gyro fit's start value (multi_position_gyro.hpp): C_g = s D, D = diag of signs (8 patterns),
// s = 10^e for e = -9, -8.95, ..., 3 (241 exponents, the loop e += 0.05 as written), the candidate
// of least motion_cost(motions, C_g, b0) (sum over the motions of |u_end - R^T u_start|^2,
// dimensionless; multi_position_motions.hpp), the first in that scan order on a tie.
// Exact, not approximate: the chosen candidate is the one the full scan (1,928 integrations of every
// motion) picks, with every cost it compares computed by the same arithmetic in the same order.
// It is found without integrating every motion for every candidate by two bounds that hold in
// floating point for sums of non-negative terms:
//   (1) a partial sum in the scan's motion order never decreases as terms are added, so a
//       candidate whose partial sum already exceeds the best total cannot win: stop it there;
//   (2) a sum over a few short "probe" motions, times (1 - 4 (n + 1) eps), is below the full total:
//       the candidates are visited in increasing order of that bound and the visit ends when the
//       bound exceeds the best total.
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
