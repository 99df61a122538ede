// Early stopping with the best weights: see early_stopping.hpp.
#include "train/early_stopping.hpp"

namespace imucal::host::train {

bool EarlyStopping::stop_after(const EpochLog& log, const Eigen::VectorXd& w) {
  if (!have_validation_) {
    best_ = w;
    best_epoch_ = log.epoch;
    return false;
  }
  if (log.validation_loss < best_loss_) {
    best_loss_ = log.validation_loss;
    best_ = w;
    best_epoch_ = log.epoch;
    fails_ = 0;
    return false;
  }
  return patience_ > 0 && ++fails_ >= patience_;
}

}  // namespace imucal::host::train
