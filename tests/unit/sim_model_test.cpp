// simulate() through the IMU error model: noise-free output is exactly the forward model of the
// truth columns (imucal::sensor_forward, M = I + diag(sf) + N); static truth is g and the Earth
// rate projected by the rig heading; white noise has sigma = density sqrt(rate); the same seed
// gives the same bytes and another seed differs.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "imucal/error_model.hpp"
#include "io/errors.hpp"
#include "model/classical_params.hpp"
#include "model/earth.hpp"
#include "sim/simulate.hpp"

using namespace imucal::host;
using namespace imucal::host::sim;

namespace {

void to_array(const Eigen::Matrix3d& m, double out[9]) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out[3 * r + c] = m(r, c);
  }
}

ScenarioOptions fast(bool noise) {
  ScenarioOptions o;
  o.duration_scale = 0.02;
  o.noise = noise;
  return o;
}

}  // namespace

TEST_CASE("noise-free measurement equals the forward model of the truth exactly", "[sim][model]") {
  ImuSpec spec = xsens_mti_g710();
  spec.g_sensitivity(1, 2) = 1e-5;  // exercises the G f term too
  const Calibration cal = spec.truth();
  double mg[9], ma[9], gs[9];
  to_array(cal.gyro.matrix, mg);
  to_array(cal.accel.matrix, ma);
  to_array(cal.g_sensitivity, gs);
  const double bg[3] = {cal.gyro.bias(0), cal.gyro.bias(1), cal.gyro.bias(2)};
  const double ba[3] = {cal.accel.bias(0), cal.accel.bias(1), cal.accel.bias(2)};
  for (const std::string& name : scenario_names()) {
    INFO(name);
    ScenarioOptions opt = fast(false);
    opt.duration_s = 100;
    const Recording rec = simulate(spec, name, 1, opt);
    REQUIRE(rec.rows() >= 400);
    for (std::size_t k = 0; k < rec.rows(); ++k) {
      const double w[3] = {rec.col("true_gx")[k], rec.col("true_gy")[k], rec.col("true_gz")[k]};
      const double f[3] = {rec.col("true_ax")[k], rec.col("true_ay")[k], rec.col("true_az")[k]};
      double yg[3], ya[3];
      imucal::sensor_forward(mg, bg, w, yg, gs, f);
      imucal::sensor_forward(ma, ba, f, ya);
      const bool same = yg[0] == rec.col("gx")[k] && yg[1] == rec.col("gy")[k] && yg[2] == rec.col("gz")[k] &&
                        ya[0] == rec.col("ax")[k] && ya[1] == rec.col("ay")[k] && ya[2] == rec.col("az")[k];
      if (!same) FAIL("row " << k << " differs from the forward model");
    }
  }
}

TEST_CASE("time is k / rate and temp is constant", "[sim][model]") {
  const Recording rec = simulate(xsens_mti_g710(), "six-position", 1, fast(true));
  const auto& t = rec.col("t");
  for (std::size_t k = 0; k < t.size(); ++k) REQUIRE(t[k] == static_cast<double>(k) / 200.0);
  for (double x : rec.col("temp")) REQUIRE(x == 22.0);
  CHECK(rec.metadata.at("rate_hz") == "200");
  CHECK(rec.metadata.at("latitude_deg") == "48.08");
  CHECK(rec.metadata.at("scenario") == "six-position");
  CHECK(rec.metadata.at("seed") == "1");
  CHECK(rec.metadata.at("sensor_id") == "xsens-mti-g-710");
  CHECK(std::stod(rec.metadata.at("gravity_m_s2")) == normal_gravity(48.08));
}

TEST_CASE("static truth is g up and the Earth rate projected by latitude and heading", "[sim][model]") {
  const ImuSpec spec = xsens_mti_g710();
  ScenarioOptions opt;
  opt.duration_s = 600;
  const Recording rec = simulate(spec, "static", 9, opt);
  REQUIRE(rec.rows() == 120000);
  const double lat = 48.08 * kDegToRad, h = 30.0 * kDegToRad, om = kEarthRateRadPerS;
  const Eigen::Vector3d w_true(om * std::cos(lat) * std::sin(h), om * std::cos(lat) * std::cos(h),
                               om * std::sin(lat));
  const Eigen::Vector3d f_true(0, 0, spec.gravity());
  const char* g_cols[3] = {"gx", "gy", "gz"};
  const char* a_cols[3] = {"ax", "ay", "az"};
  const char* tg[3] = {"true_gx", "true_gy", "true_gz"};
  const char* ta[3] = {"true_ax", "true_ay", "true_az"};
  for (int i = 0; i < 3; ++i) {
    CHECK(rec.col(tg[i]).front() == Approx(w_true(i)).margin(1e-18));
    CHECK(rec.col(ta[i]).back() == Approx(f_true(i)).margin(1e-12));
  }
  // Measured means: M x + b within the noise (white over 600 s plus flicker, < ~5 sigma).
  Eigen::Vector3d g_expect, a_expect;
  imucal::forward_classical(classical_model(spec.truth()), w_true.data(), f_true.data(), g_expect.data(),
                            a_expect.data());
  for (int i = 0; i < 3; ++i) {
    double mg = 0.0, ma = 0.0;
    for (std::size_t k = 0; k < rec.rows(); ++k) {
      mg += rec.col(g_cols[i])[k];
      ma += rec.col(a_cols[i])[k];
    }
    mg /= rec.rows();
    ma /= rec.rows();
    CHECK(mg == Approx(g_expect(i)).margin(1.5e-4));  // rad/s (~30 deg/h)
    CHECK(ma == Approx(a_expect(i)).margin(4e-4));    // m/s^2 (~40 ug)
  }
  CHECK(rec.col("true_heading").front() == Approx(h).margin(1e-15));
}

TEST_CASE("white noise alone has per-sample sigma density * sqrt(rate)", "[sim][model]") {
  ImuSpec spec = xsens_mti_g710();
  for (SensorSpec* s : {&spec.gyro, &spec.accel}) {
    s->bias_instability = 0;
    s->rate_random_walk = 0;
    s->adc_bits = 0;
  }
  ScenarioOptions opt;
  opt.duration_s = 1000;
  const Recording noisy = simulate(spec, "static", 4, opt);
  opt.noise = false;
  const Recording clean = simulate(spec, "static", 4, opt);
  const std::pair<const char*, double> cols[] = {
      {"gx", spec.gyro.white_density},  {"gy", spec.gyro.white_density},  {"gz", spec.gyro.white_density},
      {"ax", spec.accel.white_density}, {"ay", spec.accel.white_density}, {"az", spec.accel.white_density}};
  for (const auto& [c, density] : cols) {
    double s = 0.0, s2 = 0.0;
    const std::size_t n = noisy.rows();
    for (std::size_t k = 0; k < n; ++k) {
      const double d = noisy.col(c)[k] - clean.col(c)[k];
      s += d;
      s2 += d * d;
    }
    const double sd = std::sqrt(s2 / n - (s / n) * (s / n));
    INFO(c);
    CHECK(sd == Approx(density * std::sqrt(200.0)).epsilon(0.01));
  }
}

TEST_CASE("quantisation rounds to the LSB and saturation clips at the range", "[sim][model]") {
  ImuSpec spec = xsens_mti_g710();
  spec.accel.range = 9.0;  // below g: z_up clips
  spec.accel.adc_bits = 10;
  const Recording rec = simulate(spec, "static", 2, [] {
    ScenarioOptions o;
    o.duration_s = 10;
    return o;
  }());
  const double lsb_g = spec.gyro.lsb(), lsb_a = spec.accel.lsb();
  for (std::size_t k = 0; k < rec.rows(); ++k) {
    for (const char* c : {"gx", "gy", "gz"}) {
      const double q = rec.col(c)[k] / lsb_g;
      REQUIRE(std::abs(q - std::nearbyint(q)) < 1e-9);
    }
    REQUIRE(rec.col("az")[k] == 9.0);
    const double q = rec.col("ax")[k] / lsb_a;
    REQUIRE(std::abs(q - std::nearbyint(q)) < 1e-9);
  }
}

TEST_CASE("same seed gives the same bytes, another seed differs", "[sim][model]") {
  const ImuSpec spec = xsens_mti_g710();
  const std::string a = to_csv(simulate(spec, "rate-test", 11, fast(true)));
  const std::string b = to_csv(simulate(spec, "rate-test", 11, fast(true)));
  const std::string c = to_csv(simulate(spec, "rate-test", 12, fast(true)));
  CHECK(a == b);
  CHECK(a != c);
  CHECK(a.size() > 100000);
}

TEST_CASE("unknown scenario and bad options are InputErrors naming them", "[sim][model]") {
  using Catch::Matchers::Contains;
  const ImuSpec spec = xsens_mti_g710();
  CHECK_THROWS_WITH(simulate(spec, "six_position", 1), Contains("six_position") && Contains("six-position"));
  ScenarioOptions bad;
  bad.duration_scale = 0;
  CHECK_THROWS_AS(simulate(spec, "static", 1, bad), InputError);
}
