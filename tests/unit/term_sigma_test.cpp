// The fitted noise terms' 1-sigma (noise/term_sigma.hpp) against the scatter of the fit over
// simulated records whose noise is the model itself (white + 1/f flicker over the whole record +
// rate random walk): the sigma is the spread, and the residuals' chi2 per degree of freedom is ~1.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "noise/chi_squared.hpp"
#include "noise/noise_fit.hpp"
#include "noise/phase.hpp"
#include "noise/term_sigma.hpp"
#include "sim/noise.hpp"

using namespace imucal::host;

namespace {

struct Spread {
  std::vector<double> est, sigma;
  double sd() const {
    double m = 0.0, v = 0.0;
    for (double e : est) m += e / static_cast<double>(est.size());
    for (double e : est) v += (e - m) * (e - m);
    return std::sqrt(v / static_cast<double>(est.size() - 1));
  }
  double mean() const {
    double m = 0.0;
    for (double e : est) m += e / static_cast<double>(est.size());
    return m;
  }
  double median_sigma() const {
    std::vector<double> s = sigma;
    std::sort(s.begin(), s.end());
    return s[s.size() / 2];
  }
};

}  // namespace

TEST_CASE("the noise terms' sigma is the scatter of the fit over records", "[allan][sigma]") {
  // 20 Hz, 1 h: white 1e-3 u/sqrt(Hz), B 2e-4 u over poles from one sample to 10^5 s (1/f across
  // every tau the record shows), K 2e-6 u/sqrt(s); the fit's band search finds no end.
  const double rate = 20.0, tau0 = 1.0 / rate;
  sim::AxisNoiseParams p;
  p.white_density = 1e-3;
  p.bias_instability = 2e-4;
  p.band = sim::FlickerBand{tau0, 1e5, 2.0};
  p.rate_random_walk = 2e-6;
  const std::size_t samples = 72000, reps = 40;
  Spread n, b;
  double chi2_dof = 0.0;
  std::size_t fitted = 0;
  std::vector<double> y(samples);
  for (std::size_t r = 0; r < reps; ++r) {
    sim::AxisNoise an(p, rate, 11, 1000 + 10 * r);
    for (double& v : y) v = an.next();
    const noise::NoiseFit f = noise::fit_noise(noise::rate_to_phase(y, tau0), tau0);
    const auto s = noise::noise_term_sigmas(f);
    REQUIRE(s);
    if (f.terms.white > 0.0 && f.terms.bias_instability > 0.0) {
      n.est.push_back(f.terms.white);
      n.sigma.push_back(s->white.sigma);
      b.est.push_back(f.terms.bias_instability);
      b.sigma.push_back(s->bias_instability.sigma_fit);
      ++fitted;
    }
    chi2_dof += s->chi2 / static_cast<double>(s->dof) / static_cast<double>(reps);
  }
  REQUIRE(fitted >= reps - 2);
  INFO("N: mean " << n.mean() << ", sd " << n.sd() << ", median sigma " << n.median_sigma() << "; B: mean "
                  << b.mean() << ", sd " << b.sd() << ", median sigma " << b.median_sigma()
                  << "; mean chi2/dof " << chi2_dof);
  // 40 records know an sd to ~11 %
  CHECK(n.sd() / n.median_sigma() == Approx(1.0).margin(0.35));
  CHECK(b.sd() / b.median_sigma() == Approx(1.0).margin(0.35));
  CHECK(chi2_dof == Approx(1.0).margin(0.25));
}

TEST_CASE("a rate ramp does not make the chi2 cry misfit", "[allan][sigma]") {
  // White noise plus an exact ramp (100 Hz, 1000 s): the long-tau points are nearly deterministic,
  // so the fit's Howe weights are far from their covariance; the chi2 of the generalised least
  // squares residuals still has its degrees of freedom (the fit's own residuals gave chi2/dof up to
  // 10^3 on these records).
  const double rate = 100.0, tau0 = 1.0 / rate;
  for (double ramp : {3e-5, 1e-4, 3e-4}) {
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      sim::AxisNoiseParams p;
      p.white_density = 1e-3;
      sim::AxisNoise an(p, rate, seed, 7);
      std::vector<double> y(100000);
      for (std::size_t k = 0; k < y.size(); ++k) y[k] = an.next() + ramp * static_cast<double>(k) * tau0;
      const noise::NoiseFit f = noise::fit_noise(noise::rate_to_phase(y, tau0), tau0);
      const auto s = noise::noise_term_sigmas(f);
      REQUIRE(s);
      const double dof = static_cast<double>(s->dof);
      INFO("ramp " << ramp << " seed " << seed << ": chi2 " << s->chi2 << " for " << s->dof << " dof");
      CHECK(1.0 - noise::chi2_cdf(s->chi2, dof) > 1e-3);
    }
  }
}

TEST_CASE("B's sigma reaches the highest B the allowed band ends give where the fit took none",
          "[allan][sigma][band]") {
  // 20 Hz, 1 h, the presets' band (poles 10^-2.5 .. 100 s, its continuum end 168 s) with white
  // noise 1e-3 u/sqrt(Hz) and B 2e-4 u: the record shows the band's end only faintly, the fit
  // mostly takes none and then sits low (an end can only raise B). Where it took none, sigma_band
  // is at least B's distance to the highest B of the ends within the profile allowance, and the
  // sigma covers the truth on most records (20 of 23 here; half the spread: 17).
  const double rate = 20.0, tau0 = 1.0 / rate;
  sim::AxisNoiseParams p;
  p.white_density = 1e-3;
  p.bias_instability = 2e-4;
  const std::size_t samples = 72000, reps = 24;
  std::vector<double> y(samples);
  std::size_t none = 0, covered = 0, covered_half = 0;
  for (std::size_t r = 0; r < reps; ++r) {
    sim::AxisNoise an(p, rate, 21, 3000 + 10 * r);
    for (double& v : y) v = an.next();
    const noise::NoiseFit f = noise::fit_noise(noise::rate_to_phase(y, tau0), tau0);
    const auto s = noise::noise_term_sigmas(f);
    REQUIRE(s);
    const double b = f.terms.bias_instability;
    if (!(s->bias_instability.sigma_fit > 0.0) || !f.band_searched || f.terms.flicker_band_end > 0.0)
      continue;
    ++none;
    // The spread over the fit with no end and the searched ends within the allowance.
    double lo = b, hi = b;
    if (f.unbanded_deviance <= noise::kFlickerBandProfile)
      lo = std::min(lo, f.unbanded_b), hi = std::max(hi, f.unbanded_b);
    for (std::size_t k = 0; k < f.band_b.size(); ++k)
      if (f.band_deviance[k] <= noise::kFlickerBandProfile && f.band_b[k] > 0.0)
        lo = std::min(lo, f.band_b[k]), hi = std::max(hi, f.band_b[k]);
    CHECK(s->bias_instability.band_lo == Approx(lo));
    CHECK(s->bias_instability.band_hi == Approx(hi));
    CHECK(s->bias_instability.sigma_band == Approx(std::max(hi - b, (hi - lo) / 2.0)));
    CHECK(s->bias_instability.sigma ==
          Approx(std::hypot(s->bias_instability.sigma_fit, s->bias_instability.sigma_band)));
    covered += std::abs(b - p.bias_instability) <= s->bias_instability.sigma;
    covered_half +=
        std::abs(b - p.bias_instability) <= std::hypot(s->bias_instability.sigma_fit, (hi - lo) / 2.0);
  }
  INFO(none << " fits without an end of " << reps << ": covered " << covered << ", with half the spread "
            << covered_half);
  REQUIRE(none >= reps / 2);
  CHECK(double(covered) >= 0.75 * double(none));
  CHECK(covered_half < covered);  // the one-sided reach covers records half the spread missed
}
