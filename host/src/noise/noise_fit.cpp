// Weighted NNLS fit of the IEEE Std 952 five-term model; see noise_fit.hpp.
#include "noise/noise_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "io/errors.hpp"
#include "noise/deviation.hpp"
#include "noise/edf.hpp"
#include "noise/filter_region.hpp"
#include "noise/flicker_band_kernel.hpp"
#include "noise/model_edf.hpp"
#include "noise/nnls.hpp"
#include "noise/tau_grid.hpp"

namespace imucal::host::noise {
namespace {
constexpr double kBiasFactor = kBiasInstabilityFactor;

void basis(double tau, double* row) {
  row[0] = 1.0 / (tau * tau);
  row[1] = 1.0 / tau;
  row[2] = 1.0;
  row[3] = tau;
  row[4] = tau * tau;
}
}  // namespace

double model_avar(const NoiseTerms& t, double tau) {
  const double band = t.flicker_band_end > 0.0 ? flicker_band_allan_ratio(tau, t.flicker_band_end) : 1.0;
  return 3.0 * t.quantization * t.quantization / (tau * tau) + t.white * t.white / tau +
         kBiasFactor * t.bias_instability * t.bias_instability * band +
         t.random_walk * t.random_walk * tau / 3.0 + t.ramp * t.ramp * tau * tau / 2.0;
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
  NoiseFit fit = fit_noise_points(std::move(pts), N, range.band_end);
  fit.tau_cut = cut.tau_cut;
  fit.cut_reason = cut.reason;
  fit.cut_note = cut.note;
  return fit;
}

namespace {

// The four passes of noise_fit.hpp at one band end (0: the flicker unbounded) over the points idx.
NoiseFit fit_at_band(std::vector<AllanCurvePoint> all, const std::vector<std::size_t>& idx,
                     std::size_t n_phase, double band_end) {
  const auto rows = static_cast<Eigen::Index>(idx.size());
  // Pass 1 normalises each residual by the observed variance; passes 2-4 by the previous fit's
  // model variance, which removes the pull towards low observations that 1/observed^2 weights
  // give (the estimates are chi-square distributed, skewed low at large tau). With n_phase, each
  // pass after the first re-chooses every point's edf for the previous model's dominant term.
  std::vector<double> denom(idx.size()), ratio(idx.size(), 1.0);
  for (std::size_t i = 0; i < idx.size(); ++i) {
    denom[i] = all[idx[i]].avar;
    if (band_end > 0.0) ratio[i] = flicker_band_allan_ratio(all[idx[i]].tau, band_end);
  }
  NoiseFit fit;
  fit.terms.flicker_band_end = band_end;
  for (int pass = 0; pass < 4; ++pass) {
    Eigen::MatrixXd A(rows, 5);
    Eigen::VectorXd b(rows);
    for (Eigen::Index i = 0; i < rows; ++i) {
      const auto u = static_cast<std::size_t>(i);
      const AllanCurvePoint& p = all[idx[u]];
      double row[5];
      basis(p.tau, row);
      row[2] = ratio[u];
      const double s = std::sqrt(p.weight) / denom[u];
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
  return fit;
}

// Chi-square negative log-likelihood of the used points under the fit's model, each observation
// s^2 with nu_i degrees of freedom (fixed across the models compared): sum nu/2 (s^2 / m + ln m).
double deviance(const NoiseFit& f, const std::vector<std::size_t>& idx, const std::vector<double>& nu) {
  double d = 0.0;
  for (std::size_t i = 0; i < idx.size(); ++i) {
    const AllanCurvePoint& p = f.points[idx[i]];
    const double mv = model_avar(f.terms, p.tau);
    if (!(mv > 0.0)) return std::numeric_limits<double>::infinity();
    d += nu[i] / 2.0 * (p.avar / mv + std::log(mv));
  }
  return d;
}

}  // namespace

NoiseFit fit_noise_points(std::vector<AllanCurvePoint> all, std::size_t n_phase, bool band_search) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (all[i].used) idx.push_back(i);
  if (idx.size() < 5) {
    throw InputError("noise fit: only " + std::to_string(idx.size()) +
                     " Allan points with terms, too few for a five-term fit (--no-fit skips it)");
  }
  NoiseFit fit = fit_at_band(all, idx, n_phase, 0.0);
  // Where the flicker's band ends: the band end on a grid of 10 per decade from 4x the shortest
  // fitted tau (or where white noise meets the floor, below) to 10x the longest (beyond, the band's Allan
  // ratio is > 0.95 at every tau seen), the chi-square deviance of each fit against the unbounded fit's edf,
  // refined by a golden-section search in ln tau_max; taken when it lowers the deviance by more than
  // kFlickerBandEvidence.
  if (band_search && fit.terms.bias_instability > 0.0) {
    std::vector<double> nu(idx.size());
    for (std::size_t i = 0; i < idx.size(); ++i) nu[i] = 2.0 * fit.points[idx[i]].weight;
    const double d0 = deviance(fit, idx, nu);
    // An end is only looked for where the flicker shows: not below the tau where white noise
    // falls to the floor (N^2 / tau = 0.4413 B^2). Below it a short end with a larger B is a bump
    // that follows the wiggles of the many-cluster points: on the simulated Xsens gyro (1 h) ends
    // of 7-15 s with twice the B were taken; from a third of that tau, ends 0.2 of the truth in
    // 10 % of the records.
    const double white_meets_floor = fit.terms.white * fit.terms.white /
                                     (kBiasFactor * fit.terms.bias_instability * fit.terms.bias_instability);
    const double lo = std::max(4.0 * all[idx.front()].tau, white_meets_floor),
                 hi = 10.0 * all[idx.back()].tau;
    std::vector<double> grid, dev;
    std::vector<double> b_at;
    for (double t = lo; t <= hi; t *= std::pow(10.0, 0.1)) {
      grid.push_back(t);
      const NoiseFit f = fit_at_band(all, idx, n_phase, t);
      dev.push_back(deviance(f, idx, nu));
      b_at.push_back(f.terms.bias_instability);
    }
    const double b_unbanded = fit.terms.bias_instability;
    std::size_t best = 0;
    for (std::size_t i = 1; i < grid.size(); ++i)
      if (dev[i] < dev[best]) best = i;
    if (!grid.empty() && d0 - dev[best] > kFlickerBandEvidence) {
      // Golden-section search in ln tau_max between the best grid point's neighbours.
      const auto score = [&](double ln_t) {
        return deviance(fit_at_band(all, idx, n_phase, std::exp(ln_t)), idx, nu);
      };
      double a = std::log(grid[best > 0 ? best - 1 : best]),
             b = std::log(grid[best + 1 < grid.size() ? best + 1 : best]);
      const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
      double x1 = b - phi * (b - a), x2 = a + phi * (b - a), f1 = score(x1), f2 = score(x2);
      for (int it = 0; it < 24 && b - a > 1e-4; ++it) {
        if (f1 < f2) {
          b = x2, x2 = x1, f2 = f1, x1 = b - phi * (b - a), f1 = score(x1);
        } else {
          a = x1, x1 = x2, f1 = f2, x2 = a + phi * (b - a), f2 = score(x2);
        }
      }
      const double tau_best = f1 < f2 ? std::exp(x1) : std::exp(x2);
      NoiseFit banded = fit_at_band(all, idx, n_phase, tau_best);
      double d_best = std::min(f1, f2);
      if (d_best > dev[best]) {
        banded = fit_at_band(all, idx, n_phase, grid[best]);
        d_best = dev[best];
      }
      banded.band_evidence = d0 - d_best;
      // The longest band end the curve still allows: the deviance within kFlickerBandProfile of the best.
      banded.flicker_band_end_upper = std::numeric_limits<double>::infinity();
      for (std::size_t i = best + 1; i < grid.size(); ++i) {
        if (dev[i] - d_best > kFlickerBandProfile) {
          banded.flicker_band_end_upper = grid[i];
          break;
        }
      }
      // An end the record does not bound from above is not taken (calibrate would take it as the
      // end, and a longer band makes its sigmas too small).
      if (banded.terms.bias_instability > 0.0 && std::isfinite(banded.flicker_band_end_upper)) {
        fit = std::move(banded);
      } else {
        fit.band_evidence = banded.band_evidence;
      }
    } else {
      fit.band_evidence = d0 - (grid.empty() ? d0 : dev[best]);
    }
    fit.band_searched = !grid.empty();  // empty: white noise meets the floor beyond the grid
    fit.band_grid = grid;
    fit.band_deviance = dev;
    fit.band_b = b_at;
    fit.unbanded_b = b_unbanded;
    if (!dev.empty()) {
      const double d_min = *std::min_element(dev.begin(), dev.end());
      for (double& d : fit.band_deviance) d -= d_min;
      fit.unbanded_deviance = d0 - d_min;
    }
  }
  // The points' edf as reported and read (slope_readings.hpp): exact for the fitted model
  // (model_edf.hpp), which follows a band that ends and a mixture of types; the fit's weights above
  // are Howe's for the dominant type.
  if (n_phase > 0) {
    const PhaseCovariance pc = phase_covariance(fit.terms);
    for (AllanCurvePoint& p : fit.points) {
      const double e = oadev_edf_exact(pc, n_phase, p.m, p.tau / static_cast<double>(p.m));
      if (std::isfinite(e)) p.edf = e;
    }
  }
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
