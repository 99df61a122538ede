// Early stopping on the validation loss with the best weights kept (thesis Fig. 4.1, MATLAB's
// ValidationPatience): an epoch whose validation loss is below the best so far (at first: the
// initial weights') becomes the best and its weights are kept; `patience` epochs in a row without
// one stop the training (0: never). Without a validation part every epoch is the best, so the last
// weights are kept.
#pragma once

#include <Eigen/Core>

#include "train/train_result.hpp"

namespace imucal::host::train {

class EarlyStopping {
 public:
  EarlyStopping(bool have_validation, int patience, double initial_validation_loss,
                const Eigen::VectorXd& initial_weights)
      : have_validation_(have_validation),
        patience_(patience),
        best_loss_(initial_validation_loss),
        best_(initial_weights) {}
  // After an epoch that left the weights w: true when the patience ran out.
  bool stop_after(const EpochLog& log, const Eigen::VectorXd& w);
  const Eigen::VectorXd& best_weights() const { return best_; }
  int best_epoch() const { return best_epoch_; }  // 0: the initial weights

 private:
  bool have_validation_;
  int patience_;
  double best_loss_;
  Eigen::VectorXd best_;
  int best_epoch_ = 0;
  int fails_ = 0;
};

}  // namespace imucal::host::train
