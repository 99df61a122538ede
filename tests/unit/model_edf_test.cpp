// The exact OADEV edf of a noise model (noise/model_edf.hpp): each term's phase covariance gives
// back its Allan variance; for one pure type the edf agrees with Howe's formulas (edf.hpp), which
// are fits to it; the Gauss-Legendre sum (m > 64) joins the lag-by-lag sum; and for a flicker band
// that ends (the simulator's Gauss-Markov pole sum) it matches the scatter of OADEV over many
// simulated records (with 500 records the observed edf is itself known to ~10 %).
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "noise/deviation.hpp"
#include "noise/edf.hpp"
#include "noise/model_edf.hpp"
#include "noise/noise_fit.hpp"
#include "noise/phase.hpp"
#include "sim/gaussian_rng.hpp"
#include "sim/noise.hpp"

using namespace imucal::host;
using noise::NoiseTerms;

TEST_CASE("each term's phase covariance gives back its Allan variance", "[allan][edf]") {
  NoiseTerms t;
  t.quantization = 2e-4;
  t.white = 3e-3;
  t.bias_instability = 4e-4;
  t.random_walk = 2e-5;
  t.ramp = 1e-7;
  const double tau0 = 0.005;
  for (double band : {0.0, 50.0}) {
    t.flicker_band_end = band;
    const noise::PhaseCovariance c = noise::phase_covariance(t);
    for (std::size_t m : {1, 7, 100, 3000, 100000}) {
      INFO("band " << band << " m " << m);
      CHECK(noise::phase_covariance_avar(c, m, tau0) ==
            Approx(noise::model_avar(t, static_cast<double>(m) * tau0)).epsilon(1e-9));
    }
  }
}

TEST_CASE("for one pure noise type the exact edf is Howe's", "[allan][edf]") {
  const std::size_t n = 100001;
  const double tau0 = 0.01;
  struct Case {
    int alpha;
    double tolerance;
  };
  for (const Case& k : {Case{2, 0.05}, Case{0, 0.02}, Case{-1, 0.15}, Case{-2, 0.1}}) {
    NoiseTerms t;
    if (k.alpha == 2) t.quantization = 1e-3;
    if (k.alpha == 0) t.white = 1e-3;
    if (k.alpha == -1) t.bias_instability = 1e-3;
    if (k.alpha == -2) t.random_walk = 1e-3;
    for (std::size_t m : {2, 10, 64, 65, 300, 5000}) {
      const double exact = noise::oadev_edf_model(t, n, m, tau0), howe = noise::oadev_edf(n, m, k.alpha);
      INFO("alpha " << k.alpha << " m " << m << ": exact " << exact << ", Howe " << howe);
      CHECK(exact == Approx(howe).epsilon(k.tolerance));
    }
  }
  // Flicker FM at m = 1: Howe's 2 (N - 2)^2 / (2.3 N - 4.9) (NIST SP 1065 Table 5).
  NoiseTerms b;
  b.bias_instability = 1e-3;
  CHECK(noise::oadev_edf(1001, 1, -1) == Approx(2.0 * 999.0 * 999.0 / (2.3 * 1001.0 - 4.9)).epsilon(1e-12));
  CHECK(noise::oadev_edf_model(b, 1001, 1, 1.0) == Approx(noise::oadev_edf(1001, 1, -1)).epsilon(0.1));
}

TEST_CASE("the Gauss-Legendre lag sum joins the lag-by-lag sum", "[allan][edf]") {
  NoiseTerms t;
  t.white = 1e-3;
  t.bias_instability = 2e-4;
  t.flicker_band_end = 30.0;
  t.quantization = 1e-5;
  const std::size_t n = 200001;
  const double tau0 = 0.01;
  // edf x m is smooth in m: white FM's 3 M / 2, flicker's 5 N / 4; no step between m = 64 and 65.
  const double at64 = 64.0 * noise::oadev_edf_model(t, n, 64, tau0);
  const double at65 = 65.0 * noise::oadev_edf_model(t, n, 65, tau0);
  CHECK(at65 == Approx(at64).epsilon(0.01));
}

namespace {

// The simulator's pole sum (sim/noise.hpp) as a phase covariance: each Gauss-Markov pole of
// variance s^2 and time T has D(t) = 2 s^2 T^2 (|t| / T - 1 + e^{-|t| / T}), C = -D / 2; plus white.
noise::PhaseCovariance pole_sum(double b, const sim::FlickerBand& band, double n_white) {
  const double s2 = b * b * std::log(std::pow(10.0, 1.0 / band.poles_per_decade)) / 3.14159265358979323846;
  const std::vector<double> taus = sim::FlickerNoise::correlation_times(band);
  noise::PhaseCovariance c;
  c.continuous = [s2, taus, n_white](double lag) {
    const double a = std::abs(lag);
    double v = -n_white * n_white * a / 2.0;
    for (double T : taus) v -= s2 * T * T * (a / T - 1.0 + std::exp(-a / T));
    return v;
  };
  return c;
}

}  // namespace

TEST_CASE("a flicker band that ends: the exact edf matches the scatter of OADEV", "[allan][edf]") {
  // 10 Hz, 2,000 s records; poles 2-50 s (the continuum's end 84 s); white a fifth of the flicker
  // floor at tau = 200 s (beyond the band's end).
  const double rate = 10.0, tau0 = 1.0 / rate, b = 1e-3;
  const sim::FlickerBand band{2.0, 50.0, 2.0};
  const double n_white = 0.2 * 0.664 * b * std::sqrt(200.0);
  const std::size_t samples = 20000, reps = 500;
  const std::vector<std::size_t> ms = {200, 2000};
  std::vector<std::vector<double>> est(ms.size());
  std::vector<double> y(samples);
  for (std::size_t r = 0; r < reps; ++r) {
    sim::FlickerNoise fl(b, band, rate, sim::GaussianRng(7, 100 + r));
    sim::GaussianRng w(7, 100000 + r);
    for (double& v : y) v = fl.next() + n_white * std::sqrt(rate) * w.normal();
    const std::vector<double> x = noise::rate_to_phase(y, tau0);
    for (std::size_t i = 0; i < ms.size(); ++i)
      est[i].push_back(std::pow(noise::compute(noise::Deviation::oadev, x, tau0, ms[i]).value, 2));
  }
  const noise::PhaseCovariance c = pole_sum(b, band, n_white);
  for (std::size_t i = 0; i < ms.size(); ++i) {
    double s = 0.0, s2 = 0.0;
    for (double e : est[i]) {
      s += e;
      s2 += e * e;
    }
    const double mean = s / reps, var = s2 / reps - mean * mean;
    const double observed = 2.0 * mean * mean / var;
    const double exact = noise::oadev_edf_exact(c, samples + 1, ms[i], tau0);
    const double howe_flicker = noise::oadev_edf(samples + 1, ms[i], -1);
    INFO("m " << ms[i] << ": observed edf " << observed << ", exact " << exact << ", Howe flicker FM "
              << howe_flicker << "; mean " << mean << " vs model "
              << noise::phase_covariance_avar(c, ms[i], tau0));
    CHECK(mean == Approx(noise::phase_covariance_avar(c, ms[i], tau0)).epsilon(0.05));
    CHECK(exact == Approx(observed).epsilon(0.15));
  }
}
