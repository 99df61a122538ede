// The training log as CSV, an on_epoch hook (train/train_hooks.hpp; docs/training.md): the header
//   epoch,learn_rate,train_loss,train_rmse,validation_loss,validation_rmse
// then one row per epoch, flushed at once so the log can be followed while training runs.
// Numbers are written by log_number: 9 significant digits (%.9g), empty when not finite.
#pragma once

#include <cstdio>
#include <string>

#include "train/train_result.hpp"

namespace imucal::host::train {

std::string log_number(double v);

class EpochCsvLog {
 public:
  // Creates the file and writes the header; throws InputError "PATH: cannot write the training log".
  explicit EpochCsvLog(const std::string& path);
  ~EpochCsvLog() { close(); }
  EpochCsvLog(const EpochCsvLog&) = delete;
  EpochCsvLog& operator=(const EpochCsvLog&) = delete;

  void on_epoch(const EpochLog& e);
  void close();

 private:
  std::FILE* file_ = nullptr;
};

}  // namespace imucal::host::train
