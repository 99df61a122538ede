// The reported 1-sigmas against Monte Carlo scatter (the cheap version of bench/sigma_coverage.cpp,
// docs/calibration.md "What each sigma covers"). Each case fails on a sigma that covers white noise
// only (the state before issue #12): the white-only figure is 2.5-8x too small on these presets.
//   1. the pose-mean variance s^2 / n + excess (block_excess.hpp) against the scatter of 120 s means
//      of the simulator's noise (white + flicker + random walk) over 300 segments: ratio within
//      0.8..1.25 (the Monte Carlo variance has ~8 % 1-sigma), while s^2 / n alone gives ~0.4;
//   2. six-position and lsq (also given the flicker band's end: the simulator's, as the continuum's,
//      noise/flicker_band_kernel.hpp) on the mpu6050-class preset (flicker 20 deg/h, 8x its white
//      mean over a hold) over 6 seeds: the median |error| / sigma of the gyro bias and scale within 0.3..1.5
//      (Gaussian: 0.674; the sample median of 18 has a 1-sigma of ~0.2);
//   3. multi-position gyro bias over 6 seeds: median |z| within 0.2..1.8 (was ~2000 when the
//      prior term was scaled by the direction residual's variance).
// The direction residual's degrees of freedom: multi_position_direction_dof_test.cpp.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

#include "calib/block_excess.hpp"
#include "calib/calibrate.hpp"
#include "calib/multi_position.hpp"
#include "sim/imu_spec.hpp"
#include "sim/multi_position_scenario.hpp"
#include "sim/noise.hpp"
#include "sim/simulate.hpp"

// The calib headers bring Ceres and with it glog, whose CHECK (an abort, not a counted
// assertion) would replace Catch's.
#undef CHECK
#include <catch2/catch.hpp>

using namespace imucal::host;

namespace {

double median_abs(std::vector<double> z) {
  for (double& v : z) v = std::abs(v);
  std::sort(z.begin(), z.end());
  const std::size_t n = z.size();
  return n % 2 ? z[n / 2] : 0.5 * (z[n / 2 - 1] + z[n / 2]);
}

}  // namespace

TEST_CASE("pose-mean variance white + excess matches the scatter of flicker noise means",
          "[sigma][coverage]") {
  const sim::ImuSpec spec = sim::xsens_mti_g710();
  const double rate = spec.rate_hz;
  const std::size_t n = std::size_t(120.0 * rate);
  double mc = 0.0, white = 0.0, excess = 0.0;
  const int segments = 300;
  std::vector<double> x(n);
  for (int s = 0; s < segments; ++s) {
    sim::AxisNoise noise(spec.gyro.noise(), rate, 1000 + std::uint64_t(s), 0);
    double sum = 0.0, sum2 = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      x[k] = noise.next();
      sum += x[k];
      sum2 += x[k] * x[k];
    }
    const double mean = sum / double(n);
    const double var = (sum2 - double(n) * mean * mean) / double(n - 1);
    mc += mean * mean;  // the true mean is 0
    white += var / double(n);
    excess += calib::block_excess(x, 0, n);
  }
  mc /= segments;
  white /= segments;
  excess = std::max(0.0, excess / segments);
  INFO("Monte Carlo var(mean) " << mc << ", white " << white << ", excess " << excess);
  CHECK((white + excess) / mc > 0.8);
  CHECK((white + excess) / mc < 1.25);
  CHECK(white / mc < 0.6);  // the white-noise figure alone does not cover
}

TEST_CASE("six-position and lsq gyro sigmas cover their errors on a flicker-dominated part",
          "[sigma][coverage]") {
  const sim::ImuSpec spec = sim::mpu6050_class();
  const Calibration truth = spec.truth();
  std::vector<double> sp_bias, sp_scale, lsq_bias, lsq_scale, band_bias, band_scale;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const std::vector<Recording> recs{sim::simulate(spec, "six-position", seed),
                                      sim::simulate(spec, "rate-test", seed + 1000)};
    calib::CalibrateOptions co;
    co.latitude_deg = spec.site.latitude_deg;
    co.gravity_m_s2 = spec.gravity();
    co.method = calib::Method::kSixPosition;
    const auto sp = calib::calibrate_detailed(recs, co);
    co.method = calib::Method::kLsq;
    const auto lsq = calib::calibrate_detailed(recs, co);
    co.gyro_flicker_tau_max_s = sim::FlickerNoise::continuum_band_end(spec.gyro.flicker);
    const auto band = calib::calibrate_detailed(recs, co);
    for (int i = 0; i < 3; ++i) {
      band_bias.push_back((band.gyro.bias(i) - truth.gyro.bias(i)) / band.gyro.bias_sigma(i));
      band_scale.push_back((band.gyro.matrix(i, i) - truth.gyro.matrix(i, i)) / band.gyro.matrix_sigma(i, i));
      sp_bias.push_back((sp.gyro.bias(i) - truth.gyro.bias(i)) / sp.gyro.bias_sigma(i));
      sp_scale.push_back((sp.gyro.matrix(i, i) - truth.gyro.matrix(i, i)) / sp.gyro.matrix_sigma(i, i));
      lsq_bias.push_back((lsq.gyro.bias(i) - truth.gyro.bias(i)) / lsq.gyro.bias_sigma(i));
      lsq_scale.push_back((lsq.gyro.matrix(i, i) - truth.gyro.matrix(i, i)) / lsq.gyro.matrix_sigma(i, i));
      CHECK(sp.gyro.bias_sigma_white(i) < sp.gyro.bias_sigma(i));
    }
  }
  for (const auto* z : {&sp_bias, &sp_scale, &lsq_bias, &lsq_scale, &band_bias, &band_scale}) {
    INFO("median |z| " << median_abs(*z));
    CHECK(median_abs(*z) > 0.3);
    CHECK(median_abs(*z) < 1.5);
  }
}

TEST_CASE("multi-position gyro bias sigma covers its error", "[sigma][coverage][multi_position]") {
  const sim::ImuSpec spec = sim::xsens_mti_g710();
  std::vector<double> z;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    sim::MultiPositionScenario sc;
    const Recording rec = sim::simulate_multi_position(spec, seed, sc);
    calib::MultiPositionOptions opt;
    opt.gravity = spec.gravity();
    opt.detect.init_static_s = sc.init_static_s - 1.0;
    const auto r = calib::calibrate_multi_position(rec, opt);
    for (int i = 0; i < 3; ++i) z.push_back((r.gyro.bias(i) - spec.gyro.bias(i)) / r.gyro.bias_sigma(i));
  }
  INFO("median |z| " << median_abs(z));
  CHECK(median_abs(z) > 0.2);
  CHECK(median_abs(z) < 1.8);
}
