#include "calib/multi_position_direction_jacobian.hpp"

#include <ceres/rotation.h>

#include <Eigen/Core>
#include <cmath>

#include "imucal/error_model.hpp"

namespace imucal::host::calib {
namespace {

// R of a unit quaternion [w x y z] (ceres' order and product): R p = q (x) p (x) q*.
Eigen::Matrix3d rotation_of(const double* q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  Eigen::Matrix3d r;
  r << 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),  //
      2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),   //
      2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y);
  return r;
}

// J_l(a) = (1 - beta theta^2) I + alpha [a]x + beta a a^T (see the header). Below theta = 0.1 rad
// alpha and beta from their series (truncation < 1e-18; the closed forms lose digits there).
Eigen::Matrix3d left_jacobian(const double* a) {
  const double t2 = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
  double alpha, beta;
  if (t2 < 1e-2) {
    alpha = 0.5 - t2 / 24.0 * (1.0 - t2 / 30.0 * (1.0 - t2 / 56.0 * (1.0 - t2 / 90.0)));
    beta = 1.0 / 6.0 - t2 / 120.0 * (1.0 - t2 / 42.0 * (1.0 - t2 / 72.0 * (1.0 - t2 / 110.0)));
  } else {
    const double t = std::sqrt(t2);
    alpha = (1.0 - std::cos(t)) / t2;
    beta = (t - std::sin(t)) / (t2 * t);
  }
  const double d = 1.0 - beta * t2;
  Eigen::Matrix3d j;
  j << d + beta * a[0] * a[0], -alpha * a[2] + beta * a[0] * a[1], alpha * a[1] + beta * a[0] * a[2],  //
      alpha * a[2] + beta * a[1] * a[0], d + beta * a[1] * a[1], -alpha * a[0] + beta * a[1] * a[2],   //
      -alpha * a[1] + beta * a[2] * a[0], alpha * a[0] + beta * a[2] * a[1], d + beta * a[2] * a[2];
  return j;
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
  Eigen::Matrix<double, 3, 9> s = Eigen::Matrix<double, 3, 9>::Zero();
  Eigen::Matrix3d g = Eigen::Matrix3d::Zero();
  const Eigen::Vector3d b(bias[0], bias[1], bias[2]);
  Eigen::Vector3d d_prev = m.y[0] - b;
  for (std::size_t k = 0; k + 1 < m.y.size(); ++k) {
    const double yk[3] = {m.y[k + 1](0), m.y[k + 1](1), m.y[k + 1](2)};
    double w[3];
    imucal::sensor_inverse(c, bias, yk, w);
    const double h = 0.5 * m.dt[k];
    const double aa[3] = {(w[0] + w_prev[0]) * h, (w[1] + w_prev[1]) * h, (w[2] + w_prev[2]) * h};
    if (want_j) {
      // M_k = h_k R_<k J_l(a_k): G += M_k, S_i += M_k e_i v_k^T.
      const Eigen::Vector3d d = m.y[k + 1] - b;
      const Eigen::Vector3d v = d_prev + d;
      const Eigen::Matrix3d mk = h * (rotation_of(q) * left_jacobian(aa));
      g += mk;
      for (int i = 0; i < 3; ++i) s.middleCols<3>(3 * i) += mk.col(i) * v.transpose();
      d_prev = d;
    }
    double dq[4], qn[4];
    ceres::AngleAxisToQuaternion(aa, dq);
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
  // dr = -R^T [u_start]x psi, R of the final (normalised) quaternion.
  const double qn2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  const double inv = 1.0 / std::sqrt(qn2);
  const double qu[4] = {q[0] * inv, q[1] * inv, q[2] * inv, q[3] * inv};
  Eigen::Matrix3d ux;
  ux << 0, -us[2], us[1], us[2], 0, -us[0], -us[1], us[0], 0;
  const Eigen::Matrix3d n = -(rotation_of(qu).transpose() * ux);
  if (jac_c != nullptr) {
    Eigen::Map<Eigen::Matrix<double, 3, 9, Eigen::RowMajor>> jc(jac_c);
    jc = n * s;
  }
  if (jac_b != nullptr) {
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> cm(c);
    Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> jb(jac_b);
    jb = -2.0 * (n * g * cm);
  }
}

}  // namespace imucal::host::calib
