// The IEEE 952 slope readings' local slope and its 1-sigma (noise/slope_readings.hpp):
//   slope = least-squares d ln sigma / d ln tau over the fitted points within a factor 2 of the
//   reading's tau; var(slope) = sum (x_j - xbar)^2 / (2 edf_j) / (sum (x_j - xbar)^2)^2.
// 1. Calibration: on records of white + random-walk rate noise (exact Allan variance
//    N^2 / tau + K^2 tau / 3), (slope - the exact curve's slope over the same taus) / slope_sigma
//    has an RMS near 1 (the points are taken as independent; overlapped neighbours correlate
//    positively, so the figure may be a little wide, never far narrow).
// 2. The regression it was made for: a 1 h record of the simulated Xsens accelerometer, whose
//    K (3e-6 m/s^2/sqrt(s)) stays far below the flicker floor at every tau the record has. The
//    last few clusters' slopes land within 0.15 of +1/2 by chance; before, such a reading claimed
//    the term (interval_of "term") and its interval missed K every time. Now none claims it.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "noise/noise_fit.hpp"
#include "noise/phase.hpp"
#include "noise/slope_readings.hpp"
#include "sim/imu_spec.hpp"
#include "sim/noise.hpp"

using namespace imucal::host;

namespace {

// The exact curve's least-squares slope over the fitted points within a factor 2 of tau.
double exact_window_slope(const noise::NoiseFit& fit, double tau, double n2, double k2) {
  std::vector<double> xs, ys;
  for (const auto& q : fit.points) {
    if (!q.used || !(q.avar > 0.0) || q.tau < tau / 2.0 || q.tau > tau * 2.0) continue;
    xs.push_back(std::log(q.tau));
    ys.push_back(0.5 * std::log(n2 / q.tau + k2 * q.tau / 3.0));
  }
  double xb = 0.0, yb = 0.0;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    xb += xs[i];
    yb += ys[i];
  }
  xb /= double(xs.size());
  yb /= double(xs.size());
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    sxx += (xs[i] - xb) * (xs[i] - xb);
    sxy += (xs[i] - xb) * (ys[i] - yb);
  }
  return sxy / sxx;
}

}  // namespace

TEST_CASE("slope readings: the local slope's 1-sigma matches its scatter", "[allan][slope_readings]") {
  const double rate = 200.0, tau0 = 1.0 / rate;
  const double n_white = 1e-3, k_walk = 1e-3;  // white and random walk cross at 3 N^2 / K^2 = 3 s
  const std::size_t n = 200000;                // 1000 s
  double sum_z2 = 0.0;
  int count = 0, resolved_k = 0;
  std::vector<double> y(n);
  for (int seed = 1; seed <= 40; ++seed) {
    std::mt19937_64 rng{static_cast<std::uint64_t>(seed)};
    std::normal_distribution<double> g(0.0, 1.0);
    double walk = 0.0;
    for (double& v : y) {
      walk += k_walk * std::sqrt(tau0) * g(rng);
      v = n_white / std::sqrt(tau0) * g(rng) + walk;
    }
    const noise::NoiseFit fit = noise::fit_noise(noise::rate_to_phase(y, tau0), tau0);
    const noise::SlopeReadings r = noise::slope_readings(fit);
    for (const auto* rd : {&r.white, &r.random_walk}) {
      REQUIRE(rd->has_value());
      const noise::SlopeReading& s = **rd;
      REQUIRE(std::isfinite(s.slope_sigma));
      REQUIRE(s.slope_sigma > 0.0);
      const double z =
          (s.slope - exact_window_slope(fit, s.tau, n_white * n_white, k_walk * k_walk)) / s.slope_sigma;
      sum_z2 += z * z;
      ++count;
    }
    resolved_k += r.random_walk->slope_resolved;
  }
  const double rms = std::sqrt(sum_z2 / count);
  std::printf("slope z over %d readings (N and K, 40 records): rms %.3f; K slope resolved in %d of 40\n",
              count, rms, resolved_k);
  CHECK(rms > 0.6);
  CHECK(rms < 1.3);
  // The random walk dominates over the two decades from ~3 s to the record's end: the +1/2 line
  // is resolved (and K claimed) in nearly every record.
  CHECK(resolved_k >= 36);
}

TEST_CASE("slope readings: a +1/2 slope the few clusters cannot resolve claims no K",
          "[allan][slope_readings][sim]") {
  const sim::ImuSpec spec = sim::xsens_mti_g710();
  const sim::SensorSpec& ss = spec.accel;
  const double rate = spec.rate_hz, tau0 = 1.0 / rate, lsb = ss.lsb();
  std::vector<double> y(std::size_t(3600.0 * rate));
  int near_line = 0, claimed = 0;
  for (int seed = 1; seed <= 12; ++seed) {
    for (int axis = 0; axis < 3; ++axis) {
      sim::AxisNoise an(ss.noise(), rate, std::uint64_t(seed), std::uint64_t(600 + 10 * axis));
      for (double& v : y) {
        v = an.next();
        if (lsb > 0.0) v = lsb * std::round(v / lsb);
      }
      const noise::SlopeReadings r =
          noise::slope_readings(noise::fit_noise(noise::rate_to_phase(y, tau0), tau0));
      REQUIRE(r.random_walk.has_value());
      const noise::SlopeReading& k = *r.random_walk;
      INFO("seed " << seed << " axis " << axis << ": K reading at tau " << k.tau << " s, edf " << k.edf
                   << ", slope " << k.slope << " +- " << k.slope_sigma << ", reading / K "
                   << k.value / ss.rate_random_walk);
      near_line += std::fabs(k.slope - 0.5) <= 0.15;
      claimed += k.on_slope;
      CHECK_FALSE(k.on_slope);
    }
  }
  std::printf("Xsens accel, 36 records of 1 h: K slope within 0.15 of +1/2 in %d, claimed in %d\n", near_line,
              claimed);
  // The case is in the data: some slopes do land near +1/2 (what the slope test alone took as K).
  CHECK(near_line >= 1);
}
