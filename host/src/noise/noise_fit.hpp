// The five-term noise model of IEEE Std 952-1997 (Annex C) on the Allan VARIANCE of rate data
// (u = the rate unit: rad/s for a gyro, m/s^2 for an accelerometer), tau in s:
//   sigma^2(tau) = 3 Q^2 / tau^2           quantisation, Q in u*s (rad, m/s)
//                + N^2 / tau               white rate noise (ARW / VRW), N in u/sqrt(Hz)
//                + (2 ln2 / pi) B^2        bias instability, B in u; the Allan deviation floor is
//                                          sqrt(2 ln2 / pi) B = 0.664 B
//                + K^2 tau / 3             rate random walk, K in u/s/sqrt(Hz) = u/sqrt(s)
//                + R^2 tau^2 / 2           rate ramp, R in u/s
// The coefficients c = (3Q^2, N^2, 0.4413 B^2, K^2/3, R^2/2) >= 0 are fitted to the overlapping
// Allan variance at ~10 factors per decade by non-negative least squares on the RELATIVE
// residual, each point weighted by 1 / var(relative error of the variance estimate) =
// (N/m - 1) / 2 for N phase points at factor m (the IEEE 952 / Stable32 estimate of the relative
// error of an Allan deviation, 1/sqrt(2(N/m - 1)), doubled for the variance). The relative
// residual is taken against the observed variance in a first pass, then against the previous
// pass's model (3 more passes, iteratively reweighted), which avoids the low bias of dividing by
// the skewed chi-square observations. Terms that the data does not support come out exactly 0.
#pragma once

#include <cstddef>
#include <vector>

namespace imucal::host::noise {

struct NoiseTerms {
  double quantization = 0.0;      // Q, u*s
  double white = 0.0;             // N, u/sqrt(Hz)
  double bias_instability = 0.0;  // B, u
  double random_walk = 0.0;       // K, u/s/sqrt(Hz)
  double ramp = 0.0;              // R, u/s
};

struct AllanCurvePoint {
  double tau = 0.0;     // s
  double avar = 0.0;    // Allan variance, u^2
  std::size_t m = 0;    // averaging factor
  double weight = 0.0;  // 1 / var(relative error)
};

struct NoiseFit {
  NoiseTerms terms;
  std::vector<AllanCurvePoint> points;  // the points fitted
  double rms_rel_residual = 0.0;        // sqrt(sum w r^2 / sum w), r = model / avar - 1 (final)
};

// Allan variance of the model at tau.
double model_avar(const NoiseTerms& t, double tau);

// Factors ~10 per decade below the OADEV bound (tau_grid.hpp), for a fit.
std::vector<std::size_t> fit_factors(std::size_t n_phase);

// Fits the five terms to OADEV of phase x (N points, tau0 s). Throws InputError when fewer than
// 5 points are available (record too short).
NoiseFit fit_noise(const std::vector<double>& x, double tau0);

// Fits given points (exposed for tests).
NoiseFit fit_noise_points(std::vector<AllanCurvePoint> points);

}  // namespace imucal::host::noise
