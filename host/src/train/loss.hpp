// Training losses with a per-sample mask m_n in {0, 1} (or any weight >= 0), over a batch whose
// columns are samples (network.hpp's column order t*B + b):
//   MSE, Eq. 5.1:  L = sum_n m_n sum_k (y_kn - t_kn)^2 / (R * K)    R = sum_n m_n, K = outputs
//                  dL/dy = 2 m (y - t) / (R K)                        (Eq. 5.2)
//   SSE, Eq. 5.3:  L = sum_n m_n sum_k (y_kn - t_kn)^2,  dL/dy = 2 m (y - t)   (Eq. 5.4)
// The strapdown angle loss (thesis 5.5, Fig. 5.27): a rate r (rad/s) per sample is integrated
// per window with the trapezoid rule and coarsely aligned to the target angle at the window's
// first sample (the initial angle offset removed):
//   a_0 = theta_0,   a_t = a_{t-1} + dt_t (r_{t-1} + r_t) / 2        (rad; dt_t = t_t - t_{t-1}, s)
// and the MSE or SSE above is taken between a and theta (rad) with the mask, which is 0 on the
// transitions between held angles (5.5.2). dL/dr by the reverse (adjoint) cumulative sum.
#pragma once

#include <Eigen/Core>
#include <string>

namespace imucal::host::train {

enum class LossKind { kMse, kSse };
LossKind parse_loss(const std::string& name);  // "mse" | "sse", else InputError

struct LossValue {
  double loss = 0.0;
  double sum_sq = 0.0;  // sum of m (y - t)^2, for the RMSE
  double weight = 0.0;  // sum of m times the number of outputs
};

// y, t: K x N, mask: N. dy (K x N) receives dL/dy when not null.
LossValue masked_loss(LossKind kind, const Eigen::MatrixXd& y, const Eigen::MatrixXd& t,
                      const Eigen::VectorXd& mask, Eigen::MatrixXd* dy);

// The integrated, aligned angle a (N = T*B, column t*B + b) of rates r with steps dt (dt at t = 0
// is unused).
Eigen::VectorXd integrate_aligned(const Eigen::VectorXd& rate, const Eigen::VectorXd& dt,
                                  const Eigen::VectorXd& theta, int T, int B);

// Strapdown angle loss on rates r (N): returns the loss on a vs theta; dr (N) receives dL/dr.
LossValue angle_loss(LossKind kind, const Eigen::VectorXd& rate, const Eigen::VectorXd& dt,
                     const Eigen::VectorXd& theta, const Eigen::VectorXd& mask, int T, int B,
                     Eigen::VectorXd* dr);

}  // namespace imucal::host::train
