// The fitted noise terms' 1-sigma by the sandwich over correlated Allan points; see term_sigma.hpp.
#include "noise/term_sigma.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

#include "io/worker_threads.hpp"
#include "noise/avar_covariance.hpp"
#include "noise/flicker_band_kernel.hpp"

namespace imucal::host::noise {
namespace {

constexpr double kBiasFactor = kBiasInstabilityFactor;
constexpr int kBandColumn = 5;  // theta = ln tau_max, after the five coefficients

// The sandwich covariance of the parameters `cols` (columns of J); empty when singular.
Eigen::MatrixXd sandwich(const Eigen::MatrixXd& J, const Eigen::VectorXd& W, const Eigen::MatrixXd& S,
                         const std::vector<int>& cols) {
  const auto n = static_cast<Eigen::Index>(cols.size());
  Eigen::MatrixXd Js(J.rows(), n);
  Eigen::VectorXd scale(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const Eigen::VectorXd col = J.col(cols[static_cast<std::size_t>(j)]);
    // unit weighted columns (H with a unit diagonal): tau^-2 .. tau^2 differ by 10^20
    const double norm = (W.cwiseSqrt().asDiagonal() * col).norm();
    scale(j) = norm > 0.0 ? 1.0 / norm : 1.0;
    Js.col(j) = col * scale(j);
  }
  const Eigen::MatrixXd WJ = W.asDiagonal() * Js;
  const Eigen::MatrixXd H = Js.transpose() * WJ;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(H);
  if (lu.rank() < n) return {};
  const Eigen::MatrixXd Hinv = lu.inverse();
  const Eigen::MatrixXd cov = Hinv * (WJ.transpose() * S * WJ) * Hinv;
  if (!cov.allFinite()) return {};
  return scale.asDiagonal() * cov * scale.asDiagonal();
}

}  // namespace

std::optional<NoiseTermSigmas> noise_term_sigmas(const NoiseFit& fit) {
  if (fit.n_phase == 0) return std::nullopt;
  const NoiseTerms& t = fit.terms;
  std::vector<const AllanCurvePoint*> used;
  for (const AllanCurvePoint& p : fit.points)
    if (p.used) used.push_back(&p);
  const auto rows = static_cast<Eigen::Index>(used.size());
  if (rows < 5) return std::nullopt;
  const double c[5] = {3.0 * t.quantization * t.quantization, t.white * t.white,
                       kBiasFactor * t.bias_instability * t.bias_instability,
                       t.random_walk * t.random_walk / 3.0, t.ramp * t.ramp / 2.0};
  const bool banded = t.flicker_band_end > 0.0;
  Eigen::MatrixXd J(rows, 6);
  Eigen::VectorXd W(rows);
  Eigen::MatrixXd S(rows, rows);
  for (Eigen::Index i = 0; i < rows; ++i) {
    const AllanCurvePoint& p = *used[static_cast<std::size_t>(i)];
    const double tau = p.tau;
    const double ratio = banded ? flicker_band_allan_ratio(tau, t.flicker_band_end) : 1.0;
    J(i, 0) = 1.0 / (tau * tau);
    J(i, 1) = 1.0 / tau;
    J(i, 2) = ratio;
    J(i, 3) = tau;
    J(i, 4) = tau * tau;
    J(i, kBandColumn) = 0.0;
    if (banded) {
      constexpr double h = 1e-4;  // in ln tau_max
      J(i, kBandColumn) = c[2] *
                          (flicker_band_allan_ratio(tau, t.flicker_band_end * std::exp(h)) -
                           flicker_band_allan_ratio(tau, t.flicker_band_end * std::exp(-h))) /
                          (2.0 * h);
    }
    const double mv = model_avar(t, tau);
    if (!(mv > 0.0) || !(p.weight > 0.0)) return std::nullopt;
    W(i) = p.weight / (mv * mv);
  }
  // S row by row on the worker threads (io/worker_threads.hpp): each entry on its own, so the
  // result does not depend on the count.
  const double tau0 = used.front()->tau / static_cast<double>(used.front()->m);
  run_on_workers(used.size(), [&](std::size_t row) {
    const auto i = static_cast<Eigen::Index>(row);
    for (Eigen::Index j = 0; j <= i; ++j) {
      S(i, j) = S(j, i) =
          avar_covariance(t, fit.n_phase, used[row]->m, used[static_cast<std::size_t>(j)]->m, tau0);
    }
  });
  if (!S.allFinite()) return std::nullopt;
  std::vector<int> free;
  for (int j = 0; j < 5; ++j)
    if (c[j] > 0.0) free.push_back(j);
  if (banded) free.push_back(kBandColumn);
  if (free.empty()) return std::nullopt;
  const Eigen::MatrixXd cov = sandwich(J, W, S, free);
  if (cov.size() == 0) return std::nullopt;
  const auto sigma_c = [&](int col) {
    for (std::size_t k = 0; k < free.size(); ++k)
      if (free[k] == col)
        return std::sqrt(std::max(0.0, cov(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(k))));
    // Pinned: its coefficient's sigma with it freed beside the others.
    std::vector<int> with = free;
    with.push_back(col);
    const Eigen::MatrixXd cv = sandwich(J, W, S, with);
    if (cv.size() == 0) return 0.0;
    const auto last = static_cast<Eigen::Index>(with.size() - 1);
    return std::sqrt(std::max(0.0, cv(last, last)));
  };
  // term = sqrt(coefficient / a); d term / d coefficient = 1 / (2 a term)
  const double per[5] = {3.0, 1.0, kBiasFactor, 1.0 / 3.0, 0.5};
  TermSigma* out[5];
  NoiseTermSigmas s;
  out[0] = &s.quantization;
  out[1] = &s.white;
  out[2] = &s.bias_instability;
  out[3] = &s.random_walk;
  out[4] = &s.ramp;
  const double value[5] = {t.quantization, t.white, t.bias_instability, t.random_walk, t.ramp};
  for (int j = 0; j < 5; ++j) {
    const double sc = sigma_c(j);
    if (c[j] > sc)
      out[j]->sigma = out[j]->sigma_fit = sc / (2.0 * per[j] * value[j]);
    else  // pinned, or within 1 sigma of 0: the delta method's +- would exceed the term
      out[j]->bound = std::sqrt((c[j] + sc) / per[j]);
  }
  if (banded) s.band_end_factor = std::exp(sigma_c(kBandColumn));
  if (s.bias_instability.sigma_fit > 0.0 && fit.band_searched) {  // fitted and resolved from 0
    double lo = t.bias_instability, hi = lo;
    const auto take = [&](double b, double dev) {
      if (dev > kFlickerBandProfile || !(b > 0.0)) return;
      lo = std::min(lo, b);
      hi = std::max(hi, b);
    };
    take(fit.unbanded_b, fit.unbanded_deviance);
    for (std::size_t k = 0; k < fit.band_grid.size() && k < fit.band_b.size(); ++k)
      take(fit.band_b[k], fit.band_deviance[k]);
    // Half the spread; where no end was taken but ends are allowed, B's distance to the highest B
    // they give, one-sided (term_sigma.hpp).
    s.bias_instability.band_lo = lo;
    s.bias_instability.band_hi = hi;
    const double half = (hi - lo) / 2.0;
    s.bias_instability.sigma_band = t.flicker_band_end > 0.0 ? half : std::max(half, hi - t.bias_instability);
    s.bias_instability.sigma = std::hypot(s.bias_instability.sigma_fit, s.bias_instability.sigma_band);
  }
  Eigen::VectorXd r(rows);
  for (Eigen::Index i = 0; i < rows; ++i) {
    const AllanCurvePoint& p = *used[static_cast<std::size_t>(i)];
    r(i) = p.avar - model_avar(t, p.tau);
  }
  // S's scale: unit diagonal, so that its Cholesky sees the correlation only
  const Eigen::VectorXd d = S.diagonal().cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd C = d.asDiagonal() * S * d.asDiagonal();
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(C);
  // The residuals of the generalised least squares step from the fit (r - J dp, dp minimising
  // r^T S^-1 r over the free columns): the fit's own weights are not S's, and where they differ much
  // (a ramp makes the long-tau points nearly deterministic) its residuals would not be chi-square
  // with dof degrees of freedom.
  Eigen::VectorXd rs = d.asDiagonal() * r;
  Eigen::MatrixXd Js(rows, static_cast<Eigen::Index>(free.size()));
  for (std::size_t k = 0; k < free.size(); ++k) {
    Js.col(static_cast<Eigen::Index>(k)) = d.asDiagonal() * J.col(free[k]);
    const double n = Js.col(static_cast<Eigen::Index>(k)).norm();
    if (n > 0.0) Js.col(static_cast<Eigen::Index>(k)) /= n;
  }
  const Eigen::MatrixXd CiJ = ldlt.solve(Js);
  const Eigen::FullPivLU<Eigen::MatrixXd> g(Js.transpose() * CiJ);
  if (g.rank() == Js.cols()) rs -= Js * g.solve(CiJ.transpose() * rs);
  s.chi2 = rs.dot(ldlt.solve(rs));
  s.dof = used.size() > free.size() ? used.size() - free.size() : 0;
  return s;
}

}  // namespace imucal::host::noise
