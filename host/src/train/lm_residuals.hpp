// Levenberg-Marquardt's residuals e and their Jacobian J = de/dw for the trainer's two targets
// (dense-only networks; Network::output_jacobian), in blocks handed to a visitor, with the SSE
// sum e^2 that the step is judged by:
//   rate:   e_kn = sqrt(m_n) (y_kn - t_kn) per output k and sample n, in blocks of samples
//   angle:  e_t = sqrt(m_t) (a_t - theta_t) of the aligned trapezoid integral a (loss.hpp) of the
//           physical rate r = [base +] out_mean + out_std v of a one-output net, per batch; J rows are
//           the trapezoid sums of the rate's Jacobian rows,
//             da_t/dw = da_{t-1}/dw + dt_t out_std (dv_{t-1}/dw + dv_t/dw) / 2,  da_0/dw = 0.
// Units: rate residuals in the network's z units, angle residuals in rad.
#pragma once

#include <Eigen/Core>

#include <functional>
#include <vector>

#include "train/dataset.hpp"
#include "train/network.hpp"

namespace imucal::host::train {

// One block of residuals e (n) and their Jacobian J (n x params).
using ResidualVisitor = std::function<void(const Eigen::VectorXd& e, const Eigen::MatrixXd& J)>;

// Rate target on (x, t, mask), x: inputs x N, t: outputs x N; `block` samples per Jacobian block.
void rate_residuals(Network& net, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t,
                    const Eigen::VectorXd& mask, Eigen::Index block, const ResidualVisitor& visit);
// Angle target over batches (one residual block per batch).
void angle_residuals(Network& net, const std::vector<Batch>& batches, double out_mean, double out_std,
                     bool residual, const ResidualVisitor& visit);

// SSE of net on (x, t, mask), dropout off. x: inputs x N, t: outputs x N.
double network_sse(Network& net, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t,
                   const Eigen::VectorXd& mask, Eigen::Index block = 8192);
// Angle SSE of a dense-only net over batches (the trapezoid integral, aligned per window).
double angle_sse(Network& net, const std::vector<Batch>& batches, double out_mean, double out_std,
                 bool residual);

// The physical rate (rad/s) of a one-output network's z-scored output y (1 x N) for batch b:
//   r = out_mean + out_std y  [+ b.base row 0 when residual].
Eigen::VectorXd physical_rate(const Eigen::MatrixXd& y, const Batch& b, double out_mean, double out_std,
                              bool residual);

}  // namespace imucal::host::train
