// The simulator's sensor low-pass (sim/sensor_filter.hpp) and the noise fit on its output
// (noise/filter_region.hpp): the filter's response (DC gain 1, -3 dB at F, no start-up transient),
// and on a 1 h static record of the mpu6050-class preset at its 200 Hz with the filter at 0.2 x
// Nyquist (20 Hz), the five-term fit recovers the white density N within 5 % and the bias
// instability B within 20 %, with the filter region detected and with --filter-hz; without the
// cut (every tau fitted) N misses by far more. The simulator's flicker band is widened to the
// record length and down to the sample interval (see allan_simulated_fit_test: with the default
// 0.1-100 s band the floor falls off beyond 100 s and is low below 1 s, which pulls N down ~5 %).
// The slope readings agree with the fit's N (the -1/2 line is read outside the filter band).
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "io/errors.hpp"
#include "noise/noise_fit.hpp"
#include "noise/phase.hpp"
#include "noise/slope_readings.hpp"
#include "sim/sensor_filter.hpp"
#include "sim/simulate.hpp"

using namespace imucal::host;

TEST_CASE("sensor filter: DC gain 1, -3 dB at the cutoff, steady start, range checked", "[allan][sim]") {
  sim::SensorFilter dc(20.0, 200.0);
  for (int i = 0; i < 50; ++i) CHECK(dc.next(3.25) == Approx(3.25).epsilon(1e-12));
  for (const auto& [f, gain] : {std::pair<double, double>{20.0, std::sqrt(0.5)}, {2.0, 1.0}, {80.0, 0.0}}) {
    sim::SensorFilter lp(20.0, 200.0);
    double peak = 0.0;
    for (int k = 0; k < 4000; ++k) {
      const double y = lp.next(std::sin(2.0 * M_PI * f * k / 200.0));
      if (k > 2000) peak = std::max(peak, std::fabs(y));
    }
    INFO("f " << f << " Hz: peak " << peak);
    // Butterworth |H(f)| = 1 / sqrt(1 + (f'/F)^4) with the bilinear warp f' = tan(pi f / fs) / tan(pi F / fs)
    // F.
    const double w = std::tan(M_PI * f / 200.0) / std::tan(M_PI * 20.0 / 200.0);
    CHECK(peak == Approx(1.0 / std::sqrt(1.0 + std::pow(w, 4))).margin(2e-3));
    if (f == 20.0) CHECK(peak == Approx(gain).margin(2e-3));
  }
  CHECK_THROWS_AS(sim::SensorFilter(100.0, 200.0), InputError);
  CHECK_THROWS_AS(sim::SensorFilter(0.0, 200.0), InputError);
}

TEST_CASE("the noise fit holds on a filtered MEMS record: N within 5 %, B within 20 %",
          "[allan][noise_fit][sim]") {
  const auto t0 = std::chrono::steady_clock::now();
  sim::ImuSpec spec =
      sim::mpu6050_class();  // 200 Hz; gyro 0.3 deg/sqrt(h), 20 deg/h; accel 400 ug/sqrt(Hz), 60 ug
  sim::ScenarioOptions opts;
  opts.duration_s = 3600.0;
  opts.sensor_filter_hz = 0.2 * spec.rate_hz / 2.0;
  spec.gyro.flicker.tau_max_s = opts.duration_s;
  spec.accel.flicker.tau_max_s = opts.duration_s;
  spec.gyro.flicker.tau_min_s = 1.0 / spec.rate_hz;
  spec.accel.flicker.tau_min_s = 1.0 / spec.rate_hz;
  // The preset's accel floor (60 ug against 400 ug/sqrt(Hz)) only begins near 100 s, where a 1 h
  // record has ~10 clusters; 200 ug puts it at ~10 s (the 4 h run in docs/allan.md keeps 60 ug).
  spec.accel.bias_instability = 200e-6 * 9.80665;
  Recording rec = sim::simulate(spec, "static", 11, opts);
  const double tau0 = 1.0 / spec.rate_hz;
  const auto t1 = std::chrono::steady_clock::now();
  for (const char* axis : {"gx", "gy", "gz", "ax", "ay", "az"}) {
    const bool gyro = axis[0] == 'g';
    const sim::SensorSpec& s = gyro ? spec.gyro : spec.accel;
    std::vector<double>& y = rec.col(axis);
    const std::vector<double> x = noise::rate_to_phase(y, tau0);
    std::vector<double>().swap(y);
    noise::FitRange detect, flag, none;
    flag.filter_hz = opts.sensor_filter_hz;
    none.tau_min_s = 0.0;
    const noise::NoiseFit fd = noise::fit_noise(x, tau0, detect);
    const noise::NoiseFit ff = noise::fit_noise(x, tau0, flag);
    const noise::NoiseFit fn = noise::fit_noise(x, tau0, none);
    const noise::SlopeReadings r = noise::slope_readings(fd);
    std::printf(
        "%s: N/truth detected %.4f (cut %.3g s) flag %.4f none %.4f; B/truth detected %.3f flag %.3f; "
        "N reading/truth %.4f; rms %.3f\n",
        axis, fd.terms.white / s.white_density, fd.tau_cut, ff.terms.white / s.white_density,
        fn.terms.white / s.white_density, fd.terms.bias_instability / s.bias_instability,
        ff.terms.bias_instability / s.bias_instability, r.white->value / s.white_density,
        fd.rms_rel_residual);
    CHECK(fd.cut_reason == "detected");
    CHECK(fd.tau_cut > 0.0);
    CHECK(ff.tau_cut == Approx(10.0 / opts.sensor_filter_hz));
    CHECK(fd.terms.white == Approx(s.white_density).epsilon(0.05));
    CHECK(ff.terms.white == Approx(s.white_density).epsilon(0.05));
    CHECK(fd.terms.bias_instability == Approx(s.bias_instability).epsilon(0.20));
    CHECK(ff.terms.bias_instability == Approx(s.bias_instability).epsilon(0.20));
    CHECK(std::fabs(fn.terms.white / s.white_density - 1.0) > 0.10);  // the cut is what makes it hold
    REQUIRE(r.white);
    CHECK(r.white->value == Approx(s.white_density).epsilon(0.10));  // a bound: B adds a little
    CHECK(r.white->value >= 0.97 * s.white_density);
  }
  const auto t2 = std::chrono::steady_clock::now();
  std::printf("simulate %.1f s, 6 axes x 3 fits %.1f s\n", std::chrono::duration<double>(t1 - t0).count(),
              std::chrono::duration<double>(t2 - t1).count());
}
