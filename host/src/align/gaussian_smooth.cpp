#include "align/gaussian_smooth.hpp"

#include <cmath>

namespace imucal::host::align {

std::vector<double> gaussian_smooth(const std::vector<double>& t, const std::vector<double>& y,
                                    double sigma) {
  const std::size_t n = t.size();
  std::vector<double> out(n);
  const double reach = 3.0 * sigma, k = 1.0 / (2.0 * sigma * sigma);
  std::size_t lo = 0, hi = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (t[i] - t[lo] > reach) ++lo;
    while (hi + 1 < n && t[hi + 1] - t[i] <= reach) ++hi;
    double s = 0.0, ws = 0.0;
    for (std::size_t j = lo; j <= hi; ++j) {
      const double d = t[j] - t[i];
      const double wgt = std::exp(-d * d * k);
      s += wgt * y[j];
      ws += wgt;
    }
    out[i] = s / ws;
  }
  return out;
}

}  // namespace imucal::host::align
