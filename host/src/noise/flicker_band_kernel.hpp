// Flicker (1/f) noise whose band ends: the window means' covariance when the 1/f spectrum flattens
// below f = 1 / (2 pi tau_max). Modelled as a continuum of first-order Gauss-Markov processes with
// correlation times up to tau_max, equal variance h per unit ln(tau) (the simulator's pole sum,
// sim/noise.hpp, is a discrete version of it), so the covariance is a proper one:
//   R(t) = h int_0^tau_max e^(-|t| / tau) dtau / tau = h E1(|t| / tau_max)
// (one-sided PSD h / f for f >> 1 / tau_max; flat Allan variance A = 2 ln 2 h, the flicker level c of
// correlated_noise.hpp, for tau << tau_max; for |t| << tau_max, R = -h ln|t| + h (ln tau_max - gamma),
// the generalised covariance of flicker_kernel.hpp plus a level). Its Allan variance is 0.995 A at
// tau = tau_max / 100, 0.95 A at tau_max / 10, 0.655 A at tau_max (the deviation 0.81 of its floor).
// Unlike the generalised covariance it gives every combination of window means a variance, a bias
// (weights summing to 1) included. For windows [a, b], [c, d] (s; means of the process over them)
//   k = (1 / (T_1 T_2)) int_a^b int_c^d E1(|t - s| / tau_max) ds dt
//     = (G(b - c) - G(a - c) - G(b - d) + G(a - d)) / (T_1 T_2),   G(x) = tau_max^2 g(|x| / tau_max),
//   g(u) = u^2 E1(u) / 2 + ((1 - u) expm1(-u) + u) / 2      (g'' = E1, g(0) = g'(0) = 0)
// A sum of Gauss-Markov poles at r per decade whose longest is tau_top has the same zero-frequency
// level (the variance of a long mean) as the continuum with tau_max = tau_top ln(r) r / (r - 1)
// (sim/noise.hpp continuum_band_end: 1.68 tau_top at 2 per decade).
// Units: s for the times; k dimensionless (multiply by h, the sensor's units^2).
#pragma once

namespace imucal::host::noise {

// k of two windows [a, b], [c, d] (s, a < b, c < d) for h = 1 and a band ending at tau_max (s, > 0);
// NaN for an empty window or tau_max <= 0, and for tau_max above ~1e154 s (tau_max^2 overflows:
// calibrate refuses more than 1e9 s).
double flicker_band_window_kernel(double a, double b, double c, double d, double tau_max);

// G(x) = tau_max^2 g(|x| / tau_max) above (s^2): the phase's structure, Var(int_0^x y dt) = 2 h G(x) for
// a rate y with this covariance; NaN for tau_max <= 0 (noise/model_edf.hpp takes the phase from it).
double flicker_band_double_integral(double x, double tau_max);

// The band's Allan variance at tau over its floor 2 ln 2 h: (k(0, tau, 0, tau) - k(0, tau, tau, 2 tau))
// / (2 ln 2); -> 1 for tau << tau_max, 0.655 at tau = tau_max. An excess c measured at block length tau
// (correlated_noise.hpp) is the floor times this. NaN for tau <= 0 or tau_max <= 0.
double flicker_band_allan_ratio(double tau, double tau_max);

}  // namespace imucal::host::noise
