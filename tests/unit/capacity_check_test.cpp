// check_nn_capacity (common/include/imucal/capacity.hpp), the one check of a network against the
// runtime's capacity: which limit fails and where, in its stated order (counts, then widths, then
// the weight total), and the host's messages built from it (model JSON reader).
#include <catch2/catch.hpp>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "imucal/capacity.hpp"
#include "imucal/model.hpp"
#include "io/errors.hpp"
#include "model/model_json.hpp"

using namespace imucal;

TEST_CASE("within capacity: ok, and no fault is written", "[capacity]") {
  const NnLayerDesc layers[2] = {{LayerType::kLstm, 6, 16, Activation::kNone, 0},
                                 {LayerType::kDense, 16, 3, Activation::kNone, 0}};
  CapacityFault f;
  REQUIRE(check_nn_capacity({2, 6, 3, 0}, layers, 2, &f) == IMUCAL_OK);
  CHECK(f.limit == CapacityLimit::kNone);
  REQUIRE(check_nn_capacity({kMaxNnLayers, kMaxNnInputs, kMaxNnOutputs, kMaxNnWeights}) == IMUCAL_OK);
}

TEST_CASE("each limit is named, with the value, the capacity and the layer", "[capacity]") {
  CapacityFault f;
  REQUIRE(check_nn_capacity({kMaxNnLayers + 1, kMaxNnInputs + 1, 0, 0}, &f) == IMUCAL_ERR_CAPACITY);
  CHECK(f.limit == CapacityLimit::kLayers);  // counts in order: layers first
  CHECK(f.value == kMaxNnLayers + 1);
  CHECK(f.capacity == kMaxNnLayers);
  REQUIRE(check_nn_capacity({1, kMaxNnInputs + 1, kMaxNnOutputs + 1, 0}, &f) == IMUCAL_ERR_CAPACITY);
  CHECK(f.limit == CapacityLimit::kInputs);
  REQUIRE(check_nn_capacity({1, 1, kMaxNnOutputs + 1, 0}, &f) == IMUCAL_ERR_CAPACITY);
  CHECK(f.limit == CapacityLimit::kOutputs);
  REQUIRE(check_nn_capacity({1, 1, 1, kMaxNnWeights + 1}, &f) == IMUCAL_ERR_CAPACITY);
  CHECK(f.limit == CapacityLimit::kWeights);

  // Widths of every layer come before the weight total: layer 0 is too heavy, layer 1 too wide.
  const NnLayerDesc wide[2] = {{LayerType::kLstm, 8, 32, Activation::kNone, 0},
                               {LayerType::kDense, 32, kMaxNnWidth + 1, Activation::kNone, 0}};
  REQUIRE(check_nn_capacity({2, 8, 3, 0}, wide, 2, &f) == IMUCAL_ERR_CAPACITY);
  CHECK(f.limit == CapacityLimit::kWidth);
  CHECK(f.layer == 1);
  CHECK_FALSE(f.input_side);
  CHECK(f.value == kMaxNnWidth + 1);
  const NnLayerDesc wide_in[1] = {{LayerType::kDense, kMaxNnWidth + 1, 3, Activation::kNone, 0}};
  REQUIRE(check_nn_capacity({1, 8, 3, 0}, wide_in, 1, &f) == IMUCAL_ERR_CAPACITY);
  CHECK(f.limit == CapacityLimit::kWidth);
  CHECK(f.input_side);

  // Only the layers described so far count: layer 0 alone fits, with layer 1 the total does not.
  constexpr auto W = static_cast<std::uint32_t>(kMaxNnWidth);
  static_assert(4 * W * 16 + 4 * W * W + 8 * W > kMaxNnWeights, "layer 1 must not fit");
  const NnLayerDesc heavy[2] = {{LayerType::kLstm, 8, 16, Activation::kNone, 0},
                                {LayerType::kLstm, 16, W, Activation::kNone, 0}};
  REQUIRE(check_nn_capacity({2, 8, 3, 0}, heavy, 1, &f) == IMUCAL_OK);
  REQUIRE(check_nn_capacity({2, 8, 3, 0}, heavy, 2, &f) == IMUCAL_ERR_CAPACITY);
  CHECK(f.limit == CapacityLimit::kWeights);
  CHECK(f.layer == 1);
  const std::size_t total =
      layer_weight_count(LayerType::kLstm, 8, 16) + layer_weight_count(LayerType::kLstm, 16, W);
  CHECK(f.value == total);
  CHECK(f.capacity == kMaxNnWeights);
}

TEST_CASE("the model JSON reader words each limit as before", "[capacity][model_json]") {
  const nlohmann::json base = {
      {"format", "imucal.model"},
      {"version", 1},
      {"gyro", {{"bias", {0, 0, 0}}, {"matrix", {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}}},
      {"accel", {{"bias", {0, 0, 0}}, {"matrix", {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}}},
      {"nn",
       {{"inputs", {"gx", "gy", "gz"}},
        {"outputs", {"gx", "gy", "gz"}},
        {"layers", {{{"type", "dense"}, {"in", 3}, {"out", 3}}}}}}};
  auto message = [](const nlohmann::json& j) {
    try {
      host::model_from_json(j, "m.json");
    } catch (const host::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  nlohmann::json j = base;
  j["nn"]["inputs"] = {"gx", "gy", "gz", "ax", "ay", "az", "temp", "gx", "gy"};
  CHECK(message(j) == "m.json: 'nn.inputs' has more than 8 channels");
  j = base;
  j["nn"]["outputs"] = {"gx", "gy", "gz", "ax", "ay", "az", "gx"};
  CHECK(message(j) == "m.json: 'nn.outputs' has more than 6 channels");
  j = base;
  j["nn"]["layers"] = nlohmann::json::array();
  for (int l = 0; l < 5; ++l) j["nn"]["layers"].push_back(base["nn"]["layers"][0]);
  CHECK(message(j) == "m.json: 'nn.layers' has more than 4 layers");
  j = base;
  const std::string wide = std::to_string(kMaxNnWidth + 8), cap = std::to_string(kMaxNnWidth);
  j["nn"]["layers"][0]["out"] = kMaxNnWidth + 8;
  CHECK(message(j) == "m.json: 'nn.layers[0].out' = " + wide + " exceeds the runtime's capacity " + cap);
  j = base;
  j["nn"]["layers"][0] = {{"type", "lstm"}, {"input_size", 5000000000LL}, {"hidden_size", 3}};
  CHECK(message(j) == "m.json: 'nn.layers[0].input_size' = 5000000000 exceeds the runtime's capacity " + cap);
  // An LSTM 3 -> kMaxNnWidth with all its arrays: more weights than kMaxNnWeights.
  const std::size_t H = kMaxNnWidth;
  static_assert(4 * kMaxNnWidth * 3 + 4 * kMaxNnWidth * kMaxNnWidth + 8 * kMaxNnWidth > kMaxNnWeights);
  auto zeros = [](std::size_t rows, std::size_t cols) {
    nlohmann::json m = nlohmann::json::array();
    for (std::size_t r = 0; r < rows; ++r) m.push_back(nlohmann::json(std::vector<double>(cols, 0.0)));
    return m;
  };
  j = base;
  j["nn"]["layers"][0] = {{"type", "lstm"},
                          {"input_size", 3},
                          {"hidden_size", H},
                          {"weight_ih", zeros(4 * H, 3)},
                          {"weight_hh", zeros(4 * H, H)},
                          {"bias_ih", std::vector<double>(4 * H, 0.0)},
                          {"bias_hh", std::vector<double>(4 * H, 0.0)}};
  CHECK(message(j) ==
        "m.json: the network has more weights than the runtime's capacity " + std::to_string(kMaxNnWeights));
}
