// Levenberg-Marquardt's residuals and Jacobians of the rate and angle targets: see lm_residuals.hpp.
#include "train/lm_residuals.hpp"

#include <algorithm>

#include "train/loss.hpp"

namespace imucal::host::train {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

void rate_residuals(Network& net, const MatrixXd& x, const MatrixXd& t, const VectorXd& mask, Index block,
                    const ResidualVisitor& visit) {
  MatrixXd J;
  for (Index c0 = 0; c0 < x.cols(); c0 += block) {
    const Index n = std::min(block, x.cols() - c0);
    const MatrixXd y = net.forward(x.middleCols(c0, n), 1, static_cast<int>(n));
    const VectorXd w = mask.segment(c0, n).cwiseSqrt();
    for (int k = 0; k < net.n_outputs(); ++k) {
      net.output_jacobian(k, J);
      J = w.asDiagonal() * J;
      const VectorXd e = w.cwiseProduct((y.row(k) - t.row(k).segment(c0, n)).transpose());
      visit(e, J);
    }
  }
}

void angle_residuals(Network& net, const std::vector<Batch>& batches, double out_mean, double out_std,
                     bool residual, const ResidualVisitor& visit) {
  const Index P = static_cast<Index>(net.n_params());
  MatrixXd Jv, A;
  for (const Batch& b : batches) {
    const MatrixXd y = net.forward(b.x, b.T, b.B);
    const VectorXd rate = physical_rate(y, b, out_mean, out_std, residual);
    const VectorXd a = integrate_aligned(rate, b.dt, b.theta, b.T, b.B);
    net.output_jacobian(0, Jv);  // (T*B) x P, rows in column order t*B + j
    A.setZero(static_cast<Index>(b.T) * b.B, P);
    for (int j = 0; j < b.B; ++j) {
      for (int t = 1; t < b.T; ++t) {
        const Index k = static_cast<Index>(t) * b.B + j;
        A.row(k) = A.row(k - b.B) + (0.5 * b.dt(k) * out_std) * (Jv.row(k - b.B) + Jv.row(k));
      }
    }
    const VectorXd w = b.mask.cwiseSqrt();
    A = w.asDiagonal() * A;
    const VectorXd e = w.cwiseProduct(a - b.theta);
    visit(e, A);
  }
}

double network_sse(Network& net, const MatrixXd& x, const MatrixXd& t, const VectorXd& mask, Index block) {
  double s = 0.0;
  for (Index c0 = 0; c0 < x.cols(); c0 += block) {
    const Index n = std::min(block, x.cols() - c0);
    const MatrixXd& y = net.forward(x.middleCols(c0, n), 1, static_cast<int>(n));
    s += ((y - t.middleCols(c0, n)).array().square().rowwise() * mask.segment(c0, n).transpose().array())
             .sum();
  }
  return s;
}

VectorXd physical_rate(const MatrixXd& y, const Batch& b, double out_mean, double out_std, bool residual) {
  VectorXd r = (out_mean + out_std * y.row(0).array()).matrix().transpose();
  if (residual) r += b.base.row(0).transpose();
  return r;
}

double angle_sse(Network& net, const std::vector<Batch>& batches, double out_mean, double out_std,
                 bool residual) {
  double s = 0.0;
  for (const Batch& b : batches) {
    const MatrixXd& y = net.forward(b.x, b.T, b.B);
    s += angle_loss(LossKind::kSse, physical_rate(y, b, out_mean, out_std, residual), b.dt, b.theta, b.mask,
                    b.T, b.B, nullptr)
             .loss;
  }
  return s;
}

}  // namespace imucal::host::train
