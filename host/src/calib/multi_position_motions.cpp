#include "calib/multi_position_motions.hpp"

#include <utility>

namespace imucal::host::calib {

std::vector<Motion> motions_between_poses(const Recording& rec, const std::vector<StaticPose>& poses) {
  const auto& t = rec.col("t");
  const std::vector<double>* gcol[3] = {&rec.col("gx"), &rec.col("gy"), &rec.col("gz")};
  auto gyro_at = [&](std::size_t k) { return Eigen::Vector3d((*gcol[0])[k], (*gcol[1])[k], (*gcol[2])[k]); };
  std::vector<Motion> motions;
  for (std::size_t i = 0; i + 1 < poses.size(); ++i) {
    Motion m;
    const std::size_t a = poses[i].end - 1, b = poses[i + 1].begin;
    for (std::size_t k = a; k <= b; ++k) {
      m.y.push_back(gyro_at(k));
      if (k < b) m.dt.push_back(t[k + 1] - t[k]);
    }
    m.u_start = poses[i].gravity_dir;
    m.u_end = poses[i + 1].gravity_dir;
    motions.push_back(std::move(m));
  }
  return motions;
}

double motion_residual_sq(const Motion& m, const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>& c,
                          const Eigen::Vector3d& b) {
  double r[3];
  gravity_direction_residual(m, c.data(), b.data(), r);
  return r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
}

double motion_cost(const std::vector<Motion>& motions, const Eigen::Matrix3d& c, const Eigen::Vector3d& b) {
  double cost = 0.0;
  const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> cr = c;
  for (const auto& m : motions) cost += motion_residual_sq(m, cr, b);
  return cost;
}

Eigen::Vector3d turned_about_axes(const std::vector<Motion>& motions, const Eigen::Matrix3d& c,
                                  const Eigen::Vector3d& b) {
  Eigen::Vector3d turned = Eigen::Vector3d::Zero();
  for (const auto& m : motions) {
    Eigen::Vector3d a = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < m.dt.size(); ++k) a += c * (m.y[k] - b) * m.dt[k];
    turned += a.cwiseAbs();
  }
  return turned;
}

}  // namespace imucal::host::calib
