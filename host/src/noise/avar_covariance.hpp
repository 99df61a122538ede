// The covariance of two overlapping Allan variance estimates of one record under a Gaussian noise
// model (the fitted terms of noise_fit.hpp, a flicker band that ends included): what the fit's
// 1-sigma needs (term_sigma.hpp), since points 10 per decade apart share most of their data.
// Phase x (u*s) with generalised covariance C(t) (model_edf.hpp), tau_j = m_j tau0,
// z_j(n) = x_{n+2m_j} - 2 x_{n+m_j} + x_n (n = 0 .. M_j - 1, M_j = N - 2 m_j), A_j = sum z_j^2 / (2 tau_j^2
// M_j):
//   R_12(k) = Cov(z_1(n), z_2(n + k)) = sum_{a in {0, m1, 2m1}} sum_{b in {0, m2, 2m2}} c_a c_b C((k + b - a)
//   tau0),
//             c = (1, -2, 1) on (0, m, 2m)
//   Cov(A_1, A_2) = sum_k n(k) (2 R_12(k)^2 + 4 d_1 d_2 R_12(k)) / (4 tau_1^2 tau_2^2 M_1 M_2)
//   n(k) = #{(n, p): p - n = k} = min(M_1, M_2 - k) - max(0, -k),   d_j = R tau_j^2 (the ramp's mean of z_j)
// (Gaussian z: Cov(z^2, w^2) = 2 Cov(z, w)^2 + 4 E z E w Cov(z, w)). For m_1 = m_2 it is the variance
// of model_edf.hpp: E[A]^2 2 / edf.
// White rate noise and rate random walk give an R_12 that vanishes outside -2 m_2 <= k <= 2 m_1
// (|t| and |t|^3 under two second differences); flicker's falls as 1 / k^2 beyond and is summed to
// 8 max(m_1, m_2) past that span (what is left out: ~(1/8)^3 of the R^2 sum; a ramp's linear term
// 4 d_1 d_2 sum n R keeps a 1 / K tail of flicker, a few % where ramp and flicker are equal at
// short records, as in model_edf.hpp), and a band that ends to 40 tau_max at most (E1 < e^-40
// beyond; g by flicker_band_structure.hpp); the 1/f phase covariance's t^2 ln|t| is rewritten as
// t^2 log1p(d / k) in the far field so that nothing cancels. The lags are summed one by one within
// 8 of every kink (k where an argument crosses 0, and where n(k) bends), and by 4-point
// Gauss-Legendre on pieces that double in length away from them (Euler-Maclaurin end correction);
// the white-phase spikes at the kinks are added exactly. Against the direct sum over every pair:
// 2e-3 (tests); an independent check (the review: N = 200-50,000, 250 random mixtures, at the
// previous 16 / 8-point settings) 9e-5; the sigmas of a 4 h, 200 Hz record moved by < 2e-5 between
// the two settings.
// Units: u^4 (u the rate unit: rad/s, m/s^2).
#pragma once

#include <cstddef>

#include "noise/noise_fit.hpp"

namespace imucal::host::noise {

// Cov(A(m1), A(m2)) for N = n_phase phase points at tau0 s (2 m < N for both); NaN otherwise.
double avar_covariance(const NoiseTerms& t, std::size_t n_phase, std::size_t m1, std::size_t m2, double tau0);

}  // namespace imucal::host::noise
