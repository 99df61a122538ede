// The pose misfit of calib/linear_fit.hpp assess(): the residuals of the least squares fit of the
// rows against each pose mean's full variance v_k = var_k / n_k + excess_k + K^2 G_kk,
//   chi2_full = sum_k r_k^2 / v_k,  misfit_ratio = sqrt(chi2_full / (K - 4)),
//   misfit_p = P(chi^2(K - 4) >= chi2_full).
//   1. Pose means drawn from the linear model with v_k, samples alternating 2000 / 200 and an
//      excess 4x the larger pose's white variance (so v_k is not proportional to 1 / n_k, and a fit
//      weighted by n_k would not give a chi-square): chi2 over 4000 draws has mean K - 4 and p is
//      uniform (the generalised least squares fit makes it exactly chi-square).
//   2. With an excess 9x the white variance (equal samples) the ratio stays near 1 where the Birge
//      ratio (white alone) is near 3; one pose 20 sigma off gives a ratio > 4 and p < 1e-3.
//   3. The estimate passed in does not enter: a classical estimate without cross-axis terms (large
//      Birge ratio) has the same misfit as the least squares one.
//   4. Not tested (NaN): K <= 4 poses; more poses but a design of rank < 4; rows without a noise
//      estimate (var 0), which are left out and not counted. A noise-free recording's rounding
//      variance (1e-30) against a deterministic 1e-7 is no misfit: the 1 ppm resolution holds it.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "calib/linear_fit.hpp"

using namespace imucal::host;

namespace {

constexpr double kVar = 1e-4;  // per-sample variance, units^2
constexpr double kN = 2000.0;  // samples per pose

// Twelve poses: +-g along each axis (six-position) and +-1 about each axis with a small tilt.
std::vector<Eigen::Vector3d> inputs() {
  std::vector<Eigen::Vector3d> x;
  for (int a = 0; a < 3; ++a) {
    for (const double s : {1.0, -1.0}) {
      Eigen::Vector3d v = Eigen::Vector3d::Zero();
      v(a) = 9.81 * s;
      x.push_back(v);
      Eigen::Vector3d w = Eigen::Vector3d::Constant(0.05);
      w(a) = s;
      x.push_back(w);
    }
  }
  return x;
}

Eigen::Vector4d truth_row() { return Eigen::Vector4d(1.01, 0.002, -0.001, 0.05); }  // M row 0, b

// alternate: samples 2000 / 200 from pose to pose; else 2000 on every pose.
calib::SensorRows draw_rows(std::mt19937_64& rng, double excess, bool alternate = true) {
  std::normal_distribution<double> z(0.0, 1.0);
  const Eigen::Vector4d t = truth_row();
  calib::SensorRows rows;
  std::size_t k = 0;
  for (const Eigen::Vector3d& x : inputs()) {
    calib::FitRow r;
    r.x = x;
    r.n = alternate && k % 2 ? kN / 10.0 : kN;
    r.var = kVar;
    r.excess = excess;
    r.pose = k++;
    r.y = t.head<3>().dot(x) + t(3) + std::sqrt(kVar / r.n + excess) * z(rng);
    for (auto& axis : rows) axis.push_back(r);  // the same row on every output axis: only axis 0 checked
  }
  return rows;
}

}  // namespace

TEST_CASE("pose misfit: chi2 against the full variance is chi-square with K - 4 dof", "[calib][misfit]") {
  std::mt19937_64 rng(11);
  const int draws = 4000;
  const double dof = double(inputs().size()) - 4.0;
  double mean_chi2 = 0.0;
  int p_below_5pct = 0, p_below_50pct = 0;
  for (int d = 0; d < draws; ++d) {
    const calib::SensorRows rows = draw_rows(rng, 4.0 * kVar / kN);
    const calib::FitQuality q = calib::assess(calib::fit_rows(rows), rows);
    mean_chi2 += q.misfit_ratio(0) * q.misfit_ratio(0) * dof / draws;
    p_below_5pct += q.misfit_p(0) < 0.05;
    p_below_50pct += q.misfit_p(0) < 0.5;
  }
  // sd of the mean: sqrt(2 dof / draws) = 0.063 for dof 8
  CHECK(mean_chi2 == Approx(dof).margin(0.25));
  // binomial sd: 0.0034 at 5 %, 0.0079 at 50 %
  CHECK(double(p_below_5pct) / draws == Approx(0.05).margin(0.015));
  CHECK(double(p_below_50pct) / draws == Approx(0.5).margin(0.03));
}

TEST_CASE("pose misfit: a pose off the model by 20 sigma is named, the excess is in the variance",
          "[calib][misfit]") {
  std::mt19937_64 rng(12);
  const double excess = 9.0 * kVar / kN;  // the correlated part 9x the white one (equal samples)
  calib::SensorRows rows = draw_rows(rng, excess, false);
  calib::FitQuality q = calib::assess(calib::fit_rows(rows), rows);
  CHECK(q.misfit_ratio(0) < 2.0);
  CHECK(q.misfit_p(0) > 1e-3);
  CHECK(q.misfit_poses[0] == 12);
  // Against the white variance alone the same rows look misfit (the Birge ratio).
  CHECK(q.birge_ratio(0) > 2.2);
  rows[0][4].y += 20.0 * std::sqrt(kVar / rows[0][4].n + excess);
  q = calib::assess(calib::fit_rows(rows), rows);
  CHECK(q.misfit_ratio(0) > 4.0);
  CHECK(q.misfit_p(0) < 1e-3);
}

TEST_CASE("pose misfit: the estimate passed in does not enter (classical methods leave terms out)",
          "[calib][misfit]") {
  std::mt19937_64 rng(13);
  const calib::SensorRows rows = draw_rows(rng, 0.0);
  const calib::SensorEstimate lsq = calib::fit_rows(rows);
  calib::SensorEstimate diagonal = lsq;  // six-position: off-diagonals set to 0
  diagonal.matrix(0, 1) = diagonal.matrix(0, 2) = 0.0;
  const calib::FitQuality a = calib::assess(lsq, rows), b = calib::assess(diagonal, rows);
  CHECK(b.birge_ratio(0) > 10.0 * a.birge_ratio(0));
  CHECK(b.misfit_ratio(0) == a.misfit_ratio(0));
  CHECK(b.misfit_p(0) == a.misfit_p(0));
}

TEST_CASE("pose misfit: not tested with K <= 4 poses, rank < 4, or rows without noise", "[calib][misfit]") {
  std::mt19937_64 rng(14);
  calib::SensorRows rows = draw_rows(rng, 0.0);
  const calib::SensorEstimate est = calib::fit_rows(rows);
  calib::SensorRows four = rows;
  for (auto& axis : four) axis.resize(4);
  calib::FitQuality q = calib::assess(est, four);
  CHECK(std::isnan(q.misfit_ratio(0)));
  CHECK(std::isnan(q.misfit_p(0)));
  // Twelve poses whose inputs span only x and the bias (rank 2).
  calib::SensorRows flat = rows;
  for (auto& r : flat[0]) r.x = Eigen::Vector3d(r.x(0), 0.0, 0.0);
  q = calib::assess(est, flat);
  CHECK(q.misfit_poses[0] == 12);
  CHECK(std::isnan(q.misfit_ratio(0)));
  // Rows without a noise estimate (var 0) are left out and not counted: 3 left, not tested.
  calib::SensorRows some = rows;
  for (std::size_t k = 0; k < 9; ++k) some[0][k].var = 0.0;
  q = calib::assess(est, some);
  CHECK(q.misfit_poses[0] == 3);
  CHECK(std::isnan(q.misfit_ratio(0)));
  for (auto& r : some[0]) r.var = 0.0;
  q = calib::assess(est, some);
  CHECK(q.misfit_poses[0] == 0);
  CHECK(std::isnan(q.misfit_p(0)));
  // A noise-free recording: exact means but for an unmodelled 1e-7 on every third pose (the
  // horizontal Earth rate of a gyro, say), and only the arithmetic's variance (1e-30): tested
  // against the 1 ppm resolution (1e-5 here), not a misfit. Without it the ratio would be ~1e8.
  calib::SensorRows exact = rows;
  const Eigen::Vector4d t = truth_row();
  for (std::size_t k = 0; k < exact[0].size(); ++k) {
    calib::FitRow& r = exact[0][k];
    r.y = t.head<3>().dot(r.x) + t(3) + (k % 3 == 0 ? 1e-7 : 0.0);
    r.var = 1e-30;
  }
  q = calib::assess(est, exact);
  CHECK(q.misfit_poses[0] == 12);
  CHECK(q.misfit_ratio(0) < 0.1);
  CHECK(q.misfit_p(0) > 0.5);
}
