// Adam epochs (train/adam.hpp; thesis Table 5.3, MATLAB's trainingOptions("adam")): per epoch the
// learn rate of the schedule,
//   lr_e = initial_learn_rate * drop_factor^floor((e - 1) / drop_period)   (piecewise; else constant)
// the training windows shuffled (training.shuffle; not when the LSTM state is carried), then one
// Adam step per mini-batch of mini_batch_size windows on the gradient by backpropagation (through
// time), with dropout. Shuffling and dropout draw from the GaussianRng streams 2 and 3 of
// training.seed. The epoch's loss / RMSE are the means over the batches that carried loss.
#pragma once

#include <Eigen/Core>

#include <cstddef>

#include "sim/gaussian_rng.hpp"
#include "train/adam.hpp"
#include "train/epoch_optimiser.hpp"

namespace imucal::host::train {

class AdamEpochs final : public EpochOptimiser {
 public:
  AdamEpochs(const TrainConfig& cfg, std::size_t n_params);
  EpochLog run_epoch(int epoch, Network& net, TrainingObjective& objective,
                     const std::function<void(const BatchProgress&)>& on_batch) override;

 private:
  double learn_rate(int epoch) const;

  const TrainConfig& cfg_;
  Adam adam_;
  sim::GaussianRng shuffle_rng_, dropout_rng_;
  Eigen::VectorXd grad_;
};

}  // namespace imucal::host::train
