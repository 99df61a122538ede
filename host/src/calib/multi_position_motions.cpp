#include "calib/multi_position_motions.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace imucal::host::calib {

namespace {

// The quiet middle half [lo, hi) of a pose: the raw gyro's mean and per-sample standard deviation.
struct QuietHalf {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero(), sd = Eigen::Vector3d::Zero();
  std::size_t lo = 0, hi = 0;
};

template <class At>
QuietHalf quiet_half(const StaticPose& p, const At& gyro_at) {
  QuietHalf q;
  const std::size_t n = p.end - p.begin;
  q.lo = p.begin + n / 4;
  q.hi = p.end - n / 4;
  const double k = static_cast<double>(q.hi - q.lo);
  for (std::size_t i = q.lo; i < q.hi; ++i) q.mean += gyro_at(i);
  q.mean /= k;
  for (std::size_t i = q.lo; i < q.hi; ++i) q.sd += (gyro_at(i) - q.mean).cwiseAbs2();
  q.sd = (q.sd / std::max(1.0, k - 1.0)).cwiseSqrt();
  return q;
}

// Whether the window [from, from + kLeakWindow) has left the quiet half's mean.
template <class At>
bool turning(const QuietHalf& q, const At& gyro_at, std::size_t from) {
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  for (std::size_t i = from; i < from + kLeakWindow; ++i) s += gyro_at(i);
  const Eigen::Vector3d off = (s / static_cast<double>(kLeakWindow) - q.mean).cwiseAbs();
  const Eigen::Vector3d limit = kLeakSigmas * q.sd / std::sqrt(static_cast<double>(kLeakWindow));
  return (off.array() > limit.array()).any();
}

// The first sample of the motion leaving pose p (its last sample when nothing leaked).
template <class At>
std::size_t motion_start(const StaticPose& p, const At& gyro_at) {
  if (p.end - p.begin < 4 * kLeakWindow) return p.end - 1;  // too short to tell a leak from rest
  const QuietHalf q = quiet_half(p, gyro_at);
  for (std::size_t k = q.hi; k + kLeakWindow <= p.end; k += kLeakWindow)
    if (turning(q, gyro_at, k)) return k;
  return p.end - 1;
}

// The last sample of the motion arriving in pose p (its first sample when nothing leaked).
template <class At>
std::size_t motion_end(const StaticPose& p, const At& gyro_at) {
  if (p.end - p.begin < 4 * kLeakWindow) return p.begin;
  const QuietHalf q = quiet_half(p, gyro_at);
  for (std::size_t k = q.lo; k >= p.begin + kLeakWindow; k -= kLeakWindow)
    if (turning(q, gyro_at, k - kLeakWindow)) return k - 1;
  return p.begin;
}

}  // namespace

std::vector<Motion> motions_between_poses(const Recording& rec, const std::vector<StaticPose>& poses) {
  const auto& t = rec.col("t");
  const std::vector<double>* gcol[3] = {&rec.col("gx"), &rec.col("gy"), &rec.col("gz")};
  auto gyro_at = [&](std::size_t k) { return Eigen::Vector3d((*gcol[0])[k], (*gcol[1])[k], (*gcol[2])[k]); };
  std::vector<Motion> motions;
  for (std::size_t i = 0; i + 1 < poses.size(); ++i) {
    Motion m;
    // Never into the initial rest (pose 0): its samples are the bias prior's.
    const std::size_t a = i == 0 ? poses[i].end - 1 : motion_start(poses[i], gyro_at);
    const std::size_t b = motion_end(poses[i + 1], gyro_at);
    for (std::size_t k = a; k <= b; ++k) {
      m.y.push_back(gyro_at(k));
      if (k < b) m.dt.push_back(t[k + 1] - t[k]);
    }
    m.t_start = t[a];
    m.t_end = t[b];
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
