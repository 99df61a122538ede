// The fixed rotation R between a reference's frame and the IMU's from paired rate vectors (Kabsch):
//   minimise sum |(w_i - w_mean) - R (v_i - v_mean)|^2 over rotations R (w: IMU, v: reference),
//   H = sum (v_i - v_mean)(w_i - w_mean)^T = U S V^T,  R = V diag(1, 1, det(V U^T)) U^T.
// rotation_angle_deg(R) = acos((trace R - 1) / 2) in degrees.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace imucal::host::align {

Eigen::Matrix3d kabsch_rotation(const std::vector<Eigen::Vector3d>& v, const std::vector<Eigen::Vector3d>& w);
double rotation_angle_deg(const Eigen::Matrix3d& R);

}  // namespace imucal::host::align
