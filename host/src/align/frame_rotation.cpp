#include "align/frame_rotation.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "io/units.hpp"

namespace imucal::host::align {

Eigen::Matrix3d kabsch_rotation(const std::vector<Eigen::Vector3d>& v,
                                const std::vector<Eigen::Vector3d>& w) {
  Eigen::Vector3d vm = Eigen::Vector3d::Zero(), wm = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < v.size(); ++i) {
    vm += v[i];
    wm += w[i];
  }
  vm /= double(v.size());
  wm /= double(w.size());
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < v.size(); ++i) H += (v[i] - vm) * (w[i] - wm).transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d U = svd.matrixU(), V = svd.matrixV();
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d VU = V * U.transpose();
  D(2, 2) = VU.determinant() < 0.0 ? -1.0 : 1.0;
  return V * D * U.transpose();
}

double rotation_angle_deg(const Eigen::Matrix3d& R) {
  return std::acos(std::clamp((R.trace() - 1.0) / 2.0, -1.0, 1.0)) / kDegToRad;
}

}  // namespace imucal::host::align
