#include "align/clock_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "io/errors.hpp"

namespace imucal::host::align {
namespace {

struct Params {
  double c, s;
  Eigen::MatrixXd A;
  Eigen::Vector3d b;
};

// A, b by linear least squares with tau fixed.
void solve_affine(const std::vector<double>& t, const Eigen::Matrix3Xd& w, const ReferenceSignal& ref,
                  const std::vector<double>& wt, double t_mid, Params& p) {
  const int d = ref.dims();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(d + 1, d + 1), C = Eigen::MatrixXd::Zero(3, d + 1);
  std::size_t hint = 0;
  Eigen::VectorXd x(d + 1);
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (wt[i] == 0.0) continue;
    Eigen::Vector3d v, dv;
    ref.eval(p.c + (1.0 + p.s) * (t[i] - t_mid), hint, v, dv);
    x.head(d) = v.head(d);
    x(d) = 1.0;
    M += wt[i] * x * x.transpose();
    C += wt[i] * w.col(i) * x.transpose();
  }
  const Eigen::MatrixXd AB = M.ldlt().solve(C.transpose()).transpose();
  p.A = AB.leftCols(d);
  p.b = AB.col(d);
}

// One Gauss-Newton step; returns the normal matrix of the last linearisation.
Eigen::MatrixXd gauss_newton(const std::vector<double>& t, const Eigen::Matrix3Xd& w,
                             const ReferenceSignal& ref, const std::vector<double>& wt, double t_mid,
                             bool fit_s, Params& p, int iters) {
  const int d = ref.dims();
  const int nt = fit_s ? 2 : 1, P = nt + 3 * d + 3;
  Eigen::MatrixXd N(P, P);
  for (int it = 0; it < iters; ++it) {
    N.setZero();
    Eigen::VectorXd g = Eigen::VectorXd::Zero(P);
    Eigen::Matrix<double, 3, Eigen::Dynamic> J(3, P);
    std::size_t hint = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (wt[i] == 0.0) continue;
      const double u = t[i] - t_mid;
      Eigen::Vector3d v, dv;
      ref.eval(p.c + (1.0 + p.s) * u, hint, v, dv);
      const Eigen::Vector3d r = w.col(i) - p.A * v.head(d) - p.b;
      const Eigen::Vector3d Adv = p.A * dv.head(d);
      J.setZero();
      J.col(0) = -Adv;
      if (fit_s) J.col(1) = -Adv * u;
      for (int j = 0; j < 3; ++j) {
        for (int k = 0; k < d; ++k) J(j, nt + j * d + k) = -v(k);
        J(j, nt + 3 * d + j) = -1.0;
      }
      N.noalias() += wt[i] * J.transpose() * J;
      g.noalias() += wt[i] * J.transpose() * r;
    }
    const Eigen::VectorXd step = -N.ldlt().solve(g);
    p.c += step(0);
    if (fit_s) p.s += step(1);
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < d; ++k) p.A(j, k) += step(nt + j * d + k);
    for (int j = 0; j < 3; ++j) p.b(j) += step(nt + 3 * d + j);
    if (std::abs(step(0)) < 1e-10 && (!fit_s || std::abs(step(1)) < 1e-12)) break;
  }
  return N;
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

ClockFit fit_clock(const std::vector<double>& t, const Eigen::Matrix3Xd& w, const ReferenceSignal& ref,
                   double lag, double skew0, const FitOptions& opt) {
  const std::size_t n = t.size();
  const int d = ref.dims();
  ClockFit f;
  f.state.assign(n, SampleState::kUncovered);
  // Coverage at the initial lag; the mean covered IMU time is the fit's epoch t_mid.
  std::size_t hint = 0;
  double sum_t = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double tau = t[i] + lag + opt.fixed_skew.value_or(skew0) * (t[i] - t.back() / 2);
    if (ref.covered(tau, hint) && t[i] >= opt.edge_s && t[i] <= t.back() - opt.edge_s) {
      f.state[i] = SampleState::kUsed;
      sum_t += t[i];
      ++f.covered;
    }
  }
  const std::size_t P = (opt.fixed_skew ? 1 : 2) + 3 * d + 3;
  if (f.covered < 10 * P) {
    throw InputError("the reference covers " + std::to_string(f.covered) +
                     " IMU samples at the correlation peak; the fit needs at least " +
                     std::to_string(10 * P));
  }
  f.t_mid = sum_t / double(f.covered);
  const double s0 = opt.fixed_skew.value_or(skew0);
  Params p{lag + f.t_mid + s0 * (f.t_mid - t.back() / 2), s0, Eigen::MatrixXd::Identity(3, d),
           Eigen::Vector3d::Zero()};
  const std::vector<SampleState> covered_state = f.state;
  std::vector<SampleState> st = covered_state;
  std::vector<char> win_masked;
  Eigen::MatrixXd N;
  const long nwin = static_cast<long>(std::floor(t.back() / opt.window_s)) + 1;
  // Residuals of every covered sample at p (coverage recomputed), their window RMS and its median.
  std::vector<double> ms(nwin), cnt(nwin);
  auto windows = [&](const Params& q) {
    std::fill(ms.begin(), ms.end(), 0.0);
    std::fill(cnt.begin(), cnt.end(), 0.0);
    f.residual.assign(n, std::numeric_limits<double>::quiet_NaN());
    std::size_t h = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double tau = q.c + (1.0 + q.s) * (t[i] - f.t_mid);
      if (!ref.covered(tau, h) || t[i] < opt.edge_s || t[i] > t.back() - opt.edge_s) continue;
      Eigen::Vector3d v, dv;
      ref.eval(tau, h, v, dv);
      const double e = (w.col(i) - q.A * v.head(d) - q.b).norm();
      f.residual[i] = e;
      const long j = static_cast<long>(t[i] / opt.window_s);
      ms[j] += e * e;
      cnt[j] += 1.0;
    }
    std::vector<double> rms_list;
    for (long j = 0; j < nwin; ++j) {
      if (cnt[j] > 0.0) {
        ms[j] = std::sqrt(ms[j] / cnt[j]);
        rms_list.push_back(ms[j]);
      }
    }
    return median(rms_list);
  };
  auto window_of = [&](std::size_t i) { return static_cast<long>(t[i] / opt.window_s); };
  std::vector<double> wt(n);
  for (std::size_t i = 0; i < n; ++i) wt[i] = st[i] == SampleState::kUsed ? 1.0 : 0.0;
  // Stage 0, a robust start with the skew held: window weights 1 / (1 + (rms / (1.5 median))^2)
  // (Cauchy), so that a stretch of other motion cannot bend the nuisance terms A, b to itself.
  for (int r = 0; r < opt.max_rounds; ++r) {
    const double c_before = p.c;
    solve_affine(t, w, ref, wt, f.t_mid, p);
    gauss_newton(t, w, ref, wt, f.t_mid, false, p, 30);
    const double med = windows(p);
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(f.residual[i])) {
        wt[i] = 0.0;
        continue;
      }
      const double z = ms[window_of(i)] / (1.5 * med);
      wt[i] = 1.0 / (1.0 + z * z);
    }
    if (std::abs(p.c - c_before) < 1e-7) break;
  }
  // Stage 1 holds the skew (at 0 or the fixed value) while the hard mask settles, so that a
  // disagreeing stretch cannot pull the skew and spread its residual over the record; stage 2 frees it.
  bool skew_free = false;
  const int stages = opt.fixed_skew ? 1 : 2;
  int stage = 1;
  double med = windows(p);
  for (f.rounds = 1; f.rounds <= 2 * opt.max_rounds; ++f.rounds) {
    std::vector<char> masked(nwin, 0);
    for (long j = 0; j < nwin; ++j) masked[j] = cnt[j] > 0.0 && ms[j] > opt.mask_factor * med;
    std::vector<SampleState> next(n, SampleState::kUncovered);
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(f.residual[i])) continue;
      next[i] = masked[window_of(i)] ? SampleState::kMasked : SampleState::kUsed;
      wt[i] = next[i] == SampleState::kUsed ? 1.0 : 0.0;
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (next[i] == SampleState::kUncovered) wt[i] = 0.0;
    }
    const bool same = next == st && f.rounds > 1;
    st = next;
    win_masked = masked;
    if (same || f.rounds == stage * opt.max_rounds) {
      if (stage == stages) break;
      ++stage;
      skew_free = true;
    }
    solve_affine(t, w, ref, wt, f.t_mid, p);
    N = gauss_newton(t, w, ref, wt, f.t_mid, skew_free, p, 30);
    med = windows(p);
  }
  f.rounds = std::min(f.rounds, 2 * opt.max_rounds);
  f.state = st;
  f.c = p.c;
  f.skew = p.s;
  f.A = p.A;
  f.b = p.b;
  // Residual statistics over the used samples.
  double rss = 0.0, sig = 0.0, r01 = 0.0, r00 = 0.0;
  Eigen::Vector3d prev = Eigen::Vector3d::Zero();
  bool have_prev = false;
  hint = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (st[i] != SampleState::kUsed) {
      have_prev = false;
      continue;
    }
    Eigen::Vector3d v, dv;
    ref.eval(f.tau(t[i]), hint, v, dv);
    const Eigen::Vector3d r = w.col(i) - p.A * v.head(d) - p.b;
    rss += r.squaredNorm();
    sig += (p.A * v.head(d)).squaredNorm();
    if (have_prev) {
      r01 += r.dot(prev);
      r00 += r.squaredNorm();
    }
    prev = r;
    have_prev = true;
    ++f.used;
  }
  if (f.used * 2 < f.covered) {
    throw InputError(
        "the IMU and the reference disagree on " + std::to_string(f.covered - f.used) + " of the " +
        std::to_string(f.covered) +
        " covered samples (residual above the masking threshold): not the same motion, or frames not "
        "rigidly connected");
  }
  const double dof = 3.0 * double(f.used) - double(P);
  const double s2 = rss / dof;
  f.residual_rms = std::sqrt(rss / double(f.used));
  f.signal_rms = std::sqrt(sig / double(f.used));
  f.rho = r00 > 0.0 ? std::max(0.0, r01 / r00) : 0.0;
  f.inflation = std::sqrt((1.0 + f.rho) / std::max(1e-6, 1.0 - f.rho));
  const Eigen::MatrixXd cov =
      N.ldlt().solve(Eigen::MatrixXd::Identity(N.rows(), N.cols())) * s2 * (f.inflation * f.inflation);
  f.sigma_c = std::sqrt(cov(0, 0));
  if (!opt.fixed_skew) {
    f.sigma_skew = std::sqrt(cov(1, 1));
    f.cov_cs = cov(0, 1);
  }
  // Masked stretches: runs of masked windows.
  for (long j = 0; j < static_cast<long>(win_masked.size()); ++j) {
    if (!win_masked[j]) continue;
    Stretch s;
    double e2 = 0.0;
    bool first = true;
    long k = j;
    while (k < static_cast<long>(win_masked.size()) && win_masked[k]) ++k;
    for (std::size_t i = 0; i < n; ++i) {
      const long wi = static_cast<long>(t[i] / opt.window_s);
      if (wi < j || wi >= k || st[i] != SampleState::kMasked) continue;
      if (first) s.t_start = t[i];
      first = false;
      s.t_end = t[i];
      e2 += f.residual[i] * f.residual[i];
      ++s.samples;
    }
    s.rms = s.samples ? std::sqrt(e2 / double(s.samples)) : 0.0;
    if (s.samples) f.masked.push_back(s);
    j = k;
  }
  return f;
}

}  // namespace imucal::host::align
