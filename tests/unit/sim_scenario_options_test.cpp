// Scenario options (sim/scenarios.hpp ScenarioOptions): step-rates levels and up axis, the dynamic
// motion's seed and amplitude, their metadata, and the refusal of options by other scenarios.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "io/errors.hpp"
#include "model/earth.hpp"
#include "sim/simulate.hpp"
#include "sim_runs.hpp"

using namespace imucal::host;
using namespace imucal::host::sim;

using sim_test::labelled_runs;
using sim_test::options;
using sim_test::Run;

TEST_CASE("linspace: ends exact, count 1, descending", "[sim][scenario][options]") {
  CHECK(linspace(-1, 1, 60) == step_rate_levels());
  CHECK(linspace(0.5, 2, 1) == std::vector<double>{0.5});
  const std::vector<double> v = linspace(1, -1, 119);  // the thesis' halved steps
  REQUIRE(v.size() == 119);
  CHECK(v.front() == 1.0);
  CHECK(v.back() == -1.0);
  CHECK(v[59] == 0.0);
  CHECK(v[1] == Approx(1.0 - 1.0 / 59.0));
  CHECK_THROWS_AS(linspace(0, 1, 0), InputError);
}

TEST_CASE("step-rates: given levels in order, rate 0 is a rest, metadata lists them",
          "[sim][scenario][options]") {
  ScenarioOptions o = options(0.01);
  o.step_rates = {0.5, 0.0, -0.25, 2.0};
  const Recording rec = simulate(xsens_mti_g710(), "step-rates", 1, o);
  const auto runs = labelled_runs(rec);
  REQUIRE(runs.size() == 6);
  const std::vector<std::string> labels = {"z_up", "rot_z_ccw", "z_up", "rot_z_cw", "rot_z_ccw", "z_up"};
  const double wz_earth = kEarthRateRadPerS * std::sin(48.08 * kDegToRad);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    INFO(i);
    CHECK(runs[i].label == labels[i]);
    if (i == 0 || i == 5) continue;
    CHECK(runs[i].end - runs[i].begin == 240u);  // 120 s * 0.01
    CHECK(rec.col("true_gz")[runs[i].begin] == Approx(o.step_rates[i - 1] + wz_earth).margin(1e-12));
  }
  CHECK(rec.metadata.at("step_rates_rad_s") == "0.5 0 -0.25 2");
  CHECK(rec.metadata.at("up_axis") == "z");
  // Default levels unchanged.
  const Recording d = simulate(xsens_mti_g710(), "step-rates", 1, options(0.01));
  CHECK(labelled_runs(d).size() == 62);
  CHECK(d.metadata.at("step_rates_rad_s").rfind("-1 ", 0) == 0);
}

TEST_CASE("step-rates --up x / y: that axis up senses the rates, labels follow", "[sim][scenario][options]") {
  const ImuSpec spec = xsens_mti_g710();
  for (char axis : {'x', 'y'}) {
    INFO(axis);
    ScenarioOptions o = options(0.01);
    o.up_axis = axis;
    o.step_rates = {-1.0, 1.0};
    const Recording rec = simulate(spec, "step-rates", 1, o);
    const auto runs = labelled_runs(rec);
    REQUIRE(runs.size() == 4);
    const std::string a(1, axis);
    CHECK(runs[0].label == a + "_up");
    CHECK(runs[1].label == "rot_" + a + "_cw");
    CHECK(runs[2].label == "rot_" + a + "_ccw");
    CHECK(runs[3].label == a + "_up");
    const std::string tg = "true_g" + a, ta = "true_a" + a;
    const double w_earth_up = kEarthRateRadPerS * std::sin(48.08 * kDegToRad);
    CHECK(rec.col(ta)[runs[0].begin] == Approx(spec.gravity()).margin(1e-12));
    CHECK(rec.col(tg)[runs[1].begin] == Approx(-1.0 + w_earth_up).margin(1e-12));
    CHECK(rec.col(tg)[runs[2].end - 1] == Approx(1.0 + w_earth_up).margin(1e-12));
    CHECK(std::abs(rec.col("true_gz")[runs[1].begin]) < 1e-4);  // only the Earth rate's share
    CHECK(rec.metadata.at("up_axis") == a);
  }
}

TEST_CASE("dynamic: seed 0 is the default motion; a seed is reproducible and differs",
          "[sim][scenario][options]") {
  const ImuSpec spec = xsens_mti_g710();
  const auto base = to_csv(simulate(spec, "dynamic", 1, options(0.1)));
  ScenarioOptions o = options(0.1);
  o.motion_seed = 0;
  CHECK(to_csv(simulate(spec, "dynamic", 1, o)) == base);
  o.motion_seed = 42;
  const Recording a = simulate(spec, "dynamic", 1, o);
  CHECK(to_csv(simulate(spec, "dynamic", 1, o)) == to_csv(a));
  CHECK(to_csv(a) != base);
  o.motion_seed = 43;
  CHECK(to_csv(simulate(spec, "dynamic", 1, o)) != to_csv(a));
  CHECK(a.metadata.at("motion_seed") == "42");
  CHECK(a.metadata.at("motion_amplitude") == "1");
  CHECK(a.rows() == simulate(spec, "dynamic", 1, options(0.1)).rows());

  // Same kind: every term within the default's bands.
  const DynamicMotion d = default_dynamic_motion();
  for (std::uint64_t seed : {1u, 7u, 99u}) {
    const DynamicMotion m = dynamic_motion(seed);
    for (int axis = 0; axis < 3; ++axis) {
      REQUIRE(m.rate_b[axis].size() == 3);
      REQUIRE(m.accel_n[axis].size() == 2);
      for (int i = 0; i < 3; ++i) {
        CHECK(m.rate_b[axis][i].freq_hz >= 0.03);
        CHECK(m.rate_b[axis][i].freq_hz <= 2.3);
        CHECK(m.rate_b[axis][i].amp >= 0.1);
        CHECK(m.rate_b[axis][i].amp <= 1.0);
      }
      for (int i = 0; i < 2; ++i) {
        CHECK(m.accel_n[axis][i].freq_hz >= 0.11);
        CHECK(m.accel_n[axis][i].freq_hz <= 3.1);
        CHECK(m.accel_n[axis][i].amp <= 1.5);
      }
    }
    CHECK(m.rate_b[0][0].phase_rad != d.rate_b[0][0].phase_rad);
  }
}

TEST_CASE("dynamic: amplitude scales rates and linear accelerations", "[sim][scenario][options]") {
  const DynamicMotion d = default_dynamic_motion(), h = dynamic_motion(0, 0.5);
  CHECK(h.rate_b[1][2].amp == 0.5 * d.rate_b[1][2].amp);
  CHECK(h.accel_n[2][0].amp == 0.5 * d.accel_n[2][0].amp);
  CHECK(h.rate_b[1][2].freq_hz == d.rate_b[1][2].freq_hz);
  const ImuSpec spec = xsens_mti_g710();
  ScenarioOptions o = options(0.1);
  o.motion_amplitude = 0.5;
  const Recording a = simulate(spec, "dynamic", 1, o), b = simulate(spec, "dynamic", 1, options(0.1));
  double peak_a = 0, peak_b = 0;
  for (std::size_t k = 0; k < a.rows(); ++k) {
    peak_a = std::max(peak_a, std::abs(a.col("true_gx")[k]));
    peak_b = std::max(peak_b, std::abs(b.col("true_gx")[k]));
  }
  CHECK(peak_a == Approx(0.5 * peak_b).epsilon(0.05));
  CHECK(a.metadata.at("motion_amplitude") == "0.5");
}

TEST_CASE("options of another scenario are refused", "[sim][scenario][options]") {
  using Catch::Matchers::Contains;
  const ImuSpec spec = xsens_mti_g710();
  ScenarioOptions up = options(0.01);
  up.up_axis = 'x';
  CHECK_THROWS_WITH(simulate(spec, "rate-test", 1, up), Contains("step-rates"));
  up.up_axis = 'w';
  CHECK_THROWS_WITH(simulate(spec, "step-rates", 1, up), Contains("x, y or z"));
  ScenarioOptions rates = options(0.01);
  rates.step_rates = {1.0};
  CHECK_THROWS_WITH(simulate(spec, "dynamic", 1, rates), Contains("step-rates"));
  rates.step_rates = {std::nan("")};
  CHECK_THROWS_AS(simulate(spec, "step-rates", 1, rates), InputError);
  ScenarioOptions mo = options(0.01);
  mo.motion_seed = 3;
  CHECK_THROWS_WITH(simulate(spec, "static", 1, mo), Contains("dynamic"));
  mo.motion_seed = 0;
  mo.motion_amplitude = 0.0;
  CHECK_THROWS_WITH(simulate(spec, "dynamic", 1, mo), Contains("amplitude"));
}
