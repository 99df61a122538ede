// The optimiser of a config (training.optimizer): see epoch_optimiser.hpp.
#include "train/epoch_optimiser.hpp"

#include "train/adam_epochs.hpp"
#include "train/lm_epochs.hpp"

namespace imucal::host::train {

std::unique_ptr<EpochOptimiser> make_epoch_optimiser(const TrainConfig& cfg, std::size_t n_params) {
  if (cfg.optimizer == Optimizer::kLm) return std::make_unique<LmEpochs>(cfg);
  return std::make_unique<AdamEpochs>(cfg, n_params);
}

}  // namespace imucal::host::train
