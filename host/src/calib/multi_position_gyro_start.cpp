#include "calib/multi_position_gyro_start.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <utility>

namespace imucal::host::calib {
namespace {

using RowMatrix3d = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

// What bound (2) needs of one motion: delta = |u_end - u_start| and A = sum_k |(d_k + d_k+1) dt_k / 2|,
// d = y - b0 (gyro units x s), so that the integrated rotation at C_g = s D turns by at most s A.
struct MotionReach {
  double delta = 0.0, reach = 0.0;
  std::size_t steps = 0;
};

MotionReach motion_reach(const Motion& m, const Eigen::Vector3d& b0) {
  MotionReach r;
  r.delta = (m.u_end - m.u_start).norm();
  r.steps = m.dt.size();
  for (std::size_t k = 0; k < m.dt.size(); ++k)
    r.reach += ((m.y[k] - b0) + (m.y[k + 1] - b0)).norm() * 0.5 * m.dt[k];
  return r;
}

// Lower bound of motion_residual_sq at C_g = s D: |u_end - R^T u_start| >= delta - angle(R) and
// angle(R) <= s A (the angles of the steps add at most). Widened for rounding by far more than
// the integration's own (a few eps per step): 1e-9 relative and absolute plus 16 eps per step.
double residual_sq_floor(const MotionReach& r, double s) {
  const double eps = std::numeric_limits<double>::epsilon();
  const double turn = s * r.reach * (1.0 + 1e-9) + 1e-9 + 16.0 * eps * double(r.steps);
  const double gap = r.delta * (1.0 - 1e-9) - turn - 1e-9;
  if (!(gap > 0.0)) return 0.0;  // also for a NaN
  return gap * gap * (1.0 - 1e-9);
}

}  // namespace

std::vector<Eigen::Matrix3d> gyro_start_candidates() {
  std::vector<Eigen::Matrix3d> out;
  for (int signs = 0; signs < 8; ++signs) {
    Eigen::Vector3d d(signs & 1 ? -1 : 1, signs & 2 ? -1 : 1, signs & 4 ? -1 : 1);
    for (double e = -9.0; e <= 3.0; e += 0.05)
      out.push_back(std::pow(10.0, e) * d.asDiagonal().toDenseMatrix());
  }
  return out;
}

Eigen::Matrix3d gyro_scale_and_sign_start(const std::vector<Motion>& motions, const Eigen::Vector3d& b0) {
  const std::vector<Eigen::Matrix3d> cand = gyro_start_candidates();
  const std::size_t nc = cand.size(), nm = motions.size();
  if (nm == 0) return cand.front();  // every cost is 0: the scan keeps its first candidate
  std::vector<MotionReach> reach;
  for (const auto& m : motions) reach.push_back(motion_reach(m, b0));
  // The motions integrated in order of length, shortest first.
  std::vector<std::size_t> order(nm);
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return motions[a].y.size() < motions[b].y.size(); });
  // Per candidate: its motions' exact costs (NaN until integrated), how many of `order` are done,
  // and its bound: (sum of exact costs + sum of floors of the rest) (1 - 4 (nm + 1) eps) <= its total.
  const double shrink = 1.0 - 4.0 * double(nm + 1) * std::numeric_limits<double>::epsilon();
  std::vector<double> cost(nc * nm, std::numeric_limits<double>::quiet_NaN());
  std::vector<double> floor_sum(nc, 0.0), exact_sum(nc, 0.0);
  std::vector<std::size_t> done(nc, 0);
  std::vector<double> floor(nc * nm);
  using Entry = std::pair<double, std::size_t>;  // (bound, candidate): least bound first, then index
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for (std::size_t i = 0; i < nc; ++i) {
    const double s = std::abs(cand[i](0, 0));
    for (std::size_t k = 0; k < nm; ++k) {
      floor[i * nm + k] = residual_sq_floor(reach[k], s);
      floor_sum[i] += floor[i * nm + k];
    }
    queue.push({floor_sum[i] * shrink, i});
  }
  double best = std::numeric_limits<double>::infinity();
  std::size_t best_i = nc;  // none yet: the scan's initial C_g (identity)
  while (!queue.empty()) {
    const auto [bound, i] = queue.top();
    if (bound > best) break;  // every other bound is at least this one
    queue.pop();
    if (done[i] < nm) {
      // Integrate one more motion of candidate i: its floor becomes its exact cost.
      const std::size_t k = order[done[i]++];
      const RowMatrix3d c = cand[i];
      const double q = motion_residual_sq(motions[k], c, b0);
      if (!(q < std::numeric_limits<double>::infinity())) continue;  // a NaN or infinite total: never chosen
      cost[i * nm + k] = q;
      exact_sum[i] += q;
      floor_sum[i] -= floor[i * nm + k];
      double rest = 0.0;  // recomputed, not updated: no drift from the subtractions
      for (std::size_t j = done[i]; j < nm; ++j) rest += floor[i * nm + order[j]];
      floor_sum[i] = rest;
      queue.push({(exact_sum[i] + rest) * shrink, i});
      continue;
    }
    // Every motion integrated: the total exactly as motion_cost adds it, in the motions' order.
    double total = 0.0;
    for (std::size_t k = 0; k < nm; ++k) total += cost[i * nm + k];
    // The scan keeps the first (lowest index) of equal costs, and only a cost below infinity.
    if (total < best || (best_i < nc && total == best && i < best_i)) {
      best = total;
      best_i = i;
    }
  }
  return best_i < nc ? cand[best_i] : Eigen::Matrix3d::Identity();
}

}  // namespace imucal::host::calib
