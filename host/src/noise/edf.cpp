// Howe's edf and chi-squared intervals; see edf.hpp.
#include "noise/edf.hpp"

#include <algorithm>
#include <cmath>

#include "noise/chi_squared.hpp"

namespace imucal::host::noise {

double oadev_edf(std::size_t n_phase, std::size_t m_factor, int alpha) {
  const auto N = static_cast<double>(n_phase);
  const auto m = static_cast<double>(m_factor);
  double edf = 1.0;
  switch (alpha) {
    case 2: edf = (N + 1.0) * (N - 2.0 * m) / (2.0 * (N - m)); break;
    case 1: {
      const double a = std::log((N - 1.0) / (2.0 * m)), b = std::log((2.0 * m + 1.0) * (N - 1.0) / 4.0);
      edf = a > 0.0 && b > 0.0 ? std::exp(std::sqrt(a * b)) : 1.0;
      break;
    }
    case -1:
      edf = m_factor == 1 ? 2.0 * (N - 2.0) * (N - 2.0) / (2.3 * N - 4.9)
                          : 5.0 * N * N / (4.0 * m * (N + 3.0 * m));
      break;
    case -2:
      edf = (N - 2.0) / m * ((N - 1.0) * (N - 1.0) - 3.0 * m * (N - 1.0) + 4.0 * m * m) /
            ((N - 3.0) * (N - 3.0));
      break;
    default:
      edf = (3.0 * (N - 1.0) / (2.0 * m) - 2.0 * (N - 2.0) / N) * 4.0 * m * m / (4.0 * m * m + 5.0);
      break;
  }
  return std::isfinite(edf) ? std::max(edf, 1.0) : 1.0;
}

int dominant_alpha(const NoiseTerms& t, double tau) {
  NoiseTerms flicker;
  flicker.bias_instability = t.bias_instability;
  flicker.flicker_band_end = t.flicker_band_end;
  const double c[5] = {3.0 * t.quantization * t.quantization / (tau * tau), t.white * t.white / tau,
                       model_avar(flicker, tau), t.random_walk * t.random_walk * tau / 3.0,
                       t.ramp * t.ramp * tau * tau / 2.0};
  static constexpr int kAlpha[5] = {2, 0, -1, -2, -2};
  const auto at = std::max_element(c, c + 5) - c;
  return c[at] > 0.0 ? kAlpha[at] : 0;
}

Interval deviation_interval(double s, double nu, double confidence) {
  const double lo_p = (1.0 - confidence) / 2.0, hi_p = (1.0 + confidence) / 2.0;
  return {s * std::sqrt(nu / chi2_quantile(hi_p, nu)), s * std::sqrt(nu / chi2_quantile(lo_p, nu))};
}

}  // namespace imucal::host::noise
