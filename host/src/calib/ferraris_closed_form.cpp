#include "calib/ferraris_closed_form.hpp"

#include <Eigen/LU>
#include <cmath>

namespace imucal::host::calib {

FerrarisParams ferraris_closed_form(const FerrarisSections& s, double rate_hz, double gravity,
                                    double rotation_rad, bool* singular) {
  FerrarisParams p;
  Eigen::Matrix3d up, ua, vp, va;
  Eigen::Vector3d gyro_sum = Eigen::Vector3d::Zero();
  double static_n = 0.0;
  for (int ax = 0; ax < 3; ++ax) {
    const int jp = 2 * ax, ja = 2 * ax + 1;
    up.col(ax) = s.mean.block<3, 1>(0, jp);
    ua.col(ax) = s.mean.block<3, 1>(0, ja);
    vp.col(ax) = s.mean.block<3, 1>(3, jp);
    va.col(ax) = s.mean.block<3, 1>(3, ja);
    gyro_sum += vp.col(ax) * s.samples[jp] + va.col(ax) * s.samples[ja];
    static_n += s.samples[jp] + s.samples[ja];
  }
  const double g2 = 2.0 * gravity;
  p.accel_matrix = (up - ua) / g2;
  for (int i = 0; i < 3; ++i) p.accel_bias(i) = (up(i, i) + ua(i, i)) / 2.0;
  p.gyro_bias = gyro_sum / static_n;
  p.g_sensitivity = (vp - va) / g2;
  p.gyro_matrix.setZero();
  const bool bad = p.accel_matrix.determinant() == 0.0;
  if (singular != nullptr) *singular = bad;
  if (bad) return p;
  const Eigen::Matrix3d ainv = p.accel_matrix.inverse();
  Eigen::Matrix3d w;
  for (int ax = 0; ax < 3; ++ax) {
    const int j = 6 + ax;
    const Eigen::Vector3d f = ainv * (s.mean.block<3, 1>(0, j) - p.accel_bias);
    w.col(ax) =
        section_duration(s, j, rate_hz) * (s.mean.block<3, 1>(3, j) - p.gyro_bias - p.g_sensitivity * f);
  }
  p.gyro_matrix = w / rotation_rad;
  return p;
}

Eigen::Matrix<double, kFerrarisParams, 1> ferraris_param_vector(const FerrarisParams& p) {
  Eigen::Matrix<double, kFerrarisParams, 1> v;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      v(3 * i + j) = p.accel_matrix(i, j);
      v(15 + 3 * i + j) = p.g_sensitivity(i, j);
      v(24 + 3 * i + j) = p.gyro_matrix(i, j);
    }
    v(9 + i) = p.accel_bias(i);
    v(12 + i) = p.gyro_bias(i);
  }
  return v;
}

}  // namespace imucal::host::calib
