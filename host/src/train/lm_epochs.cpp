// Levenberg-Marquardt epochs: see lm_epochs.hpp.
#include "train/lm_epochs.hpp"

namespace imucal::host::train {

LmEpochs::LmEpochs(const TrainConfig& cfg)
    : cfg_(cfg), lm_(LmOptions{cfg.mu, cfg.mu_dec, cfg.mu_inc, cfg.mu_max, LmOptions{}.block}) {}

EpochLog LmEpochs::run_epoch(int epoch, Network& net, TrainingObjective& objective,
                             const std::function<void(const BatchProgress&)>& on_batch) {
  EpochLog log;
  log.epoch = epoch;
  const double sse = lm_.epoch(
      net, [&](const ResidualVisitor& visit) { objective.residuals(net, lm_.options().block, visit); },
      [&] { return objective.sse(net); });
  log.learn_rate = lm_.mu();
  log.train_loss = cfg_.loss == LossKind::kMse ? sse / objective.residual_weight() : sse;
  log.train_rmse = objective.evaluate(net, Part::kTrain, &log.train_rmse_outputs).second;
  if (on_batch) on_batch({epoch, 1, 1, 1, log.train_loss});
  return log;
}

}  // namespace imucal::host::train
