// The target runtime's per-sample path: Eq. 2.13/2.14 against the host's double-precision
// correction, flags for non-finite and saturated input, and no state change from a bad sample.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <memory>
#include <random>

#include <Eigen/Dense>

#include "blob_fixtures.hpp"
#include "imucal/imucal_runtime.h"
#include "imucal/runtime.hpp"
#include "model/calibration.hpp"
#include "model/classical_params.hpp"
#include "test_runtime.hpp"

using namespace imucal;

namespace {
std::unique_ptr<imucal::testing::TestRuntime> loaded(const Model& m) {
  auto rt = std::make_unique<imucal::testing::TestRuntime>();
  const auto b = fixtures::encode(m);
  REQUIRE(rt->load(b.data(), b.size()) == IMUCAL_OK);
  return rt;
}
}  // namespace

TEST_CASE("float runtime matches the double-precision host correction", "[runtime]") {
  const Model m = fixtures::calibration_model();
  auto rt = loaded(m);
  const host::Calibration cal = host::model_to_calibration(m);
  const CorrectionParams<double> host_cal = host::correction_params(cal);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> g(-5.0f, 5.0f), a(-20.0f, 20.0f);
  double worst_g = 0, worst_a = 0;
  for (int k = 0; k < 10000; ++k) {
    ImuSample s{{g(rng), g(rng), g(rng)}, {a(rng), a(rng), a(rng)}, 22.0f};
    CorrectedSample out{};
    REQUIRE(rt->correct(s, out) == IMUCAL_SAMPLE_OK);
    const Eigen::Vector3d gm(s.gyro[0], s.gyro[1], s.gyro[2]);
    const Eigen::Vector3d am(s.accel[0], s.accel[1], s.accel[2]);
    Eigen::Vector3d gt, at;
    correct_classical(host_cal, gm.data(), am.data(), gt.data(), at.data());
    for (int i = 0; i < 3; ++i) {
      worst_g =
          std::max(worst_g, std::abs(static_cast<double>(out.gyro[i]) - gt(i)) / (1.0 + std::abs(gt(i))));
      worst_a =
          std::max(worst_a, std::abs(static_cast<double>(out.accel[i]) - at(i)) / (1.0 + std::abs(at(i))));
    }
  }
  // float32 epsilon is 1.19e-7; a 3x3 product and a subtraction stay within a few of them.
  CHECK(worst_g < 6e-7);
  CHECK(worst_a < 6e-7);
}

TEST_CASE("non-finite input is flagged, gives NaN, and changes nothing", "[runtime]") {
  auto rt = loaded(fixtures::calibration_model());
  const ImuSample good{{0.1f, -0.2f, 0.3f}, {0.5f, -0.4f, 9.8f}, 22.0f};
  CorrectedSample ref{}, out{};
  REQUIRE(rt->correct(good, ref) == IMUCAL_SAMPLE_OK);
  ImuSample bad = good;
  bad.gyro[1] = std::numeric_limits<float>::quiet_NaN();
  REQUIRE(rt->correct(bad, out) == IMUCAL_SAMPLE_GYRO_NON_FINITE);
  REQUIRE(std::isnan(out.gyro[0]));
  REQUIRE(out.accel[2] == ref.accel[2]);
  bad = good;
  bad.accel[0] = std::numeric_limits<float>::infinity();
  REQUIRE(rt->correct(bad, out) == IMUCAL_SAMPLE_ACCEL_NON_FINITE);
  REQUIRE(std::isnan(out.accel[1]));
  REQUIRE(out.gyro[0] == ref.gyro[0]);  // no g-sensitivity: the gyro does not need the accel
  REQUIRE(rt->correct(good, out) == IMUCAL_SAMPLE_OK);
  for (int i = 0; i < 3; ++i) {
    REQUIRE(out.gyro[i] == ref.gyro[i]);
    REQUIRE(out.accel[i] == ref.accel[i]);
  }
}

TEST_CASE("saturated input is corrected and flagged", "[runtime]") {
  auto rt = loaded(fixtures::calibration_model());
  CorrectedSample out{};
  ImuSample s{{7.853982f, 0, 0}, {0, 0, 9.8f}, 22.0f};
  REQUIRE(rt->correct(s, out) == IMUCAL_SAMPLE_GYRO_SATURATED);
  REQUIRE(std::isfinite(out.gyro[0]));
  s = ImuSample{{0, 0, 0}, {0, -50.0f, 0}, 22.0f};
  REQUIRE(rt->correct(s, out) == IMUCAL_SAMPLE_ACCEL_SATURATED);
}

TEST_CASE("an unloaded runtime flags every sample", "[runtime]") {
  auto rt = std::make_unique<imucal::testing::TestRuntime>();
  CorrectedSample out{};
  REQUIRE(rt->correct(ImuSample{{0, 0, 0}, {0, 0, 0}, 0}, out) == IMUCAL_SAMPLE_NOT_LOADED);
  REQUIRE(std::isnan(out.gyro[0]));
  auto b = fixtures::encode(fixtures::calibration_model());
  b[100] ^= 1;
  REQUIRE(rt->load(b.data(), b.size()) == IMUCAL_ERR_PAYLOAD_CRC);
  REQUIRE(rt->correct(ImuSample{{0, 0, 0}, {0, 0, 0}, 0}, out) == IMUCAL_SAMPLE_NOT_LOADED);
}

TEST_CASE("the C API gives the same results as the C++ API", "[runtime]") {
  const Model m = fixtures::calibration_model();
  auto rt = loaded(m);
  const auto b = fixtures::encode(m);
  auto c_rt = std::make_unique<imucal_runtime_t>();
  imucal_runtime_init(c_rt.get());
  REQUIRE(imucal_runtime_size() <= IMUCAL_RUNTIME_STORAGE_BYTES);
  REQUIRE(imucal_load(c_rt.get(), b.data(), b.size()) == IMUCAL_OK);
  const float gin[3] = {0.3f, -1.2f, 2.0f}, ain[3] = {1.0f, -9.0f, 3.0f};
  float gout[3], aout[3];
  REQUIRE(imucal_correct(c_rt.get(), gin, ain, 22.0f, gout, aout) == 0u);
  CorrectedSample out{};
  rt->correct(ImuSample{{gin[0], gin[1], gin[2]}, {ain[0], ain[1], ain[2]}, 22.0f}, out);
  for (int i = 0; i < 3; ++i) {
    REQUIRE(gout[i] == out.gyro[i]);
    REQUIRE(aout[i] == out.accel[i]);
  }
}
