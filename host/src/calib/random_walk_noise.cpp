#include "calib/random_walk_noise.hpp"

#include <algorithm>
#include <cmath>

namespace imucal::host::calib {
namespace {

double g3(double x) { return std::abs(x) * x * x / 6.0; }

}  // namespace

double walk_window_cov(double a, double b, double c, double d) {
  const double t1 = b - a, t2 = d - c;
  const double mid = 0.5 * ((a + b) / 2.0 + (c + d) / 2.0);
  if (t1 <= 0.0 || t2 <= 0.0) {
    // A point (or both): E[min] of the point(s) against the other window's mean.
    if (t1 <= 0.0 && t2 <= 0.0) return std::min(a, c);
    const double p = t1 <= 0.0 ? a : c, lo = t1 <= 0.0 ? c : a, hi = t1 <= 0.0 ? d : b;
    if (p <= lo) return p;
    if (p >= hi) return (lo + hi) / 2.0;
    // mean over [lo, hi] of min(t, p)
    return ((p - lo) * (p + lo) / 2.0 + (hi - p) * p) / (hi - lo);
  }
  const double abs_int = g3(b - c) + g3(a - d) - g3(b - d) - g3(a - c);  // int int |t - s|
  return mid - abs_int / (2.0 * t1 * t2);
}

Eigen::MatrixXd pose_walk_kernel(const std::vector<Pose>& poses, const std::vector<Segment>& segs,
                                 const std::vector<double>& t0) {
  const Eigen::Index np = Eigen::Index(poses.size());
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(np, np);
  std::vector<double> total(poses.size(), 0.0);
  for (std::size_t p = 0; p < poses.size(); ++p) {
    for (const auto& s : segs) {
      if (s.label == poses[p].label) total[p] += double(s.samples());
    }
  }
  for (std::size_t p = 0; p < poses.size(); ++p) {
    for (std::size_t q = p; q < poses.size(); ++q) {
      double sum = 0.0;
      for (const auto& s : segs) {
        if (s.label != poses[p].label || s.file >= t0.size()) continue;
        for (const auto& u : segs) {
          if (u.label != poses[q].label || u.file != s.file) continue;
          const double o = t0[s.file];
          sum += double(s.samples()) * double(u.samples()) *
                 walk_window_cov(s.t_start - o, s.t_end - o, u.t_start - o, u.t_end - o);
        }
      }
      const double w = total[p] * total[q];
      g(Eigen::Index(p), Eigen::Index(q)) = w > 0 ? sum / w : 0.0;
      g(Eigen::Index(q), Eigen::Index(p)) = g(Eigen::Index(p), Eigen::Index(q));
    }
  }
  return g;
}

void add_random_walk(std::vector<Pose>& poses, const std::vector<Segment>& segs,
                     const std::vector<double>& t0, const Eigen::Vector3d& gyro_k,
                     const Eigen::Vector3d& accel_k) {
  if (gyro_k.isZero(0.0) && accel_k.isZero(0.0)) return;
  const Eigen::MatrixXd g = pose_walk_kernel(poses, segs, t0);
  for (std::size_t p = 0; p < poses.size(); ++p) {
    poses[p].index = p;
    poses[p].walk_kernel.resize(poses.size());
    for (std::size_t q = 0; q < poses.size(); ++q)
      poses[p].walk_kernel[q] = g(Eigen::Index(p), Eigen::Index(q));
    poses[p].gyro_walk2 = gyro_k.cwiseAbs2();
    poses[p].accel_walk2 = accel_k.cwiseAbs2();
  }
}

double walk_cov(const Pose& p, const Pose& q) {
  return p.walk_kernel.size() > q.index ? p.walk_kernel[q.index] : 0.0;
}

}  // namespace imucal::host::calib
