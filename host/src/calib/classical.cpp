#include "calib/classical.hpp"

#include <algorithm>
#include <cmath>

#include "calib/flicker_kernel.hpp"
#include "calib/random_walk_noise.hpp"
#include "io/errors.hpp"

namespace imucal::host::calib {
namespace {

// Two readings l1, l2 (variances v1, v2 of the means) at true inputs x1, x2 of a line l = m x + b.
// v = white variance of the mean, e = its correlated excess (correlated_noise.hpp), w = the
// variance of l1 - l2 from the bias's random walk (random_walk_noise.hpp; 0 when not modelled).
struct TwoPoint {
  double slope, slope_sigma, slope_sigma_white;
};
// f: the flicker excess of l1 - l2 from where the two poses' segments lie (flicker_kernel.hpp:
// c F); NaN when not known (different recordings): then e1 + e2, independent.
TwoPoint two_point(double x1, double l1, double v1, double e1, double x2, double l2, double v2, double e2,
                   double w, double f) {
  const double dx = x1 - x2;
  const double flicker = std::isfinite(f) ? f : e1 + e2;
  return {(l1 - l2) / dx, std::sqrt(v1 + v2 + flicker + w) / std::abs(dx), std::sqrt(v1 + v2) / std::abs(dx)};
}

// c F of the difference of two pose means (flicker_kernel.hpp), c of the output axis; NaN when F is
// not known.
double flicker_var(const Pose& p1, const Pose& p2, double c) {
  return std::max(0.0, c) * flicker_difference_factor(p1, p2);
}

// 1-sigma of (l1 + l2) / 2 (a bias): white variances v, excesses e either independent or common
// to the two poses (adjacent holds share the slow flicker), the larger of the two; w = the variance
// of l1 + l2 from the random walk.
double mean_sigma(double v1, double e1, double v2, double e2, double w) {
  const double indep = v1 + e1 + v2 + e2;
  const double common = v1 + v2 + (std::sqrt(e1) + std::sqrt(e2)) * (std::sqrt(e1) + std::sqrt(e2));
  return std::sqrt(std::max(indep, common) + w) / 2.0;
}

// K^2 (G_11 + G_22 +- 2 G_12): the walk's variance of l1 +- l2.
double walk_var(const Pose& p1, const Pose& p2, double k2, double sign) {
  return k2 * (walk_cov(p1, p1) + walk_cov(p2, p2) + 2.0 * sign * walk_cov(p1, p2));
}

const Pose& need(const std::vector<Pose>& poses, const SegmentLabel& l) { return *find_pose(poses, l); }

void require(const std::vector<Pose>& poses, const std::vector<SegmentLabel>& wanted,
             const std::string& method, const std::string& files) {
  const std::string missing = missing_labels(poses, wanted);
  if (!missing.empty()) throw InputError(files + ": " + method + ": " + missing);
}

// The six-position static test: accel bias and scale (Eq. 3.1, 3.2) and gyro bias (Eq. 3.1) from
// the up/down static pose of each axis.
void fit_six_position_static_test(const std::vector<Pose>& poses, ClassicalResult& r) {
  for (int a = 0; a < 3; ++a) {
    const Pose& up = need(poses, {Motion::kStatic, a, 1});
    const Pose& dn = need(poses, {Motion::kStatic, a, -1});
    const double vu = up.accel_var(a) / double(up.samples), vd = dn.accel_var(a) / double(dn.samples);
    const double eu = up.accel_excess(a), ed = dn.accel_excess(a);
    const double k2a = up.accel_walk2(a), k2g = up.gyro_walk2(a);
    const TwoPoint s =
        two_point(up.accel_truth(a), up.accel_mean(a), vu, eu, dn.accel_truth(a), dn.accel_mean(a), vd, ed,
                  walk_var(up, dn, k2a, -1.0), flicker_var(up, dn, up.accel_flicker_c(a)));
    r.accel.matrix(a, a) = s.slope;
    r.accel.matrix_sigma(a, a) = s.slope_sigma;
    r.accel.matrix_sigma_white(a, a) = s.slope_sigma_white;
    r.accel.bias(a) = (up.accel_mean(a) + dn.accel_mean(a)) / 2.0;
    r.accel.bias_sigma(a) = mean_sigma(vu, eu, vd, ed, walk_var(up, dn, k2a, 1.0));
    r.accel.bias_sigma_white(a) = std::sqrt(vu + vd) / 2.0;
    const double gu = up.gyro_var(a) / double(up.samples), gd = dn.gyro_var(a) / double(dn.samples);
    r.gyro.bias(a) = (up.gyro_mean(a) + dn.gyro_mean(a)) / 2.0;
    r.gyro.bias_sigma(a) =
        mean_sigma(gu, up.gyro_excess(a), gd, dn.gyro_excess(a), walk_var(up, dn, k2g, 1.0));
    r.gyro.bias_sigma_white(a) = std::sqrt(gu + gd) / 2.0;
  }
}

// Column j of the gyro's M from the rot_j pair (rows: all outputs when off_diagonal, else j only).
bool gyro_column(const std::vector<Pose>& poses, int j, bool off_diagonal, SensorEstimate& g) {
  const Pose* ccw = find_pose(poses, {Motion::kRate, j, 1});
  const Pose* cw = find_pose(poses, {Motion::kRate, j, -1});
  if (!ccw || !cw) return false;
  for (int i = 0; i < 3; ++i) {
    if (i != j && !off_diagonal) continue;
    const TwoPoint s = two_point(
        ccw->gyro_truth(j), ccw->gyro_mean(i), ccw->gyro_var(i) / double(ccw->samples), ccw->gyro_excess(i),
        cw->gyro_truth(j), cw->gyro_mean(i), cw->gyro_var(i) / double(cw->samples), cw->gyro_excess(i),
        walk_var(*ccw, *cw, ccw->gyro_walk2(i), -1.0), flicker_var(*ccw, *cw, ccw->gyro_flicker_c(i)));
    g.matrix(i, j) = s.slope;
    g.matrix_sigma(i, j) = s.slope_sigma;
    g.matrix_sigma_white(i, j) = s.slope_sigma_white;
  }
  return true;
}

}  // namespace

ClassicalResult six_position(const std::vector<Pose>& poses, const std::string& files) {
  require(poses, all_static_labels(), "six-position", files);
  ClassicalResult r;
  fit_six_position_static_test(poses, r);
  for (int j = 0; j < 3; ++j) {
    if (!gyro_column(poses, j, false, r.gyro)) {
      r.notes.push_back(std::string("gyro scale factor ") + "xyz"[j] + " not estimated (set to 0): " +
                        missing_labels(poses, {{Motion::kRate, j, 1}, {Motion::kRate, j, -1}}));
    }
  }
  r.notes.push_back("off-diagonals (non-orthogonality) not estimated by six-position: set to 0");
  return r;
}

ClassicalResult rate_test(const std::vector<Pose>& poses, const std::string& files) {
  std::vector<SegmentLabel> wanted = all_static_labels();
  for (const auto& l : all_rate_labels()) wanted.push_back(l);
  require(poses, wanted, "rate-test", files);
  ClassicalResult r;
  fit_six_position_static_test(poses, r);
  for (int j = 0; j < 3; ++j) {
    gyro_column(poses, j, true, r.gyro);
    const Pose& up = need(poses, {Motion::kStatic, j, 1});
    const Pose& dn = need(poses, {Motion::kStatic, j, -1});
    for (int i = 0; i < 3; ++i) {
      if (i == j) continue;
      const TwoPoint s = two_point(
          up.accel_truth(j), up.accel_mean(i), up.accel_var(i) / double(up.samples), up.accel_excess(i),
          dn.accel_truth(j), dn.accel_mean(i), dn.accel_var(i) / double(dn.samples), dn.accel_excess(i),
          walk_var(up, dn, up.accel_walk2(i), -1.0), flicker_var(up, dn, up.accel_flicker_c(i)));
      r.accel.matrix(i, j) = s.slope;
      r.accel.matrix_sigma(i, j) = s.slope_sigma;
      r.accel.matrix_sigma_white(i, j) = s.slope_sigma_white;
    }
  }
  return r;
}

}  // namespace imucal::host::calib
