// g(u) of flicker_band_kernel.hpp, the band-limited flicker's phase structure in units of tau_max^2,
// without std::expint (a series or continued fraction of tens of steps, 6x the time of this one):
// noise/avar_covariance.hpp evaluates g nine times per lag, and with std::expint that was three
// quarters of `imucal allan` on a record whose axes show a band end.
//   g(u) = u^2 E1(|u|) / 2 + ((1 - |u|) expm1(-|u|) + |u|) / 2,   u = x / tau_max (dimensionless)
// Below 1, from E1 = -gamma - ln u + sum_{n >= 1} (-1)^(n+1) u^n / (n n!) and the series of the
// second part:
//   g = (u^2 / 2) (Q(u) - gamma - ln u),   Q = 3/2 + sum_{j >= 1} 2 (-1)^(j+1) u^j / (j (j + 2)!)
// (17 terms: the next is 1e-18). From 1 on, with f(u) = u e^u E1(u) (-> 1 - 1/u + 2/u^2 ...):
//   g = u - 1/2 + e^-u (u (f(u) - 1) + 1) / 2
// f is a polynomial in s = 4 a / u - 3 on each octave [a, 2 a) up to 32 (Chebyshev interpolation of
// f at 30 points in mpmath, 40 digits, then the power form, trimmed where a coefficient falls below
// 5e-18: scripts/flicker_band_structure_coefficients.py); above 32 f's asymptotic series to 1/u^2
// (what is dropped, 12 e^-u / u^3, is under 1e-18 of g there). Against mpmath at 20,000 u from 1e-7
// to 100: 3.5e-16 relative at most (the std::expint form: 1.8e-15); the two differ by < 2e-15.
// The fit keeps the std::expint form (flicker_band_kernel.cpp): its band-end search lands on other
// bits with this g (the end of a 4 h record moved by 5e-5, within the search's resolution, and the
// sigmas by 1e-6 with it); in the covariance alone the sigmas move by < 1e-15.
#pragma once

namespace imucal::host::noise {

// g(u) above (dimensionless; even in u, g(0) = 0).
double flicker_band_structure(double u);

}  // namespace imucal::host::noise
