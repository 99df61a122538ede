// Temperature terms (common/include/imucal/temperature.hpp) through every layer: the correction
// inverts its forward model, degree 0 is Eq. 2.14 bit for bit, the float runtime matches the host's
// double correction, clipping and NaN temp are flagged, the version-2 blob section round-trips
// and is validated, every blob committed under models/ still loads, and the calibration JSON
// keys round-trip (older files without them load with no terms).
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <random>
#include <string>

#include "blob_fixtures.hpp"
#include "imucal/blob_codec.hpp"
#include "imucal/runtime.hpp"
#include "io/errors.hpp"
#include "model/calibration.hpp"
#include "model/classical_params.hpp"
#include "model/model_json.hpp"
#include "test_runtime.hpp"

using namespace imucal;

namespace {

// The fixture calibration + degree-3 terms of MEMS size (bias ~1e-4 / K, scale ~1e-4 / K).
Model temperature_model() {
  Model m = fixtures::calibration_model();
  TemperatureTerms<float>& t = m.temperature;
  t.degree = 3;
  t.t_ref = 30.0f;
  t.t_min = 15.0f;
  t.t_max = 45.0f;
  for (int i = 0; i < 3; ++i) {
    const float s = i == 1 ? -1.0f : 1.0f;
    t.gyro_bias[i][0] = s * 7e-5f;
    t.gyro_bias[i][1] = s * 2e-6f;
    t.gyro_bias[i][2] = -s * 4e-8f;
    t.gyro_scale[i][0] = -s * 6e-5f;
    t.gyro_scale[i][1] = s * 1e-6f;
    t.gyro_scale[i][2] = s * 2e-8f;
    t.accel_bias[i][0] = s * 2e-3f;
    t.accel_bias[i][1] = -s * 3e-5f;
    t.accel_bias[i][2] = s * 5e-7f;
    t.accel_scale[i][0] = -s * 8e-5f;
    t.accel_scale[i][1] = s * 2e-6f;
    t.accel_scale[i][2] = -s * 3e-8f;
  }
  // quadratic scale of the simulator's nonlinear preset's size (1 per rad/s, 1 per m/s^2)
  const float gq[3] = {1.0e-3f, -8.0e-4f, 1.2e-3f}, aq[3] = {3.1e-5f, -2.1e-5f, 2.6e-5f};
  for (int i = 0; i < 3; ++i) {
    t.gyro_quad[i] = gq[i];
    t.accel_quad[i] = aq[i];
  }
  return m;
}

std::unique_ptr<imucal::testing::TestRuntime> loaded(const std::vector<std::uint8_t>& b) {
  auto rt = std::make_unique<imucal::testing::TestRuntime>();
  REQUIRE(rt->load(b.data(), b.size()) == IMUCAL_OK);
  return rt;
}

std::vector<std::uint8_t> file_bytes(const std::string& rel) {
  std::ifstream in(std::string(IMUCAL_SOURCE_DIR) + "/" + rel, std::ios::binary);
  REQUIRE(in.good());
  return std::vector<std::uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The forward model of temperature.hpp, true -> measured, in double (the test's own statement of
// the equation): y_i = b_i + beta_i(dT) + (u_i + q_i u_i^2) / (1 + kappa_i(dT)), u = M x + G f.
void forward(const host::Calibration& c, const double w[3], const double f[3], double temp, double g_out[3],
             double a_out[3]) {
  const TemperatureTerms<double>& t = c.temperature;
  const double dT = std::min(std::max(temp, t.t_min), t.t_max) - t.t_ref;
  auto poly = [&](const double* k) {
    double s = 0.0;
    for (std::uint32_t n = 1; n <= t.degree; ++n) s += k[n - 1] * std::pow(dT, n);
    return s;
  };
  for (int i = 0; i < 3; ++i) {
    double mg = 0.0, ma = 0.0;
    for (int j = 0; j < 3; ++j) {
      mg += c.gyro.matrix(i, j) * w[j] + c.g_sensitivity(i, j) * f[j];
      ma += c.accel.matrix(i, j) * f[j];
    }
    mg += t.gyro_quad[i] * mg * mg;
    ma += t.accel_quad[i] * ma * ma;
    g_out[i] = c.gyro.bias(i) + poly(t.gyro_bias[i]) + mg / (1.0 + poly(t.gyro_scale[i]));
    a_out[i] = c.accel.bias(i) + poly(t.accel_bias[i]) + ma / (1.0 + poly(t.accel_scale[i]));
  }
}

}  // namespace

TEST_CASE("the temperature correction inverts its forward model, with g-sensitivity", "[temperature]") {
  host::Calibration cal = host::model_to_calibration(temperature_model());
  cal.has_g_sensitivity = true;
  cal.g_sensitivity << 2e-5, 1e-6, -3e-6, 4e-6, 1.5e-5, 2e-6, -1e-6, 3e-6, 2.5e-5;
  const CorrectionParams<double> p = host::correction_params(cal);
  REQUIRE(p.temp.degree == 3);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> wr(-3, 3), fr(-15, 15), tr(10, 50);
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const double w[3] = {wr(rng), wr(rng), wr(rng)}, f[3] = {fr(rng), fr(rng), fr(rng)};
    const double temp = tr(rng);
    double g[3], a[3];
    forward(cal, w, f, temp, g, a);
    const std::uint32_t flags = correct_classical(p, g, a, temp, g, a);  // in place
    CHECK(flags == ((temp < 15.0 || temp > 45.0) ? IMUCAL_SAMPLE_TEMP_CLIPPED : IMUCAL_SAMPLE_OK));
    for (int i = 0; i < 3; ++i) worst = std::max({worst, std::abs(g[i] - w[i]), std::abs(a[i] - f[i])});
  }
  // the quadratic inverse's truncation 4 q^3 d^4: gyro 4 (1.2e-3)^3 3^4 = 5.6e-7 rad/s at 3 rad/s,
  // accel 4 (3.1e-5)^3 15^4 = 6e-9 m/s^2; through M^-1 (~1)
  CHECK(worst < 7e-7);
}

TEST_CASE("quadratic scale: the two-step inverse is within its stated truncation error", "[temperature]") {
  double worst_ratio = 0.0;
  for (double q : {1.2e-3, -8e-4, 2.6e-5, -3e-2}) {
    for (double u = -4.0; u <= 4.0; u += 0.01) {
      const double d = quad_forward(q, u);
      const double back = quad_inverse(q, d);
      const double bound = 4.0 * std::abs(q * q * q) * d * d * d * d;
      // next term of the series: 4 q^3 d^4 (1 + O(q d)); |q d| <= 0.13 here
      CHECK(std::abs(back - u) <= 1.6 * bound + 1e-15);
      if (bound > 1e-12) worst_ratio = std::max(worst_ratio, std::abs(back - u) / bound);
    }
    CHECK(quad_inverse(0.0, 1.7) == 1.7);
    CHECK(quad_inverse(0.0f, -2.3f) == -2.3f);
  }
  CHECK(worst_ratio > 0.5);  // the bound is tight, not loose by orders of magnitude
}

TEST_CASE("degree 0 is the Eq. 2.14 correction bit for bit, temp unread", "[temperature]") {
  const Model m = fixtures::calibration_model();
  const CorrectionParams<float> p = [&] {
    CorrectionParams<float> q{};
    REQUIRE(make_correction_params(m.accel.matrix, m.accel.bias, m.gyro.matrix, m.gyro.bias,
                                   m.gyro_g_sensitivity, q));
    return q;
  }();
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-10.0f, 10.0f);
  for (int k = 0; k < 1000; ++k) {
    const float g[3] = {u(rng), u(rng), u(rng)}, a[3] = {u(rng), u(rng), u(rng)};
    float g0[3], a0[3], g1[3], a1[3];
    correct_classical(p, g, a, g0, a0);
    const float temp = k % 2 ? std::numeric_limits<float>::quiet_NaN() : u(rng);
    REQUIRE(correct_classical(p, g, a, temp, g1, a1) == IMUCAL_SAMPLE_OK);
    for (int i = 0; i < 3; ++i) {
      REQUIRE(g0[i] == g1[i]);
      REQUIRE(a0[i] == a1[i]);
    }
  }
}

TEST_CASE("float runtime with temperature terms matches the host double correction",
          "[temperature][runtime]") {
  const Model m = temperature_model();
  const auto blob = fixtures::encode(m);
  auto rt = loaded(blob);
  const CorrectionParams<double> host_p = host::correction_params(host::model_to_calibration(m));
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> g(-5.0f, 5.0f), a(-20.0f, 20.0f), t(5.0f, 55.0f);
  double worst_g = 0, worst_a = 0;
  int clipped = 0;
  for (int k = 0; k < 20000; ++k) {
    ImuSample s{{g(rng), g(rng), g(rng)}, {a(rng), a(rng), a(rng)}, t(rng)};
    CorrectedSample out{};
    const std::uint32_t flags = rt->correct(s, out);
    const bool outside = s.temp < 15.0f || s.temp > 45.0f;
    REQUIRE(flags == (outside ? IMUCAL_SAMPLE_TEMP_CLIPPED : IMUCAL_SAMPLE_OK));
    clipped += outside ? 1 : 0;
    double gi[3], ai[3], go[3], ao[3];
    for (int i = 0; i < 3; ++i) {
      gi[i] = s.gyro[i];
      ai[i] = s.accel[i];
    }
    REQUIRE(correct_classical(host_p, gi, ai, static_cast<double>(s.temp), go, ao) ==
            (outside ? IMUCAL_SAMPLE_TEMP_CLIPPED : IMUCAL_SAMPLE_OK));
    for (int i = 0; i < 3; ++i) {
      worst_g = std::max(worst_g, std::abs(double(out.gyro[i]) - go[i]) / (1.0 + std::abs(go[i])));
      worst_a = std::max(worst_a, std::abs(double(out.accel[i]) - ao[i]) / (1.0 + std::abs(ao[i])));
    }
  }
  CHECK(clipped > 1000);
  // float32: a few ulp of |value| ~ 20 (2.4e-6 per ulp at 20) through M^-1 and the polynomials.
  CHECK(worst_g < 2e-6);
  CHECK(worst_a < 2e-6);
}

TEST_CASE("outside the fitted range the terms are held at its end; NaN temp is T_ref",
          "[temperature][runtime]") {
  const Model m = temperature_model();
  auto rt = loaded(fixtures::encode(m));
  const ImuSample base{{0.3f, -0.2f, 0.1f}, {0.5f, -0.4f, 9.8f}, 45.0f};
  CorrectedSample at_max{}, hot{}, at_ref{}, nan_out{};
  REQUIRE(rt->correct(base, at_max) == IMUCAL_SAMPLE_OK);
  ImuSample s = base;
  s.temp = 70.0f;
  REQUIRE(rt->correct(s, hot) == IMUCAL_SAMPLE_TEMP_CLIPPED);
  s.temp = 30.0f;
  REQUIRE(rt->correct(s, at_ref) == IMUCAL_SAMPLE_OK);
  s.temp = std::numeric_limits<float>::quiet_NaN();
  REQUIRE(rt->correct(s, nan_out) == IMUCAL_SAMPLE_TEMP_NON_FINITE);
  for (int i = 0; i < 3; ++i) {
    CHECK(hot.gyro[i] == at_max.gyro[i]);
    CHECK(hot.accel[i] == at_max.accel[i]);
    CHECK(nan_out.gyro[i] == at_ref.gyro[i]);
    CHECK(nan_out.accel[i] == at_ref.accel[i]);
  }
  // and the terms matter: 15 K from T_ref moves the accel by ~0.03 m/s^2
  CHECK(std::abs(at_max.accel[0] - at_ref.accel[0]) > 0.01f);
}

TEST_CASE("version-2 blob: the temperature section round-trips and is validated", "[temperature][blob]") {
  const Model m = temperature_model();
  const auto b = fixtures::encode(m);
  REQUIRE(read_u16_le(b.data() + header_offset::kVersion) == 2);
  REQUIRE(b.size() == fixtures::encode(fixtures::calibration_model()).size() + kTemperatureSectionSize);
  auto back = std::make_unique<Model>();
  REQUIRE(blob_parse(b.data(), b.size(), *back) == IMUCAL_OK);
  CHECK(back->format_version == 2);
  CHECK(back->temperature.degree == 3);
  CHECK(back->temperature.t_ref == 30.0f);
  CHECK(back->temperature.t_min == 15.0f);
  CHECK(back->temperature.t_max == 45.0f);
  for (int i = 0; i < 3; ++i) {
    for (int n = 0; n < 3; ++n) {
      CHECK(back->temperature.gyro_bias[i][n] == m.temperature.gyro_bias[i][n]);
      CHECK(back->temperature.gyro_scale[i][n] == m.temperature.gyro_scale[i][n]);
      CHECK(back->temperature.accel_bias[i][n] == m.temperature.accel_bias[i][n]);
      CHECK(back->temperature.accel_scale[i][n] == m.temperature.accel_scale[i][n]);
    }
    CHECK(back->temperature.gyro_quad[i] == m.temperature.gyro_quad[i]);
    CHECK(back->temperature.accel_quad[i] == m.temperature.accel_quad[i]);
  }
  CHECK(fixtures::encode(*back) == b);  // blob_write is blob_parse's inverse

  const std::size_t sec = b.size() - kTemperatureSectionSize;
  auto patched = [&](std::size_t at, std::uint32_t v) {
    auto c = b;
    write_u32_le(c.data() + at, v);
    fixtures::reseal(c);
    return blob_parse(c.data(), c.size(), *back);
  };
  CHECK(patched(sec, 0) == IMUCAL_ERR_BAD_VALUE);  // degree 0 in a v2 section
  CHECK(patched(sec, 4) == IMUCAL_ERR_BAD_VALUE);  // above kMaxTempDegree
  // degree 2 with a cubic coefficient left: a reserved value
  CHECK(patched(sec, 2) == IMUCAL_ERR_RESERVED);
  float v = 50.0f;  // t_min above t_max
  std::uint32_t bits;
  std::memcpy(&bits, &v, 4);
  CHECK(patched(sec + 8, bits) == IMUCAL_ERR_BAD_VALUE);
  v = std::numeric_limits<float>::infinity();
  std::memcpy(&bits, &v, 4);
  CHECK(patched(sec + 16, bits) == IMUCAL_ERR_NON_FINITE);  // a coefficient
  auto shorter = b;                                         // a v2 header on a v1 payload
  shorter.resize(sec);
  write_u32_le(shorter.data() + header_offset::kPayloadSize, static_cast<std::uint32_t>(sec - kHeaderSize));
  fixtures::reseal(shorter);
  CHECK(blob_parse(shorter.data(), shorter.size(), *back) == IMUCAL_ERR_SIZE);
}

TEST_CASE("every blob committed under models/ still loads, without temperature terms",
          "[temperature][blob]") {
  for (const char* rel : {"models/xsens-mti-g-710-default.bin", "models/golden/format_v1_calibration.bin",
                          "models/golden/format_v1_network.bin", "models/golden/reference_model.bin"}) {
    INFO(rel);
    const auto b = file_bytes(rel);
    auto rt = std::make_unique<imucal::testing::TestRuntime>();
    REQUIRE(rt->load(b.data(), b.size()) == IMUCAL_OK);
    CHECK(rt->format_version() == 1);
    CHECK(rt->temperature() == nullptr);  // no terms: none in the arena
    // and a model without terms is still written as that very version-1 blob
    auto m = std::make_unique<Model>();
    REQUIRE(blob_parse(b.data(), b.size(), *m) == IMUCAL_OK);
    CHECK(fixtures::encode(*m) == b);
  }
  CHECK(fixtures::encode(fixtures::calibration_model()) ==
        file_bytes("models/golden/format_v1_calibration.bin"));
}

TEST_CASE("calibration JSON: the temperature keys round-trip; files without them have none",
          "[temperature][json]") {
  const host::Calibration cal = host::model_to_calibration(temperature_model());
  const nlohmann::json j = host::calibration_to_json(cal);
  REQUIRE(j.contains("temperature"));
  CHECK(j["temperature"]["degree"] == 3);
  CHECK(j["temperature"]["gyro"]["bias_per_c_n"].size() == 3);
  CHECK(j["temperature"]["gyro"]["bias_per_c_n"][0].size() == 3);
  const host::Calibration back = host::calibration_from_json(j, "t.json");
  CHECK(back.temperature.degree == 3);
  CHECK(back.temperature.t_ref == cal.temperature.t_ref);
  CHECK(back.temperature.t_max == cal.temperature.t_max);
  for (int i = 0; i < 3; ++i) {
    for (int n = 0; n < 3; ++n) {
      CHECK(back.temperature.accel_scale[i][n] == cal.temperature.accel_scale[i][n]);
      CHECK(back.temperature.gyro_bias[i][n] == cal.temperature.gyro_bias[i][n]);
    }
    CHECK(back.temperature.gyro_quad[i] == cal.temperature.gyro_quad[i]);
    CHECK(back.temperature.accel_quad[i] == cal.temperature.accel_quad[i]);
  }
  // a temperature object from before the quadratic key: no quadratic terms
  nlohmann::json noq = j;
  noq["temperature"]["gyro"].erase("scale_quadratic_per_unit");
  noq["temperature"]["accel"].erase("scale_quadratic_per_unit");
  const host::Calibration nq = host::calibration_from_json(noq, "noq.json");
  CHECK(nq.temperature.degree == 3);
  for (int i = 0; i < 3; ++i)
    CHECK((nq.temperature.gyro_quad[i] == 0.0 && nq.temperature.accel_quad[i] == 0.0));
  CHECK_FALSE(host::calibration_to_json(nq)["temperature"]["gyro"].contains("scale_quadratic_per_unit"));
  // the model JSON (what `imucal inspect` prints) carries the same object
  const nlohmann::json mj = host::model_to_json(temperature_model());
  CHECK(mj["temperature"] == j["temperature"]);

  nlohmann::json old = j;
  old.erase("temperature");
  CHECK(host::calibration_from_json(old, "old.json").temperature.degree == 0);
  CHECK_FALSE(
      host::calibration_to_json(host::calibration_from_json(old, "old.json")).contains("temperature"));

  nlohmann::json bad = j;
  bad["temperature"]["degree"] = 2;  // rows still have 3 entries
  CHECK_THROWS_WITH(host::calibration_from_json(bad, "bad.json"),
                    Catch::Contains("bad.json") && Catch::Contains("temperature.gyro.bias_per_c_n"));
  bad = j;
  bad["temperature"]["min_c"] = 50.0;
  CHECK_THROWS_WITH(host::calibration_from_json(bad, "bad.json"), Catch::Contains("temperature.min_c"));
  bad = j;
  bad["temperature"]["degree"] = 4;
  CHECK_THROWS_WITH(host::calibration_from_json(bad, "bad.json"), Catch::Contains("temperature.degree"));
}
