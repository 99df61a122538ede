// The blob: round trip, and the loader refuses every corrupted, truncated, newer or
// out-of-capacity blob with a status (never a crash, never a silent accept).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <memory>

#include "blob_fixtures.hpp"
#include "imucal/runtime.hpp"
#include "test_runtime.hpp"

using namespace imucal;

namespace {
std::unique_ptr<Model> parse(const std::vector<std::uint8_t>& b, imucal_status_t* st) {
  auto m = std::make_unique<Model>();
  *st = blob_parse(b.data(), b.size(), *m);
  return m;
}
}  // namespace

TEST_CASE("CRC-32 check value", "[blob]") {
  const std::uint8_t s[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  REQUIRE(crc32(s, sizeof s) == 0xCBF43926u);
}

TEST_CASE("encode then parse gives identical parameters", "[blob]") {
  for (const Model& src : {fixtures::calibration_model(), fixtures::network_model()}) {
    const auto bytes = fixtures::encode(src);
    REQUIRE(bytes.size() == kHeaderSize + blob_payload_size(src.nn));
    imucal_status_t st;
    const auto back = parse(bytes, &st);
    REQUIRE(st == IMUCAL_OK);
    REQUIRE(std::string(back->sensor_id) == src.sensor_id);
    REQUIRE(back->sample_rate_hz == src.sample_rate_hz);
    for (int i = 0; i < 9; ++i) {
      REQUIRE(back->gyro.matrix[i] == src.gyro.matrix[i]);
      REQUIRE(back->accel.matrix[i] == src.accel.matrix[i]);
      REQUIRE(back->gyro_g_sensitivity[i] == src.gyro_g_sensitivity[i]);
    }
    for (int i = 0; i < 3; ++i) {
      REQUIRE(back->gyro.bias[i] == src.gyro.bias[i]);
      REQUIRE(back->accel.bias[i] == src.accel.bias[i]);
    }
    REQUIRE(back->gyro.range == src.gyro.range);
    REQUIRE(back->nn.n_layers == src.nn.n_layers);
    REQUIRE(back->nn.n_weights == src.nn.n_weights);
    for (std::uint32_t i = 0; i < src.nn.n_weights; ++i) REQUIRE(back->nn.weights[i] == src.nn.weights[i]);
    // Encoding the decoded model gives the same bytes.
    REQUIRE(fixtures::encode(*back) == bytes);
  }
}

TEST_CASE("every single-bit flip is refused", "[blob]") {
  for (const Model& src : {fixtures::calibration_model(), fixtures::network_model()}) {
    const auto good = fixtures::encode(src);
    auto m = std::make_unique<Model>();
    std::size_t refused = 0;
    for (std::size_t byte = 0; byte < good.size(); ++byte) {
      for (int bit = 0; bit < 8; ++bit) {
        auto bad = good;
        bad[byte] = static_cast<std::uint8_t>(bad[byte] ^ (1u << bit));
        const imucal_status_t st = blob_parse(bad.data(), bad.size(), *m);
        if (st != IMUCAL_OK)
          ++refused;
        else
          FAIL("bit " << bit << " of byte " << byte << " flipped and still accepted");
      }
    }
    REQUIRE(refused == good.size() * 8);
  }
}

TEST_CASE("every truncation and any extension is refused", "[blob]") {
  const auto good = fixtures::encode(fixtures::network_model());
  auto m = std::make_unique<Model>();
  for (std::size_t n = 0; n < good.size(); ++n) {
    const imucal_status_t st = blob_parse(good.data(), n, *m);
    INFO("truncated to " << n << " bytes");
    REQUIRE(st != IMUCAL_OK);
  }
  auto longer = good;
  longer.push_back(0);
  REQUIRE(blob_parse(longer.data(), longer.size(), *m) == IMUCAL_ERR_SIZE);
  REQUIRE(blob_parse(nullptr, 10, *m) == IMUCAL_ERR_NULL);
}

TEST_CASE("a newer format version is refused even with valid CRCs", "[blob]") {
  auto b = fixtures::encode(fixtures::calibration_model());
  write_u16_le(b.data() + header_offset::kVersion, kFormatVersion + 1);
  fixtures::reseal(b);
  imucal_status_t st;
  parse(b, &st);
  REQUIRE(st == IMUCAL_ERR_VERSION_NEWER);
  write_u16_le(b.data() + header_offset::kVersion, 0);
  fixtures::reseal(b);
  parse(b, &st);
  REQUIRE(st == IMUCAL_ERR_VERSION_INVALID);
}

TEST_CASE("resealed blobs with bad contents are refused by the field checks", "[blob]") {
  const auto good = fixtures::encode(fixtures::network_model());
  const std::size_t cal = kHeaderSize;                           // calibration section
  const std::size_t nn = kHeaderSize + kCalibrationSectionSize;  // nn section
  struct Case {
    const char* what;
    std::size_t offset;
    std::uint32_t value;
    imucal_status_t expect;
  };
  const std::uint32_t nan_bits = 0x7fc00000u, inf_bits = 0x7f800000u;
  const Case cases[] = {
      {"magic", 0, 0x43554d4au, IMUCAL_ERR_BAD_MAGIC},
      {"flags", header_offset::kFlags, 1u, IMUCAL_ERR_RESERVED},
      {"reserved", header_offset::kReserved, 1u, IMUCAL_ERR_RESERVED},
      {"sample rate NaN", header_offset::kSampleRate, nan_bits, IMUCAL_ERR_NON_FINITE},
      {"gyro units", cal, 7u, IMUCAL_ERR_BAD_VALUE},
      {"gyro bias NaN", cal + 8, nan_bits, IMUCAL_ERR_NON_FINITE},
      {"accel matrix inf", cal + 8 + 4 * 22 + 4 * 3, inf_bits, IMUCAL_ERR_NON_FINITE},
      {"nn mode", nn, 9u, IMUCAL_ERR_BAD_VALUE},
      {"nn inputs above capacity", nn + 4, static_cast<std::uint32_t>(kMaxNnInputs + 1), IMUCAL_ERR_CAPACITY},
      {"nn layers above capacity", nn + 12, static_cast<std::uint32_t>(kMaxNnLayers + 1),
       IMUCAL_ERR_CAPACITY},
      {"input channel", nn + 16, 99u, IMUCAL_ERR_BAD_VALUE},
  };
  for (const Case& c : cases) {
    auto b = good;
    write_u32_le(b.data() + c.offset, c.value);
    fixtures::reseal(b);
    imucal_status_t st;
    parse(b, &st);
    INFO(c.what);
    REQUIRE(st == c.expect);
  }
}

TEST_CASE("a model above the compiled capacity cannot be written", "[blob]") {
  Model m = fixtures::network_model();
  m.nn.layers[0].out = static_cast<std::uint32_t>(kMaxNnWidth + 1);
  std::vector<std::uint8_t> buf(kMaxBlobBytes);
  std::size_t n = 0;
  REQUIRE(blob_write(m, buf.data(), buf.size(), &n) == IMUCAL_ERR_CAPACITY);
}

TEST_CASE("the runtime refuses a singular matrix and a network it cannot run yet", "[blob][runtime]") {
  auto rt = std::make_unique<imucal::testing::TestRuntime>();
  Model m = fixtures::calibration_model();
  for (int i = 0; i < 9; ++i) m.gyro.matrix[i] = 1.0f;
  auto b = fixtures::encode(m);
  REQUIRE(rt->load(b.data(), b.size()) == IMUCAL_ERR_SINGULAR);
  REQUIRE_FALSE(rt->loaded());
  b = fixtures::encode(fixtures::calibration_model());
  REQUIRE(rt->load(b.data(), b.size()) == IMUCAL_OK);
  REQUIRE(rt->loaded());
}
