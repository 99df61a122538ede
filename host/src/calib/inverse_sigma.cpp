#include "calib/inverse_sigma.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace imucal::host::calib {

Eigen::Matrix3d inverse_sigma(const Eigen::Matrix3d& c, const Eigen::Matrix<double, 9, 9>& cov_c) {
  const Eigen::Matrix3d m = c.inverse();
  Eigen::Matrix<double, 9, 9> j;
  for (int k = 0; k < 9; ++k) {
    Eigen::Matrix3d dc = Eigen::Matrix3d::Zero();
    dc(k / 3, k % 3) = 1.0;
    const Eigen::Matrix3d dm = -m * dc * m;
    for (int l = 0; l < 9; ++l) j(l, k) = dm(l / 3, l % 3);
  }
  const Eigen::Matrix<double, 9, 9> cov_m = j * cov_c * j.transpose();
  Eigen::Matrix3d s;
  for (int l = 0; l < 9; ++l) s(l / 3, l % 3) = std::sqrt(std::max(0.0, cov_m(l, l)));
  return s;
}

}  // namespace imucal::host::calib
