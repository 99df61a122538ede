// The target runtime with a network: reset() restores the initial state, a non-finite sample
// (gyro, accel, or temp when the network reads it) is skipped and leaves the LSTM state untouched,
// a saturated sample does not advance it, blobs above the compiled capacity are refused at load,
// the C API runs networks like the C++ API, and deeper networks (an LSTM after an LSTM or after a
// dense layer: the input copied into the slot before h) give the row-major kernels' bits.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <vector>

#include "blob_fixtures.hpp"
#include "imucal/byte_io.hpp"
#include "imucal/imucal_runtime.h"
#include "imucal/runtime.hpp"
#include "prepared_network.hpp"
#include "test_runtime.hpp"

using namespace imucal;

namespace {

const float kNan = std::numeric_limits<float>::quiet_NaN();

// fixtures::network_model() (residual, gx..az -> LSTM 6->4 -> dense 4->3 -> gx gy gz) with
// weights large enough that the state matters, optionally reading temp too.
Model net_model(bool with_temp) {
  Model m = fixtures::network_model();
  NnSection& nn = m.nn;
  for (std::uint32_t i = 0; i < nn.n_weights; ++i)
    nn.weights[i] = 0.3f * std::sin(1.7f * static_cast<float>(i));
  for (std::uint32_t o = 0; o < 3; ++o) nn.output_std[o] = 0.5f;
  if (with_temp) nn.input_channel[5] = Channel::kTemp;
  return m;
}

std::unique_ptr<imucal::testing::TestRuntime> load(const Model& m) {
  auto rt = std::make_unique<imucal::testing::TestRuntime>();
  const auto b = fixtures::encode(m);
  REQUIRE(!b.empty());
  REQUIRE(rt->load(b.data(), b.size()) == IMUCAL_OK);
  return rt;
}

ImuSample sample(int n) {
  const float t = 0.01f * static_cast<float>(n);
  return ImuSample{{std::sin(t), 0.5f * std::cos(1.3f * t), 0.2f + 0.1f * t},
                   {0.3f * std::sin(0.7f * t), -0.2f, 9.8f + 0.1f * std::cos(t)},
                   22.0f + t};
}

bool same(const CorrectedSample& a, const CorrectedSample& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::size_t layer0_offset(const Model& m) {  // the first layer's u32 type field in the blob
  return kHeaderSize + kCalibrationSectionSize + kNnSectionFixedSize + 12u * m.nn.n_inputs +
         12u * m.nn.n_outputs;
}

}  // namespace

TEST_CASE("a network model loads and its state matters", "[nn][runtime]") {
  auto rt = load(net_model(false));
  CorrectedSample first{}, out{};
  REQUIRE(rt->correct(sample(0), first) == IMUCAL_SAMPLE_OK);
  REQUIRE(rt->correct(sample(0), out) == IMUCAL_SAMPLE_OK);
  CHECK_FALSE(same(first, out));          // same input, different state: different output
  CHECK(out.accel[0] == first.accel[0]);  // accel is not a network output (residual on gyro)
}

TEST_CASE("reset() restores the initial state", "[nn][runtime]") {
  auto rt = load(net_model(false));
  std::vector<CorrectedSample> a(300), b(300);
  for (int n = 0; n < 300; ++n) rt->correct(sample(n), a[n]);
  rt->reset();
  for (int n = 0; n < 300; ++n) rt->correct(sample(n), b[n]);
  for (int n = 0; n < 300; ++n) REQUIRE(same(a[n], b[n]));
  // A fresh runtime starts from the same state as a reset one.
  auto fresh = load(net_model(false));
  CorrectedSample c{};
  fresh->correct(sample(0), c);
  REQUIRE(same(c, a[0]));
}

TEST_CASE("a non-finite sample skips the network and leaves its state untouched", "[nn][runtime]") {
  for (bool with_temp : {false, true}) {
    INFO("network reads temp: " << with_temp);
    auto clean = load(net_model(with_temp));
    auto dirty = load(net_model(with_temp));
    for (int n = 0; n < 400; ++n) {
      CorrectedSample a{}, b{};
      const ImuSample s = sample(n);
      if (n % 50 == 25) {  // an extra bad sample into `dirty` only
        ImuSample bad = s;
        std::uint32_t expect = 0;
        switch ((n / 50) % 4) {
          case 0:
            bad.gyro[1] = kNan;
            expect = IMUCAL_SAMPLE_GYRO_NON_FINITE;
            break;
          case 1:
            bad.accel[2] = std::numeric_limits<float>::infinity();
            expect = IMUCAL_SAMPLE_ACCEL_NON_FINITE;
            break;
          case 2:
            bad.temp = kNan;
            expect = with_temp ? IMUCAL_SAMPLE_TEMP_NON_FINITE : 0u;
            break;
          default:
            bad.gyro[0] = -std::numeric_limits<float>::infinity();
            bad.temp = kNan;
            expect = IMUCAL_SAMPLE_GYRO_NON_FINITE | (with_temp ? IMUCAL_SAMPLE_TEMP_NON_FINITE : 0u);
        }
        if (expect == 0) continue;  // temp NaN but the network ignores temp: a normal sample
        CorrectedSample o{};
        REQUIRE(dirty->correct(bad, o) == expect);
        for (int k = 0; k < 3; ++k) REQUIRE(std::isnan(o.gyro[k]));  // the network's outputs
        if (expect == IMUCAL_SAMPLE_TEMP_NON_FINITE) {
          CorrectedSample ref{};
          auto probe = load(net_model(with_temp));
          probe->correct(s, ref);
          REQUIRE(o.accel[0] == ref.accel[0]);  // not a network output: corrected as usual
        }
      }
      REQUIRE(clean->correct(s, a) == IMUCAL_SAMPLE_OK);
      REQUIRE(dirty->correct(s, b) == IMUCAL_SAMPLE_OK);
      REQUIRE(same(a, b));
    }
  }
  SECTION("temp NaN is not a flag when the network does not read temp") {
    auto rt = load(net_model(false));
    ImuSample s = sample(3);
    s.temp = kNan;
    CorrectedSample o{};
    REQUIRE(rt->correct(s, o) == IMUCAL_SAMPLE_OK);
    REQUIRE(std::isfinite(o.gyro[0]));
  }
}

TEST_CASE("a saturated sample is corrected by the network but does not advance its state", "[nn][runtime]") {
  auto a = load(net_model(false));
  auto b = load(net_model(false));
  for (int n = 0; n < 100; ++n) {
    CorrectedSample x{}, y{};
    if (n == 40) {
      ImuSample sat = sample(n);
      sat.gyro[0] = 8.0f;  // fixture gyro range 7.853982
      CorrectedSample o{};
      REQUIRE(b->correct(sat, o) == IMUCAL_SAMPLE_GYRO_SATURATED);
      for (int k = 0; k < 3; ++k) REQUIRE(std::isfinite(o.gyro[k]));
    }
    a->correct(sample(n), x);
    b->correct(sample(n), y);
    REQUIRE(same(x, y));
  }
}

TEST_CASE("blobs above the compiled capacity are refused at load", "[nn][runtime][capacity]") {
  const Model m = fixtures::network_model();
  const auto good = fixtures::encode(m);
  auto rt = std::make_unique<imucal::testing::TestRuntime>();
  REQUIRE(rt->load(good.data(), good.size()) == IMUCAL_OK);
  const std::size_t nn0 = kHeaderSize + kCalibrationSectionSize;
  const std::size_t l0 = layer0_offset(m);
  struct Case {
    const char* what;
    std::size_t offset;
    std::uint32_t value;
  };
  const Case cases[] = {
      {"LSTM hidden size above kMaxNnWidth", l0 + 8, static_cast<std::uint32_t>(kMaxNnWidth + 1)},
      {"LSTM input size above kMaxNnWidth", l0 + 4, static_cast<std::uint32_t>(kMaxNnWidth + 1)},
      {"LSTM 6 -> 32: more weights than kMaxNnWeights", l0 + 8, static_cast<std::uint32_t>(kMaxNnWidth)},
      {"more layers than kMaxNnLayers", nn0 + 12, static_cast<std::uint32_t>(kMaxNnLayers + 1)},
      {"more inputs than kMaxNnInputs", nn0 + 4, static_cast<std::uint32_t>(kMaxNnInputs + 1)},
      {"more outputs than kMaxNnOutputs", nn0 + 8, static_cast<std::uint32_t>(kMaxNnOutputs + 1)},
  };
  // 4 * 32 * 6 + 4 * 32 * 32 + 8 * 32 = 5120 floats > kMaxNnWeights
  STATIC_REQUIRE(4 * kMaxNnWidth * 6 + 4 * kMaxNnWidth * kMaxNnWidth + 8 * kMaxNnWidth > kMaxNnWeights);
  for (const Case& c : cases) {
    INFO(c.what);
    auto b = good;
    write_u32_le(b.data() + c.offset, c.value);
    fixtures::reseal(b);
    REQUIRE(rt->load(b.data(), b.size()) == IMUCAL_ERR_CAPACITY);
    REQUIRE_FALSE(rt->loaded());
    CorrectedSample o{};
    REQUIRE(rt->correct(sample(0), o) == IMUCAL_SAMPLE_NOT_LOADED);
  }
}

TEST_CASE("the C API runs a network exactly like the C++ API", "[nn][runtime]") {
  const Model m = net_model(true);
  auto rt = load(m);
  const auto b = fixtures::encode(m);
  auto c_rt = std::make_unique<imucal_runtime_t>();
  imucal_runtime_init(c_rt.get());
  REQUIRE(imucal_runtime_size() <= IMUCAL_RUNTIME_STORAGE_BYTES);
  // the inline arena holds a classical blob's; a network needs the application's, sized by it
  REQUIRE(imucal_load(c_rt.get(), b.data(), b.size()) == IMUCAL_ERR_ARENA);
  std::size_t need = 0;
  REQUIRE(imucal_required_bytes(b.data(), b.size(), &need) == IMUCAL_OK);
  std::vector<std::max_align_t> arena(need / sizeof(std::max_align_t) + 1);
  imucal_runtime_init_arena(c_rt.get(), arena.data(), need);
  REQUIRE(imucal_load(c_rt.get(), b.data(), b.size()) == IMUCAL_OK);
  for (int n = 0; n < 200; ++n) {
    if (n == 100) {
      imucal_reset(c_rt.get());
      rt->reset();
    }
    const ImuSample s = sample(n);
    float g[3], a[3];
    const std::uint32_t fc = imucal_correct(c_rt.get(), s.gyro, s.accel, s.temp, g, a);
    CorrectedSample o{};
    REQUIRE(rt->correct(s, o) == fc);
    REQUIRE(std::memcmp(g, o.gyro, sizeof g) == 0);
    REQUIRE(std::memcmp(a, o.accel, sizeof a) == 0);
  }
}

namespace {

// gx..az -> the given layers -> gx gy gz (residual), weights from a sine.
Model layered_model(std::initializer_list<NnLayerDesc> layers) {
  Model m = fixtures::network_model();
  NnSection& nn = m.nn;
  nn.n_layers = 0;
  std::uint32_t used = 0;
  for (NnLayerDesc d : layers) {
    d.weight_offset = used;
    nn.layers[nn.n_layers++] = d;
    used += static_cast<std::uint32_t>(layer_weight_count(d.type, d.in, d.out));
  }
  nn.n_weights = used;
  for (std::uint32_t i = 0; i < used; ++i)
    nn.weights[i] = 0.4f * std::sin(0.37f * static_cast<float>(i) + 0.2f);
  for (std::uint32_t o = 0; o < 3; ++o) nn.output_std[o] = 0.5f;
  return m;
}

}  // namespace

TEST_CASE("deeper networks: the runtime gives the row-major kernels' results bit for bit", "[nn][runtime]") {
  using L = LayerType;
  const Activation none = Activation::kNone, tanh = Activation::kTanh;
  const Model models[] = {
      layered_model({{L::kLstm, 6, 5, none, 0}, {L::kLstm, 5, 9, none, 0}, {L::kDense, 9, 3, none, 0}}),
      layered_model({{L::kDense, 6, 7, tanh, 0}, {L::kLstm, 7, 4, none, 0}, {L::kDense, 4, 3, none, 0}}),
      layered_model({{L::kLstm, 6, 3, none, 0},
                     {L::kDense, 3, 8, tanh, 0},
                     {L::kLstm, 8, 2, none, 0},
                     {L::kDense, 2, 3, none, 0}}),
      // Ending in an LSTM: the panel path's 2 h comes back as h through output_std (pack_network).
      layered_model({{L::kDense, 6, 7, tanh, 0}, {L::kLstm, 7, 3, none, 0}}),
  };
  int which = 0;
  for (const Model& m : models) {
    const auto blob = fixtures::encode(m);
    auto rt = load(m);
    imucal::testing::PreparedFloat row_major(blob, false), packed(blob);
    REQUIRE(row_major.status == IMUCAL_OK);
    REQUIRE(packed.status == IMUCAL_OK);
    REQUIRE(!row_major.net.packed);
    int differ = 0;
    CorrectedSample first{}, last{};
    for (int n = 0; n < 40; ++n) {
      CorrectedSample a{}, b{}, c{};
      rt->correct(sample(n), a);
      row_major.step<nn::TargetActivations>(sample(n), b);
      packed.step<nn::TargetActivations>(sample(n), c);
      differ += !same(a, b) || !same(a, c);
      if (n == 0) first = a;
      last = a;
    }
    INFO("model " << which++);
    CHECK(differ == 0);
    CHECK(std::isfinite(last.gyro[0]));
    CHECK(last.gyro[0] != first.gyro[0]);  // the state and the input moved the output
  }
}
