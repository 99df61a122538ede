// lsq with the flicker band's end on an axis whose excess came out <= 0 (calib/correlated_noise.hpp
// at_bound): there the measured c (0) goes in, not its 1-sigma bound c = sigma_c, because the band's
// level error (var = W + c U + U^2 sigma_c^2 / (W + (c + sigma_c) U), linear_fit.hpp) already pays for
// c's error; the bound on top would count it twice (~1.2x on the sigma). Checked through an
// independent path: a flicker floor of ~0 with sigma_c as its 1-sigma (CalibrateOptions'
// accel_flicker_floor, what --noise-from gives) must give the same sigmas, and a floor at the bound
// (c = sigma_c) larger ones. Units: the accel's, m/s^2 (bias) and 1 (matrix).
#include <catch2/catch.hpp>

#include <vector>

#include "calib/calibrate.hpp"
#include "noise/flicker_band_kernel.hpp"
#include "sim/imu_spec.hpp"
#include "sim/simulate.hpp"

using namespace imucal::host;

TEST_CASE("lsq with a band end takes the measured excess (0) on an axis at its bound", "[calib][lsq]") {
  const sim::ImuSpec spec = sim::imu_preset("mpu6050-class");
  const std::vector<Recording> recs = {sim::simulate(spec, "six-position", 3),
                                       sim::simulate(spec, "rate-test", 1003)};
  calib::CalibrateOptions co;
  co.method = calib::Method::kLsq;
  co.latitude_deg = spec.site.latitude_deg;
  co.gravity_m_s2 = spec.gravity();
  const double tau_max = 168.0;  // s, the preset's flicker band end (sim::FlickerNoise)
  co.accel_flicker_tau_max_s = tau_max;
  const calib::CalibrationResult banded = calib::calibrate_detailed(recs, co);

  int axis = -1;  // an accel axis at its bound, with a bound to take
  for (int i = 0; i < 3 && axis < 0; ++i)
    if (banded.correlated.accel_at_bound[std::size_t(i)] && banded.correlated.accel_sigma(i) > 0.0) axis = i;
  REQUIRE(axis >= 0);
  // sigma_c at the band's floor (calibrate lifts the blocks' excess by the band's Allan ratio).
  const double lift = 1.0 / noise::flicker_band_allan_ratio(banded.correlated.block_s, tau_max);
  const double sc = banded.correlated.accel_sigma(axis) * lift;
  REQUIRE(sc > 0.0);

  const auto with_floor = [&](double c) {
    calib::CalibrateOptions o = co;
    o.accel_flicker_floor(axis) = c;
    o.accel_flicker_floor_sigma(axis) = sc;
    return calib::calibrate_detailed(recs, o);
  };
  // c = 0 measured (a floor must be > 0 to be taken: 1e-12 of sigma_c is 0 to the digits checked).
  const calib::CalibrationResult measured = with_floor(1e-12 * sc);
  const calib::CalibrationResult bound = with_floor(sc);
  CHECK(banded.accel.bias(axis) == measured.accel.bias(axis));  // only the sigmas can move
  CHECK(banded.accel.bias_sigma(axis) == Approx(measured.accel.bias_sigma(axis)).epsilon(1e-9));
  for (int j = 0; j < 3; ++j) {
    CHECK(banded.accel.matrix_sigma(axis, j) == Approx(measured.accel.matrix_sigma(axis, j)).epsilon(1e-9));
  }
  // The bound on top of the level error is what the measured c avoids: clearly larger.
  CHECK(bound.accel.bias_sigma(axis) > 1.05 * banded.accel.bias_sigma(axis));
  // And the measured c keeps more than white noise alone (the level error is paid for).
  CHECK(banded.accel.bias_sigma(axis) > 1.05 * banded.accel.bias_sigma_white(axis));
}
