#include "calib/multi_position_direction_jacobian.hpp"

#include <ceres/rotation.h>

#include <cmath>

#include "imucal/error_model.hpp"

namespace imucal::host::calib {
namespace {

// R of a unit quaternion [w x y z] (ceres' order and product): R p = q (x) p (x) q*; row-major.
inline void rotation_of(const double* q, double* r) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double xx = x * x, yy = y * y, zz = z * z, xy = x * y, xz = x * z, yz = y * z, wx = w * x, wy = w * y,
               wz = w * z;
  r[0] = 1 - 2 * (yy + zz);
  r[1] = 2 * (xy - wz);
  r[2] = 2 * (xz + wy);
  r[3] = 2 * (xy + wz);
  r[4] = 1 - 2 * (xx + zz);
  r[5] = 2 * (yz - wx);
  r[6] = 2 * (xz - wy);
  r[7] = 2 * (yz + wx);
  r[8] = 1 - 2 * (xx + yy);
}

// h J_l(a), row-major: J_l(a) = (1 - beta theta^2) I + alpha [a]x + beta a a^T (see the header).
// Below theta = 0.1 rad alpha and beta from their series (truncation < 1e-18; the closed forms lose
// digits there).
inline void scaled_left_jacobian(const double* a, double h, double* j) {
  const double t2 = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
  double alpha, beta;
  if (t2 < 1e-2) {
    alpha = 0.5 - t2 * (1.0 / 24.0) *
                      (1.0 - t2 * (1.0 / 30.0) * (1.0 - t2 * (1.0 / 56.0) * (1.0 - t2 * (1.0 / 90.0))));
    beta = 1.0 / 6.0 - t2 * (1.0 / 120.0) *
                           (1.0 - t2 * (1.0 / 42.0) * (1.0 - t2 * (1.0 / 72.0) * (1.0 - t2 * (1.0 / 110.0))));
  } else {
    const double t = std::sqrt(t2);
    alpha = (1.0 - std::cos(t)) / t2;
    beta = (t - std::sin(t)) / (t2 * t);
  }
  const double d = h * (1.0 - beta * t2), ha = h * alpha, hb = h * beta;
  const double b0 = hb * a[0], b1 = hb * a[1], b2 = hb * a[2];
  const double x0 = ha * a[0], x1 = ha * a[1], x2 = ha * a[2];
  const double b01 = b0 * a[1], b02 = b0 * a[2], b12 = b1 * a[2];
  j[0] = d + b0 * a[0];
  j[1] = b01 - x2;
  j[2] = b02 + x1;
  j[3] = b01 + x2;
  j[4] = d + b1 * a[1];
  j[5] = b12 - x0;
  j[6] = b02 - x1;
  j[7] = b12 + x0;
  j[8] = d + b2 * a[2];
}

}  // namespace

void gravity_direction_residual_and_jacobian(const Motion& m, const double* c, const double* bias, double* r,
                                             double* jac_c, double* jac_b) {
  const bool want_j = jac_c != nullptr || jac_b != nullptr;
  // The residual: the operations of gravity_direction_residual<double>, in its order.
  double q[4] = {1, 0, 0, 0};
  double w_prev[3];
  {
    const double y0[3] = {m.y[0](0), m.y[0](1), m.y[0](2)};
    imucal::sensor_inverse(c, bias, y0, w_prev);
  }
  // S (3 x 9, row-major: S(row, 3 i + j) = sum_k M_k(row, i) v_k(j)) and G = sum_k M_k (3 x 3).
  double s[27] = {0}, g[9] = {0};
  double d_prev[3] = {m.y[0](0) - bias[0], m.y[0](1) - bias[1], m.y[0](2) - bias[2]};
  for (std::size_t k = 0; k + 1 < m.y.size(); ++k) {
    const double yk[3] = {m.y[k + 1](0), m.y[k + 1](1), m.y[k + 1](2)};
    double w[3];
    imucal::sensor_inverse(c, bias, yk, w);
    const double h = 0.5 * m.dt[k];
    const double aa[3] = {(w[0] + w_prev[0]) * h, (w[1] + w_prev[1]) * h, (w[2] + w_prev[2]) * h};
    if (want_j) {
      // M_k = h_k R_<k J_l(a_k): G += M_k, S_i += M_k e_i v_k^T.
      const double d[3] = {yk[0] - bias[0], yk[1] - bias[1], yk[2] - bias[2]};
      const double v[3] = {d_prev[0] + d[0], d_prev[1] + d[1], d_prev[2] + d[2]};
      double rk[9], jl[9], mk[9];
      rotation_of(q, rk);
      scaled_left_jacobian(aa, h, jl);
      for (int row = 0; row < 3; ++row) {
        for (int col = 0; col < 3; ++col) {
          mk[3 * row + col] =
              rk[3 * row] * jl[col] + rk[3 * row + 1] * jl[3 + col] + rk[3 * row + 2] * jl[6 + col];
        }
      }
      for (int e = 0; e < 9; ++e) g[e] += mk[e];
      for (int row = 0; row < 3; ++row) {
        for (int i = 0; i < 3; ++i) {
          const double mri = mk[3 * row + i];
          double* sr = s + 9 * row + 3 * i;
          sr[0] += mri * v[0];
          sr[1] += mri * v[1];
          sr[2] += mri * v[2];
        }
      }
      for (int i = 0; i < 3; ++i) d_prev[i] = d[i];
    }
    double dq[4], qn[4];
    step_quaternion(aa, dq);
    ceres::QuaternionProduct(q, dq, qn);
    for (int i = 0; i < 4; ++i) q[i] = qn[i];
    for (int i = 0; i < 3; ++i) w_prev[i] = w[i];
  }
  const double qc[4] = {q[0], -q[1], -q[2], -q[3]};
  const double us[3] = {m.u_start(0), m.u_start(1), m.u_start(2)};
  double pred[3];
  ceres::QuaternionRotatePoint(qc, us, pred);
  for (int i = 0; i < 3; ++i) r[i] = m.u_end(i) - pred[i];
  if (!want_j) return;
  // dr = N psi, N = -R^T [u_start]x, R of the final (normalised) quaternion.
  const double inv = 1.0 / std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  const double qu[4] = {q[0] * inv, q[1] * inv, q[2] * inv, q[3] * inv};
  double rf[9];
  rotation_of(qu, rf);
  const double ux[9] = {0, -us[2], us[1], us[2], 0, -us[0], -us[1], us[0], 0};
  double n[9];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      n[3 * i + j] = -(rf[i] * ux[j] + rf[3 + i] * ux[3 + j] + rf[6 + i] * ux[6 + j]);
  }
  if (jac_c != nullptr) {
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 9; ++j)
        jac_c[9 * i + j] = n[3 * i] * s[j] + n[3 * i + 1] * s[9 + j] + n[3 * i + 2] * s[18 + j];
    }
  }
  if (jac_b != nullptr) {
    // dr / db = -2 N G C.
    double ng[9];
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j)
        ng[3 * i + j] = n[3 * i] * g[j] + n[3 * i + 1] * g[3 + j] + n[3 * i + 2] * g[6 + j];
    }
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j)
        jac_b[3 * i + j] = -2.0 * (ng[3 * i] * c[j] + ng[3 * i + 1] * c[3 + j] + ng[3 * i + 2] * c[6 + j]);
    }
  }
}

}  // namespace imucal::host::calib
