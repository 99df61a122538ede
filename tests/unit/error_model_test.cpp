// Eq. 2.11-2.14: forward then inverse is the identity, for double and float, with and without
// g-sensitivity; the inverse refuses singular matrices.
#include <catch2/catch.hpp>

#include <random>

#include "fitter_params.hpp"
#include "imucal/correction.hpp"
#include "imucal/error_model.hpp"

using namespace imucal;

TEST_CASE("forward then inverse is identity (double)", "[error_model]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    double m[9], b[3], g[9], x[3], f[3];
    for (int i = 0; i < 9; ++i) m[i] = (i % 4 == 0 ? 1.0 : 0.0) + 0.02 * u(rng);
    for (int i = 0; i < 9; ++i) g[i] = 1e-4 * u(rng);
    for (int i = 0; i < 3; ++i) {
      b[i] = 0.1 * u(rng);
      x[i] = 5.0 * u(rng);
      f[i] = 9.8 * u(rng);
    }
    double y[3], m_inv[9], back[3];
    sensor_forward(m, b, x, y, g, f);
    REQUIRE(mat3_inverse(m, m_inv, 1e-12));
    sensor_inverse(m_inv, b, y, back, g, f);
    for (int i = 0; i < 3; ++i) REQUIRE(back[i] == Approx(x[i]).margin(1e-12));
  }
}

TEST_CASE("fitter parameterisation: zeros are identity and match the matrix form", "[error_model]") {
  double p[kSensorParams] = {};
  const double x[3] = {1.0, -2.0, 3.0};
  double y[3];
  sensor_forward_params(p, x, y);
  for (int i = 0; i < 3; ++i) REQUIRE(y[i] == x[i]);
  for (std::size_t i = 0; i < kSensorParams; ++i) p[i] = 0.001 * static_cast<double>(i + 1);
  double m[9], y2[3];
  params_to_matrix(p, m);
  sensor_forward_params(p, x, y);
  sensor_forward(m, p + 9, x, y2);
  for (int i = 0; i < 3; ++i) REQUIRE(y[i] == Approx(y2[i]).epsilon(1e-15));
}

TEST_CASE("singular matrices are refused", "[error_model]") {
  const double m[9] = {1, 2, 3, 2, 4, 6, 0, 0, 1};
  double inv[9];
  REQUIRE_FALSE(mat3_inverse(m, inv, 1e-12));
}

TEST_CASE("float correction agrees with double to float rounding", "[error_model]") {
  const double am[9] = {1.01, 0.0008, -0.0005, -0.0006, 0.99, 0.0007, 0.0004, -0.0009, 1.01};
  const double gm[9] = {1.0015, 0.0008, -0.0005, -0.0006, 0.9985, 0.0007, 0.0004, -0.0009, 1.0015};
  const double ab[3] = {0.049, -0.049, 0.049};
  const double gb[3] = {0.0034, -0.0034, 0.0034};
  const double gs[9] = {};
  CorrectionParams<double> pd{};
  CorrectionParams<float> pf{};
  REQUIRE(make_correction_params(am, ab, gm, gb, gs, pd));
  REQUIRE(make_correction_params(am, ab, gm, gb, gs, pf));
  const double gin[3] = {0.5, -1.0, 0.25};
  const double ain[3] = {0.1, 9.8, -0.3};
  double go[3], ao[3];
  correct_classical(pd, gin, ain, go, ao);
  const float gin_f[3] = {0.5f, -1.0f, 0.25f};
  const float ain_f[3] = {0.1f, 9.8f, -0.3f};
  float gof[3], aof[3];
  correct_classical(pf, gin_f, ain_f, gof, aof);
  for (int i = 0; i < 3; ++i) {
    REQUIRE(static_cast<double>(gof[i]) == Approx(go[i]).margin(1e-6));
    REQUIRE(static_cast<double>(aof[i]) == Approx(ao[i]).margin(1e-5));
  }
}

TEST_CASE("forward_classical then correct_classical is identity, with g-sensitivity", "[error_model]") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    ClassicalModel<double> m{};
    for (int i = 0; i < 9; ++i) {
      m.accel_matrix[i] = (i % 4 == 0 ? 1.0 : 0.0) + 0.02 * u(rng);
      m.gyro_matrix[i] = (i % 4 == 0 ? 1.0 : 0.0) + 0.002 * u(rng);
      m.gyro_g_sens[i] = 1e-4 * u(rng);
    }
    m.use_g_sens = true;
    double w[3], f[3];
    for (int i = 0; i < 3; ++i) {
      m.accel_bias[i] = 0.1 * u(rng);
      m.gyro_bias[i] = 0.01 * u(rng);
      w[i] = 5.0 * u(rng);
      f[i] = 9.8 * u(rng);
    }
    CorrectionParams<double> p{};
    REQUIRE(make_correction_params(m, p));
    REQUIRE(p.use_g_sens);
    double gm[3], am[3], gb[3], ab[3];
    forward_classical(m, w, f, gm, am);
    correct_classical(p, gm, am, gb, ab);
    for (int i = 0; i < 3; ++i) {
      REQUIRE(gb[i] == Approx(w[i]).margin(1e-12));
      REQUIRE(ab[i] == Approx(f[i]).margin(1e-12));
    }
  }
}
