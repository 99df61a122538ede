// The simulated IMU's spec (sim/imu_spec.hpp): Table 5.1 defaults and their truth calibration,
// JSON overrides in datasheet units, and one-line errors naming the file and the key.
#include <catch2/catch.hpp>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "io/errors.hpp"
#include "model/earth.hpp"
#include "sim/imu_spec.hpp"

using namespace imucal::host;
using namespace imucal::host::sim;

namespace {

const double kDegPerH = kDegToRad / 3600.0;
const double kUg = 1e-6 * kStandardGravity;

// A scratch directory for this process, removed at exit.
struct ScratchDir {
  std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("imucal_sim_spec_" + std::to_string(getpid()));
  ScratchDir() { std::filesystem::create_directories(path); }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

std::string write_temp(const std::string& name, const std::string& text) {
  static const ScratchDir dir;
  const std::string path = (dir.path / name).string();
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& json_text) {
  const std::string path = write_temp("bad.json", json_text);
  try {
    load_imu_spec(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("default spec is thesis Table 5.1 with signed per-axis values", "[sim][spec]") {
  const ImuSpec s = xsens_mti_g710();
  CHECK(s.sensor_id == "xsens-mti-g-710");
  CHECK(s.rate_hz == 200.0);
  CHECK(s.gyro.bias(0) == Approx(700 * kDegPerH));
  CHECK(s.gyro.bias(1) == Approx(-700 * kDegPerH));
  CHECK(s.gyro.scale_factor(2) == Approx(0.0015));
  CHECK(s.gyro.white_density == Approx(kDegToRad / 60.0));
  CHECK(s.gyro.bias_instability == Approx(10 * kDegPerH));
  CHECK(s.accel.bias(1) == Approx(-5000 * kUg));
  CHECK(s.accel.scale_factor(0) == Approx(0.01));
  CHECK(s.accel.white_density == Approx(60 * kUg));
  CHECK(s.accel.bias_instability == Approx(15 * kUg));
  CHECK(s.gyro.lsb() == Approx(900.0 * kDegToRad / 65536.0));
  CHECK(s.accel.lsb() == Approx(100.0 / 65536.0));
  CHECK(s.gravity() == Approx(normal_gravity(48.08)));
  // Off-diagonal terms ~0.87 mrad, all distinct, so an axis mix-up or transposition shows.
  std::set<double> values;
  for (const auto* m : {&s.gyro.misalignment, &s.accel.misalignment}) {
    for (int r = 0; r < 3; ++r) {
      CHECK((*m)(r, r) == 0.0);
      for (int c = 0; c < 3; ++c) {
        if (r == c) continue;
        CHECK(std::abs((*m)(r, c)) > 0.3e-3);
        CHECK(std::abs((*m)(r, c)) < 1.0e-3);
        values.insert((*m)(r, c));
      }
    }
  }
  CHECK(values.size() == 12);
}

TEST_CASE("truth() is the calibration M = I + diag(sf) + N, b", "[sim][spec]") {
  const ImuSpec s = xsens_mti_g710();
  const Calibration cal = s.truth();
  CHECK(cal.gyro.units == "rad/s");
  CHECK(cal.accel.units == "m/s2");
  CHECK(cal.sensor_id == "xsens-mti-g-710");
  CHECK(cal.rate_hz == 200.0);
  CHECK(cal.gyro.matrix(0, 0) == 1.0015);
  CHECK(cal.gyro.matrix(1, 1) == 1.0 - 0.0015);
  CHECK(cal.gyro.matrix(0, 1) == s.gyro.misalignment(0, 1));
  CHECK(cal.accel.matrix(2, 0) == s.accel.misalignment(2, 0));
  CHECK(cal.gyro.bias == s.gyro.bias);
  CHECK(cal.accel.bias == s.accel.bias);
  CHECK(cal.gyro.range == Approx(450 * kDegToRad));
  CHECK(cal.accel.range == 50.0);
  CHECK_FALSE(cal.has_g_sensitivity);
  CHECK((cal.gyro.scale_factor() - s.gyro.scale_factor).norm() < 1e-15);
}

TEST_CASE("a spec file overrides only the keys it names", "[sim][spec]") {
  const std::string path = write_temp("over.json", R"({
    "sensor_id": "test-imu", "rate_hz": 100,
    "gyro": {"bias_deg_per_h": [1, 2, 3], "arw_deg_per_sqrt_h": 0.5, "bi_tau_max_s": 1000,
             "g_sensitivity_deg_per_h_per_g": [[1, 0, 0], [0, 0, 0], [0, 0, 0]]},
    "accel": {"scale_factor_ppm": [100, 200, 300], "adc_bits": 0},
    "site": {"latitude_deg": 10, "heading_deg": 0, "gravity_m_s2": 9.8}})");
  const ImuSpec s = load_imu_spec(path);
  const ImuSpec d = xsens_mti_g710();
  CHECK(s.sensor_id == "test-imu");
  CHECK(s.rate_hz == 100.0);
  CHECK(s.gyro.bias(2) == Approx(3 * kDegPerH));
  CHECK(s.gyro.white_density == Approx(0.5 * kDegToRad / 60.0));
  CHECK(s.gyro.flicker.tau_max_s == 1000.0);
  CHECK(s.gyro.bias_instability == d.gyro.bias_instability);
  CHECK(s.gyro.misalignment == d.gyro.misalignment);
  CHECK(s.g_sensitivity(0, 0) == Approx(kDegPerH / kStandardGravity));
  CHECK(s.truth().has_g_sensitivity);
  CHECK(s.accel.scale_factor(2) == Approx(300e-6));
  CHECK(s.accel.lsb() == 0.0);
  CHECK(s.accel.bias == d.accel.bias);
  CHECK(s.gravity() == 9.8);
  CHECK(s.site.latitude_deg == 10.0);
}

TEST_CASE("the full spec JSON loads back to the same spec", "[sim][spec]") {
  const ImuSpec d = xsens_mti_g710();
  const ImuSpec s = imu_spec_from_json(imu_spec_to_json(d), "roundtrip", ImuSpec{});
  CHECK((s.gyro.bias - d.gyro.bias).norm() < 1e-15);
  CHECK((s.accel.bias - d.accel.bias).norm() < 1e-15);
  CHECK((s.gyro.matrix() - d.gyro.matrix()).norm() < 1e-15);
  CHECK((s.accel.matrix() - d.accel.matrix()).norm() < 1e-15);
  CHECK(s.gyro.white_density == Approx(d.gyro.white_density).epsilon(1e-12));
  CHECK(s.accel.bias_instability == Approx(d.accel.bias_instability).epsilon(1e-12));
  CHECK(s.gyro.rate_random_walk == d.gyro.rate_random_walk);
  CHECK(s.gyro.range == Approx(d.gyro.range).epsilon(1e-12));
  CHECK(s.accel.adc_bits == 16);
  CHECK(s.gravity() == d.gravity());
  CHECK(s.site.heading_deg == d.site.heading_deg);
}

TEST_CASE("spec errors name the file and the key", "[sim][spec]") {
  using Catch::Matchers::Contains;
  CHECK_THAT(error_of(R"({"gyro2": {}})"),
             Contains("bad.json") && Contains("'gyro2'") && Contains("unknown key"));
  CHECK_THAT(error_of(R"({"gyro": {"bias_deg_per_hr": [1, 2, 3]}})"), Contains("'gyro.bias_deg_per_hr'"));
  CHECK_THAT(error_of(R"({"gyro": {"bias_deg_per_h": [1, 2]}})"),
             Contains("'gyro.bias_deg_per_h'") && Contains("3 numbers"));
  CHECK_THAT(error_of(R"({"accel": {"bias_ug": [1, "2", 3]}})"), Contains("'accel.bias_ug[1]'"));
  CHECK_THAT(error_of(R"({"accel": {"vrw_ug_per_sqrt_hz": "60"}})"), Contains("'accel.vrw_ug_per_sqrt_hz'"));
  CHECK_THAT(error_of(R"({"accel": {"vrw_ug_per_sqrt_hz": -1}})"), Contains(">= 0"));
  CHECK_THAT(error_of(R"({"gyro": {"misalignment_mrad": [[1, 0, 0], [0, 0, 0], [0, 0, 0]]}})"),
             Contains("'gyro.misalignment_mrad'") && Contains("diagonal"));
  CHECK_THAT(error_of(R"({"gyro": {"misalignment_mrad": [[0, 0, 0], [0, 0], [0, 0, 0]]}})"),
             Contains("'gyro.misalignment_mrad[1]'"));
  CHECK_THAT(error_of(R"({"accel": {"g_sensitivity_deg_per_h_per_g": []}})"),
             Contains("'accel.g_sensitivity_deg_per_h_per_g'") && Contains("unknown key"));
  CHECK_THAT(error_of(R"({"site": {"latitude_deg": 91}})"), Contains("'site.latitude_deg'"));
  CHECK_THAT(error_of(R"({"site": {"altitude_m": 500}})"), Contains("'site.altitude_m'"));
  CHECK_THAT(error_of(R"({"rate_hz": 0})"), Contains("'rate_hz'"));
  CHECK_THAT(error_of(R"({"gyro": {"adc_bits": 12.5}})"), Contains("'gyro.adc_bits'"));
  CHECK_THAT(error_of(R"({"gyro": {"range_deg_per_s": 0}})"), Contains("'gyro.adc_bits'"));
  CHECK_THAT(error_of(R"({"gyro": {"bi_tau_min_s": 10, "bi_tau_max_s": 1}})"),
             Contains("'gyro.bi_tau_max_s'"));
  CHECK_THAT(error_of("[1, 2]"), Contains("bad.json") && Contains("object"));
  CHECK_THAT(error_of("{\"gyro\": "), Contains("bad.json") && Contains("not valid JSON"));
  CHECK_THAT(error_of(R"({"format": "imucal.model"})"), Contains("'format'"));
  CHECK_THROWS_WITH(load_imu_spec("/nonexistent/imu.json"), Contains("/nonexistent/imu.json"));
  // One line each.
  CHECK(error_of(R"({"gyro": {"x": 1}})").find('\n') == std::string::npos);
}
