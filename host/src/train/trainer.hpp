// `imucal train` in process (docs/training.md): recordings -> calibration (none / fit / file) ->
// series -> contiguous split -> z-score on the training part -> windows -> Adam mini-batches with
// BPTT (or Levenberg-Marquardt epochs for dense-only nets) -> early stopping on the validation
// loss (thesis Fig. 4.1; the best epoch's weights are kept) -> TrainResult (train/train_result.hpp),
// which train/model_export.hpp turns into the model. The parts: the objective (train/objective.hpp),
// the optimisers behind one run_epoch (train/epoch_optimiser.hpp), the starting weights
// (train/initial_weights.hpp), early stopping (train/early_stopping.hpp) and the hooks
// (train/train_hooks.hpp). Deterministic for a seed: initial weights, shuffling and dropout draw
// from sim::GaussianRng streams 1, 2, 3 of training.seed.
#pragma once

#include <vector>

#include "io/recording.hpp"
#include "train/config.hpp"
#include "train/train_hooks.hpp"
#include "train/train_result.hpp"

namespace imucal::host::train {

// Throws InputError on bad data or options.
TrainResult train_network(const TrainConfig& cfg, const std::vector<Recording>& recs,
                          const TrainHooks& hooks = {});
// Reads the config's recordings (csv) and trains.
// The config's recordings through the one reader (data.format and the unit keys; the rate:
// data.rate_hz, else training.rate_hz, for recordings without t), all held in the same units.
std::vector<Recording> read_training_recordings(const TrainConfig& cfg);
TrainResult train_from_config(const TrainConfig& cfg, const TrainHooks& hooks = {});

}  // namespace imucal::host::train
