// Parity of the two builds of the per-sample path: the target runtime (imucal::Runtime, float32,
// the firmware's source) against the host's double-precision forward pass (host/src/reference/forward_pass,
// the same correct_sample() template in double, libm activations). Over 5000 steps of a random
// walk with NaN samples sprinkled in, every output of every step must agree to 1e-5 relative,
// with equal flags. "Relative" is |float - double| / max(|double|, floor_k): a network output near
// zero is the difference of the de-normalisation's terms (v * output_std + output_mean, or
// corrected + y), so its floor is |output_mean_k| + output_std_k; every channel's floor is at least
// 1e-3 (rad/s or m/s^2). The worst plain |float - double| / |double| is reported beside it. Models: the
// golden reference (LSTM 6->16 + dense 16->3) in residual and in replace mode, and a four-layer dense(tanh)
// -> LSTM -> dense(relu) -> dense(sigmoid) network that reads temp and replaces all six channels.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "../unit/blob_fixtures.hpp"
#include "../unit/prepared_network.hpp"
#include "../unit/test_runtime.hpp"
#include "imucal/runtime.hpp"
#include "model/model_json.hpp"
#include "reference/forward_pass.hpp"

using namespace imucal;
using nlohmann::json;

namespace {

json reference_json() {
  std::ifstream in(std::string(IMUCAL_SOURCE_DIR) + "/models/golden/reference_model.json");
  REQUIRE(in.good());
  return json::parse(in);
}

json four_layer_json() {
  json j = reference_json();
  auto formula = [](std::size_t rows, std::size_t cols, double a, double b, double scale) {
    json m = json::array();
    for (std::size_t r = 0; r < rows; ++r) {
      json row = json::array();
      for (std::size_t k = 0; k < cols; ++k)
        row.push_back(scale * std::sin(a * static_cast<double>(r) + b * static_cast<double>(k) + 0.4));
      m.push_back(row);
    }
    return m;
  };
  auto bias = [](std::size_t n, double a) {
    json v = json::array();
    for (std::size_t r = 0; r < n; ++r) v.push_back(0.1 * std::cos(a * static_cast<double>(r)));
    return v;
  };
  json& nn = j["nn"];
  nn["inputs"] = {"gx", "gy", "gz", "ax", "ay", "az", "temp"};
  nn["input_mean"] = {0, 0, 0, 0, 0, 9.8, 25.0};
  nn["input_std"] = {2.0, 2.0, 2.0, 8.0, 8.0, 8.0, 6.0};
  json d0 = {{"type", "dense"}, {"in", 7}, {"out", 10}, {"activation", "tanh"}};
  d0["weight"] = formula(10, 7, 0.83, 1.91, 0.6);
  d0["bias"] = bias(10, 0.9);
  json l1 = {{"type", "lstm"}, {"input_size", 10}, {"hidden_size", 12}};
  l1["weight_ih"] = formula(48, 10, 1.17, 0.53, 0.35);
  l1["weight_hh"] = formula(48, 12, 0.71, 1.33, 0.3);
  l1["bias_ih"] = bias(48, 1.3);
  l1["bias_hh"] = bias(48, 0.4);
  json d2 = {{"type", "dense"}, {"in", 12}, {"out", 8}, {"activation", "relu"}};
  d2["weight"] = formula(8, 12, 1.49, 0.37, 0.7);
  d2["bias"] = bias(8, 2.1);
  json d3 = {{"type", "dense"}, {"in", 8}, {"out", 6}, {"activation", "sigmoid"}};
  d3["weight"] = formula(6, 8, 0.61, 1.07, 0.9);
  d3["bias"] = bias(6, 0.3);
  nn["layers"] = {d0, l1, d2, d3};
  nn["outputs"] = {"gx", "gy", "gz", "ax", "ay", "az"};
  nn["output_mean"] = {-0.5, -0.5, -0.5, -10, -10, 0};
  nn["output_std"] = {1.0, 1.0, 1.0, 20, 20, 20};
  nn["mode"] = "replace";
  return j;
}

struct Parity {
  double worst_rel = 0, worst_plain = 0;
  std::size_t plain_over = 0;  // steps x channels where the plain relative error exceeds 1e-5
  std::size_t steps = 0, flagged = 0;
};

using FloatStep = std::function<std::uint32_t(const ImuSample&, CorrectedSample&)>;

// The runtime's float path with an explicit activation policy, prepared from the blob as the
// runtime prepares it (folded biases, panel layout): what a build with or without
// IMUCAL_FAST_ACTIVATIONS runs.
template <typename Act>
FloatStep policy_path(const std::vector<std::uint8_t>& blob) {
  auto p = std::make_shared<imucal::testing::PreparedFloat>(blob);
  REQUIRE(p->status == IMUCAL_OK);
  REQUIRE(p->net.packed);
  return [p](const ImuSample& s, CorrectedSample& o) { return p->template step<Act>(s, o); };
}

enum class Path { kRuntime, kFast };

Parity run_parity(const json& j, int steps, Path path = Path::kRuntime) {
  const Model m = host::model_from_json(j, "parity-model");
  host::ForwardPass ref(m);
  auto rt = std::make_shared<imucal::testing::TestRuntime>();
  const auto blob = fixtures::encode(m);
  REQUIRE(!blob.empty());
  REQUIRE(rt->load(blob.data(), blob.size()) == IMUCAL_OK);
  const FloatStep float_step =
      path == Path::kFast
          ? policy_path<nn::FastActivations>(blob)
          : FloatStep([rt](const ImuSample& s, CorrectedSample& o) { return rt->correct(s, o); });
  std::mt19937 rng(2024);
  std::normal_distribution<float> step(0.0f, 1.0f);
  float g[3] = {0.3f, -0.2f, 0.1f}, a[3] = {0.5f, -0.3f, 9.8f}, temp = 22.0f;
  double floor[6] = {1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3};
  for (std::uint32_t o = 0; o < m.nn.n_outputs; ++o) {
    const auto ch = static_cast<std::size_t>(m.nn.output_channel[o]);
    floor[ch] = std::max(floor[ch], std::abs(static_cast<double>(m.nn.output_mean[o])) +
                                        static_cast<double>(m.nn.output_std[o]));
  }
  Parity p;
  for (int n = 0; n < steps; ++n) {
    for (int k = 0; k < 3; ++k) {
      g[k] = std::clamp(g[k] + 0.05f * step(rng), -5.0f, 5.0f);
      a[k] = std::clamp(a[k] + 0.2f * step(rng), -20.0f, 20.0f);
    }
    temp = std::clamp(temp + 0.02f * step(rng), 10.0f, 40.0f);
    ImuSample s{{g[0], g[1], g[2]}, {a[0], a[1], a[2]}, temp};
    if (n % 97 == 50) s.gyro[n % 3] = std::numeric_limits<float>::quiet_NaN();
    if (n % 89 == 40) s.temp = std::numeric_limits<float>::quiet_NaN();
    CorrectedSample out{};
    const std::uint32_t ff = float_step(s, out);
    host::Sample7 hs{{s.gyro[0], s.gyro[1], s.gyro[2]}, {s.accel[0], s.accel[1], s.accel[2]}, s.temp};
    double dg[3], da[3];
    const std::uint32_t fd = ref.correct(hs, dg, da);
    REQUIRE(ff == fd);
    if (ff != 0) ++p.flagged;
    for (int k = 0; k < 6; ++k) {
      const double f = static_cast<double>(k < 3 ? out.gyro[k] : out.accel[k - 3]);
      const double d = k < 3 ? dg[k] : da[k - 3];
      REQUIRE(std::isnan(f) == std::isnan(d));
      if (std::isnan(d)) continue;
      const double e = std::abs(f - d) / std::max(std::abs(d), floor[k]);
      const double plain = std::abs(f - d) / std::abs(d);
      p.worst_plain = std::max(p.worst_plain, plain);
      if (plain > 1e-5) ++p.plain_over;
      if (!(e <= 1e-5)) {
        INFO("step " << n << " channel " << k << " float " << f << " double " << d);
        REQUIRE(e <= 1e-5);
      }
      p.worst_rel = std::max(p.worst_rel, e);
    }
    ++p.steps;
  }
  return p;
}

}  // namespace

TEST_CASE("float runtime == double forward pass to 1e-5 relative, every step", "[hil][nn][parity]") {
  SECTION("reference model, residual") {
    const Parity p = run_parity(reference_json(), 5000);
    WARN("residual LSTM 6->16 + dense 16->3: worst relative "
         << p.worst_rel << " over " << p.steps << " steps (" << p.flagged << " flagged); plain relative "
         << p.worst_plain << " (" << p.plain_over << " of " << 6 * p.steps << " values above 1e-5)");
  }
  SECTION("reference model, replace") {
    json j = reference_json();
    j["nn"]["mode"] = "replace";
    j["nn"]["output_mean"] = {0.5, -0.8, 1.2};
    j["nn"]["output_std"] = {0.25, 0.25, 0.25};
    const Parity p = run_parity(j, 5000);
    WARN("replace LSTM 6->16 + dense 16->3: worst relative "
         << p.worst_rel << " over " << p.steps << " steps; plain relative " << p.worst_plain << " ("
         << p.plain_over << " values above 1e-5)");
  }
  SECTION("dense(tanh) -> LSTM -> dense(relu) -> dense(sigmoid), temp input, replace") {
    const Parity p = run_parity(four_layer_json(), 5000);
    WARN("four-layer replace: worst relative " << p.worst_rel << " over " << p.steps << " steps ("
                                               << p.flagged << " flagged); plain relative " << p.worst_plain
                                               << " (" << p.plain_over << " values above 1e-5)");
    CHECK(p.flagged > 100);
  }
  SECTION("fast activations (IMUCAL_FAST_ACTIVATIONS) keep the parity too") {
    json rep = reference_json();
    rep["nn"]["mode"] = "replace";
    rep["nn"]["output_mean"] = {0.5, -0.8, 1.2};
    rep["nn"]["output_std"] = {0.25, 0.25, 0.25};
    for (const json& j : {reference_json(), rep, four_layer_json()}) {
      const Parity p = run_parity(j, 5000, Path::kFast);
      WARN("fast activations, " << j["nn"]["layers"].size() << " layers, " << j["nn"]["mode"]
                                << ": worst relative " << p.worst_rel << " over " << p.steps << " steps");
    }
  }
}
