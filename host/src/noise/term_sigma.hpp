// The 1-sigma of the fitted noise terms (noise_fit.hpp), with the Allan points' correlation.
// The fit solves sum_i W_i (s_i^2 - m_i(p)) dm_i/dp = 0 over the used points, W_i = w_i / m_i^2
// (w_i = edf_i / 2 its weight, m_i the model's Allan variance; the band end's deviance search has
// the same equations), for p = the free coefficients c = (3Q^2, N^2, 0.4413 B^2, K^2/3, R^2/2) and,
// where a band end was taken, theta = ln tau_max. Linearised (the sandwich):
//   Cov(p) = H^-1 J^T W S W J H^-1,   H = J^T W J,   J_ij = dm_i / dp_j
// with S the covariance of the points' Allan variances under the fitted model (avar_covariance.hpp).
// Points 10 per decade apart share most of their clusters: with diag(S) alone the sigmas come out
// too small (N 2.3x, B 3.3x on the 1 h, 20 Hz records of tests/unit/term_sigma_test, where the
// full S gives the scatter to 0.86x / 1.23x).
// A term from its coefficient by the delta method: sigma_N = sigma_c1 / (2 N),
// sigma_B = sigma_c2 / (2 0.4413 B), sigma_K = 3 sigma_c3 / (2 K), sigma_Q = sigma_c0 / (6 Q),
// sigma_R = sigma_c4 / R; the band end's as a factor exp(sigma_theta). The delta method holds while
// sigma / term is small (<~0.3); a B resting on a few clusters has a skewed error.
// Where the band ends is itself uncertain, and B moves with it (an end at 170 s raises B by ~7 %
// over none on a 1 h record whose curve cannot tell the two apart): sigma_band is half the spread
// of B over the fit with no end and the searched ends (noise_fit.hpp) whose deviance is within
// kFlickerBandProfile of the best (the allowance that bounds the end from above); B's sigma adds
// it in quadrature. Where the fit took no end but ends are allowed, an unseen end can only raise B,
// so sigma_band is at least B's distance to the highest B those ends give (session 18: on the
// simulator's presets, band end 168 s, a fit without an end sat 1.0 sd low at 1 h and 2.6-4.9 sd
// low at 4 h, and its B covered the truth within 1 sigma on 0-27 % at 4 h (n = 6-30); with the one-sided
// distance 17-80 %, ends taken unchanged).
// The sandwich frees ln tau_max too, so the spread partly counts the end's uncertainty twice; over
// 78 simulated 4 h records with an end taken it calibrated best (rms z of B 1.00; the sandwich
// alone 1.27, the end held plus the spread 1.22).
// A term pinned at 0, or fitted within 1 sigma_c of 0 (where the delta method's +- would exceed it),
// has no sigma; its `bound` is the term whose coefficient is c + sigma_c (c = 0 pinned: its sigma
// with it freed), one-sided: ~84 % of such terms lie below it.
// chi2 = r^T S^-1 r of the generalised least squares residuals (the fit's residuals r_i = s_i^2 -
// m_i less their S-weighted projection on the free columns): ~ chi-square with `dof` degrees of
// freedom when the model holds (fit_checks.hpp warns at p < 1e-3). S is filled on the worker
// threads (io/worker_threads.hpp).
// Units: those of the terms (noise_fit.hpp); band_end_factor dimensionless.
#pragma once

#include <optional>

#include "noise/noise_fit.hpp"

namespace imucal::host::noise {

struct TermSigma {
  double sigma = 0.0;       // 1-sigma of a fitted term (0 when pinned): sqrt(sigma_fit^2 + sigma_band^2)
  double sigma_fit = 0.0;   // the sandwich's (ln tau_max a free parameter when an end was taken)
  double sigma_band = 0.0;  // B only: half the spread of B over the band ends the curve allows (no end
                            // taken: at least the distance to the highest)
  double bound = 0.0;       // pinned term: the 1-sigma upper bound (0 when fitted, or none)
  double band_lo = 0.0, band_hi = 0.0;  // B only: the lowest / highest B over the allowed ends (u; 0: none)
};

struct NoiseTermSigmas {
  TermSigma quantization, white, bias_instability, random_walk, ramp;
  double band_end_factor = 0.0;  // the band end's 1-sigma range is end / f .. end * f (0: no end)
  double chi2 = 0.0;             // r^T S^-1 r of the residuals r = s^2 - m over the used points
  std::size_t dof = 0;           // used points - free parameters
};

// The sigmas of fit.terms; nullopt when the fit has no phase count (fit_noise_points with n_phase 0)
// or the linearised system is singular.
std::optional<NoiseTermSigmas> noise_term_sigmas(const NoiseFit& fit);

}  // namespace imucal::host::noise
