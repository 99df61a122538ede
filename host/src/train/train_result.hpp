// What a training run gives back (train/trainer.hpp): the trained network with its normalisation
// and calibration, one EpochLog per epoch, the best epoch whose weights were kept, and the test
// part's scores. Losses are in the network's z-scored units (rad for the angle target); RMSE in
// physical units (rad/s for rate targets, rad for the angle target). An epoch's training loss / RMSE
// are the averages over its mini-batches (with dropout); validation and test are full passes without.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "model/calibration.hpp"
#include "train/dataset.hpp"
#include "train/network.hpp"

namespace imucal::host::train {

struct EpochLog {
  int epoch = 0;
  double learn_rate = 0.0;  // Adam: the rate of the epoch; LM: mu after the epoch
  double train_loss = 0.0, train_rmse = 0.0;
  double validation_loss = 0.0, validation_rmse = 0.0;  // NaN without a validation part
  // The same RMSE per output (model.outputs order, each in its own unit: rad/s, m/s^2; the angle
  // target: its one output, rad); empty validation without a validation part.
  std::vector<double> train_rmse_outputs, validation_rmse_outputs;
};

struct TrainResult {
  Network net;
  Normalisation norm;
  Calibration calibration;
  std::vector<EpochLog> history;
  int best_epoch = 0;                       // whose weights are kept (0: the initial weights)
  double test_loss = 0.0, test_rmse = 0.0;  // NaN without a test part
  std::string stop_reason;
  std::string sensor_id = "unknown";
  double rate_hz = 0.0;
  std::size_t train_samples = 0, validation_samples = 0, test_samples = 0;
};

}  // namespace imucal::host::train
