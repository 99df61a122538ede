// `imucal train` in process (docs/training.md): recordings -> calibration (none / fit / file) ->
// series -> contiguous split -> z-score on the training part -> windows -> Adam mini-batches with
// BPTT (or Levenberg-Marquardt epochs for dense-only nets) -> early stopping on the validation
// loss (thesis Fig. 4.1; the best epoch's weights are kept) -> the model (imucal::Model).
// Deterministic for a seed: initial weights, shuffling and dropout draw from sim::GaussianRng
// streams of training.seed. Losses are in the network's z-scored units; RMSE in physical units
// (rad/s for rate targets, rad for the angle target). Training loss / RMSE of an epoch are the
// averages over its mini-batches (with dropout); validation and test are full passes without.
#pragma once

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "io/recording.hpp"
#include "train/config.hpp"
#include "train/train_result.hpp"

namespace imucal::host::train {

struct TrainHooks {
  std::function<void(const EpochLog&)> on_epoch;  // after every epoch
  std::FILE* progress = nullptr;                  // a terminal: a progress bar is drawn here
};

// Throws InputError on bad data or options.
TrainResult train_network(const TrainConfig& cfg, const std::vector<Recording>& recs, const TrainHooks& hooks = {});
// Reads the config's recordings (csv) and trains.
TrainResult train_from_config(const TrainConfig& cfg, const TrainHooks& hooks = {});

}  // namespace imucal::host::train
