// The fit on holds (calib/hold_fit.hpp) against the simulator's known error model: step-rate
// recordings of the nonlinear preset (quadratic scale, temperature terms) with each axis up in turn,
// over a temperature ramp, noise-free; truth from the simulator's true_* columns. The gyro's bias,
// scale, quadratic scale and tempcos come back; what the holds cannot observe (the accelerometer
// from up-only poses, G without down poses) is refused or named.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "calib/hold_fit.hpp"
#include "calib/truth_calibration.hpp"
#include "io/errors.hpp"
#include "sim/simulate.hpp"

using namespace imucal::host;
using namespace imucal::host::calib;

namespace {

sim::ImuSpec ramp_spec() {
  sim::ImuSpec s = sim::xsens_mti_g710_nonlinear();
  s.g_sensitivity.setZero();  // not observable from up-only poses (the bias absorbs it): left out here
  s.temperature.start_c = 20.0;
  s.temperature.warmup_delta_c = 0.0;
  s.temperature.swing_c = 0.0;
  s.temperature.ramp_delta_c = 20.0;
  s.temperature.ramp_duration_s = 300.0;
  return s;
}

std::vector<Recording> steps(const sim::ImuSpec& spec, bool noise) {
  std::vector<Recording> recs;
  std::uint64_t seed = 70;
  for (char up : {'x', 'y', 'z'}) {
    sim::ScenarioOptions o;
    o.noise = noise;
    o.duration_scale = 0.25;  // 30 s holds
    o.step_rates = {-1.0, -0.5, 0.0, 0.5, 1.0};
    o.up_axis = up;
    recs.push_back(sim::simulate(spec, "step-rates", ++seed, o));
  }
  return recs;
}

}  // namespace

TEST_CASE("holds: the gyro's structured model comes back from step rates over a ramp", "[holds][calib]") {
  const sim::ImuSpec truth = ramp_spec();
  const std::vector<Recording> recs = steps(truth, false);
  HoldFitOptions o;
  o.degree = 1;
  SECTION("accelerometer not observable from up-only poses: refused with what to do") {
    CHECK_THROWS_WITH(fit_on_holds(recs, o), Catch::Contains("accel") && Catch::Contains("--accel-from"));
  }
  SECTION("with --accel-from: gyro bias, M, q and tempcos recovered") {
    Calibration
        accel;  // the simulator's accelerometer at its start temperature, as a six-position would give
    accel.accel.matrix = truth.accel.matrix();
    accel.accel.bias = truth.accel.bias;
    o.accel_from = &accel;
    const HoldFitResult r = fit_on_holds(recs, o);
    const Calibration& c = r.calibration;
    const auto& t = c.temperature;
    REQUIRE(t.degree == 1);
    const double dT = t.t_ref - truth.temperature.reference_c;  // b(T_ref) = b(reference) + dT * tempco
    for (int i = 0; i < 3; ++i) {
      INFO("axis " << i);
      CHECK(c.gyro.bias(i) == Approx(truth.gyro.bias(i) + dT * truth.gyro.bias_tempco(i)).margin(2e-6));
      CHECK(t.gyro_bias[i][0] == Approx(truth.gyro.bias_tempco(i)).epsilon(0.02));
      const double mii = truth.gyro.matrix()(i, i);
      CHECK(t.gyro_scale[i][0] == Approx(-truth.gyro.scale_tempco(i) / mii).epsilon(0.05));
      CHECK(t.gyro_quad[i] == Approx(truth.gyro.scale_quadratic(i) / (mii * mii)).epsilon(0.02));
      for (int j = 0; j < 3; ++j) {
        if (j != i) CHECK(c.gyro.matrix(i, j) == Approx(truth.gyro.matrix()(i, j)).margin(2e-5));
      }
    }
    CHECK_FALSE(c.has_g_sensitivity);
    CHECK(r.summary.find("G_x") != std::string::npos);  // named as not observable
    CHECK(c.quality["method"] == "holds");
  }
  SECTION("too narrow a temperature span for the degree is refused") {
    Calibration accel;
    o.accel_from = &accel;
    o.degree = 3;
    CHECK_THROWS_WITH(fit_on_holds(recs, o), Catch::Contains("needs >= 15 K"));
  }
}

TEST_CASE("holds: no truth or no holds is refused with the way forward", "[holds][calib]") {
  sim::ImuSpec s = ramp_spec();
  sim::ScenarioOptions o;
  o.noise = false;
  o.duration_scale = 0.05;
  Recording dyn = sim::simulate(s, "dynamic", 5, o);
  HoldFitOptions h;
  h.degree = 0;
  CHECK_THROWS_WITH(fit_on_holds({dyn}, h), Catch::Contains("holds found"));
  dyn.numeric.erase("true_gx");
  CHECK_THROWS_WITH(fit_on_holds({dyn}, h), Catch::Contains("true_gx") && Catch::Contains("imucal truth"));
}

TEST_CASE("holds: levels swept in step with a temperature drift are refused, both ways accepted",
          "[holds][calib]") {
  // Each axis up in turn, one recording per axis over its own 7 K of a drift: swept once (-1 -> +1),
  // the level is a linear function of time and so of temperature, and the scale tempco (s u) and the
  // quadratic scale (s^2) cannot be told apart; swept -1 -> +1 -> -1 they can.
  auto run = [](const std::vector<double>& levels) {
    std::vector<Recording> recs;
    double start = 20.0;
    std::uint64_t seed = 80;
    for (char up : {'x', 'y', 'z'}) {
      sim::ImuSpec s = ramp_spec();
      s.temperature.start_c = start;
      s.temperature.ramp_delta_c = 7.0;
      s.temperature.ramp_duration_s = 40.0 * double(levels.size());
      start += 7.0;
      sim::ScenarioOptions o;
      o.noise = false;
      o.duration_scale = 0.1;  // 12 s holds
      o.step_rates = levels;
      o.up_axis = up;
      recs.push_back(sim::simulate(s, "step-rates", ++seed, o));
    }
    Calibration accel;
    HoldFitOptions h;
    h.degree = 1;
    h.accel_from = &accel;
    return fit_on_holds(recs, h);
  };
  std::vector<double> one_way, two_way;
  for (int i = 0; i <= 20; ++i) one_way.push_back(-1.0 + 0.1 * i);
  two_way = one_way;
  for (int i = 19; i >= 0; --i) two_way.push_back(-1.0 + 0.1 * i);
  CHECK_THROWS_WITH(run(one_way),
                    Catch::Contains("not separable") && Catch::Contains("sweep them both ways"));
  const sim::ImuSpec truth = ramp_spec();
  const HoldFitResult r = run(two_way);
  for (int i = 0; i < 3; ++i) {
    const double mii = truth.gyro.matrix()(i, i);
    CHECK(r.calibration.temperature.gyro_quad[i] ==
          Approx(truth.gyro.scale_quadratic(i) / (mii * mii)).epsilon(0.02));
  }
}
