// A natural cubic spline through samples (x_k, y_k) with increasing, possibly non-uniform x, for
// several channels at once (the reference's rate axes). On [x_k, x_k+1], h = x_k+1 - x_k, u = x - x_k:
//   y(x) = y_k + b_k u + c_k u^2 + d_k u^3,   y''(x_0) = y''(x_n-1) = 0,
// with the second derivatives M_k = 2 c_k from the tridiagonal system
//   h_k-1 M_k-1 + 2 (h_k-1 + h_k) M_k + h_k M_k+1 = 6 ((y_k+1 - y_k) / h_k - (y_k - y_k-1) / h_k-1).
// Interpolation error O(h^4 y'''') inside, O(h^2) within a few samples of the ends. Units: those of
// x and y; derivative() is in y-units per x-unit. Evaluation outside [x_0, x_n-1] extrapolates the
// end cubic; callers keep to covered().
#pragma once

#include <cstddef>
#include <vector>

namespace imucal::host::align {

class CubicSpline {
 public:
  // x: n >= 3 increasing abscissae; y[c]: channel c, n values each.
  CubicSpline(std::vector<double> x, const std::vector<std::vector<double>>& y);

  std::size_t channels() const { return coef_.size(); }
  double front() const { return x_.front(); }
  double back() const { return x_.back(); }
  // Index k of the interval [x_k, x_k+1] holding x (clamped); `hint` speeds up increasing queries.
  std::size_t interval(double x, std::size_t hint = 0) const;
  double value(std::size_t channel, double x, std::size_t k) const;
  double derivative(std::size_t channel, double x, std::size_t k) const;
  double second_derivative(std::size_t channel, double x, std::size_t k) const;
  const std::vector<double>& knots() const { return x_; }

 private:
  struct Coef {
    std::vector<double> a, b, c, d;
  };
  std::vector<double> x_;
  std::vector<Coef> coef_;
};

}  // namespace imucal::host::align
