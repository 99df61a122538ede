#include "align/reference_signal.hpp"

#include <cmath>

namespace imucal::host::align {

ReferenceSignal::ReferenceSignal(const ReferenceSeries& ref)
    : spline_(ref.t_rel, ref.sig), dims_(ref.kind == ReferenceKind::kAngle ? 1 : 3), max_step_(5.0 * ref.median_step()) {}

bool ReferenceSignal::covered(double tau, std::size_t& hint) const {
  const std::vector<double>& x = spline_.knots();
  if (!(tau >= x[1] && tau <= x[x.size() - 2])) return false;
  hint = spline_.interval(tau, hint);
  return x[hint + 1] - x[hint] <= max_step_;
}

void ReferenceSignal::eval(double tau, std::size_t& hint, Eigen::Vector3d& v, Eigen::Vector3d& dv) const {
  hint = spline_.interval(tau, hint);
  v.setZero();
  dv.setZero();
  if (dims_ == 1) {
    v(0) = spline_.derivative(0, tau, hint);
    dv(0) = spline_.second_derivative(0, tau, hint);
    return;
  }
  for (int c = 0; c < 3; ++c) {
    v(c) = spline_.value(c, tau, hint);
    dv(c) = spline_.derivative(c, tau, hint);
  }
}

std::vector<double> ReferenceSignal::sample_norms() const {
  const std::vector<double>& x = spline_.knots();
  std::vector<double> n(x.size());
  std::size_t hint = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    Eigen::Vector3d v, dv;
    eval(x[k], hint, v, dv);
    n[k] = v.head(dims_).norm();
  }
  return n;
}

}  // namespace imucal::host::align
