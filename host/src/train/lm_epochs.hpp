// Levenberg-Marquardt epochs (train/levenberg_marquardt.hpp; thesis 5.3.3, MATLAB's trainlm) for
// dense-only networks: one damped Gauss-Newton step per epoch on every residual of the training part
// (the objective's residual blocks). The epoch's "learn rate" column is mu after the step; its
// training loss the SSE, divided by the number of residuals for MSE; its RMSE a full pass over the
// training part. Stops ("mu_max") once mu passed mu_max without a decrease.
#pragma once

#include "train/epoch_optimiser.hpp"
#include "train/levenberg_marquardt.hpp"

namespace imucal::host::train {

class LmEpochs final : public EpochOptimiser {
 public:
  explicit LmEpochs(const TrainConfig& cfg);
  EpochLog run_epoch(int epoch, Network& net, TrainingObjective& objective,
                     const std::function<void(const BatchProgress&)>& on_batch) override;
  std::string stop_reason() const override { return lm_.stalled() ? "mu_max" : ""; }

 private:
  const TrainConfig& cfg_;
  LevenbergMarquardt lm_;
};

}  // namespace imucal::host::train
