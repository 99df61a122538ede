// Weighted NNLS fit of the IEEE Std 952 five-term model; see noise_fit.hpp.
#include "noise/noise_fit.hpp"

#include <cmath>
#include <stdexcept>

#include "io/errors.hpp"
#include "noise/deviation.hpp"
#include "noise/edf.hpp"
#include "noise/filter_region.hpp"
#include "noise/nnls.hpp"
#include "noise/tau_grid.hpp"

namespace imucal::host::noise {
namespace {
constexpr double kBiasFactor = 2.0 * 0.69314718055994530942 / 3.14159265358979323846;  // 2ln2/pi

void basis(double tau, double* row) {
  row[0] = 1.0 / (tau * tau);
  row[1] = 1.0 / tau;
  row[2] = 1.0;
  row[3] = tau;
  row[4] = tau * tau;
}
}  // namespace

double model_avar(const NoiseTerms& t, double tau) {
  return 3.0 * t.quantization * t.quantization / (tau * tau) + t.white * t.white / tau +
         kBiasFactor * t.bias_instability * t.bias_instability + t.random_walk * t.random_walk * tau / 3.0 +
         t.ramp * t.ramp * tau * tau / 2.0;
}

std::vector<std::size_t> fit_factors(std::size_t n_phase) {
  const std::size_t bound = max_factor_bound(Deviation::oadev, n_phase);
  std::vector<std::size_t> ms;
  for (int k = 0;; ++k) {
    const auto m = static_cast<std::size_t>(std::llround(std::pow(10.0, k / 10.0)));
    if (m >= bound) break;
    if (ms.empty() || ms.back() != m) ms.push_back(m);
  }
  return ms;
}

std::size_t NoiseFit::used_points() const {
  std::size_t n = 0;
  for (const auto& p : points) n += p.used ? 1 : 0;
  return n;
}

const AllanCurvePoint& NoiseFit::first_used() const {
  for (const auto& p : points)
    if (p.used) return p;
  return points.front();
}

const AllanCurvePoint& NoiseFit::last_used() const {
  for (auto it = points.rbegin(); it != points.rend(); ++it)
    if (it->used) return *it;
  return points.back();
}

NoiseFit fit_noise(const std::vector<double>& x, double tau0, const FitRange& range) {
  return fit_noise_oadev(compute_at(Deviation::oadev, x, tau0, fit_factors(x.size())), x.size(), tau0, range);
}

NoiseFit fit_noise_oadev(const std::vector<DevPoint>& oadev, std::size_t N, double tau0,
                         const FitRange& range) {
  std::vector<AllanCurvePoint> pts;
  const std::vector<std::size_t> ms = fit_factors(N);
  if (oadev.size() != ms.size()) throw std::logic_error("fit_noise_oadev: OADEV not at fit_factors(n_phase)");
  for (std::size_t k = 0; k < ms.size(); ++k) {
    const std::size_t m = ms[k];
    const DevPoint p = oadev[k];
    if (p.n == 0 || !(p.value > 0.0)) continue;
    AllanCurvePoint c;
    c.tau = tau0 * static_cast<double>(m);
    c.avar = p.value * p.value;
    c.m = m;
    c.alpha = 0;
    c.edf = oadev_edf(N, m, 0);
    c.weight = c.edf / 2.0;
    pts.push_back(c);
  }
  if (pts.size() < 5) {
    throw InputError("noise fit: only " + std::to_string(pts.size()) +
                     " Allan points with terms, too few for a five-term fit" +
                     (pts.empty() && N > 16 ? " (a constant channel: every deviation is 0)" : "") +
                     " (--no-fit skips it)");
  }
  const FitCut cut = fit_cut(pts, range);
  for (auto& p : pts) p.used = p.tau >= cut.tau_cut;
  NoiseFit fit = fit_noise_points(std::move(pts), N);
  fit.tau_cut = cut.tau_cut;
  fit.cut_reason = cut.reason;
  fit.cut_note = cut.note;
  return fit;
}

NoiseFit fit_noise_points(std::vector<AllanCurvePoint> all, std::size_t n_phase) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (all[i].used) idx.push_back(i);
  if (idx.size() < 5) {
    throw InputError("noise fit: only " + std::to_string(idx.size()) +
                     " Allan points with terms, too few for a five-term fit (--no-fit skips it)");
  }
  const auto rows = static_cast<Eigen::Index>(idx.size());
  // Pass 1 normalises each residual by the observed variance; passes 2-4 by the previous fit's
  // model variance, which removes the pull towards low observations that 1/observed^2 weights
  // give (the estimates are chi-square distributed, skewed low at large tau). With n_phase, each
  // pass after the first re-chooses every point's edf for the previous model's dominant term.
  std::vector<double> denom(idx.size());
  for (std::size_t i = 0; i < idx.size(); ++i) denom[i] = all[idx[i]].avar;
  NoiseFit fit;
  for (int pass = 0; pass < 4; ++pass) {
    Eigen::MatrixXd A(rows, 5);
    Eigen::VectorXd b(rows);
    for (Eigen::Index i = 0; i < rows; ++i) {
      const AllanCurvePoint& p = all[idx[static_cast<std::size_t>(i)]];
      double row[5];
      basis(p.tau, row);
      const double s = std::sqrt(p.weight) / denom[static_cast<std::size_t>(i)];
      for (int j = 0; j < 5; ++j) A(i, j) = row[j] * s;
      b(i) = p.avar * s;
    }
    const Eigen::VectorXd c = nnls(A, b);
    fit.terms.quantization = std::sqrt(c(0) / 3.0);
    fit.terms.white = std::sqrt(c(1));
    fit.terms.bias_instability = std::sqrt(c(2) / kBiasFactor);
    fit.terms.random_walk = std::sqrt(3.0 * c(3));
    fit.terms.ramp = std::sqrt(2.0 * c(4));
    for (std::size_t i = 0; i < idx.size(); ++i) {
      const double mv = model_avar(fit.terms, all[idx[i]].tau);
      if (mv > 0.0) denom[i] = mv;
    }
    if (n_phase > 0) {
      for (AllanCurvePoint& p : all) {
        p.alpha = dominant_alpha(fit.terms, p.tau);
        p.edf = oadev_edf(n_phase, p.m, p.alpha);
        p.weight = p.edf / 2.0;
      }
    }
  }
  fit.points = std::move(all);
  fit.n_phase = n_phase;
  double sw = 0.0, swr = 0.0;
  for (const auto& p : fit.points) {
    if (!p.used) continue;
    const double r = model_avar(fit.terms, p.tau) / p.avar - 1.0;
    sw += p.weight;
    swr += p.weight * r * r;
  }
  fit.rms_rel_residual = std::sqrt(swr / sw);
  return fit;
}

}  // namespace imucal::host::noise
