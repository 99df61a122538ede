// The covariance of two overlapping Allan variance estimates; see avar_covariance.hpp.
#include "noise/avar_covariance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "noise/flicker_band_structure.hpp"

namespace imucal::host::noise {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr long kExactZone = 8;       // lags summed one by one on each side of a breakpoint
constexpr double kReach = 8.0;       // flicker summed to kReach max(m1, m2) past the kinks' span
constexpr double kBandReach = 40.0;  // a band that ends: to 40 tau_max at most (E1 < e^-40 beyond)
// 4-point Gauss-Legendre nodes and weights on [-1, 1] (the pieces double in length away from the
// kinks, so each sees a smooth function over at most its distance from them).
constexpr double kNode[2] = {0.3399810435848563, 0.8611363115940526};
constexpr double kWeight[2] = {0.6521451548625461, 0.3478548451374538};

// The nine taps of the two second differences: R_12(k) = sum_i e[i] C((k + d[i]) tau0).
struct Taps {
  std::array<double, 9> d{}, e{};
};

Taps taps(double m1, double m2) {
  const double ca[3] = {1.0, -2.0, 1.0};
  Taps t;
  int i = 0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b, ++i) {
      t.d[static_cast<std::size_t>(i)] = b * m2 - a * m1;
      t.e[static_cast<std::size_t>(i)] = ca[a] * ca[b];
    }
  return t;
}

class CrossLag {
 public:
  CrossLag(const NoiseTerms& t, double m1, double m2, double tau0)
      : taps_(taps(m1, m2)),
        tau0_(tau0),
        n2_(t.white * t.white),
        k2_(t.random_walk * t.random_walk),
        h_(t.bias_instability * t.bias_instability / kPi),
        band_(t.flicker_band_end),
        span_lo_(-2.0 * m2),
        span_hi_(2.0 * m1),
        span_(2.0 * (m1 + m2)) {}

  // R_12 at lag k (samples) of the continuous part: white rate, random walk, flicker.
  double operator()(double k) const {
    double r = 0.0;
    if (k > span_lo_ && k < span_hi_) {
      for (std::size_t i = 0; i < 9; ++i) {
        const double a = std::abs((k + taps_.d[i]) * tau0_);
        r += taps_.e[i] * (-n2_ * a / 2.0 + k2_ * a * a * a / 12.0);
      }
    }
    if (h_ > 0.0) r += flicker(k);
    return r;
  }

 private:
  double flicker(double k) const {
    double r = 0.0;
    if (band_ > 0.0) {
      for (std::size_t i = 0; i < 9; ++i)
        r -= taps_.e[i] * band_ * band_ * flicker_band_structure((k + taps_.d[i]) * tau0_ / band_);
      return h_ * r;
    }
    if (std::abs(k) > 2.0 * span_) {
      // sum e (k + d)^2 ln|k + d| = sum e (k + d)^2 log1p(d / k), since sum e (k + d)^2 = 0 and
      // |d / k| < 1/2: no large terms to cancel.
      for (std::size_t i = 0; i < 9; ++i) {
        const double t = k + taps_.d[i];
        r += taps_.e[i] * t * t * std::log1p(taps_.d[i] / k);
      }
      return h_ * tau0_ * tau0_ * r / 2.0;
    }
    for (std::size_t i = 0; i < 9; ++i) {
      const double t = std::abs((k + taps_.d[i]) * tau0_);
      if (t > 0.0) r += taps_.e[i] * t * t * std::log(t);
    }
    return h_ * r / 2.0;
  }

  Taps taps_;
  double tau0_, n2_, k2_, h_, band_, span_lo_, span_hi_, span_;
};

}  // namespace

double avar_covariance(const NoiseTerms& t, std::size_t n_phase, std::size_t m1_factor, std::size_t m2_factor,
                       double tau0) {
  if (m1_factor == 0 || m2_factor == 0 || 2 * m1_factor >= n_phase || 2 * m2_factor >= n_phase)
    return std::numeric_limits<double>::quiet_NaN();
  const auto m1 = static_cast<double>(m1_factor), m2 = static_cast<double>(m2_factor);
  const auto M1 = static_cast<long>(n_phase - 2 * m1_factor), M2 = static_cast<long>(n_phase - 2 * m2_factor);
  const double tau1 = m1 * tau0, tau2 = m2 * tau0;
  const double d1 = t.ramp * tau1 * tau1, d2 = t.ramp * tau2 * tau2;
  const CrossLag r12(t, m1, m2, tau0);
  const double q = t.quantization * t.quantization;
  const auto count = [M1, M2](long k) {
    return static_cast<double>(std::max(0L, std::min(M1, M2 - k) - std::max(0L, -k)));
  };
  const auto f_of = [&](long k, double r) { return count(k) * (2.0 * r * r + 4.0 * d1 * d2 * r); };
  const auto f_real = [&](double k) {
    // count(k) continued linearly between its kinks (the pieces never straddle one)
    const double c =
        std::max(0.0, std::min(static_cast<double>(M1), static_cast<double>(M2) - k) - std::max(0.0, -k));
    const double r = r12(k);
    return c * (2.0 * r * r + 4.0 * d1 * d2 * r);
  };
  // Lags with pairs: -(M1 - 1) .. M2 - 1; flicker's reach past the kinks' span.
  const bool flicker = t.bias_instability > 0.0;
  double reach = flicker ? kReach * std::max(m1, m2) : 0.0;
  if (flicker && t.flicker_band_end > 0.0) reach = std::min(reach, kBandReach * t.flicker_band_end / tau0);
  const long lo = std::max(-(M1 - 1), static_cast<long>(std::floor(-2.0 * m2 - reach)));
  const long hi = std::min(M2 - 1, static_cast<long>(std::ceil(2.0 * m1 + reach)));
  if (lo > hi) return 0.0;
  std::vector<long> brk = {lo, hi + 1, 0, M2 - M1};
  for (long a : {0L, static_cast<long>(m1_factor), static_cast<long>(2 * m1_factor)})
    for (long b : {0L, static_cast<long>(m2_factor), static_cast<long>(2 * m2_factor)}) brk.push_back(a - b);
  std::sort(brk.begin(), brk.end());
  brk.erase(std::unique(brk.begin(), brk.end()), brk.end());
  double sum = 0.0;
  const auto exact = [&](long a, long b) {  // sum over [a, b)
    for (long k = a; k < b; ++k) sum += f_of(k, r12(static_cast<double>(k)));
  };
  // int_a^b f by Gauss-Legendre; a run of contiguous pieces adds the Euler-Maclaurin correction
  // (f(first) - f(last)) / 2 once, the pieces' own ends cancelling in pairs.
  const auto piece = [&](double a, double b) {
    const double half = (b - a) / 2.0, mid = (a + b) / 2.0;
    double integral = 0.0;
    for (int j = 0; j < 2; ++j)
      integral += kWeight[j] * half * (f_real(mid - half * kNode[j]) + f_real(mid + half * kNode[j]));
    sum += integral;
  };
  for (std::size_t i = 0; i + 1 < brk.size(); ++i) {
    const long a = std::max(brk[i], lo), b = std::min(brk[i + 1], hi + 1);
    if (a >= b) continue;
    if (b - a <= 4 * kExactZone) {
      exact(a, b);
      continue;
    }
    exact(a, a + kExactZone);
    exact(b - kExactZone, b);
    // [a + E, b - E) in pieces doubling from both ends, meeting in the middle: sum over its integers
    // ~ int f + (f(a + E) - f(b - E)) / 2.
    long left = a + kExactZone, right = b - kExactZone, len = kExactZone;
    sum += (f_real(static_cast<double>(left)) - f_real(static_cast<double>(right))) / 2.0;
    while (right - left > 2 * len) {
      piece(static_cast<double>(left), static_cast<double>(left + len));
      piece(static_cast<double>(right - len), static_cast<double>(right));
      left += len;
      right -= len;
      len *= 2;
    }
    piece(static_cast<double>(left), static_cast<double>(right));
  }
  // The white-phase spikes: C(0) = Q^2 adds q sum e at the lags where an argument is 0.
  if (q > 0.0) {
    const Taps tp = taps(m1, m2);
    std::vector<std::pair<long, double>> spikes;
    for (std::size_t i = 0; i < 9; ++i) {
      const auto k = static_cast<long>(-tp.d[i]);
      auto it = std::find_if(spikes.begin(), spikes.end(), [k](const auto& s) { return s.first == k; });
      if (it == spikes.end())
        spikes.emplace_back(k, q * tp.e[i]);
      else
        it->second += q * tp.e[i];
    }
    for (const auto& [k, rs] : spikes) {
      if (k < lo || k > hi) continue;
      const double rc = r12(static_cast<double>(k));
      sum += f_of(k, rc + rs) - f_of(k, rc);
    }
  }
  return sum / (4.0 * tau1 * tau1 * tau2 * tau2 * static_cast<double>(M1) * static_cast<double>(M2));
}

}  // namespace imucal::host::noise
