// The temperature-term fit (calib/temperature_fit.hpp) against the simulator's known temperature
// terms: six-position + rate-test recordings of the nonlinear preset without its quadratic scale
// at 20, 30 and 40 degC (noise-free, then with noise) are fitted back, and too narrow a span or too
// high a degree is refused with what is needed.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "calib/temperature_fit.hpp"
#include "io/errors.hpp"
#include "sim/simulate.hpp"

using namespace imucal::host;
using namespace imucal::host::calib;

namespace {

sim::ImuSpec spec_at(double temp_c) {
  sim::ImuSpec s = sim::xsens_mti_g710_nonlinear();
  s.gyro.scale_quadratic.setZero();  // not a temperature term: left out of this round trip
  s.accel.scale_quadratic.setZero();
  s.temperature.start_c = temp_c;
  s.temperature.warmup_delta_c = 0.0;
  s.temperature.swing_c = 0.0;
  return s;
}

std::vector<Recording> recordings(const std::vector<double>& temps, bool noise) {
  sim::ScenarioOptions o;
  o.duration_scale = 0.25;
  o.noise = noise;
  std::vector<Recording> recs;
  std::uint64_t seed = 40;
  for (double t : temps) {
    recs.push_back(sim::simulate(spec_at(t), "six-position", ++seed, o));
    recs.push_back(sim::simulate(spec_at(t), "rate-test", ++seed, o));
  }
  return recs;
}

TemperatureFitResult fit(const std::vector<Recording>& recs, int degree, const CalibrationResult& lin) {
  TemperatureFitOptions t;
  t.degree = degree;
  return fit_temperature_terms(recs, lin, t);
}

// |fitted - expected| / |expected| over the three axes, for the degree-1 coefficients. The model's
// kappa multiplies M x while the simulator's scale tempco multiplies x_i: kappa = -s / M_ii to first
// order.
struct Worst {
  double bias = 0, scale = 0;
};
Worst compare(const Calibration& c, const sim::ImuSpec& truth) {
  Worst w;
  const auto& t = c.temperature;
  for (int i = 0; i < 3; ++i) {
    const double ga = truth.gyro.bias_tempco(i), aa = truth.accel.bias_tempco(i);
    const double gs = -truth.gyro.scale_tempco(i) / truth.gyro.matrix()(i, i);
    const double as = -truth.accel.scale_tempco(i) / truth.accel.matrix()(i, i);
    w.bias = std::max({w.bias, std::abs(t.gyro_bias[i][0] - ga) / std::abs(ga),
                       std::abs(t.accel_bias[i][0] - aa) / std::abs(aa)});
    w.scale = std::max({w.scale, std::abs(t.gyro_scale[i][0] - gs) / std::abs(gs),
                        std::abs(t.accel_scale[i][0] - as) / std::abs(as)});
  }
  return w;
}

}  // namespace

TEST_CASE("temperature fit recovers the simulator's bias and scale tempcos", "[temperature][calib]") {
  const sim::ImuSpec truth = spec_at(22.0);
  CalibrateOptions o;
  o.method = Method::kLsq;
  SECTION("noise-free") {
    const auto recs = recordings({20.0, 30.0, 40.0}, false);
    const CalibrationResult lin = calibrate_detailed(recs, o);
    const TemperatureFitResult r = fit(recs, 1, lin);
    const auto& t = r.calibration.temperature;
    CHECK(t.degree == 1);
    CHECK(t.t_min == Approx(20.0));
    CHECK(t.t_max == Approx(40.0));
    CHECK(t.t_ref == Approx(30.0));
    const Worst w = compare(r.calibration, truth);
    CHECK(w.bias < 2e-3);
    CHECK(w.scale < 2e-2);
    // M, b are the values at T_ref = 30 degC: b(30) = b(22) + 8 K * tempco
    for (int i = 0; i < 3; ++i) {
      CHECK(r.calibration.accel.bias(i) ==
            Approx(truth.accel.bias(i) + 8.0 * truth.accel.bias_tempco(i)).margin(2e-5));
    }
    // the residual with the terms is far below the linear fit's on the same windows
    const auto& q = r.calibration.quality["temperature"]["accel"];
    for (int i = 0; i < 3; ++i) {
      CHECK(q["residual_rms_m_s2"][i].get<double>() < 0.05 * q["residual_rms_linear_m_s2"][i].get<double>());
    }
    // degree 2 on linear drift: the quadratic coefficients are ~0 (below 1e-3 of the linear ones x 1 K)
    const TemperatureFitResult r2 = fit(recs, 2, lin);
    for (int i = 0; i < 3; ++i) {
      CHECK(std::abs(r2.calibration.temperature.accel_bias[i][1]) <
            1e-3 * std::abs(truth.accel.bias_tempco(i)));
    }
  }
  SECTION("with the preset's noise: within noise") {
    const auto recs = recordings({20.0, 30.0, 40.0}, true);
    const CalibrationResult lin = calibrate_detailed(recs, o);
    const auto& t = fit(recs, 1, lin).calibration.temperature;
    // 1-sigma of a tempco over a 20 K span ~ sqrt(2) sigma(level at one temperature) / 20 K. Level:
    // the bias instability between recordings (10 deg/h, 15 ug), and for the gyro scale the white
    // noise of ~22 s rate holds (1 deg/sqrt(h) -> ~60 ppm of 1 rad/s). Bounds ~3 sigma:
    constexpr double kDegH = M_PI / 180.0 / 3600.0, kUg = 9.80665e-6, kPpm = 1e-6;
    for (int i = 0; i < 3; ++i) {
      INFO("axis " << i);
      CHECK(std::abs(t.gyro_bias[i][0] - truth.gyro.bias_tempco(i)) < 2.0 * kDegH);  // per K
      CHECK(std::abs(t.accel_bias[i][0] - truth.accel.bias_tempco(i)) < 3.0 * kUg);
      CHECK(std::abs(t.gyro_scale[i][0] + truth.gyro.scale_tempco(i) / truth.gyro.matrix()(i, i)) <
            12.0 * kPpm);
      CHECK(std::abs(t.accel_scale[i][0] + truth.accel.scale_tempco(i) / truth.accel.matrix()(i, i)) <
            3.0 * kPpm);
    }
  }
}

TEST_CASE("temperature fit refuses a span too narrow or a degree too high", "[temperature][calib]") {
  CalibrateOptions o;
  o.method = Method::kLsq;
  const auto one = recordings({25.0}, false);
  const CalibrationResult lin1 = calibrate_detailed(one, o);
  CHECK_THROWS_WITH(fit(one, 1, lin1), Catch::Contains("span 0.00 K") && Catch::Contains("needs >= 5 K"));
  const auto three = recordings({20.0, 30.0, 40.0}, false);
  const CalibrationResult lin3 = calibrate_detailed(three, o);
  // three temperatures cannot fix a cubic
  CHECK_THROWS_WITH(fit(three, 3, lin3), Catch::Contains("not observable") && Catch::Contains("4 or more"));
  CHECK_THROWS_AS(fit(three, 4, lin3), InputError);
}

TEST_CASE("temperature fit recovers the quadratic scale and the gyro g-sensitivity", "[temperature][calib]") {
  // The full nonlinear preset (quadratic scale and G on), noise-free, at 20/30/40 degC. The model's q
  // multiplies (M_i . x)^2 where the simulator's k2 multiplies x_i^2: q = k2 / M_ii^2 to first order
  // in the off-diagonal terms; G enters as the simulator's (M w + G f).
  sim::ScenarioOptions o;
  o.duration_scale = 0.25;
  o.noise = false;
  std::vector<Recording> recs;
  std::uint64_t seed = 40;
  sim::ImuSpec truth = sim::xsens_mti_g710_nonlinear();
  REQUIRE(!truth.g_sensitivity.isZero(0.0));
  for (double t : {20.0, 30.0, 40.0}) {
    sim::ImuSpec s = truth;
    s.temperature.start_c = t;
    s.temperature.warmup_delta_c = 0.0;
    s.temperature.swing_c = 0.0;
    recs.push_back(sim::simulate(s, "six-position", ++seed, o));
    recs.push_back(sim::simulate(s, "rate-test", ++seed, o));
  }
  CalibrateOptions co;
  co.method = Method::kLsq;
  const CalibrationResult lin = calibrate_detailed(recs, co);
  TemperatureFitOptions t;
  t.degree = 1;
  SECTION("q and G recovered") {
    const TemperatureFitResult r = fit_temperature_terms(recs, lin, t);
    const Calibration& c = r.calibration;
    for (int i = 0; i < 3; ++i) {
      INFO("axis " << i);
      const double gq = truth.gyro.scale_quadratic(i) / std::pow(truth.gyro.matrix()(i, i), 2);
      const double aq = truth.accel.scale_quadratic(i) / std::pow(truth.accel.matrix()(i, i), 2);
      CHECK(c.temperature.gyro_quad[i] == Approx(gq).epsilon(0.01));
      CHECK(c.temperature.accel_quad[i] == Approx(aq).epsilon(0.01));
    }
    REQUIRE(c.has_g_sensitivity);
    // G to 1 % of its largest term (2e-4 of M's diagonal would be 10x worse)
    CHECK((c.g_sensitivity - truth.g_sensitivity).cwiseAbs().maxCoeff() <
          0.01 * truth.g_sensitivity.cwiseAbs().maxCoeff());
    CHECK(r.summary.find("g-sensitivity G fitted") != std::string::npos);
  }
  SECTION("without G the gyro q absorbs it (why G is fitted)") {
    t.g_sensitivity = false;
    const TemperatureFitResult r = fit_temperature_terms(recs, lin, t);
    CHECK_FALSE(r.calibration.has_g_sensitivity);
    double worst = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double gq = truth.gyro.scale_quadratic(i) / std::pow(truth.gyro.matrix()(i, i), 2);
      worst = std::max(worst, std::abs(r.calibration.temperature.gyro_quad[i] / gq - 1.0));
    }
    CHECK(worst > 0.05);
  }
}
