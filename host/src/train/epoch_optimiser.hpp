// One shape for the trainer's optimisers (train/adam_epochs.hpp, train/lm_epochs.hpp): run_epoch
// makes one pass over the objective's training part, updates net.params and returns the epoch's
// log (epoch, learn rate, training loss and RMSE; the loop adds the validation columns).
// stop_reason() names why no further epoch can help (empty: carry on).
#pragma once

#include <memory>
#include <string>

#include "train/config.hpp"
#include "train/network.hpp"
#include "train/objective.hpp"
#include "train/train_hooks.hpp"
#include "train/train_result.hpp"

namespace imucal::host::train {

class EpochOptimiser {
 public:
  virtual ~EpochOptimiser() = default;
  // on_batch may be empty. Throws InputError when the step breaks down (e.g. a non-finite gradient).
  virtual EpochLog run_epoch(int epoch, Network& net, TrainingObjective& objective,
                             const std::function<void(const BatchProgress&)>& on_batch) = 0;
  virtual std::string stop_reason() const { return {}; }
};

// training.optimizer: Adam or Levenberg-Marquardt with the config's options.
std::unique_ptr<EpochOptimiser> make_epoch_optimiser(const TrainConfig& cfg, std::size_t n_params);

}  // namespace imucal::host::train
