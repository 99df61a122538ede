#include "protocol/ramp_fit.hpp"

#include <algorithm>
#include <cmath>

namespace imucal::host::protocol {
namespace {

constexpr double kTwoPi = 6.28318530717958647692;

double cost(const std::vector<double>& t, const std::vector<double>& w, double w0, double w1, double d,
            double t0) {
  double c = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double r = w[i] - cycloidal_rate(w0, w1, d, t[i] - t0);
    c += r * r;
  }
  return c;
}

}  // namespace

double cycloidal_rate(double w0, double w1, double d, double tau) {
  if (tau <= 0.0) return w0;
  if (tau >= d) return w1;
  const double u = tau / d;
  return w0 + (w1 - w0) * (u - std::sin(kTwoPi * u) / kTwoPi);
}

double cycloidal_slope(double w0, double w1, double d, double tau) {
  if (tau <= 0.0 || tau >= d) return 0.0;
  return (w1 - w0) / d * (1.0 - std::cos(kTwoPi * tau / d));
}

RampFit fit_ramp_start(const std::vector<double>& t, const std::vector<double>& w, double w0, double w1,
                       double d, double sigma) {
  RampFit f;
  const std::size_t n = t.size();
  const double dt = n > 1 ? (t.back() - t.front()) / double(n - 1) : 0.0;
  const double lo = t.front(), hi = t.back() - d;
  double best = lo, best_c = cost(t, w, w0, w1, d, lo);
  for (double t0 = lo + dt; t0 <= hi + 1e-12; t0 += dt) {
    const double c = cost(t, w, w0, w1, d, t0);
    if (c < best_c) {
      best_c = c;
      best = t0;
    }
  }
  double a = std::max(lo, best - dt), b = std::min(hi, best + dt);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - g * (b - a), x2 = a + g * (b - a);
  double c1 = cost(t, w, w0, w1, d, x1), c2 = cost(t, w, w0, w1, d, x2);
  for (int it = 0; it < 40 && b - a > 1e-6 * dt; ++it) {
    if (c1 < c2) {
      b = x2;
      x2 = x1;
      c2 = c1;
      x1 = b - g * (b - a);
      c1 = cost(t, w, w0, w1, d, x1);
    } else {
      a = x1;
      x1 = x2;
      c1 = c2;
      x2 = a + g * (b - a);
      c2 = cost(t, w, w0, w1, d, x2);
    }
  }
  f.t0 = c1 < c2 ? x1 : x2;
  if (cost(t, w, w0, w1, d, best) < std::min(c1, c2)) f.t0 = best;
  double jj = 0.0, rr = 0.0;
  std::size_t m = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double tau = t[i] - f.t0;
    const double s = cycloidal_slope(w0, w1, d, tau);
    jj += s * s;
    if (tau >= 0.0 && tau <= d) {
      const double r = w[i] - cycloidal_rate(w0, w1, d, tau);
      rr += r * r;
      ++m;
    }
  }
  f.sigma_t0 = jj > 0.0 ? sigma / std::sqrt(jj) : INFINITY;
  f.rms = m ? std::sqrt(rr / double(m)) : INFINITY;
  f.limit =
      sigma * (1.0 + 5.0 / std::sqrt(2.0 * double(std::max<std::size_t>(m, 1)))) + 0.01 * std::abs(w1 - w0);
  return f;
}

}  // namespace imucal::host::protocol
