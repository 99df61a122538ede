// Noise-fit warnings; see fit_checks.hpp.
#include "noise/fit_checks.hpp"

#include <cstdio>

#include "noise/chi_squared.hpp"
#include "noise/noise_units.hpp"

namespace imucal::host::noise {
namespace {

std::string with_unit(double v, NoiseTerm term, SensorKind kind) {
  const TermUnits u = term_units(term, kind);
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v * u.customary_factor);
  return std::string(b) + " " + u.customary;
}

// Each reading bounds its term from above: a fit above the interval by more than its width
// contradicts the curve.
bool disagrees(double fit, const SlopeReading& r) { return fit > r.hi + (r.hi - r.lo); }

}  // namespace

std::vector<std::string> pinned_terms(const NoiseTerms& t) {
  std::vector<std::string> out;
  if (t.quantization == 0.0) out.emplace_back("quantization");
  if (t.white == 0.0) out.emplace_back("white");
  if (t.bias_instability == 0.0) out.emplace_back("bias_instability");
  if (t.random_walk == 0.0) out.emplace_back("random_walk");
  if (t.ramp == 0.0) out.emplace_back("ramp");
  return out;
}

std::vector<std::string> fit_warnings(const AxisResult& a) {
  std::vector<std::string> w;
  if (!a.fit) return w;
  const NoiseFit& f = *a.fit;
  const SensorKind kind = kind_of_axis(a.axis);
  if (f.rms_rel_residual > kLargeResidual) {
    char pct[32];
    std::snprintf(pct, sizeof pct, "%.4g", 100.0 * f.rms_rel_residual);
    w.push_back("rms relative residual " + std::string(pct) +
                " % (above 25 %): the five-term model does not describe this curve (motion, a step, a "
                "periodic disturbance, a filter?); do not use the terms, read the IEEE 952 slope readings");
  }
  // The residuals against their covariance under the fitted model (term_sigma.hpp): beyond the noise.
  if (a.sigmas && a.sigmas->dof > 0) {
    const double dof = static_cast<double>(a.sigmas->dof), p = 1.0 - chi2_cdf(a.sigmas->chi2, dof);
    if (p < kMisfitP) {
      char text[96];
      if (p > 1e-15)
        std::snprintf(text, sizeof text, "chi2 %.4g for %zu degrees of freedom (p = %.2g)", a.sigmas->chi2,
                      a.sigmas->dof, p);
      else
        std::snprintf(text, sizeof text, "chi2 %.4g for %zu degrees of freedom (p < 1e-15)", a.sigmas->chi2,
                      a.sigmas->dof);
      w.push_back("the five-term model misses this curve by more than its noise: " + std::string(text) +
                  ", the points' correlation included; the terms' sigmas cover the noise, not the misfit");
    }
  }
  if (f.terms.white == 0.0) {
    w.push_back("white noise N pinned at 0: no -1/2 slope region was fitted" +
                (a.readings.white ? "; the -1/2 line bounds it: N <= " +
                                        with_unit(a.readings.white->hi, NoiseTerm::white, kind)
                                  : std::string()));
  }
  if (f.terms.bias_instability == 0.0) {
    w.push_back("bias instability B pinned at 0: no flat region was fitted" +
                (a.readings.bias_instability
                     ? "; the curve's minimum bounds it: B <= " +
                           with_unit(a.readings.bias_instability->hi, NoiseTerm::bias_instability, kind)
                     : std::string()) +
                " (a longer record shows the floor)");
  }
  if (a.readings.white && f.terms.white > 0.0 && disagrees(f.terms.white, *a.readings.white)) {
    w.push_back("fitted N " + with_unit(f.terms.white, NoiseTerm::white, kind) +
                " is above the -1/2 line reading [" +
                with_unit(a.readings.white->lo, NoiseTerm::white, kind) + ", " +
                with_unit(a.readings.white->hi, NoiseTerm::white, kind) + "]");
  }
  // With a band end the fitted B is the floor the curve never reaches: above the minimum's reading.
  if (a.readings.bias_instability && f.terms.bias_instability > 0.0 && !(f.terms.flicker_band_end > 0.0) &&
      disagrees(f.terms.bias_instability, *a.readings.bias_instability)) {
    const SlopeReading& r = *a.readings.bias_instability;
    w.push_back("fitted B " + with_unit(f.terms.bias_instability, NoiseTerm::bias_instability, kind) +
                " is above the flat-minimum reading [" + with_unit(r.lo, NoiseTerm::bias_instability, kind) +
                ", " + with_unit(r.hi, NoiseTerm::bias_instability, kind) + "]");
  }
  return w;
}

}  // namespace imucal::host::noise
