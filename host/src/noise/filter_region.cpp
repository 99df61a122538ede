// Filter-region cut of the noise fit; see filter_region.hpp.
#include "noise/filter_region.hpp"

#include <cmath>
#include <cstdio>

#include "io/recording.hpp"

namespace imucal::host::noise {
namespace {

constexpr std::size_t kMinFitPoints = 8;
constexpr double kGStep = 0.02;   // g must fall by more than this per point to count as falling
constexpr double kGFilter = 0.1;  // a filter region: g starts above this and falls by more
constexpr double kDetectTauFactor = 4.0;

std::string g3(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

FitCut checked(const std::vector<AllanCurvePoint>& p, FitCut c) {
  std::size_t left = 0;
  for (const auto& q : p) left += q.tau >= c.tau_cut ? 1 : 0;
  if (c.tau_cut > 0.0 && left < kMinFitPoints) {
    c.note = c.reason + " would leave " + std::to_string(left) + " of " + std::to_string(p.size()) +
             " points (tau >= " + format_number(c.tau_cut) + " s): every tau fitted";
    c.tau_cut = 0.0;
    c.reason.clear();
  }
  return c;
}

}  // namespace

FitCut fit_cut(const std::vector<AllanCurvePoint>& p, const FitRange& range) {
  FitCut c;
  if (range.tau_min_s >= 0.0) {
    c.tau_cut = range.tau_min_s;
    c.reason = range.tau_min_s > 0.0 ? "--fit-tau-min" : "";
    return checked(p, c);
  }
  if (range.filter_hz > 0.0) {
    c.tau_cut = kFilterTauFactor / range.filter_hz;
    c.reason = "--filter-hz";
    return checked(p, c);
  }
  if (!range.detect || p.size() < 2) return c;
  // g_i over an octave: to the first point j with tau_j >= 2 tau_i.
  std::vector<double> g;
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::size_t j = i + 1;
    while (j < p.size() && p[j].tau < 2.0 * p[i].tau) ++j;
    if (j >= p.size()) break;
    g.push_back(std::log((p[j].avar * p[j].tau) / (p[i].avar * p[i].tau)) / std::log(p[j].tau / p[i].tau));
  }
  if (g.size() < 2) return c;
  std::size_t q = 0;
  while (q + 1 < g.size() && g[q + 1] < g[q] - kGStep) ++q;
  if (q == 0 || g[0] < kGFilter || g[0] - g[q] < kGFilter) return c;
  c.tau_cut = kDetectTauFactor * p[q].tau;
  c.reason = "detected";
  c.note = "the shortest taus lie below the white-noise line (d ln(sigma^2 tau) / d ln tau falls from " +
           g3(g[0]) + " at " + format_number(p[0].tau) + " s to " + g3(g[q]) + " at " +
           format_number(p[q].tau) + " s: a sensor low-pass filter); taus below " + format_number(c.tau_cut) +
           " s not fitted (--filter-hz F or --fit-tau-min S to set the cut)";
  return checked(p, c);
}

}  // namespace imucal::host::noise
