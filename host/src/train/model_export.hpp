// A trained network as the runtime's model (imucal::Model of common/) and as the model JSON
// (`imucal.model` version 1, docs/interfaces.md) with a "training" summary of the run.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "imucal/model.hpp"
#include "train/config.hpp"
#include "train/train_result.hpp"

namespace imucal::host::train {

// The trained network and its calibration as the runtime's model; throws InputError when it
// exceeds the runtime's capacity (capacity.hpp).
Model to_model(const TrainResult& r, const TrainConfig& cfg);
bool fits_runtime(const TrainResult& r, const TrainConfig& cfg, std::string* why = nullptr);
// Within capacity it is model_to_json(to_model()); beyond it the same keys written from the
// double weights (no blob can be made of it).
nlohmann::json to_model_json(const TrainResult& r, const TrainConfig& cfg);

}  // namespace imucal::host::train
