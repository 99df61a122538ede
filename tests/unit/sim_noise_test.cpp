// Simulator noise terms (sim/noise.hpp): white noise per-sample sigma = N sqrt(fs); the flicker
// approximation's overlapping Allan deviation is flat at 0.664 B over the middle of its band;
// the random walk grows as K sqrt(t); streams are reproducible and independent of each other.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "sim/gaussian_rng.hpp"
#include "sim/noise.hpp"

using namespace imucal::host::sim;

namespace {

// Overlapping Allan deviation of rate samples y at averaging time m / fs (IEEE Std 952, thesis
// Eq. 2.9 as corrected in ERRATA): theta = cumulative sum * dt.
double overlapping_adev(const std::vector<double>& y, double fs, std::size_t m) {
  std::vector<double> theta(y.size() + 1, 0.0);
  for (std::size_t k = 0; k < y.size(); ++k) theta[k + 1] = theta[k] + y[k] / fs;
  const double tau = static_cast<double>(m) / fs;
  double sum = 0.0;
  const std::size_t n = theta.size() - 2 * m;
  for (std::size_t k = 0; k < n; ++k) {
    const double d = theta[k + 2 * m] - 2.0 * theta[k + m] + theta[k];
    sum += d * d;
  }
  return std::sqrt(sum / (2.0 * tau * tau * static_cast<double>(n)));
}

double stddev(const std::vector<double>& v) {
  double mean = 0.0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  double s = 0.0;
  for (double x : v) s += (x - mean) * (x - mean);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

}  // namespace

TEST_CASE("gaussian rng is reproducible, standard normal, and streams differ", "[sim][noise]") {
  GaussianRng a(42, 7), b(42, 7), c(42, 8), d(43, 7);
  bool differs_stream = false, differs_seed = false;
  double sum = 0.0, sum2 = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = a.normal();
    REQUIRE(x == b.normal());
    differs_stream = differs_stream || x != c.normal();
    differs_seed = differs_seed || x != d.normal();
    sum += x;
    sum2 += x * x;
  }
  CHECK(differs_stream);
  CHECK(differs_seed);
  CHECK(std::abs(sum / n) < 0.01);
  CHECK(sum2 / n == Approx(1.0).epsilon(0.01));
}

TEST_CASE("white noise per-sample sigma is density * sqrt(rate)", "[sim][noise]") {
  AxisNoiseParams p;
  p.white_density = 2.908882e-4;  // 1 deg/sqrt(h) in rad/s/sqrt(Hz)
  const double fs = 200.0;
  AxisNoise noise(p, fs, 5, 100);
  std::vector<double> v(400000);
  for (auto& x : v) x = noise.next();
  CHECK(stddev(v) == Approx(p.white_density * std::sqrt(fs)).epsilon(0.01));
  // Its Allan deviation is N / sqrt(tau).
  CHECK(overlapping_adev(v, fs, 200) == Approx(p.white_density).epsilon(0.05));
}

TEST_CASE("flicker Allan deviation is flat at 0.664 B over the middle of the band", "[sim][noise]") {
  const double b = 4.848e-5;  // 10 deg/h
  FlickerBand band;           // defaults: 10^-2.5 s .. 100 s, 2 poles per decade
  REQUIRE(FlickerNoise::correlation_times(band).size() == 10);
  REQUIRE(FlickerNoise::correlation_times(band).back() == Approx(100.0).epsilon(1e-12));
  const double fs = 200.0;  // the presets' rate: the band reaches one sample
  const std::size_t n = static_cast<std::size_t>(10000 * fs);
  for (std::uint64_t seed : {1u, 2u}) {
    FlickerNoise flicker(b, band, fs, GaussianRng(seed, 1));
    std::vector<double> v(n);
    for (auto& x : v) x = flicker.next();
    for (double tau : {0.02, 0.1, 0.3, 1.0, 3.0, 10.0, 30.0}) {
      const double adev = overlapping_adev(v, fs, static_cast<std::size_t>(tau * fs));
      INFO("seed " << seed << " tau " << tau << " s: adev / B = " << adev / b);
      CHECK(adev == Approx(0.664 * b).epsilon(0.15));
    }
  }
}

TEST_CASE("flicker band keys move the flat region", "[sim][noise]") {
  const double b = 1.0;
  FlickerBand wide{0.1, 1000.0, 2.0};
  REQUIRE(FlickerNoise::correlation_times(wide).size() == 9);
  const double fs = 10.0;
  FlickerNoise flicker(b, wide, fs, GaussianRng(3, 1));
  std::vector<double> v(static_cast<std::size_t>(200000 * fs));
  for (auto& x : v) x = flicker.next();
  CHECK(overlapping_adev(v, fs, static_cast<std::size_t>(300 * fs)) == Approx(0.664).epsilon(0.15));
}

TEST_CASE("rate random walk grows as K sqrt(t) and starts at zero", "[sim][noise]") {
  AxisNoiseParams p;
  p.rate_random_walk = 2e-7;
  const double fs = 100.0, t_end = 100.0;
  std::vector<double> end_values;
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    AxisNoise noise(p, fs, seed, 100);
    REQUIRE(noise.next() == 0.0);
    double last = 0.0;
    for (int k = 1; k <= static_cast<int>(t_end * fs); ++k) last = noise.next();
    end_values.push_back(last);
  }
  CHECK(stddev(end_values) == Approx(p.rate_random_walk * std::sqrt(t_end)).epsilon(0.12));
}
