#include "train/levenberg_marquardt.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace imucal::host::train {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

double LevenbergMarquardt::epoch(Network& net, const ResidualBlocks& residuals,
                                 const std::function<double()>& sse) {
  const Index P = static_cast<Index>(net.n_params());
  MatrixXd JtJ = MatrixXd::Zero(P, P);
  VectorXd Jte = VectorXd::Zero(P);
  double sse0 = 0.0;
  residuals([&](const VectorXd& e, const MatrixXd& J) {
    sse0 += e.squaredNorm();
    JtJ.selfadjointView<Eigen::Lower>().rankUpdate(J.transpose());
    Jte.noalias() += J.transpose() * e;
  });
  JtJ = JtJ.selfadjointView<Eigen::Lower>();
  const VectorXd w0 = net.params;
  stalled_ = false;
  while (mu_ <= opt_.mu_max) {
    MatrixXd A = JtJ;
    A.diagonal().array() += mu_;
    const VectorXd dw = A.ldlt().solve(-Jte);
    net.params = w0 + dw;
    const double sse1 = sse();
    if (std::isfinite(sse1) && sse1 < sse0) {
      mu_ = std::max(mu_ * opt_.mu_dec, 1e-20);
      return sse1;
    }
    mu_ *= opt_.mu_inc;
  }
  net.params = w0;
  stalled_ = true;
  return sse0;
}

double LevenbergMarquardt::epoch(Network& net, const MatrixXd& x, const MatrixXd& t, const VectorXd& mask) {
  return epoch(
      net, [&](const ResidualVisitor& visit) { rate_residuals(net, x, t, mask, opt_.block, visit); },
      [&] { return network_sse(net, x, t, mask); });
}

double LevenbergMarquardt::angle_epoch(Network& net, const std::vector<Batch>& batches, double out_mean,
                                       double out_std, bool residual) {
  return epoch(
      net,
      [&](const ResidualVisitor& visit) {
        angle_residuals(net, batches, out_mean, out_std, residual, visit);
      },
      [&] { return angle_sse(net, batches, out_mean, out_std, residual); });
}

}  // namespace imucal::host::train
