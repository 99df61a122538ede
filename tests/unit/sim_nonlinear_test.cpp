// The terms a linear model cannot remove (sim/deterministic_errors.hpp, docs/imu-spec.md):
// noise-free, each appears with its sign and size (bias and scale temperature slopes, quadratic
// scale, g-sensitivity), the temperature profile's values, the nonlinear preset, the new keys'
// round trip through JSON, unknown presets and the site.temperature_c alias.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "imucal/error_model.hpp"
#include "io/errors.hpp"
#include "model/earth.hpp"
#include "sim/deterministic_errors.hpp"
#include "sim/multi_position_scenario.hpp"
#include "sim/simulate.hpp"

using namespace imucal::host;
using namespace imucal::host::sim;

namespace {

const double kDegPerH = kDegToRad / 3600.0;
const double kUg = 1e-6 * kStandardGravity;

void to_array(const Eigen::Matrix3d& m, double out[9]) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out[3 * r + c] = m(r, c);
  }
}

// The linear part M w + G f + b, M f + b of row k (imucal::sensor_forward).
void linear_part(const ImuSpec& spec, const Recording& rec, std::size_t k, double yg[3], double ya[3]) {
  double mg[9], ma[9], gs[9];
  to_array(spec.gyro.matrix(), mg);
  to_array(spec.accel.matrix(), ma);
  to_array(spec.g_sensitivity, gs);
  const double bg[3] = {spec.gyro.bias(0), spec.gyro.bias(1), spec.gyro.bias(2)};
  const double ba[3] = {spec.accel.bias(0), spec.accel.bias(1), spec.accel.bias(2)};
  const double w[3] = {rec.col("true_gx")[k], rec.col("true_gy")[k], rec.col("true_gz")[k]};
  const double f[3] = {rec.col("true_ax")[k], rec.col("true_ay")[k], rec.col("true_az")[k]};
  imucal::sensor_forward(mg, bg, w, yg, gs, f);
  imucal::sensor_forward(ma, ba, f, ya);
}

ScenarioOptions clean(double scale = 0.02) {
  ScenarioOptions o;
  o.duration_scale = scale;
  o.noise = false;
  return o;
}

const char* kG[3] = {"gx", "gy", "gz"};
const char* kA[3] = {"ax", "ay", "az"};

}  // namespace

TEST_CASE("temperature profile: warm-up and swing", "[sim][nonlinear]") {
  TemperatureProfile t;
  CHECK(t.constant());
  CHECK(t.at(0.0) == 22.0);
  CHECK(t.at(12345.0) == 22.0);
  t.warmup_delta_c = 12.0;
  t.warmup_tau_s = 900.0;
  t.swing_c = 2.0;
  t.swing_period_s = 1200.0;
  t.swing_phase_deg = 90.0;
  CHECK_FALSE(t.constant());
  CHECK(t.at(0.0) == Approx(22.0 + 2.0));  // sin(90 deg)
  CHECK(t.at(900.0) ==
        Approx(22.0 + 12.0 * (1.0 - std::exp(-1.0)) + 2.0 * std::sin(2 * kPi * 0.75 + kPi / 2)));
  CHECK(t.at(1e6) == Approx(34.0 + 2.0 * std::sin(2 * kPi * 1e6 / 1200 + kPi / 2)));
  CHECK(t.describe().find("900") != std::string::npos);
}

TEST_CASE("static z_up with only bias tempco: gyro = linear + tc dT, accel likewise", "[sim][nonlinear]") {
  ImuSpec spec = xsens_mti_g710();
  spec.gyro.bias_tempco = Eigen::Vector3d(15, -10, 12) * kDegPerH;
  spec.accel.bias_tempco = Eigen::Vector3d(200, -150, 100) * kUg;
  spec.temperature.warmup_delta_c = 12.0;
  spec.temperature.warmup_tau_s = 60.0;
  ScenarioOptions o = clean(1.0);
  o.duration_s = 300;
  const Recording rec = simulate(spec, "static", 1, o);
  for (std::size_t k = 0; k < rec.rows(); k += 37) {
    const double T = rec.col("temp")[k];
    REQUIRE(T == spec.temperature.at(rec.col("t")[k]));
    const double dT = T - 22.0;
    double yg[3], ya[3];
    linear_part(spec, rec, k, yg, ya);
    for (int i = 0; i < 3; ++i) {
      REQUIRE(rec.col(kG[i])[k] == yg[i] + spec.gyro.bias_tempco(i) * dT);
      REQUIRE(rec.col(kA[i])[k] == ya[i] + spec.accel.bias_tempco(i) * dT);
    }
  }
  // Warmed up at the end: 12 K * 15 deg/h/K = 180 deg/h on x, nearly all of it.
  double yg[3], ya[3];
  linear_part(spec, rec, rec.rows() - 1, yg, ya);
  CHECK((rec.col("gx").back() - yg[0]) / kDegPerH ==
        Approx(180.0 * (1 - std::exp(-300.0 / 60.0))).epsilon(1e-3));
  CHECK((rec.col("ay").back() - ya[1]) / kUg ==
        Approx(-1800.0 * (1 - std::exp(-300.0 / 60.0))).epsilon(1e-3));
}

TEST_CASE("step-rates with only scale_quadratic: gz - linear = k2 w^2", "[sim][nonlinear]") {
  ImuSpec spec = xsens_mti_g710();
  spec.gyro.scale_quadratic = Eigen::Vector3d(0, 0, 1200e-6);
  const Recording rec = simulate(spec, "step-rates", 1, clean());
  std::size_t checked = 0;
  for (std::size_t k = 0; k < rec.rows(); k += 11) {
    double yg[3], ya[3];
    linear_part(spec, rec, k, yg, ya);
    const double w = rec.col("true_gz")[k];
    REQUIRE(rec.col("gz")[k] - yg[2] == Approx(1200e-6 * w * w).margin(1e-15));
    REQUIRE(rec.col("gx")[k] == yg[0]);
    REQUIRE(rec.col("az")[k] == ya[2]);
    if (std::abs(w) > 0.9) ++checked;
  }
  CHECK(checked > 10);
}

TEST_CASE("scale tempco multiplies dT by the true input; accel quadratic by f^2", "[sim][nonlinear]") {
  ImuSpec spec = xsens_mti_g710();
  spec.gyro.scale_tempco = Eigen::Vector3d(60, -40, 50) * 1e-6;
  spec.accel.scale_tempco = Eigen::Vector3d(80, -60, 70) * 1e-6;
  spec.accel.scale_quadratic = Eigen::Vector3d(300, -200, 250) * 1e-6 / kStandardGravity;
  spec.temperature.swing_c = 5.0;
  spec.temperature.swing_period_s = 100.0;
  const Recording rec = simulate(spec, "six-position", 1, clean(0.05));
  for (std::size_t k = 0; k < rec.rows(); k += 13) {
    const double dT = rec.col("temp")[k] - 22.0;
    double yg[3], ya[3];
    linear_part(spec, rec, k, yg, ya);
    const double w[3] = {rec.col("true_gx")[k], rec.col("true_gy")[k], rec.col("true_gz")[k]};
    const double f[3] = {rec.col("true_ax")[k], rec.col("true_ay")[k], rec.col("true_az")[k]};
    for (int i = 0; i < 3; ++i) {
      REQUIRE(rec.col(kG[i])[k] - yg[i] == Approx(spec.gyro.scale_tempco(i) * dT * w[i]).margin(1e-16));
      const double expect =
          spec.accel.scale_tempco(i) * dT * f[i] + spec.accel.scale_quadratic(i) * f[i] * f[i];
      REQUIRE(rec.col(kA[i])[k] - ya[i] == Approx(expect).margin(1e-14));
    }
  }
  // Doc units: 300 ug/g^2 at 1 g is 300 ug.
  double g_out[3], a_out[3];
  ImuSpec only = ImuSpec{};
  only.accel.scale_quadratic = spec.accel.scale_quadratic;
  const double w0[3] = {0, 0, 0}, f1g[3] = {0, 0, kStandardGravity};
  deterministic_output(only, w0, f1g, 22.0, g_out, a_out);
  CHECK((a_out[2] - kStandardGravity) / kUg == Approx(250.0));
}

TEST_CASE("deterministic_output: g-sensitivity and all terms by hand", "[sim][nonlinear]") {
  const ImuSpec s = xsens_mti_g710_nonlinear();
  const double w[3] = {0.5, -1.0, 2.0}, f[3] = {1.0, -2.0, 9.0}, T = 30.0;
  double yg[3], ya[3];
  deterministic_output(s, w, f, T, yg, ya);
  const Eigen::Vector3d wv(w[0], w[1], w[2]), fv(f[0], f[1], f[2]);
  const Eigen::Vector3d lg = s.gyro.matrix() * wv + s.g_sensitivity * fv + s.gyro.bias;
  const Eigen::Vector3d la = s.accel.matrix() * fv + s.accel.bias;
  for (int i = 0; i < 3; ++i) {
    const double eg = lg(i) + s.gyro.bias_tempco(i) * 8 + s.gyro.scale_tempco(i) * 8 * w[i] +
                      s.gyro.scale_quadratic(i) * w[i] * w[i];
    const double ea = la(i) + s.accel.bias_tempco(i) * 8 + s.accel.scale_tempco(i) * 8 * f[i] +
                      s.accel.scale_quadratic(i) * f[i] * f[i];
    CHECK(yg[i] == Approx(eg).margin(1e-14));
    CHECK(ya[i] == Approx(ea).margin(1e-13));
  }
  // The G f term: 45 deg/h/g on z at 1 g along z.
  ImuSpec g_only = ImuSpec{};
  g_only.g_sensitivity = s.g_sensitivity;
  const double w0[3] = {0, 0, 0}, f1g[3] = {0, 0, kStandardGravity};
  deterministic_output(g_only, w0, f1g, 22.0, yg, ya);
  CHECK(yg[2] / kDegPerH == Approx(45.0));
  CHECK(yg[0] / kDegPerH == Approx(-15.0));
}

TEST_CASE("nonlinear preset: documented defaults; truth() stays linear", "[sim][nonlinear]") {
  const ImuSpec s = xsens_mti_g710_nonlinear();
  const ImuSpec d = xsens_mti_g710();
  CHECK(s.sensor_id == "xsens-mti-g-710-nonlinear");
  CHECK(s.preset == "xsens-mti-g-710-nonlinear");
  CHECK(s.has_nonlinear_terms());
  CHECK_FALSE(d.has_nonlinear_terms());
  CHECK(s.gyro.bias == d.gyro.bias);
  CHECK(s.accel.matrix() == d.accel.matrix());
  CHECK(s.gyro.scale_quadratic(1) == Approx(-800e-6));
  CHECK(s.gyro.bias_tempco(0) == Approx(15 * kDegPerH));
  CHECK(s.gyro.scale_tempco(2) == Approx(50e-6));
  CHECK(s.g_sensitivity(1, 0) == Approx(-12 * kDegPerH / kStandardGravity));
  CHECK(s.accel.scale_quadratic(0) == Approx(300e-6 / kStandardGravity));
  CHECK(s.accel.bias_tempco(1) == Approx(-150 * kUg));
  CHECK(s.accel.scale_tempco(1) == Approx(-60e-6));
  CHECK(s.temperature.warmup_delta_c == 12.0);
  CHECK(s.temperature.swing_c == 2.0);
  CHECK(s.temperature.reference_c == 22.0);
  const Calibration cal = s.truth();
  CHECK(cal.gyro.matrix == s.gyro.matrix());
  CHECK(cal.gyro.bias == s.gyro.bias);
  CHECK(cal.has_g_sensitivity);
  CHECK(imu_preset("xsens-mti-g-710").sensor_id == "xsens-mti-g-710");
  CHECK(imu_preset_names() ==
        std::vector<std::string>{"xsens-mti-g-710", "xsens-mti-g-710-nonlinear", "mpu6050-class"});
}

TEST_CASE("unknown preset is an InputError listing the names", "[sim][nonlinear]") {
  using Catch::Matchers::Contains;
  CHECK_THROWS_AS(imu_preset("mti-g-710"), InputError);
  CHECK_THROWS_WITH(imu_preset("mti-g-710"), Contains("mti-g-710") && Contains("xsens-mti-g-710-nonlinear"));
  CHECK_THROWS_WITH(imu_spec_from_json(nlohmann::json{{"preset", "nope"}}, "f.json"),
                    Contains("f.json") && Contains("'preset'") && Contains("xsens-mti-g-710"));
  CHECK_THROWS_WITH(imu_spec_from_json(nlohmann::json{{"preset", 3}}, "f.json"), Contains("'preset'"));
}

TEST_CASE("new keys round trip through imu_spec_to_json / imu_spec_from_json", "[sim][nonlinear]") {
  ImuSpec s = xsens_mti_g710_nonlinear();
  s.temperature.start_c = 15.0;
  s.temperature.swing_phase_deg = 30.0;
  s.temperature.reference_c = 25.0;
  const nlohmann::json j = imu_spec_to_json(s);
  CHECK(j.at("preset") == "xsens-mti-g-710-nonlinear");
  CHECK(j.at("gyro").at("scale_quadratic_ppm_per_rad_s") == nlohmann::json::array({1000.0, -800.0, 1200.0}));
  CHECK(j.at("gyro").at("bias_tempco_deg_per_h_per_c") == nlohmann::json::array({15.0, -10.0, 12.0}));
  CHECK(j.at("accel").at("scale_quadratic_ug_per_g2") == nlohmann::json::array({300.0, -200.0, 250.0}));
  CHECK(j.at("accel").at("bias_tempco_ug_per_c") == nlohmann::json::array({200.0, -150.0, 100.0}));
  CHECK(j.at("accel").at("scale_tempco_ppm_per_c") == nlohmann::json::array({80.0, -60.0, 70.0}));
  CHECK(j.at("temperature").at("warmup_tau_s") == 900.0);
  CHECK_FALSE(j.at("site").contains("temperature_c"));
  for (const ImuSpec& base : {ImuSpec{}, xsens_mti_g710()}) {
    const ImuSpec r = imu_spec_from_json(j, "roundtrip", base);
    for (const auto& [a, b] : {std::pair{&r.gyro, &s.gyro}, std::pair{&r.accel, &s.accel}}) {
      CHECK((a->scale_quadratic - b->scale_quadratic).norm() <= 1e-12 * b->scale_quadratic.norm());
      CHECK((a->bias_tempco - b->bias_tempco).norm() <= 1e-12 * b->bias_tempco.norm());
      CHECK((a->scale_tempco - b->scale_tempco).norm() <= 1e-12 * b->scale_tempco.norm());
    }
    CHECK((r.g_sensitivity - s.g_sensitivity).norm() <= 1e-12 * s.g_sensitivity.norm());
    CHECK(r.temperature.start_c == 15.0);
    CHECK(r.temperature.warmup_delta_c == 12.0);
    CHECK(r.temperature.warmup_tau_s == 900.0);
    CHECK(r.temperature.swing_c == 2.0);
    CHECK(r.temperature.swing_period_s == 1200.0);
    CHECK(r.temperature.swing_phase_deg == 30.0);
    CHECK(r.temperature.reference_c == 25.0);
    CHECK(r.preset == s.preset);
    CHECK(imu_spec_to_json(r) == j);
  }
}

TEST_CASE("preset key is the base; site.temperature_c is an alias of temperature.start_c",
          "[sim][nonlinear]") {
  using Catch::Matchers::Contains;
  const ImuSpec p = imu_spec_from_json(nlohmann::json::parse(R"({"preset": "xsens-mti-g-710-nonlinear",
      "gyro": {"bias_tempco_deg_per_h_per_c": [1, 2, 3]}})"),
                                       "p.json");
  CHECK(p.gyro.bias_tempco(2) == Approx(3 * kDegPerH));
  CHECK(p.gyro.scale_quadratic(0) == Approx(1000e-6));  // from the preset
  const ImuSpec a = imu_spec_from_json(nlohmann::json::parse(R"({"site": {"temperature_c": 30}})"), "a.json");
  CHECK(a.temperature.start_c == 30.0);
  CHECK(simulate(a, "static", 1,
                 [] {
                   ScenarioOptions o;
                   o.duration_s = 1;
                   return o;
                 }())
            .col("temp")
            .front() == 30.0);
  CHECK_NOTHROW(imu_spec_from_json(
      nlohmann::json::parse(R"({"site": {"temperature_c": 30}, "temperature": {"start_c": 30}})"), "b.json"));
  CHECK_THROWS_WITH(
      imu_spec_from_json(
          nlohmann::json::parse(R"({"site": {"temperature_c": 30}, "temperature": {"start_c": 20}})"),
          "b.json"),
      Contains("b.json") && Contains("site.temperature_c"));
  CHECK_THROWS_WITH(
      imu_spec_from_json(nlohmann::json::parse(R"({"temperature": {"warmup_tau_s": 0}})"), "c.json"),
      Contains("c.json") && Contains("'temperature.warmup_tau_s'"));
  CHECK_THROWS_WITH(imu_spec_from_json(nlohmann::json::parse(R"({"temperature": {"swing": 1}})"), "c.json"),
                    Contains("'temperature.swing'") && Contains("unknown key"));
  CHECK_THROWS_WITH(
      imu_spec_from_json(nlohmann::json::parse(R"({"gyro": {"scale_tempco_ppm_per_c": [1, 2]}})"), "c.json"),
      Contains("'gyro.scale_tempco_ppm_per_c'"));
  CHECK_THROWS_WITH(
      imu_spec_from_json(nlohmann::json::parse(R"({"accel": {"bias_tempco_deg_per_h_per_c": [1, 2, 3]}})"),
                         "c.json"),
      Contains("'accel.bias_tempco_deg_per_h_per_c'") && Contains("unknown key"));
}

TEST_CASE("nonlinear preset simulates: temp column follows the warm-up, metadata describes it",
          "[sim][nonlinear]") {
  const ImuSpec s = xsens_mti_g710_nonlinear();
  ScenarioOptions o;
  o.duration_s = 1800;
  o.noise = false;
  const Recording rec = simulate(s, "static", 1, o);
  CHECK(rec.col("temp").front() == 22.0);
  CHECK(rec.col("temp").back() == Approx(s.temperature.at(rec.col("t").back())));
  CHECK(rec.col("temp").back() > 32.0);
  CHECK(rec.metadata.at("temperature_c") == "22");
  CHECK(rec.metadata.at("temperature_profile").find("exp(-t / 900 s)") != std::string::npos);
  CHECK(rec.metadata.at("sensor_id") == "xsens-mti-g-710-nonlinear");
}

TEST_CASE("multi-position session carries the nonlinear terms too", "[sim][nonlinear]") {
  ImuSpec spec = xsens_mti_g710();
  spec.gyro.bias_tempco = Eigen::Vector3d(15, -10, 12) * kDegPerH;
  spec.temperature.warmup_delta_c = 10.0;
  spec.temperature.warmup_tau_s = 20.0;
  MultiPositionScenario opt;
  opt.noise = false;
  opt.poses = 6;
  const Recording rec = simulate_multi_position(spec, 1, opt);
  ImuSpec linear = spec;
  linear.gyro.bias_tempco.setZero();
  const Recording lin = simulate_multi_position(linear, 1, opt);
  REQUIRE(rec.rows() == lin.rows());
  for (std::size_t k = 0; k < rec.rows(); k += 17) {
    const double dT = spec.temperature.at(rec.col("t")[k]) - 22.0;
    for (int i = 0; i < 3; ++i) {
      REQUIRE(rec.col(kG[i])[k] - lin.col(kG[i])[k] == Approx(spec.gyro.bias_tempco(i) * dT).margin(1e-15));
      REQUIRE(rec.col(kA[i])[k] == lin.col(kA[i])[k]);
    }
  }
}
