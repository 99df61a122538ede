// Memory sized by the blob (runtime.hpp, target/src/runtime_arena.hpp) and the boot-check API
// (imucal_runtime.h): what a blob needs is known before loading (required_bytes) and is what it
// uses after (arena_used_bytes); a classical blob needs no arena, a temperature one its 184-byte
// terms, a network its weights plus a plan and a state that stay within 1 KiB for the reference
// model; a smaller arena is refused; the thesis-size networks (width 60-100, beyond the 32 of the
// fixed-capacity runtime before) load and give, bit for bit, the fixed-capacity float path of the
// same preparation (prepared_network.hpp); the getters report the blob, bind() refuses another
// sensor, and every status keeps its name.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "../../target/src/runtime_arena.hpp"
#include "blob_fixtures.hpp"
#include "imucal/crc32.hpp"
#include "imucal/imucal_runtime.h"
#include "imucal/runtime.hpp"
#include "prepared_network.hpp"

using namespace imucal;

namespace {

std::vector<std::uint8_t> file_bytes(const std::string& rel) {
  std::ifstream f(std::string(IMUCAL_SOURCE_DIR) + "/" + rel, std::ios::binary);
  REQUIRE(f.good());
  return std::vector<std::uint8_t>((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

// A runtime on an arena of exactly `bytes` (heap, aligned as the runtime wants).
struct Sized {
  std::vector<std::max_align_t> arena;
  std::unique_ptr<Runtime> rt;
  explicit Sized(std::size_t bytes)
      : arena(bytes / sizeof(std::max_align_t) + 1), rt(std::make_unique<Runtime>(arena.data(), bytes)) {}
};

Model temperature_model() {
  Model m = fixtures::calibration_model();
  m.temperature.degree = 1;
  m.temperature.t_ref = 25.0f;
  m.temperature.t_min = -10.0f;
  m.temperature.t_max = 60.0f;
  m.temperature.gyro_bias[0][0] = 1e-4f;
  m.temperature.accel_scale[2][0] = -2e-5f;
  return m;
}

// A thesis-size network on the fixture calibration: deterministic small weights.
std::unique_ptr<Model> thesis_model(const std::vector<NnLayerDesc>& layers) {
  auto m = std::make_unique<Model>(fixtures::calibration_model());
  NnSection& nn = m->nn;
  nn.mode = NnMode::kResidual;
  nn.n_inputs = 7;
  nn.n_outputs = 6;
  nn.n_layers = static_cast<std::uint32_t>(layers.size());
  for (std::uint32_t k = 0; k < 7; ++k) {
    nn.input_channel[k] = static_cast<Channel>(k);
    nn.input_mean[k] = k == 6 ? 25.0f : 0.0f;
    nn.input_std[k] = k < 3 ? 1.0f : 9.81f;
  }
  for (std::uint32_t o = 0; o < 6; ++o) {
    nn.output_channel[o] = static_cast<Channel>(o);
    nn.output_std[o] = 1e-3f;
  }
  std::mt19937 rng(60);
  std::uniform_real_distribution<float> u(-0.2f, 0.2f);
  std::uint32_t used = 0;
  for (std::size_t l = 0; l < layers.size(); ++l) {
    nn.layers[l] = layers[l];
    nn.layers[l].weight_offset = used;
    const auto n =
        static_cast<std::uint32_t>(layer_weight_count(layers[l].type, layers[l].in, layers[l].out));
    for (std::uint32_t i = 0; i < n; ++i) nn.weights[used + i] = u(rng);
    used += n;
  }
  nn.n_weights = used;
  return m;
}

}  // namespace

TEST_CASE("a classical blob needs no arena; temperature terms need theirs", "[runtime][memory]") {
  const auto plain = fixtures::encode(fixtures::calibration_model());
  std::size_t need = 99;
  REQUIRE(Runtime::required_bytes(plain.data(), plain.size(), &need) == IMUCAL_OK);
  CHECK(need == 0);
  auto rt = std::make_unique<Runtime>();  // no arena
  REQUIRE(rt->load(plain.data(), plain.size()) == IMUCAL_OK);
  CHECK(rt->arena_used_bytes() == 0);
  CHECK(sizeof(Runtime) <= 512);
  CHECK(sizeof(imucal_runtime_t) <= 512 + 64);  // x86-64 pointers; 408 B on the M4F (budgets.txt)

  const auto temp = fixtures::encode(temperature_model());
  REQUIRE(Runtime::required_bytes(temp.data(), temp.size(), &need) == IMUCAL_OK);
  CHECK(need == detail::align_up(sizeof(TemperatureTerms<float>)));
  CHECK(rt->load(temp.data(), temp.size()) == IMUCAL_ERR_ARENA);
  CHECK(!rt->loaded());
  Sized small(need - 1), exact(need);
  CHECK(small.rt->load(temp.data(), temp.size()) == IMUCAL_ERR_ARENA);
  REQUIRE(exact.rt->load(temp.data(), temp.size()) == IMUCAL_OK);
  CHECK(exact.rt->arena_used_bytes() == need);
  REQUIRE(exact.rt->temperature() != nullptr);
  CHECK(exact.rt->temperature()->degree == 1);
  // the C API's inline arena holds any classical blob's
  imucal_runtime_t c;
  imucal_runtime_init(&c);
  REQUIRE(imucal_load(&c, temp.data(), temp.size()) == IMUCAL_OK);
  CHECK(imucal_arena_used_bytes(&c) == need);
}

TEST_CASE("the reference model: weights plus less than 1 KiB; the arena it asks for is the one it uses",
          "[runtime][memory]") {
  const auto blob = file_bytes("models/golden/reference_model.bin");
  std::size_t need = 0;
  REQUIRE(Runtime::required_bytes(blob.data(), blob.size(), &need) == IMUCAL_OK);
  auto m = std::make_unique<Model>();
  REQUIRE(blob_parse(blob.data(), blob.size(), *m) == IMUCAL_OK);
  const std::size_t weights = 4 * static_cast<std::size_t>(m->nn.n_weights);
  REQUIRE(weights == 6348);
  INFO("arena " << need << " object " << sizeof(Runtime));
  CHECK(need > weights);
  CHECK(need - weights + sizeof(Runtime) <= 1024 + (sizeof(void*) > 4 ? 160 : 0));  // M4F: 988
  Sized small(need - 4), exact(need);
  CHECK(small.rt->load(blob.data(), blob.size()) == IMUCAL_ERR_ARENA);
  REQUIRE(exact.rt->load(blob.data(), blob.size()) == IMUCAL_OK);
  CHECK(exact.rt->arena_used_bytes() == need);
  CHECK(exact.rt->has_network());
  // misaligned arena pointers are rounded up inside
  std::vector<std::max_align_t> raw(need / sizeof(std::max_align_t) + 2);
  Runtime off(reinterpret_cast<unsigned char*>(raw.data()) + 1, need + 16);
  REQUIRE(off.load(blob.data(), blob.size()) == IMUCAL_OK);
}

TEST_CASE("thesis-size networks load by configuration and match the fixed-capacity path bit for bit",
          "[runtime][memory][nn]") {
  using L = NnLayerDesc;
  const std::vector<std::vector<L>> nets = {
      {{LayerType::kDense, 7, 60, Activation::kTanh, 0}, {LayerType::kDense, 60, 6, Activation::kNone, 0}},
      {{LayerType::kDense, 7, 100, Activation::kTanh, 0}, {LayerType::kDense, 100, 6, Activation::kNone, 0}},
      {{LayerType::kLstm, 7, 60, Activation::kNone, 0},
       {LayerType::kDense, 60, 60, Activation::kTanh, 0},
       {LayerType::kDense, 60, 6, Activation::kNone, 0}}};
  for (const auto& layers : nets) {
    const auto m = thesis_model(layers);
    const auto blob = fixtures::encode(*m);
    std::size_t need = 0;
    REQUIRE(Runtime::required_bytes(blob.data(), blob.size(), &need) == IMUCAL_OK);
    INFO("layers " << layers.size() << " width " << layers[0].out << " arena " << need);
    CHECK(need <= kMaxArenaBytes);
    Sized s(need);
    REQUIRE(s.rt->load(blob.data(), blob.size()) == IMUCAL_OK);
    CHECK(s.rt->arena_used_bytes() == need);
    imucal::testing::PreparedFloat ref(blob);
    REQUIRE(ref.status == IMUCAL_OK);
    std::mt19937 rng(7);
    std::normal_distribution<float> n(0.0f, 1.0f);
    for (int i = 0; i < 300; ++i) {
      ImuSample in{{n(rng), n(rng), n(rng)}, {n(rng), n(rng), 9.8f + n(rng)}, 25.0f + n(rng)};
      if (i % 50 == 7) in.gyro[1] = std::nanf("");
      CorrectedSample a{}, b{};
      const std::uint32_t fa = s.rt->correct(in, a);
      const std::uint32_t fb = ref.step<nn::TargetActivations>(in, b);
      REQUIRE(fa == fb);
      for (int k = 0; k < 3; ++k) {
        REQUIRE(std::memcmp(&a.gyro[k], &b.gyro[k], sizeof(float)) == 0);
        REQUIRE(std::memcmp(&a.accel[k], &b.accel[k], sizeof(float)) == 0);
      }
    }
  }
}

TEST_CASE("arena_layout stays within kMaxArenaBytes at the compiled capacity", "[runtime][memory]") {
  ModelSpec spec;
  spec.temperature_degree = 3;
  spec.nn.mode = NnMode::kResidual;
  spec.nn.n_inputs = static_cast<std::uint32_t>(kMaxNnInputs);
  spec.nn.n_outputs = static_cast<std::uint32_t>(kMaxNnOutputs);
  spec.nn.n_layers = static_cast<std::uint32_t>(kMaxNnLayers);
  for (std::size_t l = 0; l < kMaxNnLayers; ++l) {
    spec.nn.layers[l] = {LayerType::kLstm, static_cast<std::uint32_t>(kMaxNnWidth),
                         static_cast<std::uint32_t>(kMaxNnWidth), Activation::kNone, 0};
  }
  spec.nn.n_weights = static_cast<std::uint32_t>(kMaxNnWeights);
  CHECK(detail::arena_layout(spec).total <= kMaxArenaBytes);
}

TEST_CASE("boot-check getters and bind through the C API and the C++ API", "[runtime][c_api]") {
  Model m = fixtures::network_model();
  m.gyro.units = static_cast<std::uint32_t>(GyroUnits::kCounts);
  m.accel.units = static_cast<std::uint32_t>(AccelUnits::kCounts);
  const auto blob = fixtures::encode(m);
  std::size_t need = 0;
  REQUIRE(imucal_required_bytes(blob.data(), blob.size(), &need) == IMUCAL_OK);
  CHECK(imucal_required_bytes(blob.data(), blob.size(), nullptr) == IMUCAL_ERR_NULL);
  std::vector<std::max_align_t> arena(need / sizeof(std::max_align_t) + 1);
  imucal_runtime_t rt;
  imucal_runtime_init_arena(&rt, arena.data(), need);
  CHECK(std::string(imucal_sensor_id(&rt)).empty());
  CHECK(imucal_units(&rt) == IMUCAL_UNITS_NONE);
  CHECK(imucal_bind(&rt, "xsens-mti-g-710") == IMUCAL_ERR_NOT_LOADED);
  REQUIRE(imucal_load(&rt, blob.data(), blob.size()) == IMUCAL_OK);
  CHECK(std::string(imucal_sensor_id(&rt)) == "xsens-mti-g-710");
  CHECK(imucal_sample_rate_hz(&rt) == 200.0f);
  CHECK(imucal_units(&rt) == IMUCAL_UNITS_COUNTS);
  CHECK(imucal_gyro_units(&rt) == 2u);
  CHECK(imucal_has_network(&rt) == 1);
  CHECK(imucal_format_version(&rt) == 1u);
  CHECK(imucal_blob_crc(&rt) == crc32(blob.data(), blob.size()));
  CHECK(imucal_arena_bytes(&rt) == need);
  CHECK(imucal_arena_used_bytes(&rt) == need);
  CHECK(imucal_bind(&rt, nullptr) == IMUCAL_ERR_NULL);
  CHECK(imucal_bind(&rt, "xsens-mti-g-710") == IMUCAL_OK);
  for (const char* other : {"xsens-mti-g-71", "xsens-mti-g-7100", "XSENS-MTI-G-710", ""}) {
    INFO(other);
    REQUIRE(imucal_load(&rt, blob.data(), blob.size()) == IMUCAL_OK);
    CHECK(imucal_bind(&rt, other) == IMUCAL_ERR_SENSOR_MISMATCH);
    const float g[3] = {0, 0, 0}, a[3] = {0, 0, 9.8f};
    float go[3], ao[3];
    CHECK(imucal_correct(&rt, g, a, 25.0f, go, ao) == IMUCAL_SAMPLE_NOT_LOADED);
    CHECK(std::isnan(go[0]));
    CHECK(imucal_has_network(&rt) == 0);
    CHECK(std::string(imucal_sensor_id(&rt)).empty());
  }
  // the C++ equivalents
  Runtime cpp(arena.data(), need);
  REQUIRE(cpp.load(blob.data(), blob.size()) == IMUCAL_OK);
  CHECK(std::string(cpp.sensor_id()) == "xsens-mti-g-710");
  CHECK(cpp.gyro_units() == GyroUnits::kCounts);
  CHECK(cpp.accel_units() == AccelUnits::kCounts);
  CHECK(cpp.format_version() == 1u);
  CHECK(cpp.bind("imu-b") == IMUCAL_ERR_SENSOR_MISMATCH);
  CHECK(!cpp.loaded());
}

TEST_CASE("every status keeps its name", "[status]") {
  const char* const names[] = {"ok",
                               "null argument",
                               "truncated blob",
                               "bad magic (not an imucal blob)",
                               "format version newer than this runtime",
                               "invalid format version",
                               "header size does not match the format version",
                               "header CRC mismatch",
                               "payload CRC mismatch",
                               "size does not match the header or the dimensions",
                               "reserved field is not zero",
                               "sensor id is not NUL-terminated printable ASCII",
                               "non-finite number",
                               "calibration matrix is singular",
                               "dimensions exceed the compiled capacity",
                               "value out of its domain",
                               "feature not supported by this runtime",
                               "no model loaded",
                               "blob is for another sensor id",
                               "arena smaller than the blob needs"};
  for (int s = 0; s < static_cast<int>(sizeof names / sizeof names[0]); ++s) {
    INFO("status " << s);
    CHECK(std::string(imucal_status_name(static_cast<imucal_status_t>(s))) == names[s]);
  }
  CHECK(IMUCAL_ERR_SENSOR_MISMATCH == 18);
  CHECK(IMUCAL_ERR_ARENA == 19);
  // Values a C caller may pass beyond the enumerators (run under UBSan: no enum load of them).
  CHECK(std::string(imucal_status_name(static_cast<imucal_status_t>(20))) == "unknown status");
  CHECK(std::string(imucal_status_name(static_cast<imucal_status_t>(99))) == "unknown status");
}
