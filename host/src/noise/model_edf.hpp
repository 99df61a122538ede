// The equivalent degrees of freedom of the overlapping Allan variance for a Gaussian noise model
// itself (the fitted mixture, a flicker band that ends included), computed exactly instead of by
// Howe's per-type formulas (edf.hpp), which hold for one pure power-law type at a time.
// Phase x (u*s; u the rate unit) with generalised covariance C(t) = -D(t) / 2 (D(t) = E(x(s + t) -
// x(s))^2, up to what a second difference cancels), tau = m tau0, z_n = x_{n+2m} - 2 x_{n+m} + x_n
// (n = 0 .. M - 1, M = N - 2m for N phase points):
//   R(k) = Cov(z_n, z_{n+k}) = 6 C(k) - 4 C(k + m) - 4 C(k - m) + C(k + 2m) + C(k - 2m)
//          (lags in samples, C at lag * tau0)
//   E[OADEV^2] = (R(0) + d^2) / (2 tau^2)        d = R_ramp tau^2, the rate ramp's part of z
//   edf = 2 (E sum z^2)^2 / Var(sum z^2) = M^2 (R(0) + d^2)^2 / (S2 + 2 d^2 S1),
//   S_p = sum_{|k| < M} (M - |k|) R(k)^p          (Gaussian z: Var sum z^2 = 2 S2 + 4 d^2 S1)
// The terms of noise_fit.hpp as phase covariances (each gives back its Allan variance term):
//   Q  white phase:       C(0) = Q^2, C(t != 0) = 0         -> 3 Q^2 / tau^2
//   N  white rate:        C(t) = -N^2 |t| / 2                -> N^2 / tau
//   B  flicker rate, h = B^2 / pi:  C(t) = h t^2 ln|t| / 2    -> (2 ln2 / pi) B^2
//      with its band ending at tau_max: C(t) = -h G(t) (flicker_band_kernel.hpp) -> that times
//      flicker_band_allan_ratio(tau, tau_max)
//   K  rate random walk:  C(t) = K^2 |t|^3 / 12             -> K^2 tau / 3
// The sum runs over lags up to 64 m (only the flicker's R reaches beyond 2m, falling as m^4 / k^2: a
// relative 1e-6 of S2 is left out; S1, which only a ramp uses, loses a 1 / k^2 tail: the edf 0.3 %
// low where a ramp equals the flicker at 30 s of a 1 h record, 2.9 % where it dominates at m = 10 of
// N = 2001): exactly for m <= 64; for larger m by 8-point Gauss-Legendre on each [j m, (j + 1) m] (R
// is smooth between its kinks at multiples of m; Euler-Maclaurin end correction without the kinks'
// derivative jumps, 3e-4 for white rate noise at m = 65), the white-phase spikes at k = 0, m, 2m
// added exactly. Checked against the O(M^2) double sum (N = 2001, m = 1-600, 12 mixtures: 3e-4).
// For pure white rate noise it gives 3 M / (2 m) for m << N, Howe's leading term (tests).
#pragma once

#include <cstddef>
#include <functional>

#include "noise/noise_fit.hpp"

namespace imucal::host::noise {

struct PhaseCovariance {
  std::function<double(double)> continuous;  // C(t), t in s, even; u^2 s^2
  double white_phase = 0.0;                  // the spike C(0), u^2 s^2
  double ramp = 0.0;                         // R, u/s (deterministic)
};

// The model's phase covariance (terms as above).
PhaseCovariance phase_covariance(const NoiseTerms& t);

// E[OADEV^2] at tau = m tau0 from the covariance: (R(0) + d^2) / (2 tau^2).
double phase_covariance_avar(const PhaseCovariance& c, std::size_t m, double tau0);

// The edf above for N = n_phase points at factor m (1 <= m, 2m < N); never below 1. NaN when the
// model has no variance at that tau.
double oadev_edf_exact(const PhaseCovariance& c, std::size_t n_phase, std::size_t m, double tau0);

// oadev_edf_exact(phase_covariance(t), ...).
double oadev_edf_model(const NoiseTerms& t, std::size_t n_phase, std::size_t m, double tau0);

}  // namespace imucal::host::noise
