#include "noise/flicker_band_kernel.hpp"

#include <cmath>
#include <limits>

namespace imucal::host::noise {
namespace {

// g(u) of flicker_band_kernel.hpp; E1(u) = -Ei(-u) (std::expint is Ei). Below u = 0.5 the second
// part, ((1 - u) e^-u - 1 + 2 u) / 2, is its series sum_{n >= 2} (-1)^n (n + 1) u^n / (2 n!): the
// closed form loses its leading terms to cancellation there (windows short against tau_max).
// avar_covariance.cpp takes g from flicker_band_structure.hpp instead (6x faster, the same to 2e-15):
// the fit keeps these bits.
double g(double u) {
  u = std::abs(u);
  if (u == 0.0) return 0.0;
  const double e1 = -std::expint(-u);
  double rest = 0.0;
  if (u < 0.5) {
    double term = u * u / 2.0;  // (-1)^n u^n / n! at n = 2
    for (int n = 2; n < 24; ++n) {
      rest += (n + 1) * term / 2.0;
      term *= -u / (n + 1);
    }
  } else {
    rest = ((1.0 - u) * std::expm1(-u) + u) / 2.0;
  }
  return u * u * e1 / 2.0 + rest;
}

}  // namespace

double flicker_band_double_integral(double x, double tau_max) {
  if (!(tau_max > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  return tau_max * tau_max * g(x / tau_max);
}

double flicker_band_window_kernel(double a, double b, double c, double d, double tau_max) {
  const double t1 = b - a, t2 = d - c;
  if (!(t1 > 0.0) || !(t2 > 0.0) || !(tau_max > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  const auto big_g = [tau_max](double x) { return tau_max * tau_max * g(x / tau_max); };
  return (big_g(b - c) - big_g(a - c) - big_g(b - d) + big_g(a - d)) / (t1 * t2);
}

double flicker_band_allan_ratio(double tau, double tau_max) {
  return (flicker_band_window_kernel(0.0, tau, 0.0, tau, tau_max) -
          flicker_band_window_kernel(0.0, tau, tau, 2.0 * tau, tau_max)) /
         (2.0 * std::log(2.0));
}

}  // namespace imucal::host::noise
