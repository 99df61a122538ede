#include "train/loss.hpp"

#include "io/errors.hpp"

namespace imucal::host::train {

using Eigen::MatrixXd;
using Eigen::VectorXd;

LossKind parse_loss(const std::string& name) {
  if (name == "mse") return LossKind::kMse;
  if (name == "sse") return LossKind::kSse;
  throw InputError("loss '" + name + "' (expected mse or sse)");
}

LossValue masked_loss(LossKind kind, const MatrixXd& y, const MatrixXd& t, const VectorXd& mask,
                      MatrixXd* dy) {
  LossValue v;
  const MatrixXd e = (y - t).array().rowwise() * mask.transpose().array();
  v.sum_sq = (e.array() * (y - t).array()).sum();
  v.weight = mask.sum() * static_cast<double>(y.rows());
  const double scale = kind == LossKind::kMse ? (v.weight > 0 ? 1.0 / v.weight : 0.0) : 1.0;
  v.loss = v.sum_sq * scale;
  if (dy != nullptr) *dy = 2.0 * scale * e;
  return v;
}

VectorXd integrate_aligned(const VectorXd& rate, const VectorXd& dt, const VectorXd& theta, int T, int B) {
  VectorXd a(rate.size());
  for (int b = 0; b < B; ++b) {
    a(b) = theta(b);
    for (int t = 1; t < T; ++t) {
      const Eigen::Index k = static_cast<Eigen::Index>(t) * B + b;
      a(k) = a(k - B) + 0.5 * dt(k) * (rate(k - B) + rate(k));
    }
  }
  return a;
}

LossValue angle_loss(LossKind kind, const VectorXd& rate, const VectorXd& dt, const VectorXd& theta,
                     const VectorXd& mask, int T, int B, VectorXd* dr) {
  const VectorXd a = integrate_aligned(rate, dt, theta, T, B);
  MatrixXd da;
  const LossValue v = masked_loss(kind, a.transpose(), theta.transpose(), mask, dr ? &da : nullptr);
  if (dr == nullptr) return v;
  // Adjoint of the recursion: g_t = dL/da_t accumulated from the end; a_t feeds a_{t+1}.
  dr->setZero(rate.size());
  for (int b = 0; b < B; ++b) {
    double g = 0.0;  // total dL/da_t including every later step
    for (int t = T; t-- > 1;) {
      const Eigen::Index k = static_cast<Eigen::Index>(t) * B + b;
      g += da(0, k);
      (*dr)(k) += 0.5 * dt(k) * g;
      (*dr)(k - B) += 0.5 * dt(k) * g;
    }
  }
  return v;
}

}  // namespace imucal::host::train
