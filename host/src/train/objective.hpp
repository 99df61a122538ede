// The training objective of one run: the recordings' series (dataset.hpp), their train /
// validation / test windows, the z-score statistics of the training part, and the loss of the
// target (rate or strapdown angle, loss.hpp). It gives the optimisers what they step on and
// nothing about how they step (ensmallen's function shapes):
//   Adam:                 shuffle(), for_each_training_batch(), loss_and_gradient()
//   Levenberg-Marquardt:  residuals() (e and J = de/dw), sse(), residual_weight()
//   both, and the loop:   evaluate(part) = (loss, RMSE) without dropout
// Loss in the network's z units (the angle target: rad); RMSE in physical units (rad/s, rad).
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <functional>
#include <utility>
#include <vector>

#include "io/recording.hpp"
#include "model/calibration.hpp"
#include "sim/gaussian_rng.hpp"
#include "train/config.hpp"
#include "train/dataset.hpp"
#include "train/lm_residuals.hpp"
#include "train/loss.hpp"
#include "train/network.hpp"

namespace imucal::host::train {

enum class Part { kTrain = 0, kValidation = 1, kTest = 2 };

class TrainingObjective {
 public:
  // Batch k of n of a pass (the network's LSTM state already carried or reset for it).
  using BatchVisitor = std::function<void(std::size_t k, std::size_t n, const Batch& batch)>;

  // The recordings corrected with `cal`, split (training.split, split_blocks, sample_stride) into
  // windows of the length `net` needs, z-scored on the training part. Throws InputError when the
  // training part is empty or too small.
  TrainingObjective(const TrainConfig& cfg, const std::vector<Recording>& recs, const Calibration& cal,
                    const Network& net);

  const std::vector<Series>& series() const { return series_; }
  // training.init_from may replace it before training starts.
  Normalisation& normalisation() { return norm_; }
  std::size_t samples(Part p) const;
  bool has(Part p) const { return !windows_.part[static_cast<int>(p)].empty(); }

  // Adam. shuffle(): a Fisher-Yates shuffle of the training windows' order (draws from rng).
  void shuffle(sim::GaussianRng& rng);
  bool stateful() const { return stateful_; }
  // The training windows in their current order, in batches of `windows_per_batch`.
  void for_each_training_batch(Network& net, std::size_t windows_per_batch, const BatchVisitor& visit);
  // The batch's loss (dropout drawn from `dropout` when not null) and its physical squared error
  // (per output in `phys_sq_outputs` when not null: the sum of m e^2 of each output, its weight the
  // batch's sum of m); when the batch carries loss (weight > 0), grad = dL/dw by backpropagation.
  LossValue loss_and_gradient(Network& net, const Batch& b, sim::GaussianRng* dropout, Eigen::VectorXd& grad,
                              double* phys_sq, Eigen::VectorXd* phys_sq_outputs = nullptr);

  // Levenberg-Marquardt: the residual blocks of the training part (`block` samples per Jacobian
  // block for the rate target, 16 windows per block for the angle target), their SSE at net.params,
  // and the number of residuals the SSE sums (the MSE's divisor).
  void residuals(Network& net, Eigen::Index block, const ResidualVisitor& visit);
  double sse(Network& net);
  double residual_weight();

  // (loss, RMSE) over a part, no dropout; NaN for an empty part. `rmse_outputs`, when not null,
  // receives the RMSE of each output in its unit (empty for an empty part).
  std::pair<double, double> evaluate(Network& net, Part p, std::vector<double>* rmse_outputs = nullptr);

 private:
  void for_each_batch(Network& net, const std::vector<Window>& w, std::size_t B,
                      const BatchVisitor& visit) const;
  LossValue batch_loss(Network& net, const Batch& b, sim::GaussianRng* dropout, Eigen::MatrixXd* dy,
                       double* phys_sq, Eigen::VectorXd* phys_sq_outputs = nullptr) const;
  const std::vector<Batch>& fixed_batches();

  const TrainConfig& cfg_;
  std::vector<Series> series_;
  Windows windows_;
  std::vector<Window> order_;  // the training windows in Adam's (shuffled) order
  Normalisation norm_;
  int T_ = 1;                 // samples per window
  bool stateful_ = false;     // LSTM state carried across consecutive windows
  std::vector<Batch> fixed_;  // Levenberg-Marquardt's batches, made on first use
  Eigen::MatrixXd dy_;        // dL/dy of the last loss_and_gradient
};

}  // namespace imucal::host::train
