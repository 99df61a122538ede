// The gravity directions' sensitivity to the accel pose means; see multi_position_direction_noise.hpp.
#include "calib/multi_position_direction_noise.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace imucal::host::calib {

std::vector<Eigen::MatrixXd> direction_sensitivity(const std::vector<StaticPose>& poses,
                                                   const AccelFit& fit) {
  const auto np = static_cast<Eigen::Index>(poses.size());
  const Eigen::Matrix3d c = fit.c();
  const Eigen::Vector3d b = fit.b();
  std::vector<Eigen::Matrix<double, 3, 9>> f_theta(poses.size());
  std::vector<Eigen::Vector3d> u(poses.size());
  std::vector<double> norm(poses.size());
  std::vector<Eigen::Matrix3d> cs(poses.size());  // C_a S_p
  Eigen::MatrixXd j(np, 9), jz = Eigen::MatrixXd::Zero(np, 3 * np);
  for (Eigen::Index p = 0; p < np; ++p) {
    const StaticPose& pose = poses[std::size_t(p)];
    const Eigen::Vector3d d = pose.accel_mean - b;
    const Eigen::Vector3d f = c * d;
    norm[std::size_t(p)] = f.norm();
    u[std::size_t(p)] = f / f.norm();
    Eigen::Matrix<double, 3, 9> ft = Eigen::Matrix<double, 3, 9>::Zero();
    ft(0, 0) = d(0);
    ft(0, 1) = d(1);
    ft(0, 2) = d(2);
    ft(1, 3) = d(1);
    ft(1, 4) = d(2);
    ft(2, 5) = d(2);
    ft.rightCols<3>() = -c;
    f_theta[std::size_t(p)] = ft;
    Eigen::Vector3d s;
    const double n = static_cast<double>(std::max<std::size_t>(1, pose.samples()));
    for (int k = 0; k < 3; ++k) s(k) = std::sqrt(std::max(0.0, pose.accel_var(k)) / n);
    cs[std::size_t(p)] = c * s.asDiagonal();
    j.row(p) = -u[std::size_t(p)].transpose() * ft;
    jz.block(p, 3 * p, 1, 3) = -u[std::size_t(p)].transpose() * cs[std::size_t(p)];
  }
  const Eigen::Matrix<double, 9, 9> normal = j.transpose() * j;
  Eigen::FullPivLU<Eigen::Matrix<double, 9, 9>> lu(normal);
  if (!lu.isInvertible()) return {};
  const Eigen::MatrixXd dtheta = -lu.solve(j.transpose() * jz);  // 9 x 3P
  std::vector<Eigen::MatrixXd> out(poses.size());
  for (Eigen::Index p = 0; p < np; ++p) {
    const std::size_t i = std::size_t(p);
    const Eigen::Matrix3d tangent = (Eigen::Matrix3d::Identity() - u[i] * u[i].transpose()) / norm[i];
    Eigen::MatrixXd df = f_theta[i] * dtheta;  // 3 x 3P
    df.middleCols(3 * p, 3) += cs[i];
    out[i] = tangent * df;
  }
  return out;
}

}  // namespace imucal::host::calib
