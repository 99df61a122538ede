// The IEEE Std 952 five-term fit (noise/noise_fit.hpp): exact recovery from model curves, NNLS
// zeroing absent terms, and recovery of white N, bias instability B and random walk K from a
// synthetic 6 h record at 10 Hz (white + flicker + random walk). The flicker is a sum of
// first-order Gauss-Markov processes, one per octave of correlation time from 0.05 s to 10^5 s,
// each of variance s^2 = B^2 ln2 / pi: their summed one-sided PSD is B^2 / (pi f) between the
// corners, i.e. IEEE 952's two-sided S(f) = B^2 / (2 pi f), whose Allan floor is 0.664 B.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "io/errors.hpp"
#include "noise/nnls.hpp"
#include "noise/noise_fit.hpp"
#include "noise/noise_units.hpp"
#include "noise/phase.hpp"

using namespace imucal::host;
using namespace imucal::host::noise;

namespace {

std::vector<AllanCurvePoint> model_points(const NoiseTerms& t, std::size_t n_phase, double tau0) {
  std::vector<AllanCurvePoint> pts;
  for (std::size_t m : fit_factors(n_phase)) {
    AllanCurvePoint p;
    p.m = m;
    p.tau = tau0 * static_cast<double>(m);
    p.avar = model_avar(t, p.tau);
    p.weight = (static_cast<double>(n_phase - 1) / static_cast<double>(m) - 1.0) / 2.0;
    pts.push_back(p);
  }
  return pts;
}

std::vector<double> synthetic_rate(double rate_hz, double hours, double N, double B, double K,
                                   unsigned seed) {
  const std::size_t n = static_cast<std::size_t>(hours * 3600.0 * rate_hz);
  const double dt = 1.0 / rate_hz;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> taus;
  for (double T = 0.05; T < 1e5; T *= 2.0) taus.push_back(T);
  const double s = B * std::sqrt(std::log(2.0) / M_PI);
  std::vector<double> state(taus.size(), 0.0), a(taus.size()), q(taus.size());
  for (std::size_t k = 0; k < taus.size(); ++k) {
    a[k] = std::exp(-dt / taus[k]);
    q[k] = s * std::sqrt(1.0 - a[k] * a[k]);
    state[k] = s * g(rng);  // stationary start
  }
  std::vector<double> y(n);
  double walk = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    double flicker = 0.0;
    for (std::size_t k = 0; k < taus.size(); ++k) {
      state[k] = a[k] * state[k] + q[k] * g(rng);
      flicker += state[k];
    }
    walk += K * std::sqrt(dt) * g(rng);
    y[i] = N * std::sqrt(rate_hz) * g(rng) + flicker + walk;
  }
  return y;
}

}  // namespace

TEST_CASE("nnls solves a consistent system and clamps negative components", "[noise_fit]") {
  Eigen::MatrixXd A(4, 2);
  A << 1, 0, 0, 1, 1, 1, 2, 1;
  Eigen::VectorXd x_true(2);
  x_true << 2, 3;
  CHECK((nnls(A, A * x_true) - x_true).norm() < 1e-10);
  Eigen::VectorXd b = A * Eigen::Vector2d(2, -1);
  const Eigen::VectorXd x = nnls(A, b);
  CHECK(x(1) == 0.0);
  CHECK(x(0) > 0.0);
}

TEST_CASE("the fit recovers all five terms from an exact model curve", "[noise_fit]") {
  NoiseTerms t;
  t.quantization = 2e-6;
  t.white = 3e-4;
  t.bias_instability = 5e-5;
  t.random_walk = 2e-6;
  t.ramp = 1e-8;
  const NoiseFit f = fit_noise_points(model_points(t, 4320001, 0.005));
  CHECK(f.terms.quantization == Approx(t.quantization).epsilon(1e-6));
  CHECK(f.terms.white == Approx(t.white).epsilon(1e-6));
  CHECK(f.terms.bias_instability == Approx(t.bias_instability).epsilon(1e-6));
  CHECK(f.terms.random_walk == Approx(t.random_walk).epsilon(1e-6));
  CHECK(f.terms.ramp == Approx(t.ramp).epsilon(1e-6));
  CHECK(f.rms_rel_residual < 1e-8);
  CHECK(f.terms.flicker_band_end == 0.0);  // 1/f to the longest tau: no band end taken
  CHECK(f.band_searched);
}

TEST_CASE("the fit finds where the flicker's band ends on an exact curve", "[noise_fit]") {
  NoiseTerms t;
  t.white = 1e-4;  // meets the floor at 9 s: the search starts there
  t.bias_instability = 5e-5;
  t.random_walk = 1e-7;
  for (double end : {100.0, 300.0}) {  // 216x and 72x shorter than the record
    t.flicker_band_end = end;
    const NoiseFit f = fit_noise_points(model_points(t, 4320001, 0.005));  // 6 h at 200 Hz
    INFO("end " << end << ": fitted " << f.terms.flicker_band_end << " (upper " << f.flicker_band_end_upper
                << ", evidence " << f.band_evidence << "), B " << f.terms.bias_instability << ", K "
                << f.terms.random_walk);
    CHECK(f.terms.flicker_band_end == Approx(end).epsilon(0.005));
    CHECK(f.flicker_band_end_upper > end);
    CHECK(f.terms.bias_instability == Approx(t.bias_instability).epsilon(2e-3));
    CHECK(f.terms.white == Approx(t.white).epsilon(1e-3));
    CHECK(f.terms.random_walk == Approx(t.random_walk).epsilon(0.05));
    // The plain five terms cannot follow the fall below the floor.
    std::vector<AllanCurvePoint> pts = model_points(t, 4320001, 0.005);
    CHECK(fit_noise_points(pts, 0, false).rms_rel_residual > 10.0 * f.rms_rel_residual);
  }
}

TEST_CASE("terms absent from the curve come out exactly zero", "[noise_fit]") {
  NoiseTerms t;
  t.white = 1e-3;
  t.random_walk = 1e-5;
  const NoiseFit f = fit_noise_points(model_points(t, 100001, 0.01));
  CHECK(f.terms.white == Approx(1e-3).epsilon(1e-6));
  CHECK(f.terms.random_walk == Approx(1e-5).epsilon(1e-6));
  CHECK(f.terms.quantization == Approx(0.0).margin(1e-12));
  CHECK(f.terms.bias_instability == Approx(0.0).margin(1e-12));
  CHECK(f.terms.ramp == Approx(0.0).margin(1e-14));
}

TEST_CASE("too short a record is an input error", "[noise_fit]") {
  std::vector<double> x(12, 0.0);
  CHECK_THROWS_AS(fit_noise(x, 1.0), InputError);
}

TEST_CASE("the fit recovers N, B and K from a synthetic 6 h record", "[noise_fit]") {
  const double N = 1e-4, B = 1e-4, K = 3e-6, rate = 10.0;
  for (unsigned seed : {1u, 2u, 3u}) {
    const std::vector<double> x = rate_to_phase(synthetic_rate(rate, 6.0, N, B, K, seed), 1.0 / rate);
    const NoiseFit f = fit_noise(x, 1.0 / rate);
    INFO("seed " << seed << ": N " << f.terms.white << " B " << f.terms.bias_instability << " K "
                 << f.terms.random_walk << " Q " << f.terms.quantization << " R " << f.terms.ramp << " rms "
                 << f.rms_rel_residual);
    CHECK(f.terms.white == Approx(N).epsilon(0.05));
    CHECK(f.terms.bias_instability == Approx(B).epsilon(0.05));
    CHECK(f.terms.random_walk == Approx(K).epsilon(0.5));  // few clusters at tau > 1000 s
    CHECK(f.rms_rel_residual < 0.2);
    INFO("band evidence " << f.band_evidence);
    CHECK(f.terms.flicker_band_end == 0.0);  // the poles reach 10^5 s: no end within 6 h
  }
}

TEST_CASE("units: customary gyro and accel figures", "[noise_fit]") {
  NoiseTerms t;
  t.white = 1.0 / 60.0 * M_PI / 180.0;                // 1 deg/sqrt(h)
  t.bias_instability = 10.0 / 3600.0 * M_PI / 180.0;  // 10 deg/h
  const auto g = noise_json(t, SensorKind::gyro, 200.0);
  CHECK(g["white"]["customary"].get<double>() == Approx(1.0));
  CHECK(g["white"]["customary_unit"] == "deg/sqrt(h)");
  CHECK(g["white"]["discrete"].get<double>() == Approx(t.white * std::sqrt(200.0)));
  CHECK(g["bias_instability"]["customary"].get<double>() == Approx(10.0));
  CHECK(g["bias_instability"]["allan_floor"].get<double>() ==
        Approx(0.664 * t.bias_instability).epsilon(1e-3));
  NoiseTerms a;
  a.white = 60e-6 * 9.80665;  // 60 ug/sqrt(Hz)
  a.bias_instability = 15e-6 * 9.80665;
  const auto j = noise_json(a, SensorKind::accel, 200.0);
  CHECK(j["white"]["unit"] == "m/s^2/sqrt(Hz)");
  CHECK(j["white"]["customary"].get<double>() == Approx(60.0));
  CHECK(j["bias_instability"]["customary"].get<double>() == Approx(15.0));
}
