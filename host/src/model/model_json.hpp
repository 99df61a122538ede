// The model JSON (`imucal.model`, version 1, docs/interfaces.md) <-> the decoded blob contents
// (imucal::Model of common/). A calibration JSON (`imucal.calibration`) is accepted as a model
// with no network. Layers use PyTorch's layouts: dense weight is out x in (nn.Linear); LSTM
// weight_ih is 4H x I and weight_hh 4H x H with gate rows in the order i, f, g, o (nn.LSTM).
#pragma once

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "imucal/model.hpp"

namespace imucal::host {

// Throws InputError naming `source` and the offending key.
Model model_from_json(const nlohmann::json& j, const std::string& source);
nlohmann::json model_to_json(const Model& m);

// The writer's parts, also used by the trainer to write a network beyond the runtime's capacity
// from its double weights (train/model_export.cpp), so both give the same keys and layouts.
// An array of n numbers (float values widened to double):
nlohmann::json numbers_json(const float* v, std::size_t n);
nlohmann::json numbers_json(const double* v, std::size_t n);
// One entry of "nn.layers" from the layer's flat weights w in the blob's order (dense: weight
// out x in, then bias; lstm: weight_ih 4H x in, weight_hh 4H x H, bias_ih, bias_hh; H = out).
nlohmann::json layer_json(LayerType type, std::uint32_t in, std::uint32_t out, Activation activation,
                          const float* w);
nlohmann::json layer_json(LayerType type, std::uint32_t in, std::uint32_t out, Activation activation,
                          const double* w);
// "nn.mode": "residual" or "replace".
const char* nn_mode_name(NnMode mode);

}  // namespace imucal::host
