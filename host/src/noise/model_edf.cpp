// The exact OADEV edf of a Gaussian noise model; see model_edf.hpp.
#include "noise/model_edf.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "noise/flicker_band_kernel.hpp"

namespace imucal::host::noise {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::size_t kExactUpTo = 64;  // m up to which the lags are summed one by one
constexpr double kLagReach = 64.0;      // lags summed up to kLagReach m

// 8-point Gauss-Legendre nodes and weights on [-1, 1].
constexpr double kNode[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
constexpr double kWeight[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                               0.1012285362903763};

}  // namespace

PhaseCovariance phase_covariance(const NoiseTerms& t) {
  PhaseCovariance c;
  c.white_phase = t.quantization * t.quantization;
  c.ramp = t.ramp;
  const double n2 = t.white * t.white, k2 = t.random_walk * t.random_walk;
  const double h = t.bias_instability * t.bias_instability / kPi;
  const double band = t.flicker_band_end;
  c.continuous = [n2, k2, h, band](double lag) {
    const double a = std::abs(lag);
    double v = -n2 * a / 2.0 + k2 * a * a * a / 12.0;
    if (h > 0.0 && a > 0.0)
      v += band > 0.0 ? -h * flicker_band_double_integral(a, band) : h * a * a * std::log(a) / 2.0;
    return v;
  };
  return c;
}

namespace {

// R(k) of the continuous part (k a real lag in samples).
double r_continuous(const PhaseCovariance& c, double k, double m, double tau0) {
  const auto& f = c.continuous;
  return 6.0 * f(k * tau0) - 4.0 * f((k + m) * tau0) - 4.0 * f((k - m) * tau0) + f((k + 2.0 * m) * tau0) +
         f((k - 2.0 * m) * tau0);
}

// The white-phase spikes' R(k): 6 q, -4 q, q at |k| = 0, m, 2m.
double r_spike(const PhaseCovariance& c, std::size_t k, std::size_t m) {
  const double q = c.white_phase;
  return k == 0 ? 6.0 * q : k == m ? -4.0 * q : k == 2 * m ? q : 0.0;
}

}  // namespace

double phase_covariance_avar(const PhaseCovariance& c, std::size_t m, double tau0) {
  const double tau = static_cast<double>(m) * tau0;
  const double d = c.ramp * tau * tau;
  return (r_continuous(c, 0.0, static_cast<double>(m), tau0) + r_spike(c, 0, m) + d * d) / (2.0 * tau * tau);
}

double oadev_edf_exact(const PhaseCovariance& c, std::size_t n_phase, std::size_t m_factor, double tau0) {
  if (m_factor == 0 || 2 * m_factor >= n_phase) return std::numeric_limits<double>::quiet_NaN();
  const auto M = static_cast<double>(n_phase - 2 * m_factor);
  const auto m = static_cast<double>(m_factor);
  const double tau = m * tau0, d = c.ramp * tau * tau;
  const double r0 = r_continuous(c, 0.0, m, tau0) + r_spike(c, 0, m_factor);
  if (!(r0 + d * d > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  const auto k_end = static_cast<std::size_t>(std::min(M - 1.0, kLagReach * m));
  double s1 = M * r0, s2 = M * r0 * r0;  // the k = 0 term; each k > 0 counts twice (+-k)
  if (m_factor <= kExactUpTo) {
    for (std::size_t k = 1; k <= k_end; ++k) {
      const double r = r_continuous(c, static_cast<double>(k), m, tau0) + r_spike(c, k, m_factor);
      s1 += 2.0 * (M - static_cast<double>(k)) * r;
      s2 += 2.0 * (M - static_cast<double>(k)) * r * r;
    }
  } else {
    // sum_{k=1}^{K} f(k) = int_0^K f + (f(K) - f(0)) / 2, f(k) = (M - k) R(k)^p, over segments of m.
    const auto end = static_cast<double>(k_end);
    double i1 = 0.0, i2 = 0.0;
    for (double lo = 0.0; lo < end; lo += m) {
      const double hi = std::min(lo + m, end), half = (hi - lo) / 2.0, mid = (hi + lo) / 2.0;
      for (int j = 0; j < 4; ++j) {
        for (double sgn : {-1.0, 1.0}) {
          const double k = mid + sgn * half * kNode[j];
          const double r = r_continuous(c, k, m, tau0);
          i1 += kWeight[j] * half * (M - k) * r;
          i2 += kWeight[j] * half * (M - k) * r * r;
        }
      }
    }
    const double r_end = r_continuous(c, end, m, tau0), rc0 = r_continuous(c, 0.0, m, tau0);
    s1 += 2.0 * (i1 + ((M - end) * r_end - M * rc0) / 2.0);
    s2 += 2.0 * (i2 + ((M - end) * r_end * r_end - M * rc0 * rc0) / 2.0);
    // The spikes at k = m and 2m on top of the continuous R there (k = 0 is in r0 above).
    for (std::size_t k : {m_factor, 2 * m_factor}) {
      if (k > k_end) continue;
      const double rc = r_continuous(c, static_cast<double>(k), m, tau0), rs = r_spike(c, k, m_factor);
      s1 += 2.0 * (M - static_cast<double>(k)) * rs;
      s2 += 2.0 * (M - static_cast<double>(k)) * ((rc + rs) * (rc + rs) - rc * rc);
    }
  }
  const double e = r0 + d * d;
  const double var = s2 + 2.0 * d * d * s1;
  if (!(var > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  return std::max(1.0, M * M * e * e / var);
}

double oadev_edf_model(const NoiseTerms& t, std::size_t n_phase, std::size_t m, double tau0) {
  return oadev_edf_exact(phase_covariance(t), n_phase, m, tau0);
}

}  // namespace imucal::host::noise
