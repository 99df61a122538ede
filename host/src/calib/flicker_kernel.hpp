// Flicker (1/f) noise in the difference of two pose means, from where their segments lie in time.
// A pose mean's excess beyond white noise (correlated_noise.hpp) is mostly flicker: one-sided PSD
// S(f) = h / f, flat Allan variance A = 2 ln 2 h (its estimate c is that Allan variance at the
// block length). 1/f noise has no finite variance, but a generalised covariance
//   K(t - s) = -h ln|t - s|          (int (cos 2 pi f t - cos 2 pi f t0) h / f df = -h ln(t / t0))
// that gives the exact variance of every combination whose weights sum to zero, such as the
// difference of two pose means (a scale or a cross-axis term of the two-point formulas,
// classical.hpp). For windows [a, b], [c, d] (s; means of the process over them)
//   k = (1 / (T_1 T_2)) int_a^b int_c^d -ln|t - s| ds dt
//     = -(P(b - c) - P(a - c) - P(b - d) + P(a - d)) / (T_1 T_2),  P(x) = x^2 ln|x| / 2 - 3 x^2 / 4
// (P'' = ln|x|, P(0) = 0), and for two poses pooled from segments j (weights w_j = +n_j / N_1 for
// the first, -n_l / N_2 for the second) var(mean_1 - mean_2) = h sum_j sum_l w_j w_l k(j, l)
// = c F,  F = sum w w k / (2 ln 2). Two adjacent windows of equal length give F = 2 (var = 2 A, the
// Allan variance's definition: the same as two independent excesses c + c); a pose whose segments
// interleave with the other's (the rate test's reversals every 90 s) gives F < 2: the slow
// wander that both share cancels, which counting the two excesses as independent missed.
// Units: s for the times, F dimensionless.
#pragma once

#include "calib/observations.hpp"

namespace imucal::host::calib {

// k of two windows [a, b], [c, d] (s, a < b, c < d) for h = 1.
double flicker_window_kernel(double a, double b, double c, double d);

// F of two poses (their windows); NaN when they have no windows or lie in different recordings
// (independent flicker: the caller adds the two excesses).
double flicker_difference_factor(const Pose& p1, const Pose& p2);

// The flicker's share of an estimate's variance when its level c is itself an estimate (1-sigma
// c_sigma): c F plus what c's scatter adds to the error's expected z^2 to second order
// (E[sigma^2 / sigma_hat^2] = 1 + F^2 var(c) / sigma^4, sigma^2 = W + c F), sigma^4 taken one
// c_sigma up so the term stays below c_sigma F where c is not resolved:
//   c F + F^2 c_sigma^2 / (W + (c + c_sigma) F)
// W the rest of the variance (white, walk), F the estimate's flicker per unit c (both >= 0); units:
// those of W. Used by the multi-position gyro bias prior (session_flicker.hpp) and lsq with the
// band's end (linear_fit.hpp).
double flicker_excess_with_level_error(double w, double c, double c_sigma, double f);

}  // namespace imucal::host::calib
