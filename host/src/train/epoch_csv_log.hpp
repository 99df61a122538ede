// The training log as CSV, an on_epoch hook (train/train_hooks.hpp; docs/training.md): the header
//   epoch,learn_rate,train_loss,train_rmse,validation_loss,validation_rmse,
//   train_rmse_<out>...,validation_rmse_<out>...
// (one pair of columns per model output, e.g. train_rmse_gx: that output's RMSE in its own unit,
// rad/s or m/s^2, rad for the angle target; train_rmse mixes them), then one row per epoch,
// flushed at once so the log can be followed while training runs.
// Numbers are written by log_number: 9 significant digits (%.9g), empty when not finite.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "train/train_result.hpp"

namespace imucal::host::train {

std::string log_number(double v);

class EpochCsvLog {
 public:
  // Creates the file and writes the header; throws InputError "PATH: cannot write the training log".
  // `outputs`: the model's output names (model.outputs), for the per-output columns.
  EpochCsvLog(const std::string& path, const std::vector<std::string>& outputs);
  ~EpochCsvLog() { close(); }
  EpochCsvLog(const EpochCsvLog&) = delete;
  EpochCsvLog& operator=(const EpochCsvLog&) = delete;

  void on_epoch(const EpochLog& e);
  void close();

 private:
  std::FILE* file_ = nullptr;
  std::size_t outputs_ = 0;
};

}  // namespace imucal::host::train
