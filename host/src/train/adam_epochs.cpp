// Adam epochs over mini-batches: see adam_epochs.hpp.
#include "train/adam_epochs.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "io/errors.hpp"

namespace imucal::host::train {

AdamEpochs::AdamEpochs(const TrainConfig& cfg, std::size_t n_params)
    : cfg_(cfg),
      adam_(n_params, AdamOptions{0.9, 0.999, 1e-8, cfg.l2_regularization, cfg.gradient_threshold}),
      shuffle_rng_(cfg.seed, 2),
      dropout_rng_(cfg.seed, 3),
      grad_(static_cast<Eigen::Index>(n_params)) {}

double AdamEpochs::learn_rate(int epoch) const {
  if (!cfg_.piecewise) return cfg_.initial_learn_rate;
  const int drops = (epoch - 1) / cfg_.learn_rate_drop_period;
  return cfg_.initial_learn_rate * std::pow(cfg_.learn_rate_drop_factor, drops);
}

EpochLog AdamEpochs::run_epoch(int epoch, Network& net, TrainingObjective& objective,
                               const std::function<void(const BatchProgress&)>& on_batch) {
  EpochLog log;
  log.epoch = epoch;
  const double lr = learn_rate(epoch);
  log.learn_rate = lr;
  if (cfg_.shuffle && !objective.stateful()) objective.shuffle(shuffle_rng_);
  double loss_sum = 0.0, sq = 0.0, weight = 0.0, mask = 0.0;
  Eigen::VectorXd rows, batch_rows;
  int batches = 0;
  const auto mb = static_cast<std::size_t>(cfg_.mini_batch_size);
  objective.for_each_training_batch(net, mb, [&](std::size_t k, std::size_t n, const Batch& b) {
    double phys = 0.0;
    const LossValue v = objective.loss_and_gradient(net, b, &dropout_rng_, grad_, &phys, &batch_rows);
    if (v.weight <= 0) return;
    if (!grad_.allFinite()) {
      throw InputError(cfg_.source + ": the gradient became non-finite at epoch " + std::to_string(epoch) +
                       " (lower initial_learn_rate)");
    }
    adam_.step(net.params, grad_, lr);
    loss_sum += v.loss;
    sq += phys;
    weight += v.weight;
    mask += b.mask.sum();
    if (rows.size() == 0) rows = Eigen::VectorXd::Zero(batch_rows.size());
    rows += batch_rows;
    ++batches;
    if (on_batch) on_batch({epoch, k + 1, n, batches, loss_sum / batches});
  });
  const double nan = std::numeric_limits<double>::quiet_NaN();
  log.train_loss = batches ? loss_sum / batches : nan;
  log.train_rmse = weight > 0 ? std::sqrt(sq / weight) : nan;
  for (Eigen::Index k = 0; k < rows.size(); ++k)
    log.train_rmse_outputs.push_back(mask > 0 ? std::sqrt(rows(k) / mask) : nan);
  return log;
}

}  // namespace imucal::host::train
