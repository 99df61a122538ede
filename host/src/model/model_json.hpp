// The model JSON (`imucal.model`, version 1, docs/interfaces.md) <-> the decoded blob contents
// (imucal::Model of common/). A calibration JSON (`imucal.calibration`) is accepted as a model
// with no network. Layers use PyTorch's layouts: dense weight is out x in (nn.Linear); LSTM
// weight_ih is 4H x I and weight_hh 4H x H with gate rows in the order i, f, g, o (nn.LSTM).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "imucal/model.hpp"

namespace imucal::host {

// Throws InputError naming `source` and the offending key.
Model model_from_json(const nlohmann::json& j, const std::string& source);
nlohmann::json model_to_json(const Model& m);

}  // namespace imucal::host
