// IEEE 952 slope readings; see slope_readings.hpp.
#include "noise/slope_readings.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "noise/edf.hpp"

namespace imucal::host::noise {
namespace {

constexpr double kFloorFactor = 0.66428;  // sqrt(2 ln2 / pi)
constexpr double kNearOptimum = 0.02;     // 2 % in variance

// Least-squares slope of ln sigma on ln tau over the points within a factor 2 of p[i], and its
// 1-sigma: var(slope) = sum (x_j - xbar)^2 var(y_j) / (sum (x_j - xbar)^2)^2 with
// var(ln sigma_j) = 1 / (2 edf_j) (chi-squared, edf_j degrees of freedom), the points taken as
// independent. Neighbouring overlapped points are positively correlated, which makes a contrast
// such as the slope scatter less: the figure errs on the wide side.
struct LocalSlope {
  double slope = 0.0;
  double sigma = 0.0;  // +inf when a point carries neither edf nor weight, or < 2 points span the window
};

LocalSlope local_slope(const std::vector<AllanCurvePoint>& p, std::size_t i) {
  std::vector<const AllanCurvePoint*> w;
  for (const auto& q : p)
    if (q.tau >= p[i].tau / 2.0 && q.tau <= p[i].tau * 2.0) w.push_back(&q);
  LocalSlope out;
  out.sigma = std::numeric_limits<double>::infinity();
  if (w.size() < 2) return out;
  double xbar = 0.0, ybar = 0.0;
  for (const auto* q : w) {
    xbar += std::log(q->tau);
    ybar += 0.5 * std::log(q->avar);
  }
  xbar /= static_cast<double>(w.size());
  ybar /= static_cast<double>(w.size());
  double sxx = 0.0, sxy = 0.0, svar = 0.0;
  bool all_edf = true;
  for (const auto* q : w) {
    const double dx = std::log(q->tau) - xbar;
    sxx += dx * dx;
    sxy += dx * (0.5 * std::log(q->avar) - ybar);
    // The point's edf, else its fit weight (1 / var of the relative error = edf / 2), as reading() takes.
    const double edf = q->edf > 0.0 ? q->edf : 2.0 * q->weight;
    if (edf > 0.0)
      svar += dx * dx / (2.0 * edf);
    else
      all_edf = false;
  }
  if (!(sxx > 0.0)) return out;
  out.slope = sxy / sxx;
  if (all_edf) out.sigma = std::sqrt(svar) / sxx;
  return out;
}

SlopeReading reading(const std::vector<AllanCurvePoint>& p, std::size_t i, double scale, std::size_t n_phase,
                     int alpha, double want_slope, double tolerance) {
  SlopeReading r;
  const double sigma = std::sqrt(p[i].avar);
  r.tau = p[i].tau;
  // The estimate's scatter is that of the noise present at tau: the point's own edf, exact for the
  // fitted model (model_edf.hpp); the line's type (alpha) only when the point carries none. A
  // flicker FM or random-walk FM edf where white FM dominates gave intervals ~1.2x too wide (the
  // simulator: 77-83 % held the exact deviation).
  r.edf = p[i].edf > 0.0 ? p[i].edf : n_phase > 0 ? oadev_edf(n_phase, p[i].m, alpha) : 2.0 * p[i].weight;
  const Interval ci = deviation_interval(sigma, r.edf);
  r.value = sigma * scale;
  r.lo = ci.lo * scale;
  r.hi = ci.hi * scale;
  const LocalSlope ls = local_slope(p, i);
  r.slope = ls.slope;
  r.slope_sigma = ls.sigma;
  // On the line: the slope is within the tolerance of the line's AND the points resolve it to
  // that tolerance. A slope from few clusters (the long-tau end of a record) lands within
  // 0.15 of +1/2 by chance and would claim a K it does not show (simulated Xsens accelerometer,
  // 1 h: 16 of 180 readings did, 0 % of their intervals held K).
  r.slope_resolved = r.slope_sigma <= tolerance;
  r.on_slope = std::fabs(r.slope - want_slope) <= tolerance && r.slope_resolved;
  return r;
}

}  // namespace

SlopeReadings slope_readings(const NoiseFit& fit) {
  std::vector<AllanCurvePoint> p;
  for (const auto& q : fit.points)
    if (q.used && q.avar > 0.0) p.push_back(q);
  SlopeReadings out;
  if (p.size() < 3) return out;
  // Where each line touches: on the fitted model (a minimum over the noisy points themselves
  // would pick the luckiest low estimate); the reading there is the measured deviation.
  const auto model = [&fit, &p](std::size_t i) { return model_avar(fit.terms, p[i].tau); };
  // The shortest tau (most clusters, largest edf) within kNearOptimum of the model's optimum of f.
  const auto touch = [&p](std::size_t from, const auto& f) {
    std::size_t best = from;
    for (std::size_t i = from + 1; i < p.size(); ++i)
      if (f(i) < f(best)) best = i;
    for (std::size_t i = from; i < best; ++i)
      if (f(i) <= f(best) * (1.0 + kNearOptimum)) return i;
    return best;
  };
  const std::size_t in = touch(0, [&](std::size_t i) { return model(i) * p[i].tau; });
  std::size_t ib = 0;  // the model's minimum itself (its flat part is located below)
  for (std::size_t i = 1; i < p.size(); ++i)
    if (model(i) < model(ib)) ib = i;
  const std::size_t ik = touch(ib, [&](std::size_t i) { return model(i) / p[i].tau; });
  const bool floor_at_end = ib + 1 == p.size();
  ib = touch(0, [&](std::size_t i) { return model(i); });
  out.white = reading(p, in, std::sqrt(p[in].tau), fit.n_phase, 0, -0.5, 0.1);
  out.bias_instability = reading(p, ib, 1.0 / kFloorFactor, fit.n_phase, -1, 0.0, 0.1);
  // A minimum at the longest tau: the curve has not turned up yet, no floor is seen.
  if (floor_at_end) out.bias_instability->on_slope = false;
  out.random_walk = reading(p, ik, std::sqrt(3.0 / p[ik].tau), fit.n_phase, -2, 0.5, 0.15);
  return out;
}

}  // namespace imucal::host::noise
