#include "align/cubic_spline.hpp"

#include <algorithm>

#include "io/errors.hpp"

namespace imucal::host::align {

CubicSpline::CubicSpline(std::vector<double> x, const std::vector<std::vector<double>>& y)
    : x_(std::move(x)) {
  const std::size_t n = x_.size();
  if (n < 3) throw InputError("cubic spline: needs at least 3 samples");
  for (std::size_t k = 1; k < n; ++k) {
    if (!(x_[k] > x_[k - 1])) throw InputError("cubic spline: abscissae must increase");
  }
  std::vector<double> h(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) h[k] = x_[k + 1] - x_[k];
  for (const auto& yc : y) {
    // Thomas algorithm on the interior second derivatives M_1 .. M_n-2 (natural ends M = 0).
    std::vector<double> m(n, 0.0), cp(n, 0.0), dp(n, 0.0);
    for (std::size_t k = 1; k + 1 < n; ++k) {
      const double a = h[k - 1], b = 2.0 * (h[k - 1] + h[k]), c = h[k];
      const double r = 6.0 * ((yc[k + 1] - yc[k]) / h[k] - (yc[k] - yc[k - 1]) / h[k - 1]);
      const double den = b - a * cp[k - 1];
      cp[k] = c / den;
      dp[k] = (r - a * dp[k - 1]) / den;
    }
    for (std::size_t k = n - 2; k >= 1; --k) {
      m[k] = dp[k] - cp[k] * m[k + 1];
      if (k == 1) break;
    }
    Coef co;
    co.a.assign(yc.begin(), yc.end() - 1);
    co.b.resize(n - 1);
    co.c.resize(n - 1);
    co.d.resize(n - 1);
    for (std::size_t k = 0; k + 1 < n; ++k) {
      co.b[k] = (yc[k + 1] - yc[k]) / h[k] - h[k] * (2.0 * m[k] + m[k + 1]) / 6.0;
      co.c[k] = m[k] / 2.0;
      co.d[k] = (m[k + 1] - m[k]) / (6.0 * h[k]);
    }
    coef_.push_back(std::move(co));
  }
}

std::size_t CubicSpline::interval(double x, std::size_t hint) const {
  const std::size_t last = x_.size() - 2;
  if (hint > last) hint = last;
  if (x >= x_[hint] && (hint == last || x < x_[hint + 1])) return hint;
  if (hint < last && x >= x_[hint + 1] && (hint + 1 == last || x < x_[hint + 2])) return hint + 1;
  if (x <= x_.front()) return 0;
  if (x >= x_[last]) return last;
  const auto it = std::upper_bound(x_.begin(), x_.end(), x);
  return static_cast<std::size_t>(it - x_.begin()) - 1;
}

double CubicSpline::value(std::size_t ch, double x, std::size_t k) const {
  const Coef& c = coef_[ch];
  const double u = x - x_[k];
  return c.a[k] + u * (c.b[k] + u * (c.c[k] + u * c.d[k]));
}

double CubicSpline::derivative(std::size_t ch, double x, std::size_t k) const {
  const Coef& c = coef_[ch];
  const double u = x - x_[k];
  return c.b[k] + u * (2.0 * c.c[k] + 3.0 * u * c.d[k]);
}

double CubicSpline::second_derivative(std::size_t ch, double x, std::size_t k) const {
  const Coef& c = coef_[ch];
  return 2.0 * c.c[k] + 6.0 * (x - x_[k]) * c.d[k];
}

}  // namespace imucal::host::align
