// The multi-position gyro bias prior's flicker over the session (calib/session_flicker.hpp):
// - F_s by hand: a rest [0, T] before the rest of the session [T, 2T] leaves gbar_0 - bbar_after =
//   m_1 - m_2, two adjacent equal windows: var 2 c (the Allan variance's definition), F_s = 2; no
//   session after the rest leaves nothing (0); a longer session takes more of the slow wander;
// - the Allan level c on the simulator's flicker (mpu6050 class, B = 20 deg/h, 0.1-100 s band,
//   whose Allan floor is (0.664 B)^2): its mean over 10 sessions x 3 axes within 30 % of the floor
//   (relative 1-sigma ~0.7 per axis from a 30 s rest: mean of 30 within +-0.13);
// - CAL.json's prior is the formula: s^2 = sigma_white^2 + flicker_c F_s, sigma^2 = s^2 +
//   F_s^2 flicker_c_sigma^2 / (s^2 + flicker_c_sigma F_s); flicker_c_sigma, the model's 1-sigma of c, against
//   c's scatter over the 30 (their ratio within 0.7-1.4);
// - a small Monte Carlo of what the issue asks: the gyro bias errors against the simulator's
//   truth over the same 30 axis-sessions, median |z| near 0.674 (the rest's excess alone, F = 1 on
//   3 dof, gave a sigma ~1.7x small: median |z| 1.14, 41 % within 1 sigma over 60 seeds).
#include <algorithm>
#include <cmath>
#include <vector>

#include "calib/multi_position.hpp"
#include "calib/session_flicker.hpp"
#include "sim/imu_spec.hpp"
#include "sim/multi_position_scenario.hpp"

// The calib headers bring Ceres and with it glog, whose CHECK (an abort, not a counted
// assertion) would replace Catch's.
#undef CHECK
#include <catch2/catch.hpp>

using namespace imucal::host;

TEST_CASE("session flicker factor: hand-computed cases", "[sigma][multi_position]") {
  CHECK(calib::session_flicker_factor(0.0, 30.0, 60.0) == Approx(2.0).epsilon(1e-12));
  CHECK(calib::session_flicker_factor(10.0, 40.0, 70.0) == Approx(2.0).epsilon(1e-12));  // shift-free
  CHECK(calib::session_flicker_factor(0.0, 30.0, 30.0) == 0.0);
  // Longer sessions take more of the slow wander: F_s grows with the session (log-like for 1/f).
  const double f225 = calib::session_flicker_factor(0.0, 30.0, 225.0);
  CHECK(f225 > 2.0);
  CHECK(calib::session_flicker_factor(0.0, 30.0, 1000.0) > f225);
}

TEST_CASE("session flicker: c on the simulator's flicker, the prior's formula, bias z^2",
          "[sigma][coverage][multi_position]") {
  const sim::ImuSpec spec = sim::imu_preset("mpu6050-class");
  const double floor2 = std::pow(0.664 * spec.gyro.bias_instability, 2);
  double c_ratio = 0.0, c2 = 0.0, sc2 = 0.0;
  std::vector<double> absz;
  int n = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const sim::MultiPositionScenario sc;
    const Recording rec = sim::simulate_multi_position(spec, seed, sc);
    calib::MultiPositionOptions opt;
    opt.gravity = spec.gravity();
    opt.detect.init_static_s = sc.init_static_s - 1.0;
    const auto r = calib::calibrate_multi_position(rec, opt);
    const auto& prior = r.calibration.quality.at("gyro").at("bias_prior");
    const double fs = prior.at("flicker_session_factor").get<double>();
    REQUIRE(fs == Approx(r.gyro_flicker.f_session));
    for (int i = 0; i < 3; ++i) {
      const double c = prior.at("flicker_c")[std::size_t(i)].get<double>();
      const double sw = prior.at("sigma_white")[std::size_t(i)].get<double>();
      const double sc = prior.at("flicker_c_sigma")[std::size_t(i)].get<double>();
      const double s = prior.at("sigma")[std::size_t(i)].get<double>();
      const double s2 = sw * sw + c * fs;
      CHECK(s * s == Approx(s2 + fs * fs * sc * sc / (s2 + sc * fs)).epsilon(1e-9));
      if (c > 0.0) {
        CHECK(prior.at("flicker_c_dof")[std::size_t(i)].get<double>() ==
              Approx(2.0 * c * c / (sc * sc)).epsilon(1e-9));
      }
      c_ratio += c / floor2;
      c2 += (c / floor2) * (c / floor2);
      sc2 += (sc / floor2) * (sc / floor2);
      const double z = (r.gyro.bias(i) - spec.gyro.bias(i)) / r.gyro.bias_sigma(i);
      absz.push_back(std::abs(z));
      ++n;
    }
  }
  c_ratio /= n;
  std::sort(absz.begin(), absz.end());
  const double median = 0.5 * (absz[absz.size() / 2 - 1] + absz[absz.size() / 2]);
  // c's scatter over the 30 against the model's 1-sigma of c (RMS over the same 30; plug-in at
  // each estimate, so a small c gets a small sigma: the ratio runs a little above 1).
  const double c_sd = std::sqrt(std::max(0.0, c2 / n - c_ratio * c_ratio)), sc_rms = std::sqrt(sc2 / n);
  INFO("mean c / (0.664 B)^2 = " << c_ratio << ", median |z| = " << median << " over " << n
                                 << ", sd of c / RMS of flicker_c_sigma = " << c_sd / sc_rms);
  CHECK(c_sd / sc_rms > 0.7);
  CHECK(c_sd / sc_rms < 1.4);
  CHECK(c_ratio > 0.7);
  CHECK(c_ratio < 1.3);
  CHECK(median > 0.45);
  CHECK(median < 0.95);
}
