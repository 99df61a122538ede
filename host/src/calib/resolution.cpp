#include "calib/resolution.hpp"

#include <algorithm>
#include <cmath>

namespace imucal::host::calib {

double data_resolution(const std::vector<double>& x, std::size_t begin, std::size_t end) {
  if (end <= begin + 1) return 0.0;
  std::vector<double> v(x.begin() + static_cast<std::ptrdiff_t>(begin),
                        x.begin() + static_cast<std::ptrdiff_t>(end));
  std::sort(v.begin(), v.end());
  const double tie = 1e-9 * std::max(std::abs(v.front()), std::abs(v.back()));
  double q = 0.0;
  for (std::size_t i = 1; i < v.size(); ++i) {
    const double gap = v[i] - v[i - 1];
    if (gap > tie && (q == 0.0 || gap < q)) q = gap;
  }
  return q;
}

}  // namespace imucal::host::calib
