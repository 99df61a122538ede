#include "calib/linear_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "calib/flicker_kernel.hpp"
#include "noise/chi_squared.hpp"
#include "noise/flicker_band_kernel.hpp"

namespace imucal::host::calib {
namespace {

// The misfit's resolution, a fraction of the rows' largest pose mean (linear_fit.hpp FitQuality).
constexpr double kMisfitResolution = 1e-6;

Eigen::MatrixXd weighted_design(const std::vector<FitRow>& rows, Eigen::VectorXd* y) {
  Eigen::MatrixXd a(rows.size(), 4);
  if (y) y->resize(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const double s = std::sqrt(rows[k].n);
    a.row(k) << s * rows[k].x(0), s * rows[k].x(1), s * rows[k].x(2), s;
    if (y) (*y)(k) = s * rows[k].y;
  }
  return a;
}

// The flicker's meat V Sigma V^T (linear_fit.hpp) of one output row; false when a row has no
// windows (then the independent / common excess is used). *banded: every row gives the band's end;
// the meat is then the one per unit c (c = 1; the caller scales it and adds c's own error).
bool flicker_meat(const std::vector<FitRow>& rows, Eigen::Matrix4d& meat, bool* banded) {
  struct W {
    FitWindow w;
    Eigen::Vector4d v;  // the window's weight in the parameters (before N^-1)
    double c;
  };
  std::vector<W> all;
  const double tau_max = rows.empty() ? 0.0 : rows.front().flicker_tau_max;
  *banded = tau_max > 0.0;
  for (const auto& r : rows) *banded = *banded && r.flicker_tau_max == tau_max;
  for (const auto& r : rows) {
    if (r.windows.empty()) return false;
    double nk = 0.0;
    for (const auto& w : r.windows) nk += w.samples;
    if (!(nk > 0.0)) return false;
    Eigen::Vector4d ak;
    ak << r.x, 1.0;
    for (const auto& w : r.windows)
      all.push_back({w, r.n * ak * (w.samples / nk), std::max(0.0, r.flicker_c)});
  }
  meat.setZero();
  std::map<std::size_t, std::vector<std::size_t>> by_file;
  for (std::size_t j = 0; j < all.size(); ++j) by_file[all[j].w.file].push_back(j);
  const double two_ln2 = 2.0 * std::log(2.0);
  for (const auto& f : by_file) {
    const std::vector<std::size_t>& idx = f.second;
    const double c = *banded ? 1.0 : all[idx.front()].c;
    if (!(c > 0.0)) continue;
    const double h = c / two_ln2;
    const std::size_t n = idx.size();
    Eigen::MatrixXd k(n, n);
    Eigen::VectorXd m(n);
    double total = 0.0;
    for (std::size_t a = 0; a < n; ++a) total += all[idx[a]].w.samples;
    for (std::size_t a = 0; a < n; ++a) {
      m(a) = all[idx[a]].w.samples / total;
      for (std::size_t b = 0; b < n; ++b) {
        const FitWindow &wa = all[idx[a]].w, &wb = all[idx[b]].w;
        k(a, b) = *banded
                      ? noise::flicker_band_window_kernel(wa.t_start, wa.t_end, wb.t_start, wb.t_end, tau_max)
                      : flicker_window_kernel(wa.t_start, wa.t_end, wb.t_start, wb.t_end);
      }
    }
    const double kappa = *banded ? 0.0 : c * m.squaredNorm() / h - m.dot(k * m);
    Eigen::MatrixXd v(4, n);
    for (std::size_t a = 0; a < n; ++a) v.col(a) = all[idx[a]].v;
    const Eigen::MatrixXd sigma = h * (k.array() + kappa).matrix();
    meat += v * sigma * v.transpose();
  }
  return true;
}

// The pose misfit of one output row (linear_fit.hpp FitQuality): the generalised least squares fit
// of the rows with a noise estimate (var > 0) on the design scaled by 1 / sqrt(v_k), its chi2.
void pose_misfit(const std::vector<FitRow>& rows, FitQuality& q, int i) {
  std::vector<const FitRow*> used;
  std::vector<double> v;
  double output = 0.0;  // the largest pose mean, the output's units (SI or counts)
  for (const auto& r : rows) output = std::max(output, std::abs(r.y));
  const double resolution = kMisfitResolution * output;
  for (const auto& r : rows) {
    if (!(r.var > 0.0) || !(r.n > 0.0)) continue;  // no noise estimate: nothing to test it against
    const double walk = r.pose < r.walk_kernel.size() ? r.walk2 * r.walk_kernel[r.pose] : 0.0;
    used.push_back(&r);
    v.push_back(r.var / r.n + std::max(0.0, r.excess) + std::max(0.0, walk) + resolution * resolution);
  }
  q.misfit_poses[i] = static_cast<int>(used.size());
  if (used.size() <= 4) return;
  Eigen::MatrixXd a(used.size(), 4);
  Eigen::VectorXd y(used.size());
  for (std::size_t k = 0; k < used.size(); ++k) {
    const double w = 1.0 / std::sqrt(v[k]);
    a.row(Eigen::Index(k)) << w * used[k]->x.transpose(), w;
    y(Eigen::Index(k)) = w * used[k]->y;
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  qr.setThreshold(1e-10);
  if (qr.rank() < 4) return;
  const double chi2 = (y - a * qr.solve(y)).squaredNorm();
  const double dof = double(used.size() - 4);
  q.misfit_ratio(i) = std::sqrt(chi2 / dof);
  q.misfit_p(i) = 1.0 - noise::chi2_cdf(chi2, dof);
}

}  // namespace

SensorEstimate fit_rows(const SensorRows& rows) {
  SensorEstimate est;
  for (int i = 0; i < 3; ++i) {
    Eigen::VectorXd y;
    const Eigen::MatrixXd a = weighted_design(rows[i], &y);
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
    qr.setThreshold(1e-10);
    if (rows[i].size() < 4 || qr.rank() < 4) {
      throw std::invalid_argument(std::string("output ") + "xyz"[i] + ": " + std::to_string(qr.rank()) +
                                  " independent poses, 4 needed");
    }
    const Eigen::Vector4d theta = qr.solve(y);
    est.matrix.row(i) = theta.head<3>().transpose();
    est.bias(i) = theta(3);
    // Sandwich covariance: N^-1 (sum n^2 v a a^T) N^-1, N = A W A^T, v = var / n (+ excess).
    const Eigen::Matrix4d normal = a.transpose() * a;
    Eigen::Matrix4d meat = Eigen::Matrix4d::Zero(), meat_white = Eigen::Matrix4d::Zero();
    std::map<std::size_t, Eigen::Vector4d> common;  // g_f per recording
    for (std::size_t k = 0; k < rows[i].size(); ++k) {
      Eigen::Vector4d ak;
      ak << rows[i][k].x, 1.0;
      const double n = rows[i][k].n;
      meat_white += n * rows[i][k].var * ak * ak.transpose();
      meat += (n * rows[i][k].var + n * n * rows[i][k].excess) * ak * ak.transpose();
      for (const auto& fs : rows[i][k].file_share) {
        auto it = common.emplace(fs.first, Eigen::Vector4d::Zero()).first;
        it->second += n * fs.second * std::sqrt(rows[i][k].excess) * ak;
      }
    }
    const Eigen::Matrix4d ninv = normal.ldlt().solve(Eigen::Matrix4d::Identity());
    const Eigen::Matrix4d cov_white = ninv * meat_white * ninv;
    // The excess independent from pose to pose, or common to all poses (slow flicker, drift):
    // the larger of the two per parameter.
    const Eigen::Matrix4d cov_indep = ninv * meat * ninv;
    Eigen::Matrix4d meat_common = meat_white;
    for (const auto& g : common) meat_common += g.second * g.second.transpose();
    const Eigen::Matrix4d cov_common = ninv * meat_common * ninv;
    Eigen::Matrix4d cov = cov_indep.diagonal().cwiseMax(cov_common.diagonal()).asDiagonal();
    // The flicker from where the segments lie, when every row gives them (linear_fit.hpp).
    Eigen::Matrix4d meat_flicker;
    bool banded = false;
    const bool windows = flicker_meat(rows[i], meat_flicker, &banded);
    if (windows && !banded) {
      const Eigen::Matrix4d cov_flicker = ninv * (meat_white + meat_flicker) * ninv;
      // Without the band's end the bias keeps the larger of the two (linear_fit.hpp).
      for (int j = 0; j < 3; ++j) cov(j, j) = cov_flicker(j, j);
    }
    // The random walk: correlated across every pose of one recording (random_walk_noise.hpp).
    Eigen::Matrix4d meat_walk = Eigen::Matrix4d::Zero();
    for (std::size_t k = 0; k < rows[i].size(); ++k) {
      const FitRow& rk = rows[i][k];
      if (!(rk.walk2 > 0.0)) continue;
      Eigen::Vector4d ak;
      ak << rk.x, 1.0;
      for (std::size_t l = 0; l < rows[i].size(); ++l) {
        const FitRow& rl = rows[i][l];
        if (!(rl.walk2 > 0.0) || rl.pose >= rk.walk_kernel.size()) continue;
        Eigen::Vector4d al;
        al << rl.x, 1.0;
        meat_walk +=
            rk.n * rl.n * std::sqrt(rk.walk2 * rl.walk2) * rk.walk_kernel[rl.pose] * ak * al.transpose();
      }
    }
    const Eigen::Vector4d walk = (ninv * meat_walk * ninv).diagonal();
    cov += Eigen::Matrix4d(walk.asDiagonal());
    if (windows && banded) {
      // Every term from the band: W + the flicker with c's own error (flicker_kernel.hpp), per
      // unit c U; W = white + walk.
      const Eigen::Matrix4d unit = ninv * meat_flicker * ninv;
      const double c = std::max(0.0, rows[i].front().flicker_c);
      const double sc = std::max(0.0, rows[i].front().flicker_c_sigma);
      for (int j = 0; j < 4; ++j) {
        const double w = cov_white(j, j) + walk(j);
        cov(j, j) = w + flicker_excess_with_level_error(w, c, sc, std::max(0.0, unit(j, j)));
      }
    }
    for (int j = 0; j < 3; ++j) {
      est.matrix_sigma(i, j) = std::sqrt(std::max(0.0, cov(j, j)));
      est.matrix_sigma_white(i, j) = std::sqrt(std::max(0.0, cov_white(j, j)));
    }
    est.bias_sigma(i) = std::sqrt(std::max(0.0, cov(3, 3)));
    est.bias_sigma_white(i) = std::sqrt(std::max(0.0, cov_white(3, 3)));
  }
  return est;
}

bool sigma_has_flicker(const std::vector<FitRow>& rows) {
  if (rows.empty()) return false;
  if (rows.front().flicker_c > 0.0) return true;
  bool banded_with_windows = rows.front().flicker_tau_max > 0.0;
  for (const auto& r : rows) banded_with_windows = banded_with_windows && !r.windows.empty();
  return banded_with_windows && rows.front().flicker_c_sigma > 0.0;
}

FitQuality assess(const SensorEstimate& est, const SensorRows& rows) {
  FitQuality q;
  for (int i = 0; i < 3; ++i) {
    double ss = 0.0, nsum = 0.0, chi2 = 0.0;
    for (const auto& r : rows[i]) {
      const double res = r.y - (est.matrix.row(i).dot(r.x) + est.bias(i));
      ss += r.n * res * res;
      nsum += r.n;
      if (r.var > 0) chi2 += r.n * res * res / r.var;
    }
    q.residual_rms(i) = nsum > 0 ? std::sqrt(ss / nsum) : 0.0;
    if (rows[i].size() > 4) q.birge_ratio(i) = std::sqrt(chi2 / double(rows[i].size() - 4));
    q.poses[i] = static_cast<int>(rows[i].size());
    if (rows[i].empty()) continue;
    pose_misfit(rows[i], q, i);
    const Eigen::MatrixXd a = weighted_design(rows[i], nullptr);
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(a);
    const auto& sv = svd.singularValues();
    const double c = sv(sv.size() - 1) > 0 ? sv(0) / sv(sv.size() - 1) : INFINITY;
    q.condition = std::max(q.condition, c);
  }
  return q;
}

}  // namespace imucal::host::calib
