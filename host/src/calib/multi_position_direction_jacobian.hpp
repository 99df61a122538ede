// The gyro fit's direction residual with its Jacobian written out (multi_position_motions.hpp has
// the residual; multi_position_gyro.hpp the fit), in place of automatic differentiation.
// The residual: r = u_end - R^T u_start, R = exp(a_0) exp(a_1) ... exp(a_n-1), a_k = h_k C_g v_k,
// h_k = dt_k / 2, v_k = (y_k - b_g) + (y_k+1 - b_g); computed by exactly the operations of
// gravity_direction_residual<double> (the same value, bit for bit).
// The Jacobian: perturbing a_k by delta turns R on the left, exp(a + delta) = exp(J_l(a) delta) exp(a),
//   J_l(a) = (1 - beta theta^2) I + alpha [a]x + beta a a^T,   theta = |a|,
//   alpha = (1 - cos theta) / theta^2,  beta = (theta - sin theta) / theta^3  (series below 0.1 rad),
// so R changes to exp(psi) R with psi = sum_k R_<k J_l(a_k) delta_k (R_<k = exp(a_0) ... exp(a_k-1))
// and dr = -R^T [u_start]x psi. With M_k = h_k R_<k J_l(a_k), G = sum_k M_k, S_i = sum_k M_k e_i v_k^T:
//   dr / dC_g,ij = -R^T [u_start]x (S_i)_:,j,   dr / db_g = 2 R^T [u_start]x G C_g.
// Units: C_g rad/s per gyro unit, b_g in the gyro's units, r dimensionless ("rad"); jac_c per
// (rad/s per unit), jac_b per gyro unit. One pass over the samples; below 0.1 rad per step no sqrt,
// trig or division (the step quaternion and alpha, beta from series).
#pragma once

#include "calib/multi_position_motions.hpp"

namespace imucal::host::calib {

// r (3) of one motion at C_g = c (row-major 9), b_g = bias; jac_c (3 x 9, row-major: d r_i / d c_j
// at 9 i + j) and jac_b (3 x 3, row-major) when not null.
void gravity_direction_residual_and_jacobian(const Motion& m, const double* c, const double* bias, double* r,
                                             double* jac_c, double* jac_b);

}  // namespace imucal::host::calib
