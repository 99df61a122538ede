// What the training loop reports while it runs, in the shape of tiny-dnn's train(..., on_batch,
// on_epoch): on_batch after every mini-batch that counted (Levenberg-Marquardt: once per epoch),
// on_epoch after every epoch with its log. Both optional; train/progress_bar.hpp and
// train/epoch_csv_log.hpp are the two the `imucal train` command plugs in.
#pragma once

#include <cstddef>
#include <functional>

#include "train/train_result.hpp"

namespace imucal::host::train {

struct BatchProgress {
  int epoch = 0;
  std::size_t done = 0, total = 0;  // batches of this epoch done (counting skipped ones) / in all
  int counted = 0;                  // batches that carried loss so far this epoch
  double mean_loss = 0.0;           // mean training loss over the counted batches
};

struct TrainHooks {
  std::function<void(const BatchProgress&)> on_batch;
  std::function<void(const EpochLog&)> on_epoch;
};

}  // namespace imucal::host::train
