// The runtime never allocates: load() and correct() run with a global operator new that counts
// (and malloc is not reachable from target/ at all: the firmware link proves that). The object's
// size is the whole memory budget (a static_assert in runtime_c.cpp keeps it within the C API's
// storage).
#include <catch2/catch.hpp>

#include "blob_fixtures.hpp"
#include "counting_new.hpp"
#include "imucal/imucal_runtime.h"
#include "imucal/runtime.hpp"
#include "test_runtime.hpp"

static imucal::testing::TestRuntime g_runtime;  // caller-owned static storage, as on a device

TEST_CASE("load and correct do not allocate", "[runtime][memory]") {
  const auto blob = fixtures::encode(fixtures::calibration_model());
  const long before = g_allocations.load();
  REQUIRE(g_runtime.load(blob.data(), blob.size()) == IMUCAL_OK);
  imucal::CorrectedSample out{};
  float acc = 0;
  for (int k = 0; k < 100000; ++k) {
    const float x = 0.001f * static_cast<float>(k % 1000);
    const imucal::ImuSample s{{x, -x, 0.5f * x}, {x, 9.8f - x, -x}, 22.0f};
    g_runtime.correct(s, out);
    acc += out.gyro[0];
  }
  g_runtime.reset();
  REQUIRE(g_allocations.load() == before);
  REQUIRE(acc != 0.0f);
}
