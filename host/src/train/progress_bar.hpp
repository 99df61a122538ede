// The training progress bar for a terminal, an on_batch hook (train/train_hooks.hpp):
//   "\repoch  3/30 [#########.....................] loss 0.01234 "
// 30 cells filled by the share of the epoch's batches done, the mean training loss so far (%.4g);
// redrawn every 8th counted batch and at an epoch's last batch. finish() ends the line.
#pragma once

#include <cstdio>

#include "train/train_hooks.hpp"

namespace imucal::host::train {

class ProgressBar {
 public:
  ProgressBar(std::FILE* out, int max_epochs) : out_(out), max_epochs_(max_epochs) {}
  void on_batch(const BatchProgress& p);
  void finish();

 private:
  std::FILE* out_;
  int max_epochs_;
};

}  // namespace imucal::host::train
