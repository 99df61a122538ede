#include "align/reference_signal.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace imucal::host::align {
namespace {
// The natural spline's end condition is wrong for a moving signal; its error decays by about 0.27 a
// knot, so the first and last 4 intervals are not used.
constexpr std::size_t kEndKnots = 4;
}  // namespace

ReferenceSignal::ReferenceSignal(const ReferenceSeries& ref, double margin_s)
    : spline_(ref.t_rel, ref.sig),
      dims_(ref.kind == ReferenceKind::kAngle ? 1 : 3),
      quaternion_(ref.kind == ReferenceKind::kQuaternion),
      max_step_(5.0 * ref.median_step()),
      margin_(margin_s) {}

bool ReferenceSignal::covered(double tau, std::size_t& hint) const {
  const std::vector<double>& x = spline_.knots();
  if (!(tau >= x[kEndKnots] && tau <= x[x.size() - 1 - kEndKnots])) return false;
  if (tau < x.front() + margin_ || tau > x.back() - margin_) return false;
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
  if (quaternion_) {
    Eigen::Quaterniond q, q1, q2;
    q.coeffs() << spline_.value(1, tau, hint), spline_.value(2, tau, hint), spline_.value(3, tau, hint),
        spline_.value(0, tau, hint);
    q1.coeffs() << spline_.derivative(1, tau, hint), spline_.derivative(2, tau, hint),
        spline_.derivative(3, tau, hint), spline_.derivative(0, tau, hint);
    q2.coeffs() << spline_.second_derivative(1, tau, hint), spline_.second_derivative(2, tau, hint),
        spline_.second_derivative(3, tau, hint), spline_.second_derivative(0, tau, hint);
    const double n2 = q.squaredNorm();
    v = 2.0 * (q.conjugate() * q1).vec() / n2;
    dv = 2.0 * (q.conjugate() * q2).vec() / n2;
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
