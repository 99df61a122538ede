// A runtime with a network (LSTM + dense) never allocates in load(), correct() or reset(): a
// counting global operator new, as runtime_no_alloc_test does for the calibration-only path.
#include <catch2/catch.hpp>

#include <cmath>

#include "blob_fixtures.hpp"
#include "counting_new.hpp"
#include "imucal/runtime.hpp"
#include "test_runtime.hpp"

static imucal::testing::TestRuntime g_runtime;

TEST_CASE("a network runtime does not allocate", "[nn][runtime][memory]") {
  const auto blob = fixtures::encode(fixtures::network_model());
  REQUIRE(!blob.empty());
  const long before = g_allocations.load();
  REQUIRE(g_runtime.load(blob.data(), blob.size()) == IMUCAL_OK);
  imucal::CorrectedSample out{};
  float acc = 0;
  for (int k = 0; k < 20000; ++k) {
    const float x = 0.001f * static_cast<float>(k % 1000);
    const imucal::ImuSample s{{x, -x, 0.5f * x}, {x, 9.8f - x, -x}, 22.0f};
    g_runtime.correct(s, out);
    acc += out.gyro[0];
    if (k % 5000 == 0) g_runtime.reset();
  }
  REQUIRE(g_allocations.load() == before);
  REQUIRE(std::isfinite(acc));
}
