// Levenberg-Marquardt for feed-forward (dense-only) networks, as MATLAB's trainlm (thesis 5.3.3):
// residuals e over every training sample and output (train/lm_residuals.hpp), J = de/dw,
//   (J^T J + mu I) dw = -J^T e
// accepted when the SSE sum e^2 falls (then mu *= mu_dec), else mu *= mu_inc and solved again,
// until mu > mu_max. J^T J and J^T e are accumulated over blocks of residuals, so memory is
// O(params^2 + block * params). Defaults are trainlm's: mu 1e-3, dec 0.1, inc 10, max 1e10.
#pragma once

#include <Eigen/Core>

#include <functional>
#include <vector>

#include "train/dataset.hpp"
#include "train/lm_residuals.hpp"
#include "train/network.hpp"

namespace imucal::host::train {

struct LmOptions {
  double mu = 1e-3;
  double mu_dec = 0.1;
  double mu_inc = 10.0;
  double mu_max = 1e10;
  Eigen::Index block = 1024;  // samples per Jacobian block (rate target)
};

// Hands every block of residuals of the current net.params to the visitor.
using ResidualBlocks = std::function<void(const ResidualVisitor&)>;

class LevenbergMarquardt {
 public:
  explicit LevenbergMarquardt(LmOptions opt) : opt_(opt), mu_(opt.mu) {}
  // One trainlm epoch on net.params: J^T J and J^T e from `residuals`, sse() evaluates net.params.
  // Returns the new SSE; sets stalled() when mu passed mu_max without a decrease (params unchanged).
  double epoch(Network& net, const ResidualBlocks& residuals, const std::function<double()>& sse);
  // The same for the rate target on (x, t, mask) (rate_residuals, network_sse).
  double epoch(Network& net, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t, const Eigen::VectorXd& mask);
  // The same for the strapdown angle target of a one-output net (angle_residuals, angle_sse).
  double angle_epoch(Network& net, const std::vector<Batch>& batches, double out_mean, double out_std,
                     bool residual);
  const LmOptions& options() const { return opt_; }
  double mu() const { return mu_; }
  bool stalled() const { return stalled_; }

 private:
  LmOptions opt_;
  double mu_;
  bool stalled_ = false;
};

}  // namespace imucal::host::train
